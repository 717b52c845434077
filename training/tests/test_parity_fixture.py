"""The shipped parity fixture (public/models/parity_fixture.json, or HOMUNCULUS_MODELS_DIR's)
holds torch's outputs: the torch modules whose weights and normalisation are read back from
the shipped ONNX files (export.torch_module_from_file, checked against the manifest's
sha256s) reproduce its y, and Python onnxruntime on the same files agrees with them within
the fixture's tolerance. tests/unit/model_parity.test.ts compares onnxruntime-web with the
same numbers."""

import json
import os
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch

import homunculus_sim as hs
from training.config import get_config
from training.export import FIXTURE_EXPECTED, FIXTURE_FORMAT, PARITY_TOLERANCE, decode_floats, torch_module_from_file
from training.networks import human_specs

REPO = Path(__file__).resolve().parents[2]
# Torch rerunning the forward pass the fixture was written from: the same values on the same
# CPU (0 measured), a few float32 ulps elsewhere (outputs within ±2: an ulp is ≤ 2.4e-7). A y
# from another module than the file's (other weights or normalisation) differs by far more.
TORCH_RERUN_TOLERANCE = 1e-6


@pytest.fixture(scope="module")
def shipped():
    models = Path(os.environ.get("HOMUNCULUS_MODELS_DIR") or REPO / "public" / "models")
    manifest = json.loads((models / "manifest.json").read_text())
    fixture = json.loads((models / "parity_fixture.json").read_text())
    return models, manifest, fixture


def test_the_fixture_says_it_holds_torch_outputs(shipped):
    _, manifest, fixture = shipped
    assert (fixture["format"], fixture["expected"], fixture["tolerance"]) == (FIXTURE_FORMAT, FIXTURE_EXPECTED, PARITY_TOLERANCE)
    assert [f["name"] for f in fixture["networks"]] == [n["name"] for n in manifest["networks"]]


def test_torch_from_the_shipped_files_reproduces_the_fixture_and_onnxruntime_agrees(shipped):
    models, manifest, fixture = shipped
    config = get_config(manifest["config"])
    specs = {s.name: s for s in human_specs(hs.Human(seed=0))}
    entries = {n["name"]: n for n in manifest["networks"]}
    worst_torch, worst_ort = {}, {}
    for f in fixture["networks"]:
        spec, entry = specs[f["name"]], entries[f["name"]]
        x, y = decode_floats(f["x"], f["rows"], f["n_in"]), decode_floats(f["y"], f["rows"], f["n_out"])
        model = torch_module_from_file(spec, config, entry, models)
        with torch.no_grad():
            rerun = model(torch.from_numpy(x.copy())).numpy()
        session = ort.InferenceSession(str(models / entry["file"]), providers=["CPUExecutionProvider"])
        got = session.run(None, {f["input"]: x})[0]
        worst_torch[f["name"]] = float(np.abs(rerun - y).max())
        worst_ort[f["name"]] = float(np.abs(got - y).max())
        assert abs(worst_ort[f["name"]] - f["onnxruntime_vs_torch"]) <= TORCH_RERUN_TOLERANCE, (f["name"], worst_ort[f["name"]], f["onnxruntime_vs_torch"])
    print(f"\ntorch rerun vs fixture, worst {max(worst_torch.values()):.2g}; onnxruntime vs torch, worst {max(worst_ort.values()):.2g} "
          f"({max(worst_ort, key=worst_ort.get)})")
    assert all(v <= TORCH_RERUN_TOLERANCE for v in worst_torch.values()), worst_torch
    assert all(v <= PARITY_TOLERANCE for v in worst_ort.values()), worst_ort
