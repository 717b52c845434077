"""Perception training data (thesis 4.3) through the binding: shapes and codings, samples
addressable by index (so datasets resume in pieces), and bad arguments rejected with the
value named. (That the labels foveate the ball exactly is checked in Rust: retina::synth.)"""

import numpy as np
import pytest

import homunculus_sim as hs


@pytest.fixture(scope="module")
def human():
    return hs.Human(seed=0)


def test_foveation_set_shapes_and_coding(human):
    left, right, y = human.synth_foveation(40, seed=5, jobs=2)
    assert left.shape == right.shape == (40, 10_800) and left.dtype == np.uint8
    assert y.shape == (40, 4) and y.dtype == np.float32
    assert np.all(np.isfinite(y))
    # The ball lies within 65° of the gaze (retina/synth.rs) plus the eyes' vergence jitter.
    assert np.degrees(np.abs(y)).max() < 100
    assert not np.array_equal(left, right)  # two eyes, two retinas, two viewpoints


def test_samples_are_addressed_by_index(human):
    _, right, y, posture = human.synth_limb_perception(6, seed=2, jobs=2)
    _, right_tail, y_tail, posture_tail = human.synth_limb_perception(2, seed=2, start=4, jobs=1)
    np.testing.assert_array_equal(y[4:], y_tail)
    np.testing.assert_array_equal(right[4:], right_tail)
    np.testing.assert_array_equal(posture[4:], posture_tail)


def test_limb_samples_carry_the_posture_they_were_seen_in(human):
    """[θ_L, φ_L, θ_R, φ_R, q…]: eye angles within their limits that differ per eye (each
    foveates the ball from its own place), and joint angles that vary across scenes."""
    _, _, _, posture = human.synth_limb_perception(20, seed=4, jobs=2)
    assert posture.shape == (20, 4 + len(human.q)) and posture.dtype == np.float32
    eyes = posture[:, :4]
    assert np.abs(eyes).max() <= np.pi / 2 and np.all(np.abs(eyes[:, 0] - eyes[:, 2]) > 1e-4)
    assert (posture[:, 4:].std(axis=0) > 1e-3).mean() > 0.9  # the head turned, the limbs posed
    # The human's own state is unchanged by the synthesis: q is still the natural posture.
    np.testing.assert_array_equal(human.q, hs.Human(seed=0).q)


def test_limb_labels_are_in_reach_range(human):
    _, _, y, _ = human.synth_limb_perception(30, seed=4, jobs=2)
    assert y.shape == (30, 12)
    distances = np.linalg.norm(y.reshape(30, 4, 3), axis=2)
    assert distances.max() < 3.0 and distances.min() > 0.0


@pytest.mark.parametrize("n", [0, 2_000_000])
def test_bad_sample_counts_are_rejected(human, n):
    with pytest.raises(ValueError, match=str(n)):
        human.synth_foveation(n, seed=1)


def test_a_share_of_foveation_scenes_has_no_ball_and_a_zero_label():
    """Empty scenes teach the foveation nets to hold the gaze when there is nothing to look at."""
    onv_left, onv_right, labels = hs.Human(seed=0).synth_foveation(120, seed=7, jobs=1)
    empty = np.all(labels == 0, axis=1)
    assert 3 <= empty.sum() <= 25, empty.sum()
    assert np.all(np.abs(labels[~empty]).sum(axis=1) > 0)
