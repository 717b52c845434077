"""Loss curves (training and validation loss per epoch, as thesis Figs. 4.4–4.7) and the
markdown training report."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .files import replacing, write_file  # noqa: E402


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
    with replacing(path) as partial:
        fig.savefig(partial)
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
        "| # | network | hidden | weights | MB | samples | epochs | validation MSE | validation RMSE | float16 cost | ORT vs torch |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for e in manifest["networks"]:
        t = e["training"]
        cost = e.get("weights_rounding_cost")
        cost_text = f"{100 * cost['worst_relative_change']:.2g} %" if cost and e.get("weights_dtype") == "float16" else "—"
        lines.append(f"| {e['number']} | {e['name']} | {'×'.join(map(str, e['hidden']))} | {e['weights']:,} | {e['bytes'] / 1e6:.2f} | "
                     f"{t['samples']:,} | {t['epochs']} ({t['stopped']}) | {t['validation_loss']:.4g} | {_rmse_text(e)} | {cost_text} | "
                     f"{e['parity_onnxruntime_vs_torch']:.1g} |")
    lines += ["", "Validation MSE is on normalised outputs (1.0 = predicting the mean). float16 cost: the largest "
              "relative change of a validation RMSE (any output) when the weights are stored as float16, "
              "measured on up to 4,096 validation rows. Loss curves:", ""]
    lines += [f"![{e['name']}]({e['training']['loss_curve']})" for e in manifest["networks"]]
    write_file(path, "\n".join(lines) + "\n")
