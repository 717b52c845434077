"""The simulator's rigid-body algorithms against trusted references, loading the model as a
user would: Pinocchio from `to_urdf()` and MuJoCo from `to_mjcf()`, joints matched by name.

Invariant: RNEA, CRBA and ABA agree with Pinocchio to a relative error <= 1e-9 at 100 random
states; MuJoCo's mass matrix and bias forces agree at 20 states."""

import numpy as np
import pytest

import homunculus_sim as hs

N_STATES = 100
REL_TOL = 1e-9


def rel_err(a, b):
    return np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))


@pytest.fixture(scope="module")
def human():
    return hs.Human(seed=0)


@pytest.fixture(scope="module")
def pin_model(human, require_reference):
    pin = require_reference("pinocchio")
    model = pin.buildModelFromXML(human.to_urdf())
    model.gravity.linear = np.array([0.0, -hs.shared_constants()["GRAVITY"], 0.0])
    # Map: our index i -> Pinocchio q index, by joint name.
    names = human.joint_names()
    index = [model.joints[model.getJointId(n)].idx_q for n in names]
    assert all(model.existJointName(n) for n in names)
    assert model.nq == model.nv == human.nv
    return pin, model, np.array(index)


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        yield rng.uniform(-1.5, 1.5, n), rng.uniform(-3, 3, n), rng.uniform(-10, 10, n)


def test_urdf_matches_pinocchio_rnea_crba_aba(human, pin_model):
    pin, model, idx = pin_model
    data = model.createData()
    n = human.nv
    worst = {"rnea": 0.0, "crba": 0.0, "aba": 0.0}
    for q, qd, qdd in random_states(n, 0):
        qp, vp, ap = np.zeros(n), np.zeros(n), np.zeros(n)
        qp[idx], vp[idx], ap[idx] = q, qd, qdd
        tau_pin = pin.rnea(model, data, qp, vp, ap)[idx]
        worst["rnea"] = max(worst["rnea"], rel_err(human.rnea(q, qd, qdd), tau_pin))
        m_pin = pin.crba(model, data, qp)
        m_pin = np.triu(m_pin) + np.triu(m_pin, 1).T
        worst["crba"] = max(worst["crba"], rel_err(human.crba(q), m_pin[np.ix_(idx, idx)]))
        tau = human.rnea(q, qd, qdd)
        tp = np.zeros(n)
        tp[idx] = tau
        qdd_pin = pin.aba(model, data, qp, vp, tp)[idx]
        worst["aba"] = max(worst["aba"], rel_err(human.aba(q, qd, tau), qdd_pin))
    print("worst relative errors vs Pinocchio:", worst)
    assert all(e <= REL_TOL for e in worst.values()), worst


def test_mjcf_loads_in_mujoco_with_the_same_dynamics(human, require_reference):
    mujoco = require_reference("mujoco")
    m = mujoco.MjModel.from_xml_string(human.to_mjcf())
    d = mujoco.MjData(m)
    names = human.joint_names()
    assert m.nv == human.nv
    adr = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names])
    rng = np.random.default_rng(1)
    for _ in range(20):
        q, qd = rng.uniform(-1.5, 1.5, human.nv), rng.uniform(-3, 3, human.nv)
        d.qpos[adr], d.qvel[adr] = q, qd
        mujoco.mj_forward(m, d)
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, full)
        assert rel_err(human.crba(q), full[np.ix_(adr, adr)]) < 1e-9
        # qfrc_bias = Coriolis, centrifugal and gravity: our RNEA with zero acceleration.
        assert rel_err(human.rnea(q, qd, np.zeros(human.nv)), d.qfrc_bias[adr]) < 1e-9


def test_urdf_is_well_formed_with_limits(human):
    import xml.etree.ElementTree as ET

    root = ET.fromstring(human.to_urdf())
    joints = [j for j in root.iter("joint") if j.get("type") != "fixed"]
    assert [j.get("name") for j in joints] == human.joint_names()
    assert all(j.find("limit") is not None for j in joints)
