"""The training pipeline end to end on the tiny config (`python -m training all --config
tiny`): 15 ONNX models that pass onnx.checker, match torch in onnxruntime within 1e-5, a
manifest whose hashes and shapes describe the files, parity fixtures of torch's outputs that
onnxruntime reproduces, loss curves and a report; a rerun resumes instead of redoing; bad options are
refused with the value named. HOMUNCULUS_TINY_OUT, when set, keeps the output (the test
layer then runs the onnxruntime-web parity test on it)."""

import dataclasses
import base64
import hashlib
import json
import time
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch
from conftest import run_training  # the `tiny` fixture is conftest's too

TRAINING = Path(__file__).resolve().parents[1]
REPO = TRAINING.parent


def decode(s, rows, cols):
    return np.frombuffer(base64.b64decode(s), dtype="<f4").reshape(rows, cols)


def test_fifteen_models_pass_the_checker_and_match_the_manifest(tiny):
    out, manifest, _ = tiny
    assert manifest["format"] == "homunculus-models v1"
    nets = manifest["networks"]
    assert sorted(n["number"] for n in nets) == list(range(1, 16))
    assert len({n["name"] for n in nets}) == 15
    for n in nets:
        path = out / n["file"]
        assert hashlib.sha256(path.read_bytes()).hexdigest() == n["sha256"], n["file"]
        assert path.stat().st_size == n["bytes"]
        model = onnx.load(path)
        onnx.checker.check_model(model, full_check=True)
        (inp,), (outp,) = model.graph.input, model.graph.output
        assert inp.name == n["input"]["name"] and outp.name == n["output"]["name"]
        assert inp.type.tensor_type.shape.dim[1].dim_value == n["input"]["shape"][1]
        assert outp.type.tensor_type.shape.dim[1].dim_value == n["output"]["shape"][1]
        assert (out / n["training"]["loss_curve"]).stat().st_size > 1000
        assert np.isfinite(n["training"]["validation_loss"])
    assert "| 15 | motor_right_leg |" in (out / "report.md").read_text()
    # The limb nets record the pace of the oracle in their data; the neck's data are at the sim's own.
    pace = {n["name"]: n["training"].get("teacher_step_limit") for n in nets if n["kind"] == "motor"}
    from training.config import get_config

    limb_pace = get_config("tiny").limb_oracle_step_limit
    assert limb_pace == 1.0  # the cycle's oracle's reaching pace (config.py)
    assert pace == {"motor_neck": None, **{f"motor_{l}": limb_pace for l in ("left_arm", "right_arm", "left_leg", "right_leg")}}


def test_weights_are_stored_as_float16_at_a_measured_small_cost(tiny):
    """config weights_dtype float16: every layer weight is a float16 initializer behind a Cast
    (inputs, outputs, biases and normalisation stay float32), and the rounding changes each
    network's validation RMSE by under 1 % (measured on up to 4,096 validation rows)."""
    out, manifest, _ = tiny
    for n in manifest["networks"]:
        assert n["weights_dtype"] == "float16"
        graph = onnx.load(out / n["file"]).graph
        dtypes = {i.name: i.data_type for i in graph.initializer}
        weights = [node.input[1] for node in graph.node if node.op_type == "Gemm"]
        assert len(weights) == len(n["hidden"]) + 1
        casts = {node.output[0]: node.input[0] for node in graph.node if node.op_type == "Cast"}
        for w in weights:
            assert dtypes[casts[w]] == onnx.TensorProto.FLOAT16, (n["name"], w)
        assert graph.input[0].type.tensor_type.elem_type == onnx.TensorProto.FLOAT
        cost = n["weights_rounding_cost"]
        assert cost["rows"] > 0 and cost["worst_relative_change"] < 0.01, (n["name"], cost)


def test_onnxruntime_matches_torch_checkpoints(tiny):
    """Independently of the exporter's own check: rebuild each torch model from its
    checkpoint and compare with onnxruntime on random inputs in the input's range, within
    1e-4 relative to the output (absolute below 1)."""
    from training.config import get_config
    from training.export import round_weights_to_half
    from training.networks import network_specs
    from training.model import build_model

    out, manifest, _ = tiny
    rng = np.random.default_rng(0)
    worst = 0.0
    for n in manifest["networks"]:
        # A motor net ships from its last DAgger round (dagger.py), a perception net polished (polish.py).
        rounds = n["training"]["dagger"]
        name = f"{n['name']}.dagger{len(rounds)}" if rounds else f"{n['name']}.polish"
        ckpt = torch.load(out / "work" / "checkpoints" / f"{name}.pt", weights_only=False)
        from training.networks import NetworkSpec

        spec = NetworkSpec(**{**ckpt["spec"], "label_columns": tuple(ckpt["spec"]["label_columns"])})
        config = get_config("tiny")
        model = build_model(spec, config)
        model.load_state_dict(ckpt["model"])
        model.eval()
        assert n["weights_dtype"] == config.weights_dtype
        if n["weights_dtype"] == "float16":
            round_weights_to_half(model)  # what the file stores
        x = rng.uniform(0, 1, size=(8, spec.n_in)).astype(np.float32)
        with torch.no_grad():
            expected = model(torch.from_numpy(x)).numpy()
        session = ort.InferenceSession(str(out / n["file"]), providers=["CPUExecutionProvider"])
        got = session.run(None, {spec.input_name: x})[0]
        # float32 round-off in different summation orders grows with the activations' size:
        # random inputs, far outside the training range, drive some nets' outputs near 10 and
        # gave 1.96e-5 absolute once. An export fault (normalisation, fixed stage, a layer,
        # the float16 weights) moves the outputs by 1e-2 or more.
        worst = max(worst, float((np.abs(got - expected) / np.maximum(1.0, np.abs(expected))).max()))
    print(f"\nworst |onnxruntime − torch| / max(1, |torch|) over 15 nets: {worst:.2g}")
    assert worst <= 1e-4


def test_parity_fixture_holds_torch_outputs_that_onnxruntime_reproduces(tiny):
    """The fixture's y is the exported torch module's forward pass (the checkpoint with its
    float16-rounded weights), not onnxruntime's; onnxruntime agrees within the tolerance."""
    from training.config import get_config
    from training.export import round_weights_to_half
    from training.model import build_model
    from training.networks import NetworkSpec

    out, manifest, _ = tiny
    fixture = json.loads((out / "parity_fixture.json").read_text())
    assert (fixture["format"], fixture["expected"], fixture["tolerance"]) == ("homunculus-parity v2", "torch", 1e-5)
    assert len(fixture["networks"]) == 15
    for f in fixture["networks"]:
        entry = next(n for n in manifest["networks"] if n["name"] == f["name"])
        x, y = decode(f["x"], f["rows"], f["n_in"]), decode(f["y"], f["rows"], f["n_out"])
        rounds = entry["training"]["dagger"]
        name = f"{entry['name']}.dagger{len(rounds)}" if rounds else f"{entry['name']}.polish"
        ckpt = torch.load(out / "work" / "checkpoints" / f"{name}.pt", weights_only=False)
        spec = NetworkSpec(**{**ckpt["spec"], "label_columns": tuple(ckpt["spec"]["label_columns"])})
        model = build_model(spec, get_config("tiny"))
        model.load_state_dict(ckpt["model"])
        round_weights_to_half(model.eval())
        with torch.no_grad():
            np.testing.assert_allclose(model(torch.from_numpy(x.copy())).numpy(), y, rtol=0, atol=1e-6, err_msg=f["name"])
        session = ort.InferenceSession(str(out / entry["file"]), providers=["CPUExecutionProvider"])
        got = session.run(None, {f["input"]: x})[0]
        assert np.abs(got - y).max() <= 1e-5 and f["onnxruntime_vs_torch"] <= 1e-5, f["name"]


def test_a_rerun_resumes_from_the_work_directory(tiny):
    out, _, _ = tiny
    started = time.time()
    r = run_training("train", "--config", "tiny", "--out", str(out))
    assert r.returncode == 0, r.stderr[-2000:]
    # 15 networks and the 5 motor nets' DAgger rounds (training/dagger.py).
    assert r.stdout.count("kept") == 15 + 5 + 10 and r.stdout.count("DAgger round 1: done") == 5, r.stdout
    assert r.stdout.count("polish: done") == 10, r.stdout
    assert time.time() - started < 120


def test_networks_selects_what_to_train(tiny):
    out, _, _ = tiny
    r = run_training("train", "--config", "tiny", "--out", str(out), "--networks", "motor,foveation_left")
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.count("kept") == 6 + 5 + 1 and "train: 6 networks" in r.stdout, r.stdout


def test_an_export_of_some_networks_keeps_the_others_as_shipped(tiny, tmp_path):
    """`export --networks` writes those anew and keeps the rest as OUT's manifest has them,
    after checking each kept file against its sha256 (a retrained net ships without the
    others' checkpoints)."""
    import shutil

    out, manifest, _ = tiny
    copy = tmp_path / "models"
    shutil.copytree(out, copy, ignore=shutil.ignore_patterns("work"))
    args = ("export", "--config", "tiny", "--out", str(copy), "--work", str(out / "work"), "--networks", "motor_neck")
    r = run_training(*args)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "export: 1 networks" in r.stdout and "keeping 14 as shipped" in r.stdout, r.stdout
    again = json.loads((copy / "manifest.json").read_text())
    before = {n["name"]: n for n in manifest["networks"]}
    assert [n["name"] for n in again["networks"]] == list(before)
    for n in again["networks"]:
        if n["name"] == "motor_neck":
            assert n["exported"] == again["created"] > manifest["created"]
        else:
            assert n == before[n["name"]] and n["exported"] == manifest["created"]
    fixtures = json.loads((copy / "parity_fixture.json").read_text())["networks"]
    assert [f["name"] for f in fixtures] == list(before)
    (copy / "foveation_left.onnx").write_bytes(b"not a model")
    r = run_training(*args)
    assert r.returncode != 0 and "foveation_left.onnx is missing or differs from its manifest sha256" in r.stderr, r.stderr[-2000:]


def test_a_motor_net_starts_from_a_shipped_file(tiny, tmp_path):
    """`train --warm-from DIR --networks …` reads the named motor nets back from DIR's ONNX
    files (checked against DIR's manifest), fine-tunes them and runs their DAgger rounds;
    `export` with the same DIR ships them, and the manifest names the file each started
    from. A file that differs from its manifest, or a perception net, is refused by name."""
    import shutil

    out, manifest, _ = tiny
    warm, copy, work = tmp_path / "before", tmp_path / "models", tmp_path / "work"
    for d in (warm, copy):
        shutil.copytree(out, d, ignore=shutil.ignore_patterns("work"))
    shutil.copytree(out / "work" / "data" / "right_arm", work / "data" / "right_arm")
    common = ("--config", "tiny", "--out", str(copy), "--work", str(work), "--networks", "motor_right_arm", "--warm-from", str(warm))
    r = run_training("train", *common)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    entry = {n["name"]: n for n in manifest["networks"]}["motor_right_arm"]
    assert f"from motor_right_arm.onnx (sha256 {entry['sha256'][:12]}" in r.stdout, r.stdout
    # The weights read back are the shipped net's: its loss on the validation rows it was
    # trained with, but for the float16 rounding of the file.
    before = float(r.stdout.split("validation loss ")[1].split(" on the base set")[0])
    base_loss = entry["training"]["base_validation_loss"]
    assert abs(before - base_loss) <= 0.5 * base_loss or before < base_loss, (before, base_loss)
    assert "motor_right_arm DAgger round 1: validation loss" in r.stdout
    r = run_training("export", *common)
    assert r.returncode == 0 and "keeping 14 as shipped" in r.stdout, r.stdout[-2000:] + r.stderr[-2000:]
    shipped = {n["name"]: n for n in json.loads((copy / "manifest.json").read_text())["networks"]}["motor_right_arm"]
    assert shipped["training"]["initialised_from"]["sha256"] == entry["sha256"] and shipped["sha256"] != entry["sha256"]
    assert [d["round"] for d in shipped["training"]["dagger"]] == [1]  # tiny's warm_dagger_rounds
    # With no rounds after a warm start (the full config's warm_dagger_rounds), the warm
    # checkpoint itself is the result: kept from the run above, no round synthesised.
    from training.config import get_config
    from training.networks import human_specs
    from training.train import select_networks, train_all
    import homunculus_sim

    config = dataclasses.replace(get_config("tiny"), warm_dagger_rounds=0)
    specs = select_networks(human_specs(homunculus_sim.Human(seed=0)), "motor_right_arm")
    lines = []
    result = train_all(specs, config, work / "data", work / "checkpoints", log=lines.append, warm_from=warm)["motor_right_arm"]
    assert result.get("dagger") is None and result["initialised_from"]["sha256"] == entry["sha256"], lines
    assert not any("DAgger" in line for line in lines), lines
    (warm / "motor_right_arm.onnx").write_bytes(b"not a model")
    r = run_training("train", *common)
    assert r.returncode != 0 and "motor_right_arm.onnx (sha256" in r.stderr and "is not the file" in r.stderr, r.stderr[-2000:]
    r = run_training("train", *common[:-3], "foveation_left", "--warm-from", str(warm))
    assert r.returncode != 0 and "motor nets only" in r.stderr, r.stderr[-2000:]


def test_motor_nets_ship_after_their_dagger_round(tiny):
    """Each motor net is refined by one DAgger round (config dagger_rounds) on a fifth more
    data, each perception net polished at a lower learning rate; the manifest tells the round
    or the polish and the base net's loss."""
    from training.config import get_config

    _, manifest, r = tiny
    config = get_config("tiny")
    sizes = {"neck": config.neck_samples}
    for n in manifest["networks"]:
        rounds = n["training"]["dagger"]
        if n["kind"] != "motor":
            assert rounds is None, n["name"]
            polish = n["training"]["polish"]  # polish.py: the better of base and polished weights ships
            assert polish["epochs"] >= 1 and n["training"]["validation_loss"] == min(polish["validation_loss"], n["training"]["base_validation_loss"])
            continue
        base = sizes.get(n["name"].removeprefix("motor_"), config.limb_samples)
        assert [d["round"] for d in rounds] == [1], n["name"]
        assert rounds[0]["samples"] == round(config.dagger_fraction * base) and n["training"]["samples"] == base + rounds[0]["samples"]
        assert np.isfinite(rounds[0]["validation_loss"]) and np.isfinite(n["training"]["base_validation_loss"])
        assert f"{n['name']} DAgger round 1: validation loss" in r.stdout


def test_a_checkpoint_depends_only_on_its_own_kind_of_settings():
    """Changing the perception widths or the export's dtype keeps the motor checkpoints (and
    the other way round); the motor widths or the seed retrain them."""
    import dataclasses

    from training.config import get_config
    from training.networks import network_specs
    from training.checkpoint import training_key

    specs = {s.name: s for s in network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39}, {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})}
    base = get_config("tiny")
    motor, fovea = specs["motor_neck"], specs["foveation_left"]
    other_perception = dataclasses.replace(base, perception_hidden=(8, 8), weights_dtype="float32")
    assert training_key(motor, other_perception) == training_key(motor, base)
    assert training_key(fovea, other_perception) != training_key(fovea, base)
    other_motor = dataclasses.replace(base, motor_hidden=(32,) * 6)
    assert training_key(fovea, other_motor) == training_key(fovea, base)
    assert training_key(motor, other_motor) != training_key(motor, base)
    assert training_key(motor, dataclasses.replace(base, seed=9)) != training_key(motor, base)
    assert training_key(specs["motor_left_arm"], dataclasses.replace(base, neck_samples=7)) == training_key(specs["motor_left_arm"], base)
    # The limbs' teacher pace retrains the limbs, not the neck.
    paced = dataclasses.replace(base, limb_oracle_step_limit=0.3)
    assert training_key(specs["motor_left_arm"], paced) != training_key(specs["motor_left_arm"], base)
    assert training_key(motor, paced) == training_key(motor, base)


def test_the_tiny_config_never_writes_over_the_shipped_models():
    r = run_training("export", "--config", "tiny", "--out", str(REPO / "public" / "models"))
    assert r.returncode != 0 and "shipped models" in r.stderr


@pytest.mark.parametrize("args, named", [(["all", "--config", "nope"], "nope"), (["all", "--jobs", "-3"], "-3"), (["all", "--seed", "-1"], "-1"),
                                         (["train", "--networks", "motor,eyes"], "'eyes'"), (["all", "--networks", "motor"], "step all"), (["sweep", "--networks", "motor"], "step sweep"),
                                         (["train", "--warm-from", "/tmp"], "--networks"), (["synth", "--networks", "motor", "--warm-from", "/tmp"], "train and export")])
def test_bad_options_are_refused_with_the_value_named(args, named):
    r = run_training(*args)
    assert r.returncode != 0 and named in r.stderr


def test_the_shipped_models_fit_the_page_budget():
    """What the page downloads: public/models' 15 files within 20 MB (the manifest's total
    is checked against the files themselves by test_fifteen_models… on a fresh export)."""
    from training.config import PAGE_BUDGET_BYTES

    manifest = json.loads((REPO / "public" / "models" / "manifest.json").read_text())
    files = sum((REPO / "public" / "models" / n["file"]).stat().st_size for n in manifest["networks"])
    assert files == manifest["total_bytes"] <= PAGE_BUDGET_BYTES, files


def test_the_full_config_fits_the_page_budget_before_training():
    """The full config's 15 networks, as float16, within the page budget: the export refuses
    a set over it before writing anything (checked here on the widths alone)."""
    from training.config import get_config
    from training.export import check_page_budget
    from training.networks import network_specs
    from training.model import build_model

    config = get_config("full")
    specs = network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39}, {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})
    checkpoints = {s.name: {"weights": build_model(s, config).weight_count()} for s in specs}
    total = check_page_budget(specs, config, checkpoints)
    print(f"\nfull config: {total / 1e6:.1f} MB of float16 weights")
    with pytest.raises(RuntimeError, match="over the page budget"):
        check_page_budget(specs, config, checkpoints, budget=total - 1)


def test_a_motor_net_predicts_the_desired_activations_and_returns_the_change():
    """config.motor_output "absolute": the layers predict a_d, the model returns Δa = a_d − a_c
    with a_c its own input columns (after the error); training targets follow."""
    import torch

    from training.config import get_config
    from training.networks import network_specs
    from training.model import build_model, current_columns

    config = get_config("tiny")
    specs = {s.name: s for s in network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39},
                                              {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})}
    assert current_columns(specs["motor_neck"], config) == (2, 218)
    assert current_columns(specs["motor_left_leg"], config) == (3, 42)
    assert current_columns(specs["foveation_left"], config) is None
    model = build_model(specs["motor_right_arm"], config).eval()
    x = torch.rand(4, 46)
    with torch.no_grad():
        absolute = model.net(model.normalise(x)) * model.out_std + model.out_mean
        torch.testing.assert_close(model(x), absolute - x[:, 3:32])
        delta = torch.rand(4, 29)
        torch.testing.assert_close(model.normalised_target(x, delta), (delta + x[:, 3:32] - model.out_mean) / model.out_std)
    thesis = build_model(specs["motor_right_arm"], dataclasses.replace(config, motor_output="delta"))
    assert thesis.current is None
    with pytest.raises(ValueError, match="'sum'"):
        build_model(specs["motor_right_arm"], dataclasses.replace(config, motor_output="sum"))


def test_the_foveation_loss_weighs_errors_relative_to_the_eccentricity():
    import torch

    from training.config import get_config
    from training.networks import network_specs
    from training.fit import row_weights, weighted_mse

    config = get_config("full")
    specs = {s.name: s for s in network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39},
                                              {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})}
    y = torch.deg2rad(torch.tensor([[0.0, 0.0], [3.0, 4.0], [60.0, 0.0]]))
    w = row_weights(specs["foveation_left"], config, y)
    c = torch.deg2rad(torch.tensor(config.foveation_relative_loss_deg))
    no_ball = config.foveation_no_ball_weight_deg  # label (0, 0): a scene without a ball
    torch.testing.assert_close(w, 1 / (torch.deg2rad(torch.tensor([no_ball, 5.0, 60.0])) + c) ** 2)
    assert row_weights(specs["motor_neck"], config, torch.zeros(3, 216)) is None
    assert row_weights(specs["foveation_left"], dataclasses.replace(config, foveation_relative_loss_deg=0.0), y) is None
    pred, target = torch.rand(3, 2), torch.rand(3, 2)
    torch.testing.assert_close(weighted_mse(pred, target, torch.ones(3)), torch.nn.functional.mse_loss(pred, target))
    rows = ((pred - target) ** 2).mean(1)
    torch.testing.assert_close(weighted_mse(pred, target, w), (w * rows).sum() / w.sum())


def test_the_limb_perception_nets_of_one_eye_train_together():
    from training.networks import network_specs
    from training.train import training_groups

    specs = network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39},
                          {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})
    groups = [[s.name for s in g] for g in training_groups(specs)]
    assert len(groups) == 9 and sorted(len(g) for g in groups) == [1] * 7 + [4, 4]
    assert ["perception_right_eye_left_arm", "perception_right_eye_right_arm", "perception_right_eye_left_leg",
            "perception_right_eye_right_leg"] in groups
    assert all(len(g) == 1 for g in groups if not g[0].startswith("perception_"))
