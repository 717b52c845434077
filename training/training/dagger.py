"""DAgger refinement of the motor nets (Ross, Gordon & Bagnell 2011).

A motor net trained on the oracle's trajectories drifts in closed loop: its small errors take
the body to states the oracle never visits, where the net has no data, and it stops short of
its targets. A round here:

  1. synthesises `config.dagger_fraction` × the motor set's size pairs with the NET driving
     the group (`homunculus_sim.Human.synth_dagger`: the same episodes as `synth_neck` /
     `synth_limb`, applied activations dagger_beta·oracle + (1 − dagger_beta)·net) and the
     oracle's Δa at every state reached as the label — data/<set>_dagger<k>/;
  2. fine-tunes the net on the union of the base set and rounds 1…k (its normalisation kept;
     Adam at `dagger_learning_rate`, early stopping on the union's validation rows: the base
     split's plus 10 % of each round's).

Each round resumes: its data are written in pieces that record a digest of the driving
weights, its checkpoint <name>.dagger<k>.pt after every epoch. The base checkpoint
<name>.pt stays as it was, so the card can show both.
"""

import dataclasses
import time
from pathlib import Path

import numpy as np
import torch

from .synth import load_set, paced, piece_seed, set_size, teacher_pace, write_set
from .checkpoint import continued_history, saved_checkpoint, weights_digest
from .device import describe, of
from .examples import Examples, split
from .files import save_checkpoint
from .fit import evaluate, fit, physical_rmse
from .model import build_model


def policy_arguments(model) -> dict:
    """A trained `model.MLP` as the keyword arguments of `Human.synth_dagger`."""
    linears = [m for m in model.net if isinstance(m, torch.nn.Linear)]
    activations = {type(m).__name__ for m in model.net if not isinstance(m, torch.nn.Linear)}
    if activations - {"ReLU", "Tanh"} or len(activations) > 1:
        raise ValueError(f"synth_dagger evaluates ReLU or tanh MLPs, this one has {sorted(activations)}")
    f32 = lambda t: np.ascontiguousarray(t.detach().cpu().numpy(), dtype=np.float32)  # noqa: E731
    return {
        "weights": [f32(m.weight) for m in linears], "biases": [f32(m.bias) for m in linears],
        "normalisation": tuple(f32(getattr(model, k)) for k in ("in_mean", "in_std", "out_mean", "out_std")),
        "current": model.current, "activation": "tanh" if activations == {"Tanh"} else "relu",
    }


def round_set_name(spec, k: int) -> str:
    return f"{spec.dataset}_dagger{k}"


def round_samples(config, spec) -> int:
    return max(1, int(round(config.dagger_fraction * set_size(config, spec.dataset))))


def synthesise_round(human, spec, config, model, k: int, data_dir: Path, jobs: int, log=print) -> Path:
    """Round k's pairs, driven by `model` (module header, step 1)."""
    n, digest = round_samples(config, spec), weights_digest(model.state_dict())
    name = round_set_name(spec, k)
    meta = {"set": name, "samples": n, "seed": config.seed, "piece": config.piece, "beta": config.dagger_beta,
            "policy": digest, "dims": {"n_in": spec.n_in, "n_out": spec.n_out}}
    pace = teacher_pace(config, spec.dataset)
    if pace is not None:  # the oracle labels at the pace of the base set
        meta["oracle_step_limit"] = pace
    shapes = {"X": ((n, spec.n_in), np.float32), "Y": ((n, spec.n_out), np.float32)}
    policy = policy_arguments(model)
    # Seeds apart from the base set's pieces (synth.piece_seed) and from other rounds'.
    seed = lambda p: (piece_seed(config.seed, spec.dataset, p) * 31 + 1_000_003 * k) % (2**63)  # noqa: E731
    group = spec.dataset

    def generate(start, count, p):
        with paced(human, group, pace):
            return human.synth_dagger(group, count, seed(p), beta=config.dagger_beta, jobs=jobs, **policy)

    return write_set(Path(data_dir) / name, meta, shapes, generate, log)


def _union(spec, config, data_dir: Path, rounds: int):
    """Examples over the base set and rounds 1…rounds, with train / validation rows: the base
    split's, then each round's own 9:1 split, offset to its place in the union."""
    parts = [load_set(data_dir, spec.dataset)] + [load_set(data_dir, round_set_name(spec, k)) for k in range(1, rounds + 1)]
    arrays = {key: np.concatenate([np.asarray(p[key]) for p in parts]) for key in ("X", "Y")}
    train_rows, val_rows, offset = [], [], 0
    for k, p in enumerate(parts):
        n = p["X"].shape[0]
        t, v = split(n, config.validation_fraction, config.seed + k)
        train_rows.append(t + offset)
        val_rows.append(v + offset)
        offset += n
    return Examples(spec, arrays), np.concatenate(train_rows), np.concatenate(val_rows)


def round_key(base_key: dict, config, k: int, previous_digest: str) -> dict:
    """What round k's checkpoint must match: the base net's key, the DAgger settings, and the
    weights that drove it."""
    settings = {f: getattr(config, f) for f in ("dagger_fraction", "dagger_beta", "dagger_learning_rate", "dagger_epochs")}
    return {**base_key, "dagger_round": k, **settings, "driven_by": previous_digest}


def refine(spec, config, base: dict, human, data_dir: Path, checkpoint_dir: Path, jobs: int, log=print, device="cpu") -> dict:
    """The motor net of finished base checkpoint `base` after `config.dagger_rounds` rounds
    (module header), fine-tuned on `device` (its data synthesised through the simulator on the
    CPU); returns the last round's finished checkpoint (the base one if 0 rounds)."""
    state, rounds = base, []
    for k in range(1, config.dagger_rounds + 1):
        path = Path(checkpoint_dir) / f"{spec.name}.dagger{k}.pt"
        key = round_key(base["training_key"], config, k, weights_digest(state["model"]))
        saved = saved_checkpoint(path, key, f"{spec.name} DAgger round {k}", log)
        if saved is not None and saved["done"]:
            log(f"  {spec.name} DAgger round {k}: done ({saved['dagger'][-1]['samples']} samples), kept")
            state, rounds = saved, saved["dagger"]
            continue
        model = build_model(spec, config)
        model.load_state_dict(state["model"])
        model.to(device)
        started = time.time()
        synthesise_round(human, spec, config, model, k, data_dir, jobs, log)
        examples, train_rows, val_rows = _union(spec, config, data_dir, k)
        before = evaluate(model, examples, val_rows, config.batch_size, config)
        tuning = dataclasses.replace(config, learning_rate=config.dagger_learning_rate)
        history = fit(model, examples, train_rows, val_rows, tuning, max_epochs=config.dagger_epochs, checkpoint=path,
                      state=saved, log=log, label=f"{spec.name} DAgger {k}", key=key)
        seconds = time.time() - started
        rounds = rounds + [{"round": k, "samples": round_samples(config, spec), "beta": config.dagger_beta,
                            "validation_loss_before": before, "validation_loss": min(history["validation_loss"]),
                            "epochs": len(history["validation_loss"]), "stopped": history["stopped"], "seconds": round(seconds, 1)}]
        state = {
            **{f: base[f] for f in ("config", "spec", "hidden", "weights", "validation_rows")},
            "model": model.state_dict(), "done": True, "training_key": key,
            # The curve goes on from the base training's; the validation rows grow each round.
            "history": continued_history(state["history"], history),
            "samples": examples.n, "train_samples": len(train_rows), "validation_samples": len(val_rows),
            "validation_loss": min(history["validation_loss"]),
            "validation_rmse": physical_rmse(model, examples, val_rows, config.batch_size),
            "train_seconds": state["train_seconds"] + seconds, "base_validation_loss": base["validation_loss"],
            "initialised_from": base.get("initialised_from"),  # warm_start.py; None for random weights
            "device": describe(of(model)),
            "dagger": rounds,
        }
        save_checkpoint(state, path)
        log(f"  {spec.name} DAgger round {k}: validation loss {before:.4g} → {state['validation_loss']:.4g} on the union "
            f"({examples.n} samples), {rounds[-1]['epochs']} epochs, {seconds:.0f} s")
    return state
