"""Warm start of a motor net from a shipped ONNX file (`train --warm-from DIR`).

A motor net's base training from He-normal weights runs for over a hundred epochs; when its
data change but the task does not (a new data version, synth.SAMPLE_VERSIONS), the net
shipped before already knows most of the answer. Here its weights are read back from the
ONNX file the export wrote (the same initialiser names as `model.MLP`'s state dict; float16 layer weights
cast back to float32) and checked against the manifest's sha256, then fine-tuned on the base
set at `dagger_learning_rate` for up to `dagger_epochs` (early stopping), its normalisation
kept. The result stands where the base training's would (<name>.pt, keyed by the file's
sha256 too); `warm_dagger_rounds` DAgger rounds follow (config.py: none in the full config). Its checkpoint, the manifest
and the model card say which file it started from.
"""

import hashlib
import json
import time
from pathlib import Path

import numpy as np
import onnx
import torch
from onnx import numpy_helper

from .checkpoint import finished_checkpoint, saved_checkpoint, training_key
from .examples import group_examples, split
from .files import save_checkpoint
from .fit import evaluate, fit
from .model import build_model, hidden_widths


def onnx_state_dict(path: Path) -> dict:
    """The float tensors of an exported ONNX file by `model.MLP` state-dict name: the float16
    layer weights (initialisers named <name>.f16) cast back to float32, the rest as stored."""
    tensors = {}
    for init in onnx.load(path).graph.initializer:
        value = numpy_helper.to_array(init)
        if value.dtype.kind == "f":  # the Slice bounds of MLP.current are int64 constants
            tensors[init.name.removesuffix(".f16")] = torch.from_numpy(value.astype(np.float32))
    return tensors


def shipped_weights(spec, config, models_dir: Path):
    """(the `model.MLP` state dict of `spec` read from models_dir/<name>.onnx, its sha256). Raises
    ValueError naming the file when it is missing, differs from its manifest entry, or holds
    other tensors than the network's."""
    path = Path(models_dir) / f"{spec.name}.onnx"
    manifest = Path(models_dir) / "manifest.json"
    if not path.exists() or not manifest.exists():
        raise ValueError(f"--warm-from: {path if not path.exists() else manifest} does not exist")
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    entry = next((n for n in json.loads(manifest.read_text())["networks"] if n["name"] == spec.name), None)
    if entry is None or entry["sha256"] != digest:
        raise ValueError(f"--warm-from: {path.name} (sha256 {digest[:12]}…) is not the file {manifest} lists"
                         f" ({'no entry' if entry is None else entry['sha256'][:12] + '…'})")
    tensors = onnx_state_dict(path)
    expected = build_model(spec, config).state_dict()
    if set(tensors) != set(expected) or any(tensors[k].shape != expected[k].shape for k in expected):
        raise ValueError(f"--warm-from: {path.name} does not hold a {spec.name} of this config "
                         f"({len(tensors)} tensors, {len(expected)} expected; hidden {hidden_widths(spec, config)})")
    return tensors, digest


def warm_start(spec, config, models_dir: Path, data_dir: Path, checkpoint_dir: Path, log=print, device="cpu") -> dict:
    """The base checkpoint of motor net `spec` fine-tuned from its shipped file (module header)
    on `device`, resumed or kept like a base training's."""
    weights, digest = shipped_weights(spec, config, models_dir)
    key = {**training_key(spec, config), "initialised_from": digest,
           **{f: getattr(config, f) for f in ("dagger_learning_rate", "dagger_epochs")}}
    path = Path(checkpoint_dir) / f"{spec.name}.pt"
    saved = saved_checkpoint(path, key, f"{spec.name} (from the shipped file)", log)
    if saved is not None and saved["done"]:
        log(f"  {spec.name}: fine-tuned from the shipped file ({len(saved['history']['validation_loss'])} epochs), kept")
        return saved
    model = build_model(spec, config)
    model.load_state_dict(weights)
    model.to(device)
    (examples,) = group_examples([spec], data_dir)
    train_rows, val_rows = split(examples.n, config.validation_fraction, config.seed)
    before = evaluate(model, examples, val_rows, config.batch_size, config)
    log(f"  {spec.name}: from {spec.name}.onnx (sha256 {digest[:12]}…), validation loss {before:.4g} on the base set")
    started = time.time()
    history = fit(model, examples, train_rows, val_rows, config, learning_rate=config.dagger_learning_rate,
                  max_epochs=config.dagger_epochs, checkpoint=path, state=saved, log=log, label=f"{spec.name} warm", key=key)
    seconds = time.time() - started
    result = {
        **finished_checkpoint(spec, config, model, examples, (train_rows, val_rows), history, key, seconds, [spec.name]),
        "initialised_from": {"file": f"{spec.name}.onnx", "sha256": digest, "validation_loss_before": before},
    }
    save_checkpoint(result, path)
    log(f"  {spec.name}: fine-tuned from the shipped file, validation loss {before:.4g} → {result['validation_loss']:.4g}, "
        f"{len(history['validation_loss'])} epochs ({history['stopped']}), {seconds:.0f} s")
    return result
