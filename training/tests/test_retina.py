"""The retina through the Python binding: shapes and dtypes of the vision calls (docs/api.md), a ball
in front of the eye stimulating the central rings, per-eye seeds, the ONV digest shared with
the Rust tests, and ValueErrors that name the bad value and keep the state."""

import math
from pathlib import Path

import numpy as np
import pytest

import homunculus_sim as hs

GOLDEN_ONV = (Path(__file__).resolve().parents[2] / "sim-wasm" / "tests" / "golden_onv_digest.txt").read_text().strip()


@pytest.fixture
def human():
    return hs.Human(seed=0)


def test_shapes_and_dtypes(human):
    assert human.retina_layout("left").shape == (3600, 2)
    onv = human.onv("right")
    assert onv.shape == (10800,) and onv.dtype == np.float32
    assert ((onv >= 0) & (onv <= 1)).all()
    cmap = human.cortical_map("left")
    assert cmap.shape == (40, 90, 3) and cmap.dtype == np.float32
    np.testing.assert_array_equal(cmap.reshape(-1), human.onv("left"))
    assert human.photoreceptor_directions("left", 10).shape == (360, 3)
    np.testing.assert_allclose(np.linalg.norm(human.photoreceptor_directions("left"), axis=1), 1.0)


def test_ball_in_front_stimulates_the_central_rings(human):
    human.set_eye_angles("left", 0.0, math.pi / 2)  # look up: the ball's shadow is out of view
    human.set_ball([0, 0, 0], [0, 0, 0], radius=0.0)
    empty = human.cortical_map("left")
    human.set_ball(human.pupil("left") + 2.0 * human.gaze("left"), [0, 0, 0], radius=0.1)
    seen = (human.cortical_map("left") != empty).any(axis=2)  # (40, 90): rings × angles
    assert seen[:16].all()
    assert not seen[26:].any()


def test_ball_state_and_ballistic_motion(human):
    human.set_ball([0.1, 1.0, 2.0], [0.0, 0.0, -1.0], radius=0.05)
    human.step(100)
    pos, vel = human.ball()
    t, g = 0.1, hs.shared_constants()["GRAVITY"]
    np.testing.assert_allclose(pos, [0.1, 1.0 - 0.5 * g * t * t, 1.9], atol=1e-12)
    np.testing.assert_allclose(vel, [0.0, -g * t, -1.0], atol=1e-12)
    assert human.ball_radius == 0.05


def test_eyes_saccade_at_most_900_degrees_per_second(human):
    human.set_eye_target("left", 0.5, 0.0)
    human.step(10)
    theta, phi = human.eye_angles("left")
    assert theta == pytest.approx(math.radians(900) * 0.01) and phi == 0.0
    human.set_eye_angles("right", -0.3, 0.2)
    assert human.eye_angles("right") == (-0.3, 0.2)


def test_the_main_sequence_eye_lasts_its_main_sequence_duration_and_is_kept_by_reset():
    h = hs.Human(seed=0)
    assert h.eye_motion() == "thesis"
    h.set_eye_motion("main_sequence")
    h.reset()
    assert h.eye_motion() == "main_sequence"
    h.set_eye_target("left", math.radians(20), 0.0)
    h.step(30)  # half of the 65 ms a 20° saccade lasts (21 ms + 2.2 ms/°): past its middle, not there yet
    theta = h.eye_angles("left")[0]
    assert math.radians(5) < theta < math.radians(19)
    h.step(40)
    assert h.eye_angles("left")[0] == pytest.approx(math.radians(20), abs=1e-12)


def test_layouts_per_eye_and_seed():
    a, b, c = hs.Human(seed=0), hs.Human(seed=0), hs.Human(seed=1)
    assert not np.array_equal(a.retina_layout("left"), a.retina_layout("right"))
    np.testing.assert_array_equal(a.retina_layout("left"), b.retina_layout("left"))
    assert not np.array_equal(a.retina_layout("left"), c.retina_layout("left"))
    assert a.retina_seed("left") != a.retina_seed("right")
    assert a.retina_seed("left") == b.retina_seed("left")


def test_large_retina():
    h = hs.Human(seed=3)
    h.set_retina(rings=320, angles=320)
    assert h.retina_layout("left").shape == (102_400, 2)
    assert h.cortical_map("left").shape == (320, 320, 3)


def test_onv_digest_matches_rust():
    # The configuration of `golden_onv_scene` in sim-wasm/tests/retina.rs.
    h = hs.Human(seed=0)
    h.set_ball([0.15, 1.05, 1.2], [-0.2, 0.1, -0.5], radius=0.1)
    h.set_eye_angles("left", 0.05, -0.1)
    h.set_eye_target("right", -0.1, -0.2)
    h.step(300)
    assert h.onv_digest() == GOLDEN_ONV


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda h: h.onv("middle"), "'middle'"),
        (lambda h: h.set_eye_motion("quick"), "'quick'"),
        (lambda h: h.set_eye_angles("left", float("nan"), 0.0), "NaN"),
        (lambda h: h.set_eye_angles("cyclops", 0.0, 0.0), "'cyclops'"),
        (lambda h: h.set_ball([0.0, float("nan"), 1.0], [0, 0, 0]), "NaN"),
        (lambda h: h.set_ball([0.0, 1.0, 1.0], [0, 0, 0], radius=-0.5), "-0.5"),
        (lambda h: h.set_ball([0.0, 1.0], [0, 0, 0]), "2"),
        (lambda h: h.set_retina(rings=1, angles=90), "1 × 90"),
    ],
)
def test_bad_arguments_raise_and_keep_state(human, call, needle):
    human.set_eye_angles("left", 0.1, 0.2)
    before = (human.ball()[0].copy(), human.eye_angles("left"), human.retina_layout("left").copy())
    with pytest.raises(ValueError, match=needle):
        call(human)
    np.testing.assert_array_equal(human.ball()[0], before[0])
    assert human.eye_angles("left") == before[1]
    np.testing.assert_array_equal(human.retina_layout("left"), before[2])
