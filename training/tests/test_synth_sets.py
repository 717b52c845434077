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


def test_a_limb_set_is_made_at_the_configs_teacher_pace(tmp_path):
    """config.limb_oracle_step_limit sets the oracle's pace for a limb's set: the rows are the
    simulator's own at that pace, the set records it, a set of another pace is written again,
    and the body keeps its own pace afterwards."""
    import dataclasses

    import homunculus_sim as hs

    from training.config import get_config
    from training.synth import load_set, piece_seed, synthesise_set

    human = hs.Human(seed=0)
    slow = dataclasses.replace(get_config("tiny"), limb_samples=200, piece=200, limb_oracle_step_limit=0.3)
    fast = dataclasses.replace(slow, limb_oracle_step_limit=1.0)
    calls = []
    synthesise_set(human, fast, "right_arm", tmp_path, jobs=2, log=calls.append)
    assert human.oracle_step_limit("right_arm") == 0.3
    assert json.loads((tmp_path / "right_arm" / "progress.json").read_text())["oracle_step_limit"] == 1.0
    made = np.array(load_set(tmp_path, "right_arm")["Y"])
    human.set_oracle_step_limit("right_arm", 1.0)
    _, direct = human.synth_limb("right_arm", 200, piece_seed(fast.seed, "right_arm", 0), jobs=2)
    human.set_oracle_step_limit("right_arm", 0.3)
    assert np.array_equal(made, direct)

    synthesise_set(human, slow, "right_arm", tmp_path, jobs=2, log=calls.append)
    assert json.loads((tmp_path / "right_arm" / "progress.json").read_text())["oracle_step_limit"] == 0.3
    unhurried = np.array(load_set(tmp_path, "right_arm")["Y"])
    # The fast teacher's activation changes are larger: it closes the same errors sooner.
    assert np.abs(made).mean() > 1.15 * np.abs(unhurried).mean()
