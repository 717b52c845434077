"""Fitting (thesis 4.1): Adam on the MSE of normalised outputs, early stopping on the
validation loss with patience. Here too: the normalisation a model carries (from the
training rows), the loss's row weights, and the validation figures. `fit_group` trains
several networks on the same rows together; `fit` is a group of one."""

import math
import time

import numpy as np
import torch

from . import device as devices
from .files import save_checkpoint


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


def _raw_first(features) -> bool:
    """Whether the features stage passes the raw ONV through first (identity, 'rgb+red', 'rgb+hue')."""
    return getattr(features, "raw", True)


def row_weights(spec, config, y):
    """Each row's weight in the loss (the loss is Σ w·MSE_row / Σ w), or None for plain MSE.
    Foveation with `foveation_relative_loss_deg` = c > 0: w = 1 / (|Δ| + c)², |Δ| the label's
    angle — the error relative to the eccentricity. Two saccades land within 1° of a ball at
    60° only if the answer is good to about 10 % everywhere; plain MSE is dominated by the
    large eccentricities and leaves the answers near the fovea coarse."""
    c = config.foveation_relative_loss_deg
    if spec.kind != "foveation" or not c:
        return None
    angle = y.norm(dim=1)
    # A scene without a ball (label exactly (0, 0)) weighs as a ball foveation_no_ball_weight_deg
    # away: at the fovea's weight the empty scenes would outweigh all the rest, and the net
    # would learn to answer ≈ 0 for far balls.
    angle = torch.where(angle == 0, angle.new_tensor(math.radians(config.foveation_no_ball_weight_deg)), angle)
    return 1.0 / (angle + math.radians(c)) ** 2


def weighted_mse(pred, target, weights, reduction="mean"):
    """MSE, or with row weights Σ w·MSE_row / Σ w ('sum': Σ w·SE_row, with Σ w to divide by)."""
    if weights is None:
        return torch.nn.functional.mse_loss(pred, target, reduction=reduction)
    rows = ((pred - target) ** 2).mean(1)
    return (weights * rows).sum() / weights.sum() if reduction == "mean" else (weights * rows).sum()


def on(device, *tensors):
    """The tensors on `device` (a batch gathered on the CPU, for a model elsewhere)."""
    return tuple(t.to(device, non_blocking=True) for t in tensors)


def evaluate(model, examples, rows, batch_size, config=None):
    model.eval()
    device = devices.of(model)
    total, count = 0.0, 0.0
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = on(device, *examples.batch(rows[k:k + 4 * batch_size]))
            pred = model.normalised(model.normalise(x))
            w = row_weights(examples.spec, config, y) if config is not None else None
            total += weighted_mse(pred, model.normalised_target(x, y), w, reduction="sum").item()
            count += y.numel() if w is None else w.sum().item()
    return total / count


class _Run:
    """One network's training state under fit_group: optimiser, history, early stopping, and
    its checkpoint after every epoch, from which it resumes exactly (weights, Adam's moments,
    the best weights so far and the epoch; the epoch's shuffled order follows from it)."""

    def __init__(self, model, examples, config, lr, state, checkpoint, key, label, log):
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
            log(f"  {label}: resuming after epoch {self.epoch}")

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
            save_checkpoint({"model": self.model.state_dict(), "optimiser": self.optimiser.state_dict(), "history": self.history,
                             "best": self.best, "since_best": self.since_best, "epoch": self.epoch, "best_model": self.best_state,
                             "done": False, "config": self.config.as_dict(), "training_key": self.key}, self.checkpoint)

    def finish(self):
        self.model.load_state_dict(self.best_state)
        self.history["stopped"] = "early stopping" if self.since_best >= self.config.patience else "epoch limit"
        return self.history


def same_input(models, examples_list) -> bool:
    """Whether the models read the same input array through the same fixed stage and the same
    normalisation, so one normalised batch serves them all."""
    first, ex0 = models[0], examples_list[0]
    return all(ex.x is ex0.x and ex.posture is ex0.posture and type(m.features) is type(first.features) and getattr(m.features, "mode", None) == getattr(first.features, "mode", None)
               and torch.equal(m.in_mean, first.in_mean) and torch.equal(m.in_std, first.in_std)
               for m, ex in zip(models, examples_list))


def fit_group(models, examples_list, train_rows, val_rows, config, *, learning_rate=None, max_epochs=None, checkpoints=None, states=None,
              log=print, labels=None, keys=None):
    """Trains several networks on the same rows together (each with its own early stopping),
    one shuffled order for all, epoch e's drawn from (seed, e) so that a resumed run shuffles
    as an uninterrupted one; returns their histories. Networks that read the same input
    (the four limb-perception nets of one eye) share each batch's gathering, fixed stage and
    normalisation, which cost more than a limb-perception net's layers. With `checkpoints`, each saves its progress after every epoch (and
    resumes from its `states` entry). A group of one is `fit`."""
    k = len(models)
    checkpoints, states, labels, keys = checkpoints or [None] * k, states or [None] * k, labels or [""] * k, keys or [None] * k
    lr = learning_rate or config.learning_rate
    epochs = max_epochs or config.max_epochs
    runs = [_Run(m, ex, config, lr, st, ck, key, label, log) for m, ex, st, ck, key, label in zip(models, examples_list, states, checkpoints, keys, labels)]
    shared = same_input(models, examples_list)
    while any(r.active(epochs) for r in runs):
        started = time.time()
        # The runs furthest behind: all of them, but where a kill fell between their
        # checkpoints, when the one behind first catches up alone on its own epoch's order.
        epoch = min(r.epoch for r in runs if r.active(epochs))
        active = [r for r in runs if r.active(epochs) and r.epoch == epoch]
        for r in active:
            r.model.train()
            r.total, r.count = 0.0, 0
        order = np.random.default_rng((config.seed, epoch)).permutation(train_rows)
        device = devices.of(active[0].model)  # the group's models are on one device (train.py)
        for b in range(0, len(order), config.batch_size):
            index = order[b:b + config.batch_size]
            (x,) = on(device, active[0].examples.inputs(index))
            xn = active[0].model.normalise(x).detach() if shared else None
            for r in active:
                r.step(xn if shared else r.model.normalise(x), x, *on(device, r.examples.labels(index)))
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
    device = devices.of(model)
    se = torch.zeros(examples.spec.n_out, dtype=torch.float64, device=device)
    with torch.no_grad():
        for k in range(0, len(rows), 4 * batch_size):
            x, y = on(device, *examples.batch(rows[k:k + 4 * batch_size]))
            se += ((model(x) - y).double() ** 2).sum(0)
    return (se / len(rows)).sqrt().tolist()
