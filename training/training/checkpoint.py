"""Checkpoints: the training key a network's checkpoint must match to be resumed or kept, the
finished checkpoint of a base training (what the export and the model card read), and the
weights digest that ties a refinement (dagger.py, polish.py) to the weights it started from."""

import hashlib
import pickle
from pathlib import Path

import torch

from .device import describe, of
from .fit import physical_rmse
from .model import hidden_widths
from .synth import SAMPLE_VERSIONS, set_size, teacher_pace


# The config fields a network's training depends on, by kind; a checkpoint made under other
# values of these is trained again, a change elsewhere (another kind's widths, the export's
# weights_dtype) keeps it.
_COMMON_KEYS = ("seed", "piece", "learning_rate", "batch_size", "max_epochs", "patience",
                "validation_fraction", "normalisation_rows")


_KIND_KEYS = {
    "motor": ("motor_hidden", "motor_output"),
    "foveation": ("perception_hidden", "foveation_samples", "foveation_features", "foveation_relative_loss_deg",
                  "foveation_no_ball_weight_deg"),
    "limb_perception": ("limb_perception_hidden", "limb_perception_samples", "limb_perception_features"),
}


def training_key(spec, config) -> dict:
    """What a network's checkpoint must match to be resumed or kept (see _KIND_KEYS)."""
    values = config.as_dict()
    key = {k: values[k] for k in _COMMON_KEYS + _KIND_KEYS[spec.kind]}
    key["samples"] = set_size(config, spec.dataset)
    version = SAMPLE_VERSIONS[spec.dataset]
    if version != 1:  # data of another kind (synth.SAMPLE_VERSIONS); version 1 predates the key
        key["data_version"] = version
    pace = teacher_pace(config, spec.dataset)
    if pace is not None:  # a limb's teacher pace (config.limb_oracle_step_limit)
        key["oracle_step_limit"] = pace
    return key


def weights_digest(state_dict) -> str:
    """sha256 (16 hex digits) of a model's tensors, names and values: which weights a
    refinement started from (dagger.py, polish.py)."""
    h = hashlib.sha256()
    for name in sorted(state_dict):
        h.update(name.encode())
        h.update(state_dict[name].detach().cpu().numpy().tobytes())
    return h.hexdigest()[:16]


def continued_history(before: dict, after: dict) -> dict:
    """A refinement's training history appended to the one it started from (one loss curve)."""
    return {**{k: before[k] + after[k] for k in ("train_loss", "validation_loss", "epoch_seconds")}, "stopped": after["stopped"]}


def saved_checkpoint(path: Path, key: dict, label: str, log=print):
    """The checkpoint at `path` if it was made under `key` (finished or not), else None —
    saying so when one from other settings, or one that cannot be read (cut short: files.py
    writes none such, but a disk may), is set aside."""
    if not Path(path).exists():
        return None
    try:
        saved = torch.load(path, weights_only=False, map_location="cpu")
    except (EOFError, OSError, RuntimeError, pickle.UnpicklingError) as e:
        log(f"  {label}: checkpoint {Path(path).name} is unreadable ({str(e).splitlines()[0][:120]}), training again")
        return None
    if saved.get("training_key") != key:
        log(f"  {label}: checkpoint from other settings or weights, training again")
        return None
    return saved


def finished_checkpoint(spec, config, model, examples, rows, history, key, seconds, trained_with) -> dict:
    """A base training's finished checkpoint: the weights, the settings and the figures the
    export and the card read (the device it trained on among them). `rows` = (training rows,
    validation rows)."""
    train_rows, val_rows = rows
    return {
        "model": model.state_dict(), "done": True, "config": config.as_dict(), "training_key": key, "spec": spec.as_dict(),
        "history": history, "hidden": list(hidden_widths(spec, config)),
        "samples": examples.n, "train_samples": len(train_rows), "validation_samples": len(val_rows),
        "validation_loss": min(history["validation_loss"]),
        "validation_rmse": physical_rmse(model, examples, val_rows, config.batch_size),
        "train_seconds": seconds, "trained_with": trained_with, "device": describe(of(model)),
        "weights": model.weight_count(), "validation_rows": val_rows[:16].tolist(),
    }
