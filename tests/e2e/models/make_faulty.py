"""Writes the faulty stand-ins for the neck's motor net that tests/e2e/faults.spec.ts serves in
place of public/models/motor_neck.onnx, to make a fault happen in the middle of a run:

  motor_neck_nan.onnx     returns NaN for every input but an all-zero row
  motor_neck_throws.onnx  fails inside onnxruntime (a Gather index out of range) for every
                          input but an all-zero row

Both have the neck net's input and output (names, widths) and pass the loader's trial run on
an all-zero row, so the page loads them and the fault comes at the first control tick. Their
outputs are zero deltas otherwise. Run with the training environment's Python (it has onnx):
  python tests/e2e/models/make_faulty.py
"""
from pathlib import Path

import onnx
from onnx import TensorProto, helper

HERE = Path(__file__).parent
INPUT, OUTPUT = "error_activations", "delta_activations"
WIDTH_IN, WIDTH_OUT = 266, 216  # public/models/manifest.json, motor_neck


def const(name, values, dtype=TensorProto.INT64, dims=None):
    return helper.make_node("Constant", [], [name], value=helper.make_tensor(name + "_v", dtype, dims or [len(values)], values))


def zero_deltas():
    """delta = 0 · x[:, :WIDTH_OUT]: the neck's width, and 0 for any finite row."""
    return [
        const("starts", [0]), const("ends", [WIDTH_OUT]), const("axes", [1]),
        helper.make_node("Slice", [INPUT, "starts", "ends", "axes"], ["head"]),
        const("zero", [0.0], TensorProto.FLOAT, []),
        helper.make_node("Mul", ["head", "zero"], ["deltas"]),
        # s = Σx² per row (0 for the loader's all-zero trial row)
        const("keep_axes", [1]),
        helper.make_node("ReduceSumSquare", [INPUT, "keep_axes"], ["s"], keepdims=1),
    ]


def model(nodes, name):
    graph = helper.make_graph(
        nodes, name,
        [helper.make_tensor_value_info(INPUT, TensorProto.FLOAT, ["rows", WIDTH_IN])],
        [helper.make_tensor_value_info(OUTPUT, TensorProto.FLOAT, ["rows", WIDTH_OUT])],
    )
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 18)], producer_name="homunculus tests")
    m.ir_version = 8  # what onnxruntime (web and Python) reads; onnx's default is newer
    onnx.checker.check_model(m)
    return m


def nan_model():
    # delta + sqrt(−s): sqrt(−0) = 0 on the trial row, NaN on any other.
    return model(zero_deltas() + [
        helper.make_node("Neg", ["s"], ["minus_s"]),
        helper.make_node("Sqrt", ["minus_s"], ["root"]),
        helper.make_node("Add", ["deltas", "root"], [OUTPUT]),
    ], "motor_neck_nan")


def throwing_model():
    # Gather at index ⌊s·10⁹⌋ of a one-column tensor: 0 on the trial row, out of range on any other.
    return model(zero_deltas() + [
        const("big", [1e9], TensorProto.FLOAT, []),
        helper.make_node("Mul", ["s", "big"], ["scaled"]),
        helper.make_node("Cast", ["scaled"], ["index"], to=TensorProto.INT64),
        const("flat", [-1]),
        helper.make_node("Reshape", ["index", "flat"], ["indices"]),
        helper.make_node("Gather", ["s", "indices"], ["picked"], axis=1),
        helper.make_node("Mul", ["picked", "zero"], ["nothing"]),
        helper.make_node("Add", ["deltas", "nothing"], [OUTPUT]),
    ], "motor_neck_throws")


if __name__ == "__main__":
    for name, build in (("motor_neck_nan.onnx", nan_model), ("motor_neck_throws.onnx", throwing_model)):
        onnx.save(build(), HERE / name)
        print(f"wrote {HERE / name}")
