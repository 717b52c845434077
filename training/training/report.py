"""Loss curves (training and validation loss per epoch, as thesis Figs. 4.4–4.7) and the
markdown training report."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def write_loss_curve(spec, checkpoint: dict, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    h = checkpoint["history"]
    epochs = range(1, len(h["train_loss"]) + 1)
    fig, ax = plt.subplots(figsize=(5, 3.2), dpi=100)
    ax.plot(epochs, h["train_loss"], label="training")
    ax.plot(epochs, h["validation_loss"], label="validation")
    ax.set_yscale("log")
    ax.set_xlabel("epoch")
    ax.set_ylabel("MSE (normalised outputs)")
    ax.set_title(f"DNN {spec.number}: {spec.name}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def _rmse_text(entry) -> str:
    r = entry["training"]["validation_rmse"]
    if entry["kind"] == "foveation":
        return "Δθ %.2f°, Δφ %.2f°" % tuple(v * 57.29578 for v in r)
    if entry["kind"] == "limb_perception":
        return "%.1f / %.1f / %.1f cm" % tuple(v * 100 for v in r)
    return "%.4f (mean over muscles)" % (sum(r) / len(r))


def write_report(manifest: dict, path: Path):
    lines = [
        f"# Training report — config `{manifest['config']}`", "",
        f"Created {manifest['created']} with torch {manifest['torch']}, onnxruntime {manifest['onnxruntime']}; "
        f"{len(manifest['networks'])} networks, {manifest['total_bytes'] / 1e6:.1f} MB in all.", "",
        "| # | network | hidden | weights | samples | epochs | validation MSE | validation RMSE | ORT vs torch |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for e in manifest["networks"]:
        t = e["training"]
        lines.append(f"| {e['number']} | {e['name']} | {'×'.join(map(str, e['hidden']))} | {e['weights']:,} | {t['samples']:,} | "
                     f"{t['epochs']} ({t['stopped']}) | {t['validation_loss']:.4g} | {_rmse_text(e)} | {e['parity_onnxruntime_vs_torch']:.1g} |")
    lines += ["", "Validation MSE is on normalised outputs (1.0 = predicting the mean). Loss curves:", ""]
    lines += [f"![{e['name']}]({e['training']['loss_curve']})" for e in manifest["networks"]]
    Path(path).write_text("\n".join(lines) + "\n")
