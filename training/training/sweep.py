"""A reduced reproduction of the thesis 5.2.1 experiments on the foveation network (left
eye): network shape, depth, width, Adam learning rate and activation function (and, beyond
the thesis, dataset size and a fixed colour-opponent input stage), each trained
on the same smaller dataset (the thesis drew 0.1 M of 1 M samples on a GPU; this CPU sweep
uses `SWEEP_SAMPLES`). Writes one validation-loss plot per experiment, results.json and a
README.md table (epochs to converge, time per epoch, best validation error) under
training/sweep/ — the evidence for the shipped perception widths.

    python -m training sweep [--jobs 2] [--work DIR] [--out training/sweep]
"""

import dataclasses
import json
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

from .config import get_config  # noqa: E402
from .examples import Examples, split  # noqa: E402
from .files import replacing, write_file  # noqa: E402
from .fit import fit, normalisation, physical_rmse  # noqa: E402
from .model import build_model  # noqa: E402
from .networks import human_specs  # noqa: E402
from .synth import load_set, synthesise_set  # noqa: E402

SWEEP_SAMPLES = 40_000  # the architecture experiments
SIZE_SAMPLES = (10_000, 40_000, 160_000)  # the dataset-size experiment (training rows)
SWEEP_EPOCHS, SWEEP_PATIENCE = 10, 3
BASE = (64, 48, 32, 24, 16, 8)  # the shipped taper (config.full.perception_hidden)

EXPERIMENTS = {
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
    "dataset_size": {f"{n // 1000}k": {"train_samples": n} for n in SIZE_SAMPLES},
    # Not in the thesis: the fixed colour-opponent stage in front of the net (model.OpponentFeatures).
    "features": {
        "rgb (the ONV, thesis)": {"hidden": BASE},
        "red opponent": {"features": "red"},
        "rgb + red opponent": {"features": "rgb+red"},
        "red opponent, 160k": {"features": "red", "train_samples": max(SIZE_SAMPLES)},
    },
}


def run_one(examples, train_rows, val_rows, config, settings, log):
    torch.manual_seed(config.seed)
    train_rows = train_rows[: settings.get("train_samples", len(train_rows))]
    spec = examples.spec
    model = build_model(spec, config, hidden=settings.get("hidden", BASE), activation=settings.get("activation", "relu"),
                        features=settings.get("features", "rgb"))
    model.set_normalisation(*normalisation(examples, train_rows, config, model))
    started = time.time()
    history = fit(model, examples, train_rows, val_rows, config, learning_rate=settings.get("learning_rate"), log=log,
                  label=json.dumps(settings))
    best = min(history["validation_loss"])
    converged = next(i + 1 for i, v in enumerate(history["validation_loss"]) if v <= 1.05 * best)
    rmse = physical_rmse(model, examples, val_rows, config.batch_size)
    return {
        "settings": {k: list(v) if isinstance(v, tuple) else v for k, v in settings.items()},
        "weights": model.weight_count(), "megabytes_float32": model.weight_count() * 4 / 1e6,
        "history": history, "best_validation_loss": best, "epochs_to_converge": converged,
        "seconds_per_epoch": sum(history["epoch_seconds"]) / len(history["epoch_seconds"]),
        "validation_rmse_deg": [v * 57.29578 for v in rmse], "seconds": time.time() - started,
    }


def plot(name, runs, path):
    fig, ax = plt.subplots(figsize=(6, 3.8), dpi=100)
    for label, r in runs.items():
        v = r["history"]["validation_loss"]
        ax.plot(range(1, len(v) + 1), v, label=label)
    ax.set_yscale("log")
    ax.set_xlabel("epoch")
    ax.set_ylabel("validation MSE (normalised)")
    ax.set_title(f"Foveation DNN (left eye): {name.replace('_', ' ')}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with replacing(path) as partial:
        fig.savefig(partial)
    plt.close(fig)


def write_readme(results, out: Path, config):
    lines = [
        "# Thesis 5.2.1 on the CPU: foveation-network experiments", "",
        f"Reproduce: `npm run train -- sweep` (`python -m training sweep`). Dataset: {SWEEP_SAMPLES:,} foveation samples "
        f"(the size experiment: {', '.join(f'{n:,}' for n in SIZE_SAMPLES)} training rows, the same validation rows) "
        f"(seed {config.seed}), 9:1 split, Adam (lr {config.learning_rate:g} unless varied), batch {config.batch_size}, "
        f"MSE on normalised outputs, early stopping with patience {config.patience}, at most {config.max_epochs} epochs. "
        "Epochs to converge: the first epoch within 5 % of the best validation loss.", "",
        "| experiment | variant | weights | MB (f32) | epochs to converge | s / epoch | best validation MSE | RMSE Δθ, Δφ (deg) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, runs in results.items():
        for label, r in runs.items():
            lines.append(f"| {name} | {label} | {r['weights']:,} | {r['megabytes_float32']:.2f} | {r['epochs_to_converge']} | "
                         f"{r['seconds_per_epoch']:.1f} | {r['best_validation_loss']:.4f} | "
                         f"{r['validation_rmse_deg'][0]:.2f}, {r['validation_rmse_deg'][1]:.2f} |")
    lines += ["", *[f"![{name}]({name}.png)" for name in results], ""]
    write_file(out / "README.md", "\n".join(lines) + "\n" + (out / "conclusions.md").read_text() if (out / "conclusions.md").exists() else "\n".join(lines) + "\n")


def run_sweep(jobs: int, work: Path, out: Path, log=print):
    import homunculus_sim as hs

    torch.set_num_threads(jobs)
    total = SWEEP_SAMPLES + max(SIZE_SAMPLES)
    config = dataclasses.replace(get_config("full"), name="sweep", foveation_samples=total, piece=5_000,
                                 max_epochs=SWEEP_EPOCHS, patience=SWEEP_PATIENCE)
    human = hs.Human(seed=0)
    spec = next(s for s in human_specs(human) if s.name == "foveation_left")
    data_dir = Path(work) / "data"
    synthesise_set(human, config, "foveation", data_dir, jobs, log)
    examples = Examples(spec, load_set(data_dir, "foveation"))
    # The architecture runs use the first SWEEP_SAMPLES samples (9:1); the size runs add
    # training rows from the rest and keep the same validation rows.
    train_rows, val_rows = split(SWEEP_SAMPLES, config.validation_fraction, config.seed)
    more_rows = np.concatenate([train_rows, np.arange(SWEEP_SAMPLES, examples.n)])
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cache_file = Path(work) / "runs.json"
    cache = json.loads(cache_file.read_text()) if cache_file.exists() else {}
    results = {}
    for name, variants in EXPERIMENTS.items():
        results[name] = {}
        for label, settings in variants.items():
            key = json.dumps({k: list(v) if isinstance(v, tuple) else v for k, v in sorted(settings.items())})
            if key not in cache:  # identical settings across experiments train once
                log(f"sweep {name}: {label}", flush=True)
                rows = more_rows if "train_samples" in settings else train_rows
                cache[key] = run_one(examples, rows, val_rows, config, settings, log=log)
                write_file(cache_file, json.dumps(cache))
            results[name][label] = cache[key]
        plot(name, results[name], out / f"{name}.png")
    write_file(out / "results.json", json.dumps(results, indent=1) + "\n")
    write_readme(results, out, config)
    log(f"sweep: {sum(len(v) for v in results.values())} runs → {out}")
