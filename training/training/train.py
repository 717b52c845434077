"""Training (thesis 4.1): Adam on the MSE of normalised outputs, a 9:1 train/validation split,
early stopping on the validation loss with patience. One checkpoint per network under
<work>/checkpoints; it stores the config and the spec, is written after every epoch, and a
finished one is kept, so `train` resumes and skips what is done.

    python -m training train --config tiny --out /tmp/models     # after synth
"""

import json
import time
from pathlib import Path

import numpy as np
import torch

from .model import MLP
from .synth import load_set


class Examples:
    """A network's inputs and targets over a dataset (memory-mapped; ONVs stay uint8 on disk)."""

    def __init__(self, spec, arrays):
        self.spec = spec
        if spec.kind == "motor":
            self.x, self.y, self.onv = arrays["X"], arrays["Y"], False
        else:
            self.x, self.y, self.onv = arrays[f"onv_{spec.eye}"], arrays["labels"][:, list(spec.label_columns)], True
        self.n = self.x.shape[0]

    def batch(self, index):
        index = np.sort(index)
        x = np.asarray(self.x[index], dtype=np.float32)
        if self.onv:
            x *= 1.0 / 255.0
        return torch.from_numpy(x), torch.from_numpy(np.asarray(self.y[index], dtype=np.float32))


def split(n: int, fraction: float, seed: int):
    order = np.random.default_rng(seed).permutation(n)
    n_val = max(1, int(round(n * fraction)))
    return order[n_val:], order[:n_val]


def normalisation(examples, rows, config, features=None, current=None):
    """Per-input and per-output mean and std of the training rows (inputs after the model's
    fixed `features` stage, if any). The stds are floored so near-constant columns
    (photoreceptors that always see the wall, muscles the oracle never recruits) do not turn
    rare values into huge normalised ones."""
    pick = rows[: config.normalisation_rows]
    x, y = examples.batch(pick)
    if current is not None:  # the net outputs a_d = Δa + a_c (MLP.current)
        y = y + x[:, current[0]:current[1]]
    if features is not None:
        with torch.no_grad():
            x = features(x)
    if examples.onv:
        # One scale for all raw photoreceptor values: per-receptor stds would blow up the ones
        # that almost always see the same wall, and the first layer's ReLUs would die. The
        # opponent (red) responses are zero but for the ball and red things: each gets its own
        # std, floored at 0.01, which lifts the faint peripheral ball (it learns faster).
        raw = examples.x.shape[1] if _raw_first(features) else 0  # leading raw ONV columns
        x_std = torch.empty(x.shape[1])
        if raw:
            x_std[:raw] = x[:, :raw].std().clamp_min(1e-3)
        if x.shape[1] > raw:
            x_std[raw:] = x[:, raw:].std(0).clamp_min(0.01)
    else:
        x_std = x.std(0).clamp_min(0.05)  # activations in [0, 1]; errors in rad or m
    floor_y = 1e-2 if examples.spec.kind == "motor" else 1e-3
    return x.mean(0), x_std.contiguous(), y.mean(0), y.std(0).clamp_min(floor_y)


# The config fields a network's training depends on, by kind; a checkpoint made under other
# values of these is trained again, a change elsewhere (another kind's widths, the export's
# weights_dtype) keeps it.
_COMMON_KEYS = ("seed", "piece", "learning_rate", "batch_size", "max_epochs", "patience",
                "validation_fraction", "normalisation_rows")
_KIND_KEYS = {
    "motor": ("motor_hidden", "motor_output"),
    "foveation": ("perception_hidden", "foveation_samples", "foveation_features"),
    "limb_perception": ("limb_perception_hidden", "limb_perception_samples", "limb_perception_features"),
}


def training_key(spec, config) -> dict:
    """What a network's checkpoint must match to be resumed or kept (see _KIND_KEYS)."""
    from .synth import set_size

    values = config.as_dict()
    key = {k: values[k] for k in _COMMON_KEYS + _KIND_KEYS[spec.kind]}
    key["samples"] = set_size(config, spec.dataset)
    return key


def _raw_first(features) -> bool:
    """Whether the features stage passes the raw ONV through first (identity or 'rgb+red')."""
    return features is None or getattr(features, "mode", "rgb") != "red"


def features_of(spec, config) -> str:
    """The fixed input stage of a network (model.FEATURES): motor nets take their inputs as they are."""
    return {"foveation": config.foveation_features, "limb_perception": config.limb_perception_features}.get(spec.kind, "rgb")


def hidden_widths(spec, config):
    return {"motor": config.motor_hidden, "foveation": config.perception_hidden}.get(spec.kind, config.limb_perception_hidden)


def current_columns(spec, config):
    """The input columns a motor net's output is relative to (MLP.current): a_c, after the
    error (2 for the neck, 3 for a limb) — with config.motor_output "absolute"; else None."""
    if spec.kind != "motor" or config.motor_output == "delta":
        return None
    if config.motor_output != "absolute":
        raise ValueError(f"motor_output must be 'absolute' or 'delta', got {config.motor_output!r}")
    start = 2 if spec.dataset == "neck" else 3
    return (start, start + spec.n_out)


def build_model(spec, config, hidden=None, activation="relu", features=None):
    return MLP(spec.n_in, tuple(hidden or hidden_widths(spec, config)), spec.n_out, activation,
               features=features or features_of(spec, config), current=current_columns(spec, config))


def evaluate(model, examples, rows, batch_size):
    model.eval()
    total, count = 0.0, 0
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = examples.batch(rows[k:k + 4 * batch_size])
            pred = model.normalised(model.normalise(x))
            total += torch.nn.functional.mse_loss(pred, model.normalised_target(x, y), reduction="sum").item()
            count += y.numel()
    return total / count


def fit(model, examples, train_rows, val_rows, config, *, learning_rate=None, max_epochs=None, checkpoint=None, state=None, log=print, label="",
        key=None):
    """Trains `model` with early stopping; returns the history. With `checkpoint`, saves the
    progress after each epoch (and resumes from `state`, a loaded checkpoint)."""
    lr = learning_rate or config.learning_rate
    epochs = max_epochs or config.max_epochs
    optimiser = torch.optim.Adam(model.parameters(), lr=lr)
    history = {"train_loss": [], "validation_loss": [], "epoch_seconds": []}
    best, best_state, since_best, epoch = float("inf"), None, 0, 0
    if state is not None:
        model.load_state_dict(state["model"])
        optimiser.load_state_dict(state["optimiser"])
        history, best, since_best, epoch = state["history"], state["best"], state["since_best"], state["epoch"]
        best_state = state["best_model"]
    rng = np.random.default_rng(config.seed + epoch)
    while epoch < epochs and since_best < config.patience:
        started = time.time()
        model.train()
        order = rng.permutation(train_rows)
        total, count = 0.0, 0
        for k in range(0, len(order), config.batch_size):
            x, y = examples.batch(order[k:k + config.batch_size])
            pred = model.normalised(model.normalise(x))
            loss = torch.nn.functional.mse_loss(pred, model.normalised_target(x, y))
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            total += loss.item() * y.shape[0]
            count += y.shape[0]
        val = evaluate(model, examples, val_rows, config.batch_size)
        epoch += 1
        history["train_loss"].append(total / count)
        history["validation_loss"].append(val)
        history["epoch_seconds"].append(time.time() - started)
        if val < best:
            best, since_best = val, 0
            best_state = {k: v.detach().clone() for k, v in model.state_dict().items()}
        else:
            since_best += 1
        log(f"  {label} epoch {epoch:3d}: train {total / count:.4g}  validation {val:.4g}  ({history['epoch_seconds'][-1]:.1f} s)")
        if checkpoint is not None:
            torch.save({"model": model.state_dict(), "optimiser": optimiser.state_dict(), "history": history, "best": best,
                        "since_best": since_best, "epoch": epoch, "best_model": best_state, "done": False,
                        "config": config.as_dict(), "training_key": key}, checkpoint)
    model.load_state_dict(best_state)
    history["stopped"] = "early stopping" if since_best >= config.patience else "epoch limit"
    return history


def physical_rmse(model, examples, rows, batch_size):
    """Validation RMSE per output in the output's own units (rad or m)."""
    model.eval()
    se = torch.zeros(examples.spec.n_out, dtype=torch.float64)
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = examples.batch(rows[k:k + 4 * batch_size])
            se += ((model(x) - y).double() ** 2).sum(0)
    return (se / len(rows)).sqrt().tolist()


def train_network(spec, config, data_dir: Path, checkpoint_dir: Path, log=print) -> dict:
    """Trains one network (or resumes / keeps it) and returns its finished checkpoint."""
    checkpoint = Path(checkpoint_dir) / f"{spec.name}.pt"
    state = None
    key = training_key(spec, config)
    if checkpoint.exists():
        state = torch.load(checkpoint, weights_only=False)
        if state.get("training_key") != key:
            log(f"  {spec.name}: checkpoint from other settings, training again")
            state = None
        elif state["done"]:
            log(f"  {spec.name}: trained ({len(state['history']['validation_loss'])} epochs), kept")
            return state
    examples = Examples(spec, load_set(data_dir, spec.dataset))
    train_rows, val_rows = split(examples.n, config.validation_fraction, config.seed)
    model = build_model(spec, config)
    model.set_normalisation(*normalisation(examples, train_rows, config, model.features, model.current))
    started = time.time()
    history = fit(model, examples, train_rows, val_rows, config, checkpoint=checkpoint,
                  state=state if state and not state["done"] else None, log=log, label=spec.name, key=key)
    result = {
        "model": model.state_dict(), "done": True, "config": config.as_dict(), "training_key": key, "spec": spec.as_dict(),
        "history": history, "hidden": list(hidden_widths(spec, config)),
        "samples": examples.n, "train_samples": len(train_rows), "validation_samples": len(val_rows),
        "validation_loss": min(history["validation_loss"]),
        "validation_rmse": physical_rmse(model, examples, val_rows, config.batch_size),
        "train_seconds": time.time() - started, "weights": model.weight_count(),
        "validation_rows": val_rows[:16].tolist(),
    }
    torch.save(result, checkpoint)
    log(f"  {spec.name}: validation loss {result['validation_loss']:.4g}, RMSE {['%.3g' % v for v in result['validation_rmse']]}, "
        f"{len(history['validation_loss'])} epochs ({history['stopped']}), {result['train_seconds']:.0f} s")
    return result


def select_networks(specs, names: str | None):
    """The specs named by `names`: comma-separated network names or kinds (motor, foveation,
    limb_perception); None → all. Raises ValueError naming an unknown entry."""
    if not names:
        return list(specs)
    wanted = [w.strip() for w in names.split(",") if w.strip()]
    known = {s.name for s in specs} | {s.kind for s in specs}
    unknown = [w for w in wanted if w not in known]
    if unknown or not wanted:
        raise ValueError(f"--networks: unknown {', '.join(repr(w) for w in unknown) or 'empty list'} "
                         f"(network names, or the kinds motor, foveation, limb_perception)")
    return [s for s in specs if s.name in wanted or s.kind in wanted]


def train_all(specs, config, data_dir: Path, checkpoint_dir: Path, log=print) -> dict:
    Path(checkpoint_dir).mkdir(parents=True, exist_ok=True)
    log(f"train: {len(specs)} networks ({config.name}), checkpoints in {checkpoint_dir}")
    return {spec.name: train_network(spec, config, data_dir, checkpoint_dir, log) for spec in specs}
