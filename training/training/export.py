"""Export (thesis 4.4 in the browser): one ONNX file per network with named inputs and
outputs and the normalisation inside → layer weights stored as float16 (config
`weights_dtype`; a Cast back to float32 per weight, folded by onnxruntime at load) →
`onnx.checker` → onnxruntime parity with torch (≤ 1e-5, against the torch model with the
same rounded weights) → the accuracy cost of the rounding on validation rows → manifest.json
(the contract the web loader checks), parity fixtures for the onnxruntime-web test, a
loss-curve PNG per network and a markdown report.

parity_fixture.json holds, per network, a few validation input rows and torch's outputs on
them (the forward pass of the module being exported, float16-rounded weights included), with
onnxruntime's largest difference from torch on those rows; the web test compares
onnxruntime-web with torch's numbers, not with onnxruntime's. `python -m training parity
--out DIR` rewrites DIR's fixture the same way without retraining: torch modules with the
weights and normalisation read back from DIR's ONNX files (checked against the manifest's
sha256s), run on the fixture's input rows (torch_parity_fixture); the ONNX files and the
manifest are left as they are.

    python -m training export --config tiny --out /tmp/models     # after train
    python -m training export --config full --networks limb_perception   # re-export some, keep the rest

Re-exporting some networks (`--networks`) writes their files anew and keeps the others as
OUT's manifest lists them, checked first (same config, each file there with its sha256 and
its input and output sizes): a retrained net can ship without the checkpoints of the rest.
Each manifest entry says when its file was exported.

Every file is replaced whole (files.replacing), the manifest after the files it lists and
the card (which records the manifest's sha256) after it: an export killed part way leaves
the previous manifest, against whose sha256s the loader refuses a file it does not list,
until the export runs again.
"""

import base64
import contextlib
import datetime
import hashlib
import io
import json
import logging
from pathlib import Path

import numpy as np
import onnx
from onnx import helper, numpy_helper
import onnxruntime as ort
import torch

from .card import write_model_card
from .config import PAGE_BUDGET_BYTES
from .files import replacing, write_file
from .report import write_loss_curve, write_report
from .examples import Examples, split
from .model import build_model, current_columns, features_of
from .synth import load_set

MANIFEST_FORMAT = "homunculus-models v1"
FIXTURE_FORMAT = "homunculus-parity v2"  # v2: the expected outputs are torch's (v1 held onnxruntime's)
FIXTURE_ENCODING = "base64 little-endian float32, row-major"
FIXTURE_EXPECTED = "torch"  # whose forward pass the fixture's y is
PARITY_TOLERANCE = 1e-5
PARITY_ROWS = 16
COST_ROWS = 4096  # validation rows on which the float16 rounding's accuracy cost is measured
FIXTURE_ROWS = 2  # rows per network in parity_fixture.json (an ONV row is 43 kB)


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def gemm_weights_to_half(model_proto: onnx.ModelProto) -> int:
    """Stores every Gemm/MatMul weight initializer as float16 behind a Cast to float32, in
    place; returns how many were converted. The graph's inputs, outputs and arithmetic stay
    float32 (onnxruntime folds the Casts into float32 constants when the session opens)."""
    graph = model_proto.graph
    initializers = {i.name: i for i in graph.initializer}
    casts, converted = [], set()
    for node in graph.node:
        if node.op_type not in ("Gemm", "MatMul") or len(node.input) < 2:
            continue
        name = node.input[1]
        init = initializers.get(name)
        if init is None or init.data_type != onnx.TensorProto.FLOAT or name in converted:
            continue
        half = numpy_helper.from_array(numpy_helper.to_array(init).astype(np.float16), f"{name}.f16")
        graph.initializer.remove(init)
        graph.initializer.append(half)
        casts.append(helper.make_node("Cast", [half.name], [name], to=onnx.TensorProto.FLOAT, name=f"{name}.cast"))
        converted.add(name)
    for k, cast in enumerate(casts):
        graph.node.insert(k, cast)
    return len(converted)


def round_weights_to_half(model: torch.nn.Module) -> torch.nn.Module:
    """The torch model as the float16 export computes it: Linear weights rounded to float16."""
    with torch.no_grad():
        for layer in model.modules():
            if isinstance(layer, torch.nn.Linear):
                layer.weight.copy_(layer.weight.half().float())
    return model


def _physical_rmse(predict, x, y) -> list:
    return np.sqrt(((predict(x) - y) ** 2).mean(0)).tolist()


def export_network(spec, config, checkpoint: dict, data_dir: Path, out: Path, log=print) -> dict:
    if config.weights_dtype not in ("float16", "float32"):
        raise ValueError(f"weights_dtype must be 'float16' or 'float32', got {config.weights_dtype!r}")
    model = build_model(spec, config)
    model.load_state_dict(checkpoint["model"])
    model.eval()
    trained = build_model(spec, config)  # the float32 model as trained, for the rounding's cost
    trained.load_state_dict(checkpoint["model"])
    trained.eval()
    path = Path(out) / f"{spec.name}.onnx"
    example = torch.zeros(2, spec.n_in)
    logging.getLogger("torch.onnx").setLevel(logging.ERROR)  # torchvision-missing notices
    chatter = io.StringIO()
    with replacing(path) as partial:
        with contextlib.redirect_stdout(chatter):  # the exporter's step-by-step progress lines
            torch.onnx.export(
                model, (example,), partial, input_names=[spec.input_name], output_names=[spec.output_name],
                dynamic_shapes=({0: torch.export.Dim("batch", min=1, max=4096)},), dynamo=True, external_data=False,
            )
        if config.weights_dtype == "float16":
            proto = onnx.load(partial)
            gemm_weights_to_half(proto)
            onnx.save(proto, partial)
            round_weights_to_half(model)
        onnx.checker.check_model(onnx.load(partial), full_check=True)
    # Parity on real validation rows.
    examples = Examples(spec, load_set(data_dir, spec.dataset), in_memory=False)  # a few thousand rows
    x, _ = examples.batch(np.asarray(checkpoint["validation_rows"][:PARITY_ROWS]))
    with torch.no_grad():
        expected = model(x).numpy()
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    got = session.run([spec.output_name], {spec.input_name: x.numpy()})[0]
    parity = float(np.abs(got - expected).max())
    if not parity <= PARITY_TOLERANCE:
        raise RuntimeError(f"{path.name}: onnxruntime differs from torch by {parity:.3g} (> {PARITY_TOLERANCE})")
    # What the float16 rounding costs: validation RMSE (output units) of the exported model
    # and of the float32 one on the same validation rows.
    _, val_rows = split(examples.n, config.validation_fraction, config.seed)
    xv, yv = examples.batch(val_rows[:COST_ROWS])
    with torch.no_grad():
        rmse_f32 = _physical_rmse(lambda a: trained(a).numpy(), xv, yv.numpy())
    rmse_onnx = _physical_rmse(lambda a: session.run([spec.output_name], {spec.input_name: a.numpy()})[0], xv, yv.numpy())
    cost = {"rows": len(xv), "validation_rmse_float32": rmse_f32, "validation_rmse_exported": rmse_onnx,
            "worst_relative_change": max(abs(a - b) / b if b > 0 else 0.0 for a, b in zip(rmse_onnx, rmse_f32))}
    plot = write_loss_curve(spec, checkpoint, Path(out) / "loss_curves" / f"{spec.name}.png")
    log(f"  {path.name}: {path.stat().st_size / 1e6:.2f} MB ({config.weights_dtype} weights, validation RMSE change "
        f"{100 * cost['worst_relative_change']:.2g} %), checker ok, onnxruntime vs torch {parity:.2g}")
    entry = {
        "name": spec.name, "number": spec.number, "kind": spec.kind, "file": path.name,
        "sha256": sha256(path), "bytes": path.stat().st_size,
        "input": {"name": spec.input_name, "shape": [None, spec.n_in], "dtype": "float32", "layout": spec.input_layout},
        "output": {"name": spec.output_name, "shape": [None, spec.n_out], "dtype": "float32", "layout": spec.output_layout},
        "hidden": list(checkpoint["hidden"]), "activation": "relu", "weights": checkpoint["weights"],
        "input_features": features_of(spec, config),  # model.FEATURES: the fixed stage before the first layer
        "weights_dtype": config.weights_dtype, "weights_rounding_cost": cost,
        "normalisation": ("inside the model: y = net((x − μx)/σx)·σy + μy, from the training split"
                          + (f"; the net predicts a_d and returns Δa = a_d − a_c (a_c = input columns {model.current[0]}…{model.current[1] - 1})"
                             if model.current is not None else "")),
        "training": {
            "config": config.name, "samples": checkpoint["samples"], "train_samples": checkpoint["train_samples"],
            "validation_samples": checkpoint["validation_samples"], "epochs": len(checkpoint["history"]["validation_loss"]),
            "stopped": checkpoint["history"]["stopped"], "validation_loss": checkpoint["validation_loss"],
            "loss": loss_text(spec, config),
            "validation_rmse": checkpoint["validation_rmse"], "seconds": round(checkpoint["train_seconds"], 1),
            # Where torch trained it (device.describe); None in checkpoints made before it was recorded.
            "device": checkpoint.get("device"),
            "loss_curve": str(plot.relative_to(out)),
            # Motor nets: the DAgger rounds after the base training (dagger.py), None otherwise.
            "dagger": checkpoint.get("dagger"),
            # Perception nets: the polish at a lower learning rate (polish.py), None otherwise.
            "polish": checkpoint.get("polish"),
            "base_validation_loss": checkpoint.get("base_validation_loss"),
            # Motor nets fine-tuned from a shipped file (warm_start.py): its name and sha256; None otherwise.
            "initialised_from": checkpoint.get("initialised_from"),
            # Limb motor nets: the oracle's pace in their data (config.limb_oracle_step_limit, rad);
            # absent for nets made before it was a setting (the simulator's default).
            **({"teacher_step_limit": checkpoint["training_key"]["oracle_step_limit"]}
               if "oracle_step_limit" in checkpoint.get("training_key", {}) else {}),
        },
        "parity_onnxruntime_vs_torch": parity,
        "closed_loop": None,  # the closed-loop figures are the eval's records (closed_loop_*.json, card.py)
    }
    fixture = fixture_entry(spec, model, session, x.numpy()[:FIXTURE_ROWS])
    return entry, fixture


def fixture_entry(spec, model: torch.nn.Module, session, x: np.ndarray) -> dict:
    """A parity_fixture.json network: the input rows `x`, torch's outputs on them (`model`, the
    torch module as the file computes it) and onnxruntime's largest difference from torch on
    them, which must be within PARITY_TOLERANCE."""
    x = np.array(x, dtype=np.float32)  # a writable copy (a decoded fixture is a read-only buffer)
    with torch.no_grad():
        y = model(torch.from_numpy(x)).numpy()
    got = session.run([spec.output_name], {spec.input_name: x})[0]
    parity = float(np.abs(got - y).max())
    if not parity <= PARITY_TOLERANCE:
        raise RuntimeError(f"{spec.name}: onnxruntime differs from torch by {parity:.3g} on the fixture rows (> {PARITY_TOLERANCE})")
    return {"name": spec.name, "input": spec.input_name, "output": spec.output_name, "rows": len(x),
            "n_in": spec.n_in, "n_out": spec.n_out, "x": _b64(x), "y": _b64(y), "onnxruntime_vs_torch": parity}


def write_fixture(out: Path, fixtures: list) -> Path:
    path = Path(out) / "parity_fixture.json"
    write_file(path, json.dumps({"format": FIXTURE_FORMAT, "expected": FIXTURE_EXPECTED, "tolerance": PARITY_TOLERANCE,
                                 "encoding": FIXTURE_ENCODING,
                                 "about": "y is the torch module's forward pass on x (float16-rounded weights, as the ONNX file "
                                          "stores them); onnxruntime_vs_torch is Python onnxruntime's max |Δ| from it",
                                 "networks": fixtures}) + "\n")
    return path


def decode_floats(text: str, rows: int, cols: int) -> np.ndarray:
    return np.frombuffer(base64.b64decode(text), dtype="<f4").reshape(rows, cols)


def torch_module_from_file(spec, config, entry: dict, models_dir: Path) -> torch.nn.Module:
    """The torch module a shipped file computes: `spec`'s MLP (the entry's hidden widths and
    input features) with the weights and normalisation read from the file, which must have
    the manifest entry's sha256."""
    from .warm_start import onnx_state_dict

    path = Path(models_dir) / entry["file"]
    if sha256(path) != entry["sha256"]:
        raise ValueError(f"{path} differs from its manifest sha256")
    model = build_model(spec, config, hidden=entry["hidden"], features=entry["input_features"])
    try:
        model.load_state_dict(onnx_state_dict(path))
    except RuntimeError as e:
        raise ValueError(f"{path.name} does not hold the {spec.name} its manifest entry describes: {e}") from None
    return model.eval()


def torch_parity_fixture(specs, models_dir: Path, log=print) -> Path:
    """Rewrites models_dir/parity_fixture.json with torch's outputs (module header): per network
    of the manifest, the fixture's input rows through torch_module_from_file, checked against
    onnxruntime on the same file (fixture_entry). Reads the input rows from the fixture there."""
    from .config import get_config

    models_dir = Path(models_dir)
    manifest = json.loads((models_dir / "manifest.json").read_text())
    old = {f["name"]: f for f in json.loads((models_dir / "parity_fixture.json").read_text())["networks"]}
    config = get_config(manifest["config"])
    by_name = {spec.name: spec for spec in specs}
    fixtures = []
    for entry in manifest["networks"]:
        spec, previous = by_name.get(entry["name"]), old.get(entry["name"])
        if spec is None or previous is None:
            raise ValueError(f"{entry['name']}: no network spec or no fixture rows to regenerate it from")
        model = torch_module_from_file(spec, config, entry, models_dir)
        session = ort.InferenceSession(str(models_dir / entry["file"]), providers=["CPUExecutionProvider"])
        fixture = fixture_entry(spec, model, session, decode_floats(previous["x"], previous["rows"], previous["n_in"]))
        log(f"  {spec.name}: torch outputs on {fixture['rows']} rows, onnxruntime vs torch {fixture['onnxruntime_vs_torch']:.2g}")
        fixtures.append(fixture)
    return write_fixture(models_dir, fixtures)


def loss_text(spec, config) -> str:
    """What the validation loss measures (fit.row_weights, MLP.normalised_target)."""
    text = "MSE of normalised outputs, 1.0 = predicting the mean"
    if current_columns(spec, config) is not None:
        text = "MSE of the normalised desired activations a_d = a_c + Δa, 1.0 = predicting their mean"
    if spec.kind == "foveation" and config.foveation_relative_loss_deg:
        text += f"; rows weighted by 1/(|Δ| + {config.foveation_relative_loss_deg:g}°)², so not comparable with an unweighted loss"
    return text


def check_page_budget(specs, config, checkpoints: dict, budget: int = PAGE_BUDGET_BYTES, kept: dict = None) -> int:
    """The weights' bytes as stored ({float16: 2, float32: 4} per weight; the files add a few
    kB each), of the networks exported from `checkpoints` and those `kept` (manifest entries,
    stored as their weights_dtype says); raises before anything is written when they exceed
    the page's budget."""
    size = {"float16": 2, "float32": 4}
    kept = kept or {}
    weights = {spec.name: (kept[spec.name] if spec.name in kept else checkpoints[spec.name])["weights"] for spec in specs}
    total = sum(w * size[kept[n]["weights_dtype"] if n in kept else config.weights_dtype] for n, w in weights.items())
    if total > budget:
        largest = sorted(weights.items(), key=lambda kv: -kv[1])[:3]
        raise RuntimeError(f"the {len(specs)} networks' weights take {total / 1e6:.1f} MB as {config.weights_dtype}, over the page budget "
                           f"of {budget / 1e6:.0f} MB (largest: {', '.join(f'{n} {w:,}' for n, w in largest)} weights): narrow them, "
                           f"or store float16")
    return total


def kept_networks(specs, config, out: Path) -> tuple:
    """The manifest entries and parity fixtures of `specs` as OUT ships them, by name, after
    checking that they can stay: OUT's manifest is of `config`, and each network's file is
    there with the sha256 and the input and output sizes its entry and the spec say."""
    out = Path(out)
    try:
        manifest = json.loads((out / "manifest.json").read_text())
        fixture_file = json.loads((out / "parity_fixture.json").read_text())
    except FileNotFoundError as e:
        raise FileNotFoundError(f"keeping the networks not re-exported needs {e.filename}: export all 15 instead") from None
    if fixture_file.get("format") != FIXTURE_FORMAT:
        raise ValueError(f"{out / 'parity_fixture.json'} is {fixture_file.get('format')!r}, not {FIXTURE_FORMAT!r} (torch's outputs): "
                         f"run `python -m training parity --out {out}` first, or export all 15")
    if manifest.get("config") != config.name:
        raise ValueError(f"{out / 'manifest.json'} is of config {manifest.get('config')!r}, not {config.name!r}: export all 15 instead")
    shipped = {e["name"]: e for e in manifest["networks"]}
    fixtures = {f["name"]: f for f in fixture_file["networks"]}
    entries = {}
    for spec in specs:
        entry = shipped.get(spec.name)
        if entry is None or spec.name not in fixtures:
            raise ValueError(f"{out / 'manifest.json'} has no network {spec.name!r} to keep: export it too")
        path = out / entry["file"]
        if not path.exists() or sha256(path) != entry["sha256"]:
            raise ValueError(f"{path} is missing or differs from its manifest sha256: export {spec.name} too")
        if (entry["input"]["shape"][1], entry["output"]["shape"][1]) != (spec.n_in, spec.n_out):
            raise ValueError(f"{spec.name} ships {entry['input']['shape'][1]} → {entry['output']['shape'][1]}, the model now has "
                             f"{spec.n_in} → {spec.n_out}: export it too")
        entries[spec.name] = {**entry, "exported": entry.get("exported", manifest.get("created"))}
    return entries, fixtures


def export_all(specs, config, checkpoints: dict, data_dir: Path, out: Path, log=print, only=None) -> Path:
    """Exports every network of `specs` — or only those named in `only`, keeping the rest as
    OUT ships them (kept_networks) — and writes the manifest, fixtures, report and card."""
    out = Path(out)
    now = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    fresh = [spec for spec in specs if only is None or spec.name in only]
    kept, kept_fixtures = kept_networks([spec for spec in specs if spec not in fresh], config, out) if len(fresh) < len(specs) else ({}, {})
    check_page_budget(specs, config, checkpoints, kept=kept)
    out.mkdir(parents=True, exist_ok=True)
    log(f"export: {len(fresh)} networks into {out}" + (f", keeping {len(kept)} as shipped ({', '.join(kept)})" if kept else ""))
    entries, fixtures = [], []
    for spec in specs:
        if spec.name in kept:
            entry, fixture = kept[spec.name], kept_fixtures[spec.name]
        else:
            entry, fixture = export_network(spec, config, checkpoints[spec.name], data_dir, out, log)
            entry["exported"] = now
        entries.append(entry)
        fixtures.append(fixture)
    manifest = {
        "format": MANIFEST_FORMAT, "config": config.name,
        "created": now,
        "torch": torch.__version__, "onnxruntime": ort.__version__, "total_bytes": sum(e["bytes"] for e in entries),
        "networks": entries,
    }
    write_fixture(out, fixtures)
    write_report(manifest, out / "report.md")
    write_file(out / "manifest.json", json.dumps(manifest, indent=1, ensure_ascii=False) + "\n")
    write_model_card(manifest, out)
    log(f"export: manifest.json ({len(entries)} networks, {manifest['total_bytes'] / 1e6:.1f} MB), report.md")
    return out / "manifest.json"
