"""Dataset files (synth.write_set): written in resumable pieces; a set asked for with more
samples and otherwise the same settings keeps its whole pieces and adds the rest; other
settings start it again."""

import json

import numpy as np

from training.synth import write_set


def rows(start, count, piece, calls):
    calls.append(piece)
    x = np.arange(start, start + count, dtype=np.float32)[:, None] * np.ones((1, 3), np.float32)
    return x, -x[:, :1]


def make(out, n, calls, seed=1):
    meta = {"set": "toy", "samples": n, "seed": seed, "piece": 10, "dims": {"n_in": 3}}
    shapes = {"X": ((n, 3), np.float32), "Y": ((n, 1), np.float32)}
    return write_set(out, meta, shapes, lambda s, c, p: rows(s, c, p, calls), log=lambda m: None)


def test_a_larger_set_keeps_the_whole_pieces(tmp_path):
    calls = []
    make(tmp_path, 25, calls)
    assert calls == [0, 1, 2]
    calls.clear()
    make(tmp_path, 45, calls)
    assert calls == [2, 3, 4]  # piece 2 held 5 of its 10 rows: written again
    x, y = np.load(tmp_path / "X.npy"), np.load(tmp_path / "Y.npy")
    assert x.shape == (45, 3) and np.array_equal(x[:, 0], np.arange(45)) and np.array_equal(y[:, 0], -np.arange(45))
    assert json.loads((tmp_path / "progress.json").read_text())["complete"]
    calls.clear()
    make(tmp_path, 45, calls)
    assert calls == []  # complete: kept


def test_other_settings_start_again(tmp_path):
    calls = []
    make(tmp_path, 20, calls)
    calls.clear()
    make(tmp_path, 20, calls, seed=2)
    assert calls == [0, 1]
    calls.clear()
    make(tmp_path, 10, calls, seed=2)  # fewer samples: not a growth, written again
    assert calls == [0]
