"""The Python binding `homunculus_sim`: it imports, steps, and rejects bad arguments with a
ValueError naming the value while keeping the simulation's last good state."""

import math
import re

import numpy as np
import pytest

import homunculus_sim as hs


@pytest.fixture
def human():
    return hs.Human(seed=0)


def test_sizes_and_names(human):
    assert human.nq == human.nv == len(human.joint_names())
    assert human.q.shape == (human.nv,)
    assert "left_elbow_flexion" in human.joint_names()
    assert human.dt == pytest.approx(1e-3)


def test_step_advances_time_and_arms_fall(human):
    e0 = human.energy()
    q0 = human.q.copy()
    human.step(500)
    assert human.time == pytest.approx(0.5)
    assert not np.allclose(human.q, q0)
    assert human.energy() < e0  # joint damping dissipates while the arms swing down
    human.step()  # default n = 1
    assert human.time == pytest.approx(0.501)


def test_reset_restores_start(human):
    q0 = human.q.copy()
    human.step(100)
    human.reset()
    assert human.time == 0.0
    np.testing.assert_array_equal(human.q, q0)
    np.testing.assert_array_equal(human.qd, np.zeros(human.nv))


@pytest.mark.parametrize("bad", [math.nan, -0.001, 0.0, math.inf])
def test_bad_dt_raises_and_keeps_state(human, bad):
    human.step(10)
    digest, dt = human.state_digest(), human.dt
    with pytest.raises(ValueError, match="(?i)" + re.escape(str(bad))):
        human.dt = bad
    assert (human.state_digest(), human.dt) == (digest, dt)


@pytest.mark.parametrize("bad", [0, -5, 2.5, math.nan, "ten"])
def test_bad_step_count_raises_and_keeps_state(human, bad):
    digest = human.state_digest()
    with pytest.raises(ValueError, match="(?i)" + re.escape(repr(bad) if isinstance(bad, str) else str(bad))):
        human.step(bad)
    assert human.state_digest() == digest


def test_bad_pose_raises_and_keeps_state(human):
    q = human.q.copy()
    bad = q.copy()
    bad[2] = np.nan
    with pytest.raises(ValueError, match=r"q\[2\].*NaN"):
        human.q = bad
    with pytest.raises(ValueError, match="length"):
        human.q = q[:3]
    np.testing.assert_array_equal(human.q, q)


def test_algorithms_agree_and_leave_state_untouched(human):
    rng = np.random.default_rng(0)
    n = human.nv
    q, qd, qdd = rng.uniform(-1, 1, n), rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
    digest = human.state_digest()
    tau = human.rnea(q, qd, qdd)
    np.testing.assert_allclose(human.aba(q, qd, tau), qdd, rtol=1e-8, atol=1e-8)
    m = human.crba(q)
    assert m.shape == (n, n)
    np.testing.assert_allclose(m, m.T, atol=1e-12)
    np.testing.assert_allclose(m @ qdd, tau - human.rnea(q, qd, np.zeros(n)), rtol=1e-9, atol=1e-9)
    assert human.state_digest() == digest


@pytest.mark.parametrize("algorithm", ["rnea", "crba", "aba"])
def test_dynamics_with_a_bad_argument_raise_naming_it(human, algorithm):
    names = {"rnea": ["q", "qd", "qdd"], "crba": ["q"], "aba": ["q", "qd", "tau"]}[algorithm]
    call = getattr(human, algorithm)
    good = [np.zeros(human.nv) for _ in names]
    before = human.state_digest()
    for k, name in enumerate(names):
        short = [np.zeros(human.nv - 1) if j == k else v for j, v in enumerate(good)]
        with pytest.raises(ValueError, match=rf"^{name}\b.*length"):
            call(*short)
        nan = [v.copy() for v in good]
        nan[k][3] = math.nan
        with pytest.raises(ValueError, match=rf"{name}\[3\].*NaN"):
            call(*nan)
    assert human.state_digest() == before


def test_negative_seed_raises():
    with pytest.raises(ValueError, match="-1"):
        hs.Human(seed=-1)


def test_end_effectors_and_contacts(human):
    for limb in ["left_arm", "right_arm", "left_leg", "right_leg"]:
        p = human.end_effector(limb)
        assert p.shape == (3,) and np.all(np.isfinite(p))
    assert human.end_effector("left_arm")[0] > 0 > human.end_effector("right_arm")[0]  # the human's left is +x
    with pytest.raises(ValueError, match="'left_wing'"):
        human.end_effector("left_wing")
    human.step(2000)
    assert human.contacts >= 4  # thighs on the seat, feet on the floor
    hand_before = hs.Human().end_effector("left_arm")[1]
    assert human.end_effector("left_arm")[1] < hand_before - 0.2  # the raised arm fell
