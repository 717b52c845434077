"""Export (thesis 4.4 in the browser): one ONNX file per network with named inputs and
outputs and the normalisation inside → `onnx.checker` → onnxruntime parity with torch
(≤ 1e-5) → manifest.json (the contract the web loader checks), parity fixtures for the
onnxruntime-web test, a loss-curve PNG per network and a markdown report.

    python -m training export --config tiny --out /tmp/models     # after train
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
import onnxruntime as ort
import torch

from .report import write_loss_curve, write_report
from .synth import load_set
from .train import Examples, build_model

MANIFEST_FORMAT = "homunculus-models v1"
PARITY_TOLERANCE = 1e-5
PARITY_ROWS = 16
FIXTURE_ROWS = 2  # rows per network in parity_fixture.json (an ONV row is 43 kB)


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def export_network(spec, config, checkpoint: dict, data_dir: Path, out: Path, log=print) -> dict:
    model = build_model(spec, config)
    model.load_state_dict(checkpoint["model"])
    model.eval()
    path = Path(out) / f"{spec.name}.onnx"
    example = torch.zeros(2, spec.n_in)
    logging.getLogger("torch.onnx").setLevel(logging.ERROR)  # torchvision-missing notices
    chatter = io.StringIO()
    with contextlib.redirect_stdout(chatter):  # the exporter's step-by-step progress lines
        torch.onnx.export(
            model, (example,), path, input_names=[spec.input_name], output_names=[spec.output_name],
            dynamic_shapes=({0: torch.export.Dim("batch", min=1, max=4096)},), dynamo=True, external_data=False,
        )
    onnx.checker.check_model(onnx.load(path), full_check=True)
    # Parity on real validation rows.
    examples = Examples(spec, load_set(data_dir, spec.dataset))
    x, _ = examples.batch(np.asarray(checkpoint["validation_rows"][:PARITY_ROWS]))
    with torch.no_grad():
        expected = model(x).numpy()
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    got = session.run([spec.output_name], {spec.input_name: x.numpy()})[0]
    parity = float(np.abs(got - expected).max())
    if not parity <= PARITY_TOLERANCE:
        raise RuntimeError(f"{path.name}: onnxruntime differs from torch by {parity:.3g} (> {PARITY_TOLERANCE})")
    plot = write_loss_curve(spec, checkpoint, Path(out) / "loss_curves" / f"{spec.name}.png")
    log(f"  {path.name}: {path.stat().st_size / 1e6:.2f} MB, checker ok, onnxruntime vs torch {parity:.2g}")
    entry = {
        "name": spec.name, "number": spec.number, "kind": spec.kind, "file": path.name,
        "sha256": sha256(path), "bytes": path.stat().st_size,
        "input": {"name": spec.input_name, "shape": [None, spec.n_in], "dtype": "float32", "layout": spec.input_layout},
        "output": {"name": spec.output_name, "shape": [None, spec.n_out], "dtype": "float32", "layout": spec.output_layout},
        "hidden": list(checkpoint["hidden"]), "activation": "relu", "weights": checkpoint["weights"],
        "normalisation": "inside the model: y = net((x − μx)/σx)·σy + μy, from the training split",
        "training": {
            "config": config.name, "samples": checkpoint["samples"], "train_samples": checkpoint["train_samples"],
            "validation_samples": checkpoint["validation_samples"], "epochs": len(checkpoint["history"]["validation_loss"]),
            "stopped": checkpoint["history"]["stopped"], "validation_loss": checkpoint["validation_loss"],
            "validation_rmse": checkpoint["validation_rmse"], "seconds": round(checkpoint["train_seconds"], 1),
            "loss_curve": str(plot.relative_to(out)),
        },
        "parity_onnxruntime_vs_torch": parity,
        "closed_loop": None,  # filled in by `npm run eval` figures (issue: full training)
    }
    fixture = {"name": spec.name, "input": spec.input_name, "output": spec.output_name, "rows": FIXTURE_ROWS,
               "n_in": spec.n_in, "n_out": spec.n_out, "x": _b64(x.numpy()[:FIXTURE_ROWS]), "y": _b64(got[:FIXTURE_ROWS])}
    return entry, fixture


def export_all(specs, config, checkpoints: dict, data_dir: Path, out: Path, log=print) -> Path:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    log(f"export: {len(specs)} networks into {out}")
    entries, fixtures = [], []
    for spec in specs:
        entry, fixture = export_network(spec, config, checkpoints[spec.name], data_dir, out, log)
        entries.append(entry)
        fixtures.append(fixture)
    manifest = {
        "format": MANIFEST_FORMAT, "config": config.name,
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "torch": torch.__version__, "onnxruntime": ort.__version__, "total_bytes": sum(e["bytes"] for e in entries),
        "networks": entries,
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1, ensure_ascii=False) + "\n")
    (out / "parity_fixture.json").write_text(json.dumps({"format": "homunculus-parity v1", "tolerance": PARITY_TOLERANCE,
                                                         "encoding": "base64 little-endian float32, row-major",
                                                         "networks": fixtures}) + "\n")
    write_report(manifest, out / "report.md")
    log(f"export: manifest.json ({len(entries)} networks, {manifest['total_bytes'] / 1e6:.1f} MB), report.md")
    return out / "manifest.json"
