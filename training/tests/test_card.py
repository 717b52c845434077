"""The model card (training/card.py) without training: from a fake manifest built on the real
spec list and fake closed-loop records it has a section per network (15) with its data ranges,
training figures, loss curve, file size and float16 cost; the DNN vs oracle table with each
scenario's pass or FAIL against its target and the compute per control tick; the commands that
reproduce the figures; 'not measured yet — run: …' where a record is missing, and 'stale' where
the DNN's was measured on another manifest or any record on other sources than the tree's (or is
a v1 record); the cannon by the strict and the lenient rule, and the cannon and the reach beside
the passive body with the lift over it, per record and pooled over seeds. `python -m training card` rewrites it from a
directory. The data ranges are the simulator's constants (shared_constants()) and the targets
each record's own, so neither can drift from a copy; a record without targets is an error; and
where git says a range changed after the export, the card says so."""

import datetime
import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from training.card import CLOSED_LOOP_FILES, range_changes, ranges_note, sources_sha256, write_model_card
from training.card_ranges import RANGE_CONSTANTS, data_ranges
from training.constants import shared_constants
from training.networks import network_specs

TRAINING = Path(__file__).resolve().parents[1]
REPO = TRAINING.parent
MUSCLES = {"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39}
JOINTS = {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6}
SCENARIOS = ("foveation", "neck", "reach", "cannon")
TREE_SOURCES = sources_sha256()


def fake_manifest() -> dict:
    entries = []
    for spec in network_specs(MUSCLES, JOINTS):
        rmse = {"foveation": [0.0123, 0.0098], "limb_perception": [0.031, 0.027, 0.044]}.get(spec.kind, [0.01] * spec.n_out)
        entry = {
            "name": spec.name, "number": spec.number, "kind": spec.kind, "file": f"{spec.name}.onnx",
            "sha256": hashlib.sha256(spec.name.encode()).hexdigest(), "bytes": 400_000 + spec.number,
            "input": {"name": spec.input_name, "shape": [None, spec.n_in], "dtype": "float32", "layout": spec.input_layout},
            "output": {"name": spec.output_name, "shape": [None, spec.n_out], "dtype": "float32", "layout": spec.output_layout},
            "hidden": [64, 48, 32, 24, 16, 8], "activation": "relu", "weights": 700_000 + spec.number,
            "weights_dtype": "float16",
            "weights_rounding_cost": {"rows": 4096, "validation_rmse_float32": rmse, "validation_rmse_exported": rmse,
                                      "worst_relative_change": 0.0004},
            "normalisation": "inside the model",
            "training": {"config": "full", "samples": 200_000 + spec.number, "train_samples": 180_000, "validation_samples": 20_000,
                         "epochs": 40 + spec.number, "stopped": "early stopping", "validation_loss": 0.0123 + spec.number / 1e4,
                         "validation_rmse": rmse, "seconds": 321.0, "device": "cuda:0 (NVIDIA H100)" if spec.number == 3 else None, "loss_curve": f"loss_curves/{spec.name}.png"},
            "parity_onnxruntime_vs_torch": 1e-6,
            "closed_loop": None,
        }
        entries.append(entry)
    del entries[-1]["weights_dtype"], entries[-1]["weights_rounding_cost"]  # an export from before float16
    return {"format": "homunculus-models v1", "config": "full", "created": "2026-12-14T00:00:00+00:00", "torch": "2.x",
            "onnxruntime": "1.x", "total_bytes": sum(e["bytes"] for e in entries), "networks": entries}


def fake_record(controller: str, passed: dict, sha=None) -> dict:
    """A `--scenario all` record with the keys the card reads (scripts/eval.mjs, web/src/eval/cli.ts)."""
    tick = {"method": "direct", "control_rate_hz": 50, "steps_with_tick": 1234, "steps_without_tick": 23456,
            "cpu_ms_per_tick": 3.21 if controller == "dnn" else 1.23, "wall_ms_per_tick": 3.5, "cpu_ms_per_physics_step": 0.101,
            "wall_ms_per_physics_step": 0.11, "measured_in": "cannon", "realtime_factor_cpu": 4.2}
    rate = lambda ok, hi, lo: hi if ok else lo  # noqa: E731
    return {
        "format": "homunculus-closed-loop v2",
        "command": f"npm run eval -- --scenario all --controller {controller} --out x/{CLOSED_LOOP_FILES[controller]}",
        "date": "2026-12-14T01:02:03.000Z", "git": {"commit": "0123456789abcdef", "dirty": False}, "node": "v20",
        "sources": {"sha256": TREE_SOURCES, "files": 131, "pathspecs_file": "scripts/closed_loop_sources.json"},
        "models": {"dir": "public/models", "config": "full", "created": "x", "manifest_sha256": sha} if controller == "dnn" else None,
        "scenario": "all", "controller": controller, "seed": 1,
        "trials": {"cannon": 100, "foveation": 100, "neck": 5, "reach": 20},
        "pass": passed,
        "targets": {"cannon": {"rate": 0.8, "shots": 100}, "foveation": {"eccentricity_deg": 60, "within_deg": 1, "saccades": 2, "rate": 0.95},
                    "neck": {"rms_deg": 3}, "reach": {"within_m": 0.03, "time_s": 1, "rate": 0.9}},
        "compute_per_control_tick": tick,
        "scenarios": {
            "cannon": {"shots": 100, "deflected": rate(passed["cannon"], 85, 34), "rate": rate(passed["cannon"], 0.85, 0.34),
                       "by_limb": {"left_arm": 30, "right_arm": 30, "left_leg": 15, "right_leg": 10},
                       "lenient": {"deflected": rate(passed["cannon"], 90, 41), "rate": rate(passed["cannon"], 0.9, 0.41), "lift": 0.52},
                       "passive": {"controller": "none", "shots": 100, "deflected": 21, "rate": 0.21, "lenient": {"deflected": 38, "rate": 0.38}},
                       "lift": rate(passed["cannon"], 0.64, 0.13),
                       "by_outcome": {"deflected": 85, "struck_after": 3, "proximal_first": 2, "core_first": 6, "untouched": 4},
                       "foveation_error_deg": 3.9,
                       "time_to_foveate_s": 0.007, "foveated_shots": 100, "sim_warnings": 0, "control_tick": tick},
            "foveation": {"trials": 100, "foveated": rate(passed["foveation"], 97, 3), "rate": rate(passed["foveation"], 0.97, 0.03),
                          "rate_after_1_saccade": 0.9, "miss_deg_after_saccade_2": {"median": 0.3, "mean": 0.4, "p95": 0.9},
                          "pass": passed["foveation"], "sim_warnings": 0},
            "neck": {"trials": 5, "rms_deg_mean": rate(passed["neck"], 1.4, 12.5), "rms_deg_max": 1.6, "max_error_deg": 2.2,
                     "path": {"duration_s": 10}, "pass": passed["neck"], "sim_warnings": 0},
            "reach": {"trials": 20, "reached": rate(passed["reach"], 19, 2), "rate": rate(passed["reach"], 0.95, 0.1),
                      "closest_surface_m_median": -0.021, "by_limb": {"left_arm": 9, "right_arm": 11, "left_leg": 0, "right_leg": 0, "none": 0},
                      "passive": {"controller": "none", "trials": 20, "reached": 0, "rate": 0.0, "within_by_other_hand": 1},
                      "lift": rate(passed["reach"], 0.95, 0.1), "pass": passed["reach"], "sim_warnings": 0},
        },
        "wall_s": 46.3, "cpu_s": 45.0,
    }


@pytest.fixture
def models(tmp_path):
    manifest = fake_manifest()
    (tmp_path / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return tmp_path, manifest, hashlib.sha256((tmp_path / "manifest.json").read_bytes()).hexdigest()


def write_records(out: Path, sha: str, dnn_pass: dict):
    everything = {s: True for s in SCENARIOS}
    (out / CLOSED_LOOP_FILES["dnn"]).write_text(json.dumps(fake_record("dnn", dnn_pass, sha)))
    (out / CLOSED_LOOP_FILES["oracle"]).write_text(json.dumps(fake_record("oracle", everything)))


def dev_section(card: str) -> str:
    """The card's part on the development seeds."""
    return card.split("## Development seeds: DNN vs oracle")[1].split("## The networks")[0]


def table_row(card: str, first_cell: str) -> str:
    rows = [line for line in card.splitlines() if line.startswith(f"| {first_cell} |")]
    assert len(rows) == 1, (first_cell, rows)
    return rows[0]


def test_a_section_per_network_with_data_training_curve_size_and_float16_cost(models):
    out, manifest, sha = models
    card = write_model_card(manifest, out).read_text()
    sections = re.findall(r"^### DNN (\d+): `(\w+)` \(([a-z ]+)\)$", card, re.M)
    assert [int(n) for n, _, _ in sections] == list(range(1, 16))
    assert [name for _, name, _ in sections] == [e["name"] for e in manifest["networks"]]
    bodies = re.split(r"^### DNN \d+: ", card, flags=re.M)[1:]
    for entry, body in zip(manifest["networks"], bodies):
        t = entry["training"]
        assert f"![DNN {entry['number']} loss curve: {entry['name']}]({t['loss_curve']})" in body
        assert f"{t['samples']:,} samples" in body and f"{t['epochs']} epochs, stopped by early stopping" in body
        assert f"{t['validation_loss']:.4g}" in body
        where = "on cuda:0 (NVIDIA H100)" if entry["number"] == 3 else "(the device was not recorded)"
        assert f"{t['seconds']:g} s wall time {where}" in body
        assert f"{entry['bytes']:,} bytes" in body and f"{entry['bytes'] / 1e6:.2f} MB" in body
        ranges = {"foveation": "`FOVEATION_ECCENTRICITY_DEG`", "limb_perception": "`LIMB_BALL_BOX`", "motor": "`TICKS_PER_TARGET`"}
        assert ranges[entry["kind"]] in body
        if "weights_dtype" in entry:
            assert "float16 weights (computed in float32): the worst relative change of a validation RMSE is 0.04 %" in body
        else:
            assert "no `weights_dtype`" in body and "no rounding cost" in body
    # RMSE in the outputs' physical units, and the ranges as the simulator's constants give them.
    assert "Δθ 0.70°, Δφ 0.56°" in bodies[0]  # 0.0123 rad, 0.0098 rad
    assert "Δx 3.1 cm, Δy 2.7 cm, Δz 4.4 cm" in bodies[1]
    assert "Δa 0.0100 mean, 0.0100 worst over the 216 muscles" in bodies[10]
    c = shared_constants()
    num = lambda x: f"{x:g}".replace("-", "−")  # noqa: E731
    assert f"0–{num(c['FOVEATION_ECCENTRICITY_DEG'])}° from the shared gaze" in bodies[0]
    assert f"{num(c['BALL_DISTANCE'][0])}–{num(c['BALL_DISTANCE'][1])} m from the eyes" in bodies[0]
    box = c["LIMB_BALL_BOX"]
    assert f"x ∈ [{num(box[0][0])}, {num(box[0][1])}], y ∈ [{num(box[1][0])}, {num(box[1][1])}], z ∈ [{num(box[2][0])}, {num(box[2][1])}] m" in bodies[1]
    assert f"yaw within ±{num(c['HEAD_RANGE_DEG'][0])}°, pitch within ±{num(c['HEAD_RANGE_DEG'][1])}°" in bodies[10]
    rotation, knee = c["ARM_RANGES_DEG"][2], c["LEG_RANGES_DEG"][3]
    assert f"shoulder rotation [{num(rotation[0])}, {num(rotation[1])}]°" in bodies[11]
    assert f"knee flexion [{num(knee[0])}, {num(knee[1])}]°" in bodies[13]
    assert f"at least {num(100 * c['MIN_FOOT_HEIGHT'])} cm above the floor" in bodies[13] and "floor" not in bodies[11]


def test_the_range_lines_are_built_from_the_simulators_constants(models):
    out, manifest, _ = models
    c = shared_constants()
    assert set(RANGE_CONSTANTS) <= set(c), set(RANGE_CONSTANTS) - set(c)
    foveation, arm = manifest["networks"][0], next(e for e in manifest["networks"] if e["name"] == "motor_left_arm")
    assert data_ranges(foveation) == data_ranges(foveation, c)
    # A changed value changes the line that names it, and nothing else.
    far = {**c, "BALL_DISTANCE": [0.5, 9.25]}
    before, after = data_ranges(foveation, c), data_ranges(foveation, far)
    assert [k for k, (a, b) in enumerate(zip(before, after)) if a != b] == [2]
    assert "0.5–9.25 m from the eyes (`BALL_DISTANCE`" in after[2]
    slow = {**c, "CONTROL_RATE_HZ": 40, "TICKS_PER_TARGET": 10}
    assert "10 control ticks per target (0.25 s at 40 Hz, `TICKS_PER_TARGET`)" in data_ranges(arm, slow)[1]
    # The card passes its constants down to every network's lines.
    card = write_model_card(manifest, out, constants=far).read_text()
    assert card.count("0.5–9.25 m from the eyes") == sum(e["kind"] == "foveation" for e in manifest["networks"]) == 2
    missing = {k: v for k, v in c.items() if k != "LIMB_BALL_BOX"}
    with pytest.raises(KeyError, match="LIMB_BALL_BOX"):
        data_ranges(manifest["networks"][1], missing)


def test_a_warm_started_motor_net_says_which_file_it_started_from(models):
    out, manifest, _ = models
    arm = next(e for e in manifest["networks"] if e["name"] == "motor_right_arm")
    arm["training"]["initialised_from"] = {"file": "motor_right_arm.onnx", "sha256": "6f181e2ebec71270" + "0" * 48, "validation_loss_before": 1.0121}
    card = write_model_card(manifest, out).read_text()
    body = card.split("### DNN 13: `motor_right_arm`")[1].split("### DNN 14")[0]
    assert "started from the shipped `motor_right_arm.onnx` (sha256 6f181e2ebec71270…; validation loss on this data 1.012 before)" in body
    assert card.count("started from the shipped") == 1


def test_a_limb_motor_net_says_the_pace_of_its_teacher(models):
    """A limb net's manifest entry records the oracle's pace in its data
    (config.limb_oracle_step_limit) and the card says it; an entry without it (made before
    the setting, at the simulator's default) says nothing."""
    out, manifest, _ = models
    arm = next(e for e in manifest["networks"] if e["name"] == "motor_left_arm")
    assert not any("the oracle's pace" in line for line in data_ranges(arm))
    arm["training"]["teacher_step_limit"] = 1.0
    assert ("- the oracle's pace: its PD law acts on at most 1 rad of joint error per tick (`limb_oracle_step_limit`; "
            "the simulator's default 0.3, `ORACLE_STEP_LIMIT`)") in data_ranges(arm)
    assert write_model_card(manifest, out).read_text().count("the oracle's pace") == 1


def test_the_targets_are_the_records_and_a_record_without_them_is_an_error(models):
    out, manifest, sha = models
    everything = {s: True for s in SCENARIOS}
    dnn = fake_record("dnn", everything, sha)
    dnn["targets"] = {**dnn["targets"], "cannon": {"rate": 0.7, "shots": 200}}
    card = write_model_card(manifest, out, closed_loop={"dnn": dnn, "oracle": None}).read_text()
    assert "≥ 70 % of 200 cannon shots deflected (strict: first touched by a hand, forearm, foot or shank" in table_row(card, "cannon")
    assert "85 % (85/100) strict; lenient 90 % (90/100) — only 100 shots, the target counts 200" in table_row(card, "cannon")
    # No record at all: the targets are not typed by the card.
    card = write_model_card(manifest, out, closed_loop={"dnn": None, "oracle": None}, seed_records=[]).read_text()
    assert "| cannon | stated by the eval's record (none yet) |" in card
    # A record without its targets is an error naming the file, from the directory as given directly.
    (out / CLOSED_LOOP_FILES["oracle"]).write_text(json.dumps({k: v for k, v in fake_record("oracle", everything).items() if k != "targets"}))
    with pytest.raises(ValueError, match=re.escape(f"{out / CLOSED_LOOP_FILES['oracle']}: a closed-loop record without its targets")):
        write_model_card(manifest, out)
    seed = {**fake_record("dnn", everything, sha), "seed": 2}
    del seed["targets"]["neck"]
    with pytest.raises(ValueError, match=r"closed_loop_dnn_seed2\.json: a closed-loop record without its targets for neck"):
        write_model_card(manifest, out, closed_loop={"dnn": dnn, "oracle": None}, seed_records=[("closed_loop_dnn_seed2.json", seed)])
    r = subprocess.run([sys.executable, "-m", "training", "card", "--out", str(out)], cwd=TRAINING, capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "a closed-loop record without its targets for foveation, neck, reach, cannon" in r.stderr


def test_the_dnn_vs_oracle_table_judges_each_target_and_gives_the_compute_per_tick(models):
    out, manifest, sha = models
    dnn_pass = {"foveation": True, "neck": False, "reach": False, "cannon": True}
    write_records(out, sha, dnn_pass)
    card = write_model_card(manifest, out).read_text()
    assert "| scenario | target | DNN (config `full`) | oracle |" in card
    targets = {
        "foveation": "≥ 95 % of placements within 1° in ≤ 2 saccades (ball within 60° of the gaze)",
        "neck": "head direction RMS error ≤ 3°",
        "reach": "≥ 90 % of trials with the palm within 3 cm of the ball in 1 s",
        "cannon": "≥ 80 % of 100 cannon shots deflected (strict: first touched by a hand, forearm, foot or shank, and no torso, neck or head after it)",
    }
    for scenario in SCENARIOS:
        cells = [c.strip() for c in table_row(card, scenario).strip("|").split("|")]
        assert targets[scenario] in cells[1]
        assert cells[2].endswith("**pass**" if dnn_pass[scenario] else "**FAIL**"), cells
        assert cells[3].endswith("**pass**"), cells
    assert "97 % (97/100)" in table_row(card, "foveation")
    assert "RMS 12.50° (mean of 5 trials of 10 s" in table_row(card, "neck")
    assert "10 % (2/20); median closest palm 2.1 cm inside the ball's surface" in table_row(card, "reach")
    assert "85 % (85/100) strict; lenient 90 % (90/100)" in table_row(card, "cannon")
    compute = table_row(card, "compute per control tick (50 Hz)")
    assert "3.21 ms CPU (3.50 ms wall) over 1,234 ticks" in compute and "1.23 ms CPU" in compute
    assert "The DNN passes 2 of 4 targets; it fails neck, reach. The oracle passes 4 of 4." in card
    assert "On the development seeds, where the cycle was tuned, they pass **2 of 4** targets" in card
    # The exact commands, as recorded and as to rerun (paths as typed from the repository root).
    assert "`npm run eval -- --scenario all --controller dnn --out x/closed_loop_dnn.json` on 2026-12-14T01:02:03.000Z" in card
    assert f"npm run eval -- --scenario all --controller dnn --models {out} --out {out}/closed_loop_dnn.json" in card
    assert f"npm run eval -- --scenario all --controller oracle --out {out}/closed_loop_oracle.json" in card
    assert f"python -m training card --out {out}" in card
    assert "not measured yet" not in dev_section(card)


def test_missing_records_are_said_with_the_command_and_stale_ones_are_not_used(models):
    out, manifest, sha = models
    card = write_model_card(manifest, out).read_text()
    for controller in ("dnn", "oracle"):
        models_arg = f" --models {out}" if controller == "dnn" else ""
        assert (f"not measured yet — run: `npm run eval -- --scenario all --controller {controller}{models_arg} "
                f"--out {out}/{CLOSED_LOOP_FILES[controller]}`") in card
    for scenario in SCENARIOS:
        assert table_row(card, scenario).endswith("| not measured yet | not measured yet |")
    assert "**pass**" not in card and "**FAIL**" not in card
    assert "Their closed-loop figures on the development seeds are not measured yet" in card
    # A DNN record of another manifest is stale: not shown as these networks' figures.
    write_records(out, "f" * 64, {s: True for s in SCENARIOS})
    card = write_model_card(manifest, out).read_text()
    assert "measured on other networks (manifest sha256 ffffffffffff…" in card and "stale" in card
    for scenario in SCENARIOS:
        cells = [c.strip() for c in table_row(card, scenario).strip("|").split("|")]
        assert cells[2] == "not measured yet" and cells[3].endswith("**pass**")
    # Records given directly take the place of the files.
    card = write_model_card(manifest, out, closed_loop={"dnn": None, "oracle": None}).read_text()
    assert "**pass**" not in card
    # A record made with a diagnostic limb perception (eval --limb-perception) is not the networks' own.
    diagnostic = {**fake_record("dnn", {s: True for s in SCENARIOS}, sha), "limb_perception": "truth"}
    card = write_model_card(manifest, out, closed_loop={"dnn": diagnostic, "oracle": None}).read_text()
    assert "measured with a diagnostic limb perception ('truth'" in card and "**pass**" not in card
    mended = {**diagnostic, "limb_perception": "nets"}
    assert "**pass**" in write_model_card(manifest, out, closed_loop={"dnn": mended, "oracle": None}).read_text()


def seed_record(seed: int, sha: str, passed: dict) -> dict:
    return {**fake_record("dnn", passed, sha), "seed": seed}


def test_other_seeds_get_a_row_each_and_a_pooled_row_judged_against_the_targets(models):
    out, manifest, sha = models
    everything = {s: True for s in SCENARIOS}
    write_records(out, sha, everything)
    # Without seed records there is no such table, and the status says seed 1 only.
    card = write_model_card(manifest, out).read_text()
    assert "The DNN on other seeds" not in card and "pooled" not in card
    assert "pass **4 of 4** targets on seed 1" in card
    (out / "closed_loop_dnn_seed2.json").write_text(json.dumps(seed_record(2, sha, everything)))
    (out / "closed_loop_dnn_seed3.json").write_text(json.dumps(seed_record(3, sha, {**everything, "cannon": False})))
    (out / "closed_loop_dnn_seed4.json").write_text(json.dumps(seed_record(4, "e" * 64, everything)))  # other networks
    (out / "closed_loop_dnn_seed5.json").write_text(json.dumps(seed_record(6, sha, everything)))  # named for another seed
    (out / "closed_loop_dnn_seed7.json").write_text(json.dumps(seed_record(1, sha, everything) | {"seed": 7, "limb_perception": "truth"}))
    card = write_model_card(manifest, out).read_text()
    assert "### The DNN on other seeds" in card
    assert table_row(card, "seed 1") == "| seed 1 | 97/100 pass | RMS 1.40° pass | 19/20 pass | 85/100 pass | 4 of 4 |"
    assert table_row(card, "seed 2").endswith("| 85/100 pass | 4 of 4 |")
    assert table_row(card, "seed 3").endswith("| 34/100 FAIL | 3 of 4 |")
    for seed in ("4", "5", "6", "7"):
        assert not [line for line in card.splitlines() if line.startswith(f"| seed {seed} |")]
    assert "`closed_loop_dnn_seed4.json` is left out: measured on other networks (manifest sha256 eeeeeeeeeeee…" in card
    assert "`closed_loop_dnn_seed5.json` is left out: its seed is 6, not the 5 its name says" in card
    assert "`closed_loop_dnn_seed7.json` is left out: measured with a diagnostic limb perception ('truth'" in card
    # Pooled: the counts summed, (85 + 85 + 34) / 300 = 68 % < 80 %; the neck the mean RMS.
    pooled = table_row(card, "seeds 1, 2, 3 pooled")
    assert "| 97 % (291/300) — **pass** | RMS 1.40° (mean) — **pass** | 95 % (57/60) — **pass** | 68 % (204/300) — **FAIL** | 3 of 4 |" in pooled
    assert "Over seeds 1, 2, 3 together the DNN (config `full`) passes 3 of 4 targets; it fails cannon." in card
    assert "pass **4 of 4** targets on seed 1" in card and "Over seeds 1, 2, 3 pooled they pass **3 of 4** (not cannon)." in card
    # The same seed twice: the main record's row stands.
    (out / "closed_loop_dnn_seed1.json").write_text(json.dumps(seed_record(1, sha, everything)))
    card = write_model_card(manifest, out).read_text()
    assert "`closed_loop_dnn_seed1.json` is left out: seed 1 is already in the table" in card
    assert len([line for line in card.splitlines() if line.startswith("| seed 1 |")]) == 1


def test_the_card_step_rewrites_the_card_from_a_directory(models, tmp_path_factory):
    out, manifest, sha = models
    write_records(out, sha, {s: False for s in SCENARIOS})
    r = subprocess.run([sys.executable, "-m", "training", "card", "--out", str(out)], cwd=TRAINING, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    card = (out / "README.md").read_text()
    assert card.startswith("<!-- Generated by training/training/card.py")
    assert "The DNN passes 0 of 4 targets" in card and "placeholders" not in card  # config full
    # A config other than full is called what it is.
    manifest["config"] = "tiny"
    card = write_model_card(manifest, out).read_text()
    assert "These are the `tiny` config's networks — placeholders" in card and "pass **0 of 4** targets" in card
    empty = tmp_path_factory.mktemp("empty")
    r = subprocess.run([sys.executable, "-m", "training", "card", "--out", str(empty)], cwd=TRAINING, capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and f"no manifest.json in {empty}" in r.stderr


def test_the_card_says_when_the_ranges_changed_after_the_export(models):
    out, manifest, sha = models
    utc = datetime.timezone.utc
    changes = [("4d73b9a", datetime.datetime(2026, 12, 14, 16, 21, tzinfo=utc), "FOVEATION_ECCENTRICITY_DEG"),
               ("ae4a574", datetime.datetime(2026, 12, 13, 12, 30, tzinfo=utc), "BALL_RADIUS")]
    card = write_model_card(manifest, out, changes=changes).read_text()  # exported 2026-12-14T00:00
    assert "**Here they may differ**: FOVEATION_ECCENTRICITY_DEG changed in commit(s) 4d73b9a" in card
    assert "BALL_RADIUS changed" not in card
    assert "may differ" not in ranges_note("2026-12-15T00:00:00+00:00", changes)
    assert "the manifest does not record them" in ranges_note("not a date", changes)
    # From this checkout's history (nothing where git is not there): only the card's constants.
    for commit, when, name in range_changes():
        assert name in RANGE_CONSTANTS and when.tzinfo is not None and re.fullmatch(r"[0-9a-f]{7,}", commit)


def test_the_cannon_and_the_reach_stand_beside_the_passive_body_with_the_lift(models):
    out, manifest, sha = models
    everything = {s: True for s in SCENARIOS}
    write_records(out, sha, everything)
    card = write_model_card(manifest, out).read_text()
    assert "### Against the passive body" in card
    dnn = "DNN (config `full`)"
    assert table_row(card, f"{dnn} | cannon | strict") == f"| {dnn} | cannon | strict | 85 % (85/100) | 21 % (21/100) | +64 points |"
    assert table_row(card, f"{dnn} | cannon | lenient") == f"| {dnn} | cannon | lenient | 90 % (90/100) | 38 % (38/100) | +52 points |"
    assert table_row(card, f"{dnn} | reach | —") == f"| {dnn} | reach | — | 95 % (19/20) | 0 % (0/20) | +95 points |"
    assert table_row(card, "oracle (IK / ID / QP) | cannon | strict").endswith("| 85 % (85/100) | 21 % (21/100) | +64 points |")
    assert "They deflect 85 % (85/100) of the cannon's shots by the strict rule (90 % (90/100) by the lenient one); " \
           "the passive body 21 % (21/100) of the same shots (38 % (38/100) lenient)." in card
    assert "the shots by outcome: deflected 85, struck after 3, proximal first 2, core first 6, untouched 4" in card
    # A lift below the passive body's is shown with its sign.
    worse = fake_record("dnn", everything, sha)
    worse["scenarios"]["cannon"]["passive"] = {"controller": "none", "shots": 100, "deflected": 90, "rate": 0.9,
                                               "lenient": {"deflected": 95, "rate": 0.95}}
    card = write_model_card(manifest, out, closed_loop={"dnn": worse, "oracle": None}).read_text()
    assert table_row(card, f"{dnn} | cannon | strict").endswith("| 85 % (85/100) | 90 % (90/100) | −5 points |")
    # A result without its passive run says so instead of a lift.
    del worse["scenarios"]["reach"]["passive"]
    card = write_model_card(manifest, out, closed_loop={"dnn": worse, "oracle": None}).read_text()
    assert table_row(card, f"{dnn} | reach | —") == f"| {dnn} | reach | — | — | not measured | — |"
    # Over seeds: the counts pooled, the passive's too.
    second = {**fake_record("dnn", {**everything, "reach": False}, sha), "seed": 2}
    second["scenarios"]["cannon"]["passive"] = {"controller": "none", "shots": 100, "deflected": 19, "rate": 0.19,
                                                "lenient": {"deflected": 40, "rate": 0.40}}
    card = write_model_card(manifest, out, seed_records=[("closed_loop_dnn_seed2.json", second)]).read_text()
    pooled = card.split("Pooled over seeds 1, 2, beside the passive body on the same trials:")[1]
    assert f"| {dnn} | cannon | strict | 85 % (170/200) | 20 % (40/200) | +65 points |" in pooled
    assert f"| {dnn} | cannon | lenient | 90 % (180/200) | 39 % (78/200) | +51 points |" in pooled
    assert f"| {dnn} | reach | — | 52 % (21/40) | 0 % (0/40) | +52 points |" in pooled


def test_a_record_on_other_sources_or_of_the_old_format_is_stale(models):
    out, manifest, sha = models
    everything = {s: True for s in SCENARIOS}
    write_records(out, sha, everything)
    assert "stale" not in write_model_card(manifest, out).read_text()
    # The tree's sources differ from the records': both are stale, their figures not shown.
    card = write_model_card(manifest, out, sources="a" * 64).read_text()
    assert card.count(f"stale: measured on other sources (sources sha256 {TREE_SOURCES[:12]}…, the tree's is aaaaaaaaaaaa…") == 2
    for scenario in SCENARIOS:
        assert table_row(card, scenario).endswith("| not measured yet | not measured yet |")
    assert "**pass**" not in card and "Their closed-loop figures on the development seeds are not measured yet" in card
    # A record without a sources hash is stale too; a seed record on other sources is left out.
    bare = fake_record("oracle", everything)
    del bare["sources"]
    seed = {**fake_record("dnn", everything, sha), "seed": 2, "sources": {"sha256": "b" * 64, "files": 1}}
    card = write_model_card(manifest, out, closed_loop={"dnn": fake_record("dnn", everything, sha), "oracle": bare},
                            seed_records=[("closed_loop_dnn_seed2.json", seed)]).read_text()
    assert "oracle (IK / ID / QP): stale: measured on other sources (sources sha256 None…" in card
    assert "`closed_loop_dnn_seed2.json` is left out: stale: measured on other sources (sources sha256 bbbbbbbbbbbb…" in card
    assert table_row(card, "cannon").endswith("— **pass** | not measured yet |")
    # A v1 record (the lenient rule alone) is stale whatever its hashes.
    old = {**fake_record("dnn", everything, sha), "format": "homunculus-closed-loop v1"}
    card = write_model_card(manifest, out, closed_loop={"dnn": old, "oracle": None}).read_text()
    assert "stale: a v1 record (the lenient deflection rule alone, no passive baseline, no sources hash)" in card
    assert "**pass**" not in card


def test_a_record_whose_sources_changed_during_its_run_is_stale(models):
    out, manifest, sha = models
    everything = {s: True for s in SCENARIOS}
    moved = fake_record("dnn", everything, sha)
    moved["sources"] = {**moved["sources"], "changed_during_run": True}
    card = write_model_card(manifest, out, closed_loop={"dnn": moved, "oracle": None}).read_text()
    assert "stale: its sources changed while it was measured" in card and "**pass**" not in card
    moved["sources"]["changed_during_run"] = False
    assert "**pass**" in write_model_card(manifest, out, closed_loop={"dnn": moved, "oracle": None}).read_text()
