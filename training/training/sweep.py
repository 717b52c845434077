"""The thesis 5.2.1 experiments on a perception network (the left eye's foveation net, or a
limb-perception net): network shape, depth, width, Adam learning rate, weight
initialisation and activation function (and, beyond the thesis, dataset size and a fixed
colour-opponent input stage). Each variant is one run, scheduled as a Ray task
(cluster.py) on a local cluster or the one at --address; the dataset is synthesised first,
its pieces spread over the same cluster. Writes one validation-loss plot per experiment,
results.json and a README.md table (epochs to converge, time per epoch, best validation
error) under OUT (the `cpu` sweep's: training/sweep/).

    python -m training sweep --config tiny|cpu|full [--address ADDR] [--jobs N] [--work DIR] [--out DIR]

Sweeps (SWEEPS): `tiny` (a few runs in minutes, run by the test suite), `cpu` (the 40,000-sample
sweep that fits a laptop; its results are committed in training/sweep/), `full` (the thesis's
architectures at 500,000 samples: weeks of a laptop's CPU, hours on a GPU cluster) and
`full-limb` (the same on the left eye's left-arm perception net).

Every run writes under WORK/runs/<run key>/ its checkpoint after each epoch and, once
finished, result.json; a run whose worker dies is retried by Ray and resumes from its last
epoch, a finished run is never trained again, and a sweep stopped whole and started again
goes on where it stopped. attempts.json there lists the processes that took the run up."""

import dataclasses
import functools
import hashlib
import json
import os
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

from .checkpoint import saved_checkpoint  # noqa: E402
from .config import get_config  # noqa: E402
from .device import describe  # noqa: E402
from .examples import Examples, split  # noqa: E402
from .files import replacing, write_file  # noqa: E402
from .fit import fit, normalisation, physical_rmse  # noqa: E402
from .model import build_model  # noqa: E402
from .networks import human_specs  # noqa: E402
from .synth import load_set, synthesise_set  # noqa: E402

BASE = (64, 48, 32, 24, 16, 8)  # the shipped taper (config.full.perception_hidden)
THESIS = (1_000, 500, 250, 100, 50, 25)  # the thesis's 6-hidden-layer taper (5.2.1, depth 5)


@dataclasses.dataclass(frozen=True)
class Sweep:
    name: str
    samples: int  # the architecture runs' dataset (9:1 train / validation)
    size_samples: tuple  # the dataset-size runs' training rows (beyond `samples`, more are synthesised)
    epochs: int  # at most, with early stopping at `patience`
    patience: int
    piece: int  # samples per resumable (and, on a cluster, parallel) piece of the dataset
    base: tuple  # the hidden widths the runs vary from
    experiments: dict  # experiment → variant label → settings (hidden, learning_rate, activation, init, features, train_samples)
    network: str = "foveation_left"  # the network swept (networks.py)


def _cpu_experiments():
    return {
        "shape": {
            "2 layers 64-32": {"hidden": (64, 32)},
            "tapered 64…8": {"hidden": BASE},
            "straight 32×6": {"hidden": (32,) * 6},
            "inverse 8…64": {"hidden": tuple(reversed(BASE))},
            "diamond 16-32-64-32-16-8": {"hidden": (16, 32, 64, 32, 16, 8)},
        },
        "depth": {
            "2 hidden": {"hidden": (64, 32)},
            "4 hidden": {"hidden": (64, 48, 32, 16)},
            "6 hidden": {"hidden": BASE},
            "8 hidden": {"hidden": (64, 56, 48, 40, 32, 24, 16, 8)},
        },
        "width": {
            "×0.25 (16…2)": {"hidden": (16, 12, 8, 6, 4, 2)},
            "×0.5 (32…4)": {"hidden": (32, 24, 16, 12, 8, 4)},
            "×1 (64…8)": {"hidden": BASE},
            "×2 (128…16)": {"hidden": (128, 96, 64, 48, 32, 16)},
        },
        "learning_rate": {f"{lr:g}": {"learning_rate": lr} for lr in (1e-2, 1e-3, 1e-4)},
        "activation": {a: {"activation": a} for a in ("relu", "tanh", "softsign", "linear")},
        # Not in the thesis (it had 1 M samples): how far more data moves the base network.
        "dataset_size": {f"{n // 1000}k": {"train_samples": n} for n in (10_000, 40_000, 160_000)},
        # Not in the thesis: the fixed colour-opponent stage in front of the net (model.OpponentFeatures).
        "features": {
            "rgb (the ONV, thesis)": {"hidden": BASE},
            "red opponent": {"features": "red"},
            "rgb + red opponent": {"features": "rgb+red"},
            "red opponent, 160k": {"features": "red", "train_samples": 160_000},
        },
    }


def _numbered(shapes):
    """The thesis's numbered architecture lists (5.2.1) as variants: "N: a-b-c" → hidden."""
    return {f"{k}: {'-'.join(map(str, h))}": {"hidden": h} for k, h in enumerate(shapes, 1)}


def _full_experiments():
    """The thesis 5.2.1 lists as printed (its input was 10,800 photoreceptor values; ours is
    the shipped retina's), at its 6-hidden-layer taper where it fixed the architecture. Not
    here: its learning rates below 1e-8, which it reports do not converge."""
    return {
        "shape": _numbered([(100, 200), (200, 100), (300, 200, 100), (100, 200, 300), THESIS[1:], tuple(reversed(THESIS[1:])),
                            (100, 250, 500, 250, 100), (500, 250, 100, 250, 500), (10_000, 10_000), (20_000, 10_000),
                            (10_000, 20_000)]),
        "depth": _numbered([(200, 100), (300, 200, 100), (400, 300, 200, 100), THESIS[1:], THESIS, (1_800,) + THESIS,
                            (3_000, 1_800) + THESIS, (4_500, 3_000, 1_800) + THESIS,
                            (680, 550, 430, 320, 230, 150, 80, 40, 20, 10)]),
        "width": _numbered([(100, 100), (1_000, 1_000), (10_000, 10_000), (200, 100), (2_000, 1_000), (20_000, 10_000),
                            (100, 200), (1_000, 2_000), (10_000, 20_000)]),
        "learning_rate": {f"{lr:g}": {"learning_rate": lr} for lr in (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)},
        "init": {i: {"init": i} for i in ("uniform", "lecun_uniform", "normal", "orthogonal", "zeros", "ones", "he_uniform",
                                          "he_normal", "glorot_uniform", "glorot_normal")},
        "activation": {a: {"activation": a} for a in ("linear", "softplus", "softsign", "hardsigmoid", "sigmoid", "tanh", "relu")},
        "dataset_size": {f"{n // 1000}k": {"train_samples": n} for n in (100_000, 250_000, 450_000)},
        "features": {"rgb (the ONV, thesis)": {}, "red opponent": {"features": "red"}, "rgb + red opponent": {"features": "rgb+red"}},
    }


SWEEPS = {
    "tiny": Sweep("tiny", samples=1_500, size_samples=(1_350,), epochs=3, patience=2, piece=500, base=(16, 8),
                  experiments={"shape": {"2 layers 16-8": {"hidden": (16, 8)}, "straight 8×3": {"hidden": (8,) * 3}},
                               "learning_rate": {f"{lr:g}": {"learning_rate": lr} for lr in (1e-2, 1e-3)}}),
    "cpu": Sweep("cpu", samples=40_000, size_samples=(10_000, 40_000, 160_000), epochs=10, patience=3, piece=5_000, base=BASE,
                 experiments=_cpu_experiments()),
    "full": Sweep("full", samples=500_000, size_samples=(100_000, 250_000, 450_000), epochs=100, patience=5, piece=10_000,
                  base=THESIS, experiments=_full_experiments()),
    "full-limb": Sweep("full-limb", samples=500_000, size_samples=(100_000, 250_000, 450_000), epochs=100, patience=5,
                       piece=10_000, base=THESIS, experiments=_full_experiments(), network="perception_left_eye_left_arm"),
}


def get_sweep(name: str) -> Sweep:
    if name not in SWEEPS:
        raise ValueError(f"unknown sweep config {name!r} (expected {', '.join(SWEEPS)})")
    return SWEEPS[name]


def _jsonable(settings: dict) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in sorted(settings.items())}


def run_key(sweep: Sweep, settings: dict) -> str:
    """A run's directory name: the sweep's data and training settings and the variant's own,
    its defaults filled in (so identical runs across experiments train once)."""
    full = {"hidden": sweep.base, "learning_rate": sweep_config(sweep).learning_rate, "activation": "relu", "features": "rgb",
            "init": "he_normal", **settings}
    text = json.dumps({"sweep": sweep.name, "network": sweep.network, "samples": sweep.samples, "epochs": sweep.epochs, "patience": sweep.patience,
                       **_jsonable(full)}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def sweep_config(sweep: Sweep):
    """The pipeline config the sweep's runs train under."""
    total = sweep.samples + max(0, max(sweep.size_samples) - int(sweep.samples * 0.9))
    return dataclasses.replace(get_config("full"), name=f"sweep-{sweep.name}", foveation_samples=total,
                               limb_perception_samples=total, piece=sweep.piece,
                               max_epochs=sweep.epochs, patience=sweep.patience)


def _rows(sweep: Sweep, config, n: int, settings: dict):
    """(training rows, validation rows): the architecture runs split the first `samples` 9:1;
    the size runs take more training rows from the rest and keep the same validation rows."""
    train_rows, val_rows = split(sweep.samples, config.validation_fraction, config.seed)
    if "train_samples" in settings:
        train_rows = np.concatenate([train_rows, np.arange(sweep.samples, n)])[: settings["train_samples"]]
    return train_rows, val_rows


def train_run(sweep_name: str, work: str, settings: dict, device: str = "cpu", threads: int | None = None, log=print) -> dict:
    """One run (a Ray task, or called directly): its result.json if it finished before, else
    it trains — resuming from its checkpoint — and writes it. Returns the result."""
    import homunculus_sim as hs

    from .cluster import worker_threads

    sweep = get_sweep(sweep_name)
    config = sweep_config(sweep)
    run_dir = Path(work) / "runs" / run_key(sweep, settings)
    run_dir.mkdir(parents=True, exist_ok=True)
    result_file = run_dir / "result.json"
    if result_file.exists():
        return json.loads(result_file.read_text())
    attempts_file = run_dir / "attempts.json"
    attempts = json.loads(attempts_file.read_text()) if attempts_file.exists() else []
    attempts.append({"pid": os.getpid(), "host": os.uname().nodename, "started": time.time()})
    write_file(attempts_file, json.dumps(attempts))
    torch.set_num_threads(threads or worker_threads())

    spec = _spec(sweep)
    examples = Examples(spec, load_set(Path(work) / "data", spec.dataset))
    train_rows, val_rows = _rows(sweep, config, examples.n, settings)
    torch.manual_seed(config.seed)
    model = build_model(spec, config, hidden=settings.get("hidden", sweep.base), activation=settings.get("activation", "relu"),
                        features=settings.get("features", "rgb"), init=settings.get("init", "he_normal"))
    model.set_normalisation(*normalisation(examples, train_rows, config, model))
    model.to(device)
    checkpoint, key = run_dir / "checkpoint.pt", {"run": run_key(sweep, settings), **_jsonable(settings)}
    label = json.dumps(_jsonable(settings))
    state = saved_checkpoint(checkpoint, key, label, log)
    started = time.time()
    history = fit(model, examples, train_rows, val_rows, config, learning_rate=settings.get("learning_rate"), log=log,
                  label=label, checkpoint=checkpoint, state=state, key=key)
    best = min(history["validation_loss"])
    converged = next(i + 1 for i, v in enumerate(history["validation_loss"]) if v <= 1.05 * best)
    rmse = physical_rmse(model, examples, val_rows, config.batch_size)
    result = {
        "settings": _jsonable(settings), "weights": model.weight_count(), "megabytes_float32": model.weight_count() * 4 / 1e6,
        "history": history, "best_validation_loss": best, "epochs_to_converge": converged,
        "seconds_per_epoch": sum(history["epoch_seconds"]) / len(history["epoch_seconds"]),
        # Foveation answers angles (rad → deg), limb perception a vector (m).
        **({"validation_rmse_deg": [v * 57.29578 for v in rmse]} if spec.kind == "foveation" else {"validation_rmse_m": rmse}),
        "seconds": time.time() - started,
        "train_samples": len(train_rows), "validation_samples": len(val_rows),
        "device": describe(next(model.parameters()).device), "host": os.uname().nodename, "attempts": len(attempts),
    }
    write_file(result_file, json.dumps(result))
    checkpoint.unlink(missing_ok=True)  # the result stands; a large net's checkpoint is hundreds of MB
    return result


def plot(name, runs, path, network="foveation_left"):
    fig, ax = plt.subplots(figsize=(6, 3.8), dpi=100)
    for label, r in runs.items():
        v = r["history"]["validation_loss"]
        ax.plot(range(1, len(v) + 1), v, label=label)
    ax.set_yscale("log")
    ax.set_xlabel("epoch")
    ax.set_ylabel("validation MSE (normalised)")
    ax.set_title(f"{network}: {name.replace('_', ' ')}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with replacing(path) as partial:
        fig.savefig(partial)
    plt.close(fig)


@functools.cache
def _specs() -> dict:
    """The default body's network specs by name, built once per process (a Human is not free)."""
    import homunculus_sim as hs

    return {s.name: s for s in human_specs(hs.Human(seed=0))}


def _spec(sweep: Sweep):
    return _specs()[sweep.network]


def _rmse_text(result: dict) -> str:
    """A run's validation RMSE per output: Δθ, Δφ in degrees, or a vector's x, y, z in cm."""
    if "validation_rmse_deg" in result:
        return "Δθ, Δφ " + ", ".join(f"{v:.2f}" for v in result["validation_rmse_deg"][:2]) + "°"
    return "x, y, z " + ", ".join(f"{100 * v:.1f}" for v in result["validation_rmse_m"]) + " cm"


def write_readme(results, out: Path, sweep: Sweep, config):
    sizes = ", ".join(f"{n:,}" for n in sweep.size_samples)
    lines = [
        f"# Thesis 5.2.1: {sweep.network} experiments (the `{sweep.name}` sweep)", "",
        f"Reproduce: `npm run train -- sweep --config {sweep.name}` (`python -m training sweep --config {sweep.name}`). "
        f"Dataset: {sweep.samples:,} {_spec(sweep).dataset.replace('_', ' ')} samples (the size experiment: {sizes} training rows, the same validation rows) "
        f"(seed {config.seed}), 9:1 split, Adam (lr {config.learning_rate:g} unless varied), batch {config.batch_size}, "
        f"MSE on normalised outputs, early stopping with patience {config.patience}, at most {config.max_epochs} epochs. "
        "Epochs to converge: the first epoch within 5 % of the best validation loss.", "",
        "| experiment | variant | weights | MB (f32) | epochs to converge | s / epoch | best validation MSE | validation RMSE | device |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, runs in results.items():
        for label, r in runs.items():
            lines.append(f"| {name} | {label} | {r['weights']:,} | {r['megabytes_float32']:.2f} | {r['epochs_to_converge']} | "
                         f"{r['seconds_per_epoch']:.1f} | {r['best_validation_loss']:.4f} | "
                         f"{_rmse_text(r)} | {r.get('device', 'cpu')} |")
    lines += ["", *[f"![{name}]({name}.png)" for name in results], ""]
    conclusions = out / "conclusions.md"
    write_file(out / "README.md", "\n".join(lines) + "\n" + (conclusions.read_text() if conclusions.exists() else ""))


def run_sweep(jobs: int, work: Path, out: Path, log=print, device="cpu", sweep_name: str = "tiny", address: str | None = None):
    """The sweep `sweep_name` (SWEEPS) on the Ray cluster (cluster.connect: local with `jobs`
    CPUs, or the one at `address`): the dataset's pieces, then one task per run, each on
    one CPU (and `device`). Raises RuntimeError naming the runs that failed beyond their
    retries (the others are finished and kept)."""
    import homunculus_sim as hs

    from .cluster import RETRIES, as_completed, connect

    sweep = get_sweep(sweep_name)
    config = sweep_config(sweep)
    work, out = Path(work), Path(out)
    ray = connect(address, jobs, log)
    synthesise_set(hs.Human(seed=0), config, _spec(sweep).dataset, work / "data", jobs, log, ray=ray)
    variants = {(name, label): settings for name, runs in sweep.experiments.items() for label, settings in runs.items()}
    unique = {}
    for settings in variants.values():  # identical settings across experiments train once
        unique.setdefault(run_key(sweep, settings), settings)
    task = ray.remote(max_retries=RETRIES, num_cpus=1, num_gpus=1 if torch.device(device).type == "cuda" else 0)(train_run)
    refs = {key: task.remote(sweep.name, str(work), settings, str(device), 1, print) for key, settings in unique.items()}
    log(f"sweep {sweep.name}: {len(variants)} variants, {len(unique)} runs on the cluster, work {work}")
    finished, failed, started = {}, {}, time.time()
    for key, result in as_completed(ray, refs):
        if isinstance(result, Exception):
            failed[key] = result
            log(f"sweep: run {key} ({json.dumps(_jsonable(unique[key]))}) failed: {str(result).splitlines()[0]}")
            continue
        finished[key] = result
        log(f"sweep: {len(finished)} of {len(unique)} runs done ({time.time() - started:.0f} s): {json.dumps(result['settings'])} "
            f"best validation {result['best_validation_loss']:.4f}, {len(result['history']['validation_loss'])} epochs, "
            f"{result['seconds']:.0f} s, attempt {result['attempts']}")
    if failed:
        raise RuntimeError(f"sweep {sweep.name}: {len(failed)} of {len(unique)} runs failed beyond {RETRIES} retries "
                           f"({', '.join(failed)}; their logs: WORK/runs/<key>/); the {len(finished)} finished runs are kept")
    results = {}
    out.mkdir(parents=True, exist_ok=True)
    for name, runs in sweep.experiments.items():
        results[name] = {label: finished[run_key(sweep, settings)] for label, settings in runs.items()}
        plot(name, results[name], out / f"{name}.png", sweep.network)
    write_file(out / "results.json", json.dumps(results, indent=1) + "\n")
    write_readme(results, out, sweep, config)
    log(f"sweep: {sum(len(v) for v in results.values())} variants → {out}")
