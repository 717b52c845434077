"""Files a kill cannot leave half-written: each is written under a temporary name beside its
own, flushed to disk (fsync), then renamed over it (os.replace, atomic within a directory),
so a reader — or the run after a `kill -9` or a power cut — finds the old file whole or the
new one whole, never part of one. Every file the pipeline writes goes through `replacing`,
but for a dataset's memory-mapped pieces, which synth.write_set records only once flushed."""

import contextlib
import os
from pathlib import Path


@contextlib.contextmanager
def replacing(path):
    """Yields the temporary path to write `path` to (for writers that take a file name:
    torch.save, savefig, torch.onnx.export); when the block ends without an error, that file
    replaces `path`. The temporary name is fixed, so the next write of `path` clears one a
    kill left behind, and it keeps the suffix, from which some writers take the format."""
    path = Path(path)
    partial = path.with_name(f".{path.stem}.partial{path.suffix}")
    try:
        yield partial
        _fsync(partial)
        os.replace(partial, path)
        _fsync(path.parent)  # the rename itself
    finally:
        partial.unlink(missing_ok=True)


def write_file(path, content):
    """Writes `content` (str as UTF-8, or bytes) to `path` through `replacing`."""
    with replacing(path) as partial:
        partial.write_bytes(content.encode() if isinstance(content, str) else content)


def save_checkpoint(state: dict, path):
    """torch.save through `replacing`, every tensor in `state` on the CPU: a checkpoint written
    by a run on a GPU loads, resumes and exports on a machine without one (device.py)."""
    import torch  # here, so that the card (card.py) writes without loading torch

    with replacing(path) as partial:
        torch.save(_on_cpu(state, torch), partial)


def _on_cpu(value, torch):
    """`value` with its tensors (in dicts, lists and tuples, as state dicts nest them) on the CPU."""
    if isinstance(value, torch.Tensor):
        return value.cpu()
    if isinstance(value, dict):
        return {k: _on_cpu(v, torch) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(_on_cpu(v, torch) for v in value)
    return value


def _fsync(path):
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
