"""The ball and the cannon through the Python binding: a cannon shot aimed with aim_cannon_at
passes through its aim point, events come back as a list of dicts (one contact per bounce, one
miss for a wide shot), the cannon's capsules, and ValueErrors that name the bad value."""

import numpy as np
import pytest

import homunculus_sim as hs


def test_aimed_shot_passes_through_the_aim_point():
    h = hs.Human(seed=0)
    target = np.array([1.5, 0.8, 1.0])
    yaw, pitch = h.aim_cannon_at(target, 8.0)
    h.fire_cannon(8.0, yaw, pitch)
    closest = min(np.linalg.norm(h.ball()[0] - target) for _ in range(600) if h.step(1) is None)
    assert closest < 0.02


def test_events_are_dicts_and_a_wide_shot_is_a_miss():
    h = hs.Human(seed=0)
    h.fire_cannon(10.0, 0.5, 0.1)
    h.step(1500)
    events = h.take_ball_events()
    assert h.take_ball_events() == []
    misses = [e for e in events if e["kind"] == "miss"]
    assert len(misses) == 1 and misses[0]["reason"] == "behind" and misses[0]["shot"] == 1
    floor = [e for e in events if e["kind"] == "contact" and e["part"] == "floor"]
    assert floor and set(floor[0]) == {"kind", "time", "segment", "part", "reason", "point", "speed", "impulse", "shot"}
    assert len(floor[0]["point"]) == 3 and floor[0]["speed"] > 0


def test_cannon_shapes_and_pose():
    h = hs.Human(seed=0)
    shapes = h.cannon_shapes()
    assert shapes.shape == (4, 7)
    pose = h.cannon_pose()
    assert pose["base"] == [0.0, 0.0, 3.5] and pose["yaw"] == 0.0
    assert h.cannon_present
    h.cannon_present = False
    assert not h.cannon_present
    assert h.ball_mass == 0.2


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda h: h.fire_cannon(float("nan"), 0.0, 0.0), "cannon speed.*NaN"),
        (lambda h: h.fire_cannon(40.0, 0.0, 0.0), "40"),
        (lambda h: h.fire_cannon(5.0, 3.0, 0.0), "cannon yaw.*3"),
        (lambda h: h.fire_cannon(5.0, 0.0, -2.0), "cannon pitch.*-2"),
        (lambda h: h.aim_cannon_at([0.0, 1.0], 5.0), "3 entries, got 2"),
        (lambda h: h.aim_cannon_at([0.0, 1.0, -30.0], 2.0), "reachable"),
    ],
)
def test_bad_arguments_raise_and_keep_state(call, needle):
    h = hs.Human(seed=0)
    before = h.ball()[0].copy()
    with pytest.raises(ValueError, match=needle):
        call(h)
    np.testing.assert_array_equal(h.ball()[0], before)
