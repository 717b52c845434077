"""Training (thesis 4.1): Adam on the MSE of normalised outputs, a 9:1 train/validation split,
early stopping on the validation loss with patience. One checkpoint per network under
<work>/checkpoints; it stores the config and the spec, is written after every epoch, and a
finished one is kept, so `train` resumes and skips what is done.

    python -m training train --config tiny --out /tmp/models     # after synth
"""

import dataclasses
import hashlib
import json
import time
from pathlib import Path

import numpy as np
import torch

from .model import MLP
from .synth import load_set


# Inputs up to this size are read into memory once (ONVs as uint8: 2.2 GB for 200,000
# samples). Batches gathered from a memory map are fast only while the page cache holds the
# file; with several training jobs and datasets it did not, and a limb-perception batch took
# 27 ms to gather against 1.5–3 ms from memory (the network's own step: 24 ms).
IN_MEMORY_BYTES = 6_000_000_000


class Examples:
    """A network's inputs and targets over a dataset (ONVs stay uint8; read into memory up to
    IN_MEMORY_BYTES — for training, which reads every row each epoch — memory-mapped beyond,
    or always with in_memory=False, for a few rows)."""

    def __init__(self, spec, arrays, in_memory: bool = True):
        self.spec = spec
        self.posture = None  # limb perception: the posture columns after the ONV (spec.posture)
        if spec.kind == "motor":
            self.x, self.y, self.onv = arrays["X"], arrays["Y"], False
        else:
            self.x, self.y, self.onv = arrays[f"onv_{spec.eye}"], arrays["labels"][:, list(spec.label_columns)], True
            if spec.posture:
                posture = arrays.get("posture")
                if posture is None or posture.shape[1] != spec.posture:
                    raise ValueError(f"{spec.name} reads {spec.posture} posture columns; the {spec.dataset} set has "
                                     f"{'none' if posture is None else posture.shape[1]}: synthesise it again")
                self.posture = np.array(posture) if in_memory and isinstance(posture, np.memmap) else posture
        if in_memory and isinstance(self.x, np.memmap) and self.x.nbytes <= IN_MEMORY_BYTES:
            self.x = np.array(self.x)
        self.y = np.array(self.y)
        self.n = self.x.shape[0]

    def inputs(self, index):
        rows = np.sort(index)
        x = np.asarray(self.x[rows], dtype=np.float32)
        if self.onv:
            x *= 1.0 / 255.0
        if self.posture is not None:
            x = np.concatenate([x, np.asarray(self.posture[rows], dtype=np.float32)], 1)
        return torch.from_numpy(x)

    def labels(self, index):
        return torch.from_numpy(np.asarray(self.y[np.sort(index)], dtype=np.float32))

    def batch(self, index):
        """(inputs, labels) of the rows `index`, in ascending row order."""
        return self.inputs(index), self.labels(index)


def split(n: int, fraction: float, seed: int):
    order = np.random.default_rng(seed).permutation(n)
    n_val = max(1, int(round(n * fraction)))
    return order[n_val:], order[:n_val]


def normalisation(examples, rows, config, model):
    """Per-input and per-output mean and std of the training rows (inputs after the model's
    fixed stage, MLP.stage). The stds are floored so near-constant columns (photoreceptors
    that always see the wall, muscles the oracle never recruits) do not turn rare values into
    huge normalised ones."""
    pick = rows[: config.normalisation_rows]
    x, y = examples.batch(pick)
    current = model.current
    if current is not None:  # the net outputs a_d = Δa + a_c (MLP.current)
        y = y + x[:, current[0]:current[1]]
    with torch.no_grad():
        x = model.stage(x)
    if examples.onv:
        # One scale for all raw photoreceptor values: per-receptor stds would blow up the ones
        # that almost always see the same wall, and the first layer's ReLUs would die. The
        # opponent (red) responses are zero but for the ball and red things: each gets its own
        # std, floored at 0.01, which lifts the faint peripheral ball (it learns faster); so
        # does each posture angle.
        raw = examples.x.shape[1] if _raw_first(model.features) else 0  # leading raw ONV columns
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
    "foveation": ("perception_hidden", "foveation_samples", "foveation_features", "foveation_relative_loss_deg",
                  "foveation_no_ball_weight_deg"),
    "limb_perception": ("limb_perception_hidden", "limb_perception_samples", "limb_perception_features"),
}


def training_key(spec, config) -> dict:
    """What a network's checkpoint must match to be resumed or kept (see _KIND_KEYS)."""
    from .synth import SAMPLE_VERSIONS, set_size

    values = config.as_dict()
    key = {k: values[k] for k in _COMMON_KEYS + _KIND_KEYS[spec.kind]}
    key["samples"] = set_size(config, spec.dataset)
    version = SAMPLE_VERSIONS[spec.dataset]
    if version != 1:  # data of another kind (synth.SAMPLE_VERSIONS); version 1 predates the key
        key["data_version"] = version
    return key


def _raw_first(features) -> bool:
    """Whether the features stage passes the raw ONV through first (identity, 'rgb+red', 'rgb+hue')."""
    return getattr(features, "raw", True)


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
               features=features or features_of(spec, config), current=current_columns(spec, config), joined=spec.posture)


def row_weights(spec, config, y):
    """Each row's weight in the loss (the loss is Σ w·MSE_row / Σ w), or None for plain MSE.
    Foveation with `foveation_relative_loss_deg` = c > 0: w = 1 / (|Δ| + c)², |Δ| the label's
    angle — the error relative to the eccentricity. Two saccades land within 1° of a ball at
    60° only if the answer is good to about 10 % everywhere; plain MSE is dominated by the
    large eccentricities and left the net 0.9° off at 0–2° and 1.3° at 2–5° (median)."""
    c = config.foveation_relative_loss_deg
    if spec.kind != "foveation" or not c:
        return None
    angle = y.norm(dim=1)
    # A scene without a ball (label exactly (0, 0)) weighs as a ball foveation_no_ball_weight_deg
    # away: at the fovea's weight the 10 % of empty scenes outweighed all the rest a
    # thousandfold, and the net learnt to answer ≈ 0 beyond 30° (median error 31° at 30–45°).
    angle = torch.where(angle == 0, torch.deg2rad(torch.tensor(config.foveation_no_ball_weight_deg)), angle)
    return 1.0 / (angle + float(torch.deg2rad(torch.tensor(c)))) ** 2


def weighted_mse(pred, target, weights, reduction="mean"):
    """MSE, or with row weights Σ w·MSE_row / Σ w ('sum': Σ w·SE_row, with Σ w to divide by)."""
    if weights is None:
        return torch.nn.functional.mse_loss(pred, target, reduction=reduction)
    rows = ((pred - target) ** 2).mean(1)
    return (weights * rows).sum() / weights.sum() if reduction == "mean" else (weights * rows).sum()


def evaluate(model, examples, rows, batch_size, config=None):
    model.eval()
    total, count = 0.0, 0.0
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = examples.batch(rows[k:k + 4 * batch_size])
            pred = model.normalised(model.normalise(x))
            w = row_weights(examples.spec, config, y) if config is not None else None
            total += weighted_mse(pred, model.normalised_target(x, y), w, reduction="sum").item()
            count += y.numel() if w is None else w.sum().item()
    return total / count


class _Run:
    """One network's training state under fit_group: optimiser, history, early stopping, and
    its checkpoint after every epoch."""

    def __init__(self, model, examples, config, lr, state, checkpoint, key, label):
        self.model, self.examples, self.config = model, examples, config
        self.checkpoint, self.key, self.label = checkpoint, key, label
        self.optimiser = torch.optim.Adam(model.parameters(), lr=lr)
        self.history = {"train_loss": [], "validation_loss": [], "epoch_seconds": []}
        self.best, self.best_state, self.since_best, self.epoch = float("inf"), None, 0, 0
        if state is not None:
            model.load_state_dict(state["model"])
            self.optimiser.load_state_dict(state["optimiser"])
            self.history, self.best, self.since_best, self.epoch = state["history"], state["best"], state["since_best"], state["epoch"]
            self.best_state = state["best_model"]

    def active(self, epochs: int) -> bool:
        return self.epoch < epochs and self.since_best < self.config.patience

    def step(self, xn, x, y):
        """One optimiser step on a batch: xn the normalised inputs, x and y the raw ones."""
        pred = self.model.normalised(xn)
        loss = weighted_mse(pred, self.model.normalised_target(x, y), row_weights(self.examples.spec, self.config, y))
        self.optimiser.zero_grad(set_to_none=True)
        loss.backward()
        self.optimiser.step()
        self.total += loss.item() * y.shape[0]
        self.count += y.shape[0]

    def end_epoch(self, val_rows, seconds: float, log):
        val = evaluate(self.model, self.examples, val_rows, self.config.batch_size, self.config)
        self.epoch += 1
        self.history["train_loss"].append(self.total / self.count)
        self.history["validation_loss"].append(val)
        self.history["epoch_seconds"].append(seconds)
        if val < self.best:
            self.best, self.since_best = val, 0
            self.best_state = {k: v.detach().clone() for k, v in self.model.state_dict().items()}
        else:
            self.since_best += 1
        log(f"  {self.label} epoch {self.epoch:3d}: train {self.total / self.count:.4g}  validation {val:.4g}  ({seconds:.1f} s)")
        if self.checkpoint is not None:
            torch.save({"model": self.model.state_dict(), "optimiser": self.optimiser.state_dict(), "history": self.history,
                        "best": self.best, "since_best": self.since_best, "epoch": self.epoch, "best_model": self.best_state,
                        "done": False, "config": self.config.as_dict(), "training_key": self.key}, self.checkpoint)

    def finish(self):
        self.model.load_state_dict(self.best_state)
        self.history["stopped"] = "early stopping" if self.since_best >= self.config.patience else "epoch limit"
        return self.history


def _same_input(models, examples_list) -> bool:
    """Whether the models read the same input array through the same fixed stage and the same
    normalisation, so one normalised batch serves them all."""
    first, ex0 = models[0], examples_list[0]
    return all(ex.x is ex0.x and ex.posture is ex0.posture and type(m.features) is type(first.features) and getattr(m.features, "mode", None) == getattr(first.features, "mode", None)
               and torch.equal(m.in_mean, first.in_mean) and torch.equal(m.in_std, first.in_std)
               for m, ex in zip(models, examples_list))


def fit_group(models, examples_list, train_rows, val_rows, config, *, learning_rate=None, max_epochs=None, checkpoints=None, states=None,
              log=print, labels=None, keys=None):
    """Trains several networks on the same rows together (each with its own early stopping),
    one shuffled order for all; returns their histories. Networks that read the same input
    (the four limb-perception nets of one eye) share each batch's gathering, fixed stage and
    normalisation — most of a limb-perception step (27 + 15 of 51 ms measured, against 9 ms
    for the layers). With `checkpoints`, each saves its progress after every epoch (and
    resumes from its `states` entry). A group of one is `fit`."""
    k = len(models)
    checkpoints, states, labels, keys = checkpoints or [None] * k, states or [None] * k, labels or [""] * k, keys or [None] * k
    lr = learning_rate or config.learning_rate
    epochs = max_epochs or config.max_epochs
    runs = [_Run(m, ex, config, lr, st, ck, key, label) for m, ex, st, ck, key, label in zip(models, examples_list, states, checkpoints, keys, labels)]
    shared = _same_input(models, examples_list)
    rng = np.random.default_rng(config.seed + min(r.epoch for r in runs))
    while any(r.active(epochs) for r in runs):
        started = time.time()
        active = [r for r in runs if r.active(epochs)]
        for r in active:
            r.model.train()
            r.total, r.count = 0.0, 0
        order = rng.permutation(train_rows)
        for b in range(0, len(order), config.batch_size):
            index = order[b:b + config.batch_size]
            x = active[0].examples.inputs(index)
            xn = active[0].model.normalise(x).detach() if shared else None
            for r in active:
                r.step(xn if shared else r.model.normalise(x), x, r.examples.labels(index))
        seconds = time.time() - started
        for r in active:
            r.end_epoch(val_rows, seconds, log)
    return [r.finish() for r in runs]


def fit(model, examples, train_rows, val_rows, config, *, learning_rate=None, max_epochs=None, checkpoint=None, state=None, log=print, label="",
        key=None):
    """Trains `model` with early stopping; returns the history. With `checkpoint`, saves the
    progress after each epoch (and resumes from `state`, a loaded checkpoint)."""
    return fit_group([model], [examples], train_rows, val_rows, config, learning_rate=learning_rate, max_epochs=max_epochs,
                     checkpoints=[checkpoint], states=[state], log=log, labels=[label], keys=[key])[0]


def physical_rmse(model, examples, rows, batch_size):
    """Validation RMSE per output in the output's own units (rad or m)."""
    model.eval()
    se = torch.zeros(examples.spec.n_out, dtype=torch.float64)
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = examples.batch(rows[k:k + 4 * batch_size])
            se += ((model(x) - y).double() ** 2).sum(0)
    return (se / len(rows)).sqrt().tolist()


def group_examples(specs, data_dir: Path) -> list:
    """Examples of networks of one dataset, each input array read into memory once (up to
    IN_MEMORY_BYTES) and shared by those that read it."""
    datasets = {spec.dataset for spec in specs}
    if len(datasets) != 1:
        raise ValueError(f"a training group reads one dataset, got {sorted(datasets)}")
    arrays = dict(load_set(data_dir, specs[0].dataset))  # memory maps
    for spec in specs:
        for source in ("X",) if spec.kind == "motor" else (f"onv_{spec.eye}",) + (("posture",) if spec.posture else ()):
            if isinstance(arrays[source], np.memmap) and arrays[source].nbytes <= IN_MEMORY_BYTES:
                arrays[source] = np.array(arrays[source])
    return [Examples(spec, arrays) for spec in specs]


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
    saying so when one from other settings is set aside."""
    saved = torch.load(path, weights_only=False) if Path(path).exists() else None
    if saved is not None and saved.get("training_key") != key:
        log(f"  {label}: checkpoint from other settings or weights, training again")
        return None
    return saved


def finished_checkpoint(spec, config, model, examples, rows, history, key, seconds, trained_with) -> dict:
    """A base training's finished checkpoint: the weights, the settings and the figures the
    export and the card read. `rows` = (training rows, validation rows)."""
    train_rows, val_rows = rows
    return {
        "model": model.state_dict(), "done": True, "config": config.as_dict(), "training_key": key, "spec": spec.as_dict(),
        "history": history, "hidden": list(hidden_widths(spec, config)),
        "samples": examples.n, "train_samples": len(train_rows), "validation_samples": len(val_rows),
        "validation_loss": min(history["validation_loss"]),
        "validation_rmse": physical_rmse(model, examples, val_rows, config.batch_size),
        "train_seconds": seconds, "trained_with": trained_with,
        "weights": model.weight_count(), "validation_rows": val_rows[:16].tolist(),
    }


def train_network(spec, config, data_dir: Path, checkpoint_dir: Path, log=print) -> dict:
    """Trains one network (or resumes / keeps it) and returns its finished checkpoint."""
    return train_group([spec], config, data_dir, checkpoint_dir, log)[spec.name]


def train_group(specs, config, data_dir: Path, checkpoint_dir: Path, log=print) -> dict:
    """Trains networks of one dataset together (fit_group), each resumed or kept on its own;
    returns their finished checkpoints by name."""
    results, pending = {}, []
    for spec in specs:
        checkpoint = Path(checkpoint_dir) / f"{spec.name}.pt"
        key = training_key(spec, config)
        state = saved_checkpoint(checkpoint, key, spec.name, log)
        if state is not None and state["done"]:
            log(f"  {spec.name}: trained ({len(state['history']['validation_loss'])} epochs), kept")
            results[spec.name] = state
            continue
        pending.append((spec, checkpoint, state, key))
    if not pending:
        return results
    examples_list = group_examples([spec for spec, *_ in pending], data_dir)
    n = examples_list[0].n
    train_rows, val_rows = split(n, config.validation_fraction, config.seed)
    models = []
    for (spec, *_), ex in zip(pending, examples_list):
        model = build_model(spec, config)
        model.set_normalisation(*normalisation(ex, train_rows, config, model))
        models.append(model)
    if len(pending) > 1:
        log(f"  training together ({'one shared input batch' if _same_input(models, examples_list) else 'separate inputs'}): "
            f"{', '.join(spec.name for spec, *_ in pending)}")
    started = time.time()
    histories = fit_group(models, examples_list, train_rows, val_rows, config, checkpoints=[c for _, c, _, _ in pending],
                          states=[st if st and not st["done"] else None for _, _, st, _ in pending], log=log,
                          labels=[spec.name for spec, *_ in pending], keys=[key for *_, key in pending])
    seconds = time.time() - started
    for (spec, checkpoint, _, key), model, ex, history in zip(pending, models, examples_list, histories):
        result = finished_checkpoint(spec, config, model, ex, (train_rows, val_rows), history, key, seconds, [s.name for s, *_ in pending])
        torch.save(result, checkpoint)
        log(f"  {spec.name}: validation loss {result['validation_loss']:.4g}, RMSE {['%.3g' % v for v in result['validation_rmse']]}, "
            f"{len(history['validation_loss'])} epochs ({history['stopped']}), {seconds:.0f} s"
            + (f" (with {len(pending) - 1} others)" if len(pending) > 1 else ""))
        results[spec.name] = result
    return results


def training_groups(specs) -> list:
    """The networks trained together: the limb-perception nets of one eye (the same ONV array
    and fixed stage); every other network alone. In the order of `specs`' first members."""
    groups = {}
    for spec in specs:
        together = spec.kind == "limb_perception"
        groups.setdefault((spec.kind, spec.eye) if together else spec.name, []).append(spec)
    return list(groups.values())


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


def train_all(specs, config, data_dir: Path, checkpoint_dir: Path, log=print, human=None, jobs: int = 1, warm_from=None) -> dict:
    """Trains (or resumes, or keeps) `specs`, then refines them: the motor nets by
    `config.dagger_rounds` DAgger rounds (dagger.py; synthesis through `human` on `jobs`
    threads), the perception nets by a polish at a lower learning rate (polish.py). With
    `warm_from` (a models directory), the motor nets start from their files there
    (warm_start.py) instead of a base training, and `config.warm_dagger_rounds` rounds follow.
    Returns the finished checkpoints by name — the refined ones."""
    from .dagger import refine
    from .polish import polish_group
    from .warm_start import warm_start

    if warm_from is not None and any(spec.kind != "motor" for spec in specs):
        raise ValueError("--warm-from starts motor nets only; name them with --networks (e.g. --networks motor)")

    Path(checkpoint_dir).mkdir(parents=True, exist_ok=True)
    log(f"train: {len(specs)} networks ({config.name}), checkpoints in {checkpoint_dir}")
    refining = config if warm_from is None else dataclasses.replace(config, dagger_rounds=config.warm_dagger_rounds)
    results = {}
    for group in training_groups(specs):
        if warm_from is not None:
            results.update({spec.name: warm_start(spec, config, warm_from, data_dir, checkpoint_dir, log) for spec in group})
        else:
            results.update(train_group(group, config, data_dir, checkpoint_dir, log))
        if group[0].kind != "motor" and config.polish_epochs > 0:
            results.update(polish_group(group, config, results, data_dir, checkpoint_dir, log))
        for spec in group:
            if spec.kind == "motor" and refining.dagger_rounds > 0:
                if human is None:
                    raise ValueError("train_all: DAgger rounds synthesise through the simulator; pass human")
                results[spec.name] = refine(spec, refining, results[spec.name], human, data_dir, checkpoint_dir, jobs, log)
    return {spec.name: results[spec.name] for spec in specs}
