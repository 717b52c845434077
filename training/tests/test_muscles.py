"""The muscle API of homunculus_sim, and the muscles in MuJoCo: the exported MJCF's spatial
tendons must have the simulator's muscle lengths and moment arms (P = -dl/dq = -ten_J)."""

import json
import math

import numpy as np
import pytest

import homunculus_sim as hs


@pytest.fixture
def human():
    return hs.Human(seed=0)


def test_names_groups_and_activation_clipping(human):
    names = human.muscle_names()
    groups = human.muscle_groups()
    assert len(names) == 352 and len(set(names)) == 352
    assert {g: len(i) for g, i in groups.items()} == {"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39}
    a = np.linspace(-0.5, 1.5, 352)
    human.activations = a
    np.testing.assert_array_equal(human.activations, np.clip(a, 0, 1))
    a[7] = math.nan
    with pytest.raises(ValueError, match=r"activations\[7\]"):
        human.activations = a
    assert human.controller == "none"
    with pytest.raises(ValueError, match="'dnn'"):
        human.controller = "dnn"


def test_lengths_and_moment_arms(human):
    p = human.moment_arms()
    assert p.shape == (352, human.nv)
    lengths = human.muscle_lengths()
    assert np.all(lengths > 0)
    q = human.q.copy()
    j = human.joint_names().index("left_elbow_flexion")
    dq = np.zeros(human.nv)
    dq[j] = 1e-6
    human.q = q + dq
    lp = human.muscle_lengths()
    human.q = q - dq
    lm = human.muscle_lengths()
    np.testing.assert_allclose(p[:, j], -(lp - lm) / 2e-6, atol=1e-8)


def test_malformed_muscle_file_is_rejected_and_set_kept(human):
    from pathlib import Path

    text = (Path(__file__).parents[2] / "sim-wasm" / "data" / "muscles.json").read_text()
    doc = json.loads(text)
    doc["muscles"][40]["path"][0]["point"] = [0.0, "x", 0.0]
    name = doc["muscles"][40]["name"]
    with pytest.raises(ValueError, match=rf"{name}.*path\[0\]\.point\[1\]"):
        human.load_muscles(json.dumps(doc))
    assert len(human.muscle_names()) == 352
    human.load_muscles(text)  # the valid file loads


def head_pitch_path_deg(h, steps, every=20):
    """The head's pitch (°, + up) every `every` steps over `steps` steps, first sample before."""
    pitch = [math.degrees(h.head_orientation()[1])]
    for _ in range(steps // every):
        h.step(every)
        pitch.append(math.degrees(h.head_orientation()[1]))
    return np.array(pitch)


def test_zero_activation_head_drop_and_active_hold_differ(human):
    """Thesis §5.1.1's deactivation experiment (sim-wasm/tests/muscles.rs does it in Rust, the
    muscle-deactivation scene in the app): with every activation zero the passive muscles
    cannot carry the head and it drops by over 20° within 1 s; with the neck's holding
    pattern (hold_pose: the least activations balancing gravity at the pose, plus a reflex
    around it) it stays within 2° for 2 s, carried by the neck muscles' tension."""
    start = math.degrees(human.head_orientation()[1])
    limp = head_pitch_path_deg(human, 1000)
    assert np.all(np.isfinite(human.q)) and not human.warnings
    drop = np.abs(limp - start).max()
    assert drop > 20.0, f"with zero activation the head moved only {drop:.1f}° in 1 s"

    held = hs.Human(seed=0)
    residual = held.hold_pose("neck")
    assert residual < 1e-3, f"the holding pattern leaves {residual} N·m unbalanced"
    neck = held.muscle_groups()["neck"]
    assert held.activations[neck].max() > 0.0
    path = head_pitch_path_deg(held, 2000)
    assert np.all(np.isfinite(held.q)) and not held.warnings
    drift = np.abs(path - start).max()
    assert drift < 2.0, f"with the holding pattern the head moved {drift:.1f}° in 2 s"
    t = held.muscle_tensions()
    assert t.shape == (352,) and np.all(t >= 0)
    # What holds the head is the neck's tension, well above the limp body's.
    assert t[neck].sum() > 2.0 * human.muscle_tensions()[neck].sum(), (t[neck].sum(), human.muscle_tensions()[neck].sum())


def test_mjcf_tendons_match_muscle_lengths_and_moment_arms(human, require_reference):
    mujoco = require_reference("mujoco")
    m = mujoco.MjModel.from_xml_string(human.to_mjcf())
    d = mujoco.MjData(m)
    assert m.ntendon == 352 and m.nu == 352
    names = human.joint_names()
    adr = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names])
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform(-0.6, 0.6, human.nv)
        human.q = q
        d.qpos[adr] = q
        mujoco.mj_forward(m, d)
        np.testing.assert_allclose(d.ten_length, human.muscle_lengths(), rtol=1e-9, atol=1e-12)
        ten_j = np.zeros((m.ntendon, m.nv))
        mujoco.mju_sparse2dense(ten_j, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
        ten_j = ten_j[:, adr]
        np.testing.assert_allclose(-ten_j, human.moment_arms(), atol=1e-9)


def test_oracle_turns_the_head_and_synthesises_neck_data(human):
    human.controller = "oracle"
    assert human.controller == "oracle"
    human.set_head_target(0.3, 0.1)
    human.step(1000)
    theta, phi = human.head_orientation()
    assert abs(theta - 0.3) < 0.02 and abs(phi - 0.1) < 0.02
    with pytest.raises(ValueError, match="(?i)nan"):
        human.set_head_target(math.nan, 0.0)
    with pytest.raises(ValueError, match="'left_wing'"):
        human.set_limb_target("left_wing", np.zeros(3))
    x, y = human.synth_neck(40, seed=1, jobs=1)
    assert x.shape == (40, 2 + 216 + 2 * 24) and y.shape == (40, 216) and x.dtype == np.float32
    assert np.all(np.isfinite(x)) and np.all(np.isfinite(y))
    a = x[:, 2:218]
    assert np.all((a >= 0) & (a <= 1))  # current activations
    assert np.all((a + y >= -1e-6) & (a + y <= 1 + 1e-6))  # desired = current + delta in [0, 1]
    x2, y2 = human.synth_neck(40, seed=1, jobs=2)
    np.testing.assert_array_equal(x, x2)  # the dataset depends on (n, seed), not on jobs
    xl, yl = human.synth_limb("right_leg", 10, seed=2)
    assert xl.shape == (10, 3 + 39 + 2 * 6) and yl.shape == (10, 39)


def test_proprioception_and_voluntary_activations_as_the_dnn_drives_them(human):
    """proprioception(group) = the group's joint angles then speeds (the motor nets' last
    inputs, as in the synthesised rows); set_group_voluntary drives one group only."""
    human.reset()
    x, _ = human.synth_limb("right_arm", 1, seed=4, jobs=1)
    p = human.proprioception("right_arm")
    assert p.shape == (14,) and np.all(p[7:] == 0)  # at rest: no joint speed
    assert x.shape[1] == 3 + 29 + 14
    assert human.proprioception("neck").shape == (48,) and human.proprioception("left_leg").shape == (12,)
    with pytest.raises(ValueError, match="'tail'"):
        human.proprioception("tail")
    groups = human.muscle_groups()
    human.controller = "external"
    before = human.activations.copy()
    human.set_group_voluntary("left_arm", np.full(len(groups["left_arm"]), 2.0), 0.0)  # clipped to 1
    after = human.activations
    assert np.all(after[groups["left_arm"]] == 1.0)
    others = np.setdiff1d(np.arange(len(after)), groups["left_arm"])
    np.testing.assert_array_equal(after[others], before[others])
    with pytest.raises(ValueError, match="length"):
        human.set_group_voluntary("left_arm", np.zeros(3), 0.0)
    with pytest.raises(ValueError, match="(?i)nan"):
        human.set_group_voluntary("left_arm", np.full(len(groups["left_arm"]), np.nan), 0.0)
    human.step(10)
    assert np.abs(human.proprioception("left_arm")[7:]).max() > 1e-3  # fully activated, the arm moves
