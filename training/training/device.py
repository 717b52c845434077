"""Where torch trains: `--device auto|cpu|cuda[:N]` (cli.py), resolved once per run.

The models are moved to the device and each batch follows them there (fit.py reads the
device off the model); what leaves a run stays device-free: checkpoints are written with
CPU tensors (files.save_checkpoint), so a run begun on a GPU resumes on a CPU and the
other way round, and the export traces the ONNX graphs on the CPU (an ONNX file does not
depend on where its weights were trained)."""

import torch

DEVICES = "auto, cpu, cuda or cuda:N"


def resolve(name: str) -> torch.device:
    """The torch device `name` stands for: auto → the first CUDA GPU when torch sees one, else
    the CPU. Raises ValueError naming `name` when it is not one of DEVICES, or names a GPU
    this torch cannot use."""
    text = str(name).strip().lower()
    if text == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        device = torch.device(text)
    except RuntimeError:
        raise ValueError(f"--device: {name!r} is not a device ({DEVICES})") from None
    if device.type == "cpu":
        return device
    if device.type != "cuda":
        raise ValueError(f"--device: {name!r} is not a device this pipeline trains on ({DEVICES})")
    if not torch.cuda.is_available():
        built = torch.version.cuda
        raise ValueError(f"--device {name}: torch sees no CUDA GPU here ("
                         + (f"torch {torch.__version__} is built for CUDA {built}, but no GPU or driver answers"
                            if built else f"torch {torch.__version__} is a CPU-only build") + "); use --device cpu or auto")
    if device.index is not None and device.index >= torch.cuda.device_count():
        raise ValueError(f"--device {name}: torch sees {torch.cuda.device_count()} CUDA GPU(s), numbered from 0")
    return device


def describe(device: torch.device) -> str:
    """The device as the manifest and the model card record it: 'cpu' or 'cuda (<GPU name>)'."""
    device = torch.device(device)
    if device.type == "cuda":
        return f"{device} ({torch.cuda.get_device_name(device)})"
    return "cpu"


def of(model: torch.nn.Module) -> torch.device:
    """The device a model's weights are on (where its batches must go)."""
    return next(model.parameters()).device
