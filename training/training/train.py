"""The train step (thesis 4.1): each network's base training (fit.py) or, with --warm-from,
its warm start (warm_start.py), then its refinement: DAgger rounds for the motor nets
(dagger.py), a polish for the perception nets (polish.py). One checkpoint per network under
<work>/checkpoints; it stores the config and the spec, is written after every epoch, and a
finished one is kept, so `train` resumes and skips what is done.

    python -m training train --config tiny --out /tmp/models     # after synth
"""

import dataclasses
import time
from pathlib import Path

import torch

from .checkpoint import finished_checkpoint, saved_checkpoint, training_key
from .dagger import refine
from .device import describe
from .examples import group_examples, split
from .files import save_checkpoint
from .fit import fit_group, normalisation, same_input
from .model import build_model
from .polish import polish_group
from .warm_start import warm_start


def train_network(spec, config, data_dir: Path, checkpoint_dir: Path, log=print, device="cpu") -> dict:
    """Trains one network (or resumes / keeps it) and returns its finished checkpoint."""
    return train_group([spec], config, data_dir, checkpoint_dir, log, device)[spec.name]


def train_group(specs, config, data_dir: Path, checkpoint_dir: Path, log=print, device="cpu") -> dict:
    """Trains networks of one dataset together (fit_group) on `device`, each resumed or kept
    on its own; returns their finished checkpoints by name."""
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
        # Each net's initial weights its own (seed, thesis number), whatever was built before it:
        # a run that resumes after a kill, or trains some networks, starts each as a whole run does.
        model = build_model(spec, config, seed=config.seed * 100 + spec.number)
        model.set_normalisation(*normalisation(ex, train_rows, config, model))
        models.append(model.to(device))
    if len(pending) > 1:
        log(f"  training together ({'one shared input batch' if same_input(models, examples_list) else 'separate inputs'}): "
            f"{', '.join(spec.name for spec, *_ in pending)}")
    started = time.time()
    histories = fit_group(models, examples_list, train_rows, val_rows, config, checkpoints=[c for _, c, _, _ in pending],
                          states=[st if st and not st["done"] else None for _, _, st, _ in pending], log=log,
                          labels=[spec.name for spec, *_ in pending], keys=[key for *_, key in pending])
    seconds = time.time() - started
    for (spec, checkpoint, _, key), model, ex, history in zip(pending, models, examples_list, histories):
        result = finished_checkpoint(spec, config, model, ex, (train_rows, val_rows), history, key, seconds, [s.name for s in specs])
        save_checkpoint(result, checkpoint)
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


def train_all(specs, config, data_dir: Path, checkpoint_dir: Path, log=print, human=None, jobs: int = 1, warm_from=None,
              device="cpu") -> dict:
    """Trains (or resumes, or keeps) `specs`, then refines them: the motor nets by
    `config.dagger_rounds` DAgger rounds (dagger.py; synthesis through `human` on `jobs`
    threads), the perception nets by a polish at a lower learning rate (polish.py). With
    `warm_from` (a models directory), the motor nets start from their files there
    (warm_start.py) instead of a base training, and `config.warm_dagger_rounds` rounds follow.
    Every network trains on `device` (a torch device; device.resolve). Returns the finished
    checkpoints by name — the refined ones."""
    if warm_from is not None and any(spec.kind != "motor" for spec in specs):
        raise ValueError("--warm-from starts motor nets only; name them with --networks (e.g. --networks motor)")

    Path(checkpoint_dir).mkdir(parents=True, exist_ok=True)
    log(f"train: {len(specs)} networks ({config.name}) on {describe(torch.device(device))}, checkpoints in {checkpoint_dir}")
    refining = config if warm_from is None else dataclasses.replace(config, dagger_rounds=config.warm_dagger_rounds)
    results = {}
    for group in training_groups(specs):
        if warm_from is not None:
            results.update({spec.name: warm_start(spec, config, warm_from, data_dir, checkpoint_dir, log, device) for spec in group})
        else:
            results.update(train_group(group, config, data_dir, checkpoint_dir, log, device))
        if group[0].kind != "motor" and config.polish_epochs > 0:
            results.update(polish_group(group, config, results, data_dir, checkpoint_dir, log, device))
        for spec in group:
            if spec.kind == "motor" and refining.dagger_rounds > 0:
                if human is None:
                    raise ValueError("train_all: DAgger rounds synthesise through the simulator; pass human")
                results[spec.name] = refine(spec, refining, results[spec.name], human, data_dir, checkpoint_dir, jobs, log, device)
    return {spec.name: results[spec.name] for spec in specs}
