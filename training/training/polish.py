"""Polish of the perception nets (foveation, limb perception): after the base training stops
(early stopping at `config.learning_rate`), a second phase from its best weights at
`config.polish_learning_rate`, until early stopping again (`polish_patience`) or
`polish_epochs` — a one-step learning-rate decay, which lowers the validation loss and
places more saccades within 1° in closed loop. The motor nets get theirs in their DAgger
rounds (dagger.py, `dagger_learning_rate`). A polish that does not lower the validation loss
keeps the base weights.

Checkpoints <name>.polish.pt after every epoch (resumed); the base <name>.pt stays. Networks
of one eye polish together as they trained (fit.fit_group)."""

import dataclasses
import time
from pathlib import Path

from .checkpoint import continued_history, saved_checkpoint, weights_digest
from .device import describe, of
from .examples import group_examples, split
from .files import save_checkpoint
from .fit import fit_group, physical_rmse
from .model import build_model


def polish_key(base: dict, config) -> dict:
    """What a polish checkpoint must match: the base net's key, the polish settings and the
    base weights it started from."""
    settings = {f: getattr(config, f) for f in ("polish_learning_rate", "polish_epochs", "polish_patience")}
    return {**base["training_key"], **settings, "polished_from": weights_digest(base["model"])}


def polish_group(specs, config, bases: dict, data_dir: Path, checkpoint_dir: Path, log=print, device="cpu") -> dict:
    """Polishes the finished base checkpoints `bases[spec.name]` of `specs` (one dataset) on `device`;
    returns the polished checkpoints by name (kept ones loaded, the rest trained)."""
    results, pending = {}, []
    for spec in specs:
        base = bases[spec.name]
        path, key = Path(checkpoint_dir) / f"{spec.name}.polish.pt", polish_key(base, config)
        saved = saved_checkpoint(path, key, f"{spec.name} polish", log)
        if saved is not None and saved["done"]:
            log(f"  {spec.name} polish: done ({saved['polish']['epochs']} epochs), kept")
            results[spec.name] = saved
            continue
        pending.append((spec, base, path, key, saved))
    if not pending:
        return results
    examples_list = group_examples([spec for spec, *_ in pending], data_dir)
    train_rows, val_rows = split(examples_list[0].n, config.validation_fraction, config.seed)
    models = []
    for spec, base, *_ in pending:
        model = build_model(spec, config)
        model.load_state_dict(base["model"])  # weights and normalisation
        models.append(model.to(device))
    slow = dataclasses.replace(config, learning_rate=config.polish_learning_rate, patience=config.polish_patience)
    started = time.time()
    histories = fit_group(models, examples_list, train_rows, val_rows, slow, max_epochs=config.polish_epochs,
                          checkpoints=[p for _, _, p, _, _ in pending], states=[s for *_, s in pending], log=log,
                          labels=[f"{spec.name} polish" for spec, *_ in pending], keys=[k for *_, k, _ in pending])
    seconds = time.time() - started
    for (spec, base, path, key, _), model, ex, history in zip(pending, models, examples_list, histories):
        improved = min(history["validation_loss"]) < base["validation_loss"]
        if not improved:  # the base weights stand (the same validation rows)
            model.load_state_dict(base["model"])
        result = {
            **base, "model": model.state_dict(), "training_key": key,
            # The curve goes on from the base training's, on the same validation rows.
            "history": continued_history(base["history"], history),
            "validation_loss": min(base["validation_loss"], *history["validation_loss"]),
            "validation_rmse": physical_rmse(model, ex, val_rows, config.batch_size) if improved else base["validation_rmse"],
            "train_seconds": base["train_seconds"] + seconds, "base_validation_loss": base["validation_loss"],
            "device": describe(of(model)),
            "polish": {"learning_rate": config.polish_learning_rate, "epochs": len(history["validation_loss"]),
                       "stopped": history["stopped"], "validation_loss_before": base["validation_loss"],
                       "validation_loss": min(history["validation_loss"]), "kept": "polished" if improved else "base"},
        }
        save_checkpoint(result, path)
        log(f"  {spec.name} polish: validation loss {base['validation_loss']:.4g} → {min(history['validation_loss']):.4g}, "
            f"{result['polish']['epochs']} epochs ({history['stopped']}){'' if improved else ': no better, the base weights kept'}")
        results[spec.name] = result
    return results
