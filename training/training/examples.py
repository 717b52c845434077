"""A network's training examples: its inputs and targets over one of synth.py's datasets,
read into memory or memory-mapped, and the train / validation split (thesis 4.1: 9:1)."""

from pathlib import Path

import numpy as np
import torch

from .synth import load_set


# Inputs up to this size are read into memory once (ONVs as uint8: 2.2 GB for 200,000
# samples): batches gathered from a memory map are fast only while the page cache holds the
# file, and several training jobs' datasets do not fit in it.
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
