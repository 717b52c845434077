//! The Python `Human` class (docs/api.md): a thin PyO3 wrapper over the core, its methods one
//! file per subsystem beside this one. Bad arguments raise `ValueError` naming the value and
//! leave the simulation untouched.

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::dynamics::{aba::aba, crba::crba, rnea::rnea, Data};
use crate::error::SimError;
use crate::sim::{Simulation, MAX_STEPS_PER_CALL};

/// A core error as a Python `ValueError` with the same message.
pub(crate) fn value_error(e: SimError) -> PyErr {
    PyValueError::new_err(e.message)
}

/// The seated human: skeleton dynamics, stepped at a fixed dt.
#[pyclass(module = "homunculus_sim", unsendable)]
pub struct Human {
    pub(crate) sim: Simulation,
    /// Workspace for the explicit-argument algorithms (rnea, crba, aba), apart from the state's.
    scratch: Data,
    pub(crate) seed: u64,
}

impl Human {
    fn joint_vector(&self, name: &str, x: &PyReadonlyArray1<'_, f64>) -> PyResult<Vec<f64>> {
        let v = x.as_slice().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?.to_vec();
        self.sim.check_joint_vector(name, &v).map_err(value_error)?;
        Ok(v)
    }
}

#[pymethods]
impl Human {
    /// Human(seed=0): the seated human in its starting pose. `seed` (int ≥ 0) fixes the
    /// random choices made from it (the retina layouts).
    #[new]
    #[pyo3(signature = (seed = 0))]
    fn new(seed: i64) -> PyResult<Self> {
        if seed < 0 {
            return Err(PyValueError::new_err(format!("seed must be a non-negative integer, got {seed}")));
        }
        let mut sim = Simulation::new();
        sim.set_retina(crate::retina::RetinaParams::default(), seed as u64).map_err(value_error)?;
        let scratch = Data::new(sim.model());
        Ok(Self { sim, scratch, seed: seed as u64 })
    }

    /// The seed given at construction.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }
    /// Number of generalised coordinates (= nv: every joint is revolute).
    #[getter]
    fn nq(&self) -> usize {
        self.sim.nv()
    }
    /// Number of degrees of freedom.
    #[getter]
    fn nv(&self) -> usize {
        self.sim.nv()
    }
    /// Physics step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.sim.dt()
    }
    #[setter]
    fn set_dt(&mut self, dt: f64) -> PyResult<()> {
        self.sim.set_dt(dt).map_err(value_error)
    }
    /// Simulated time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.sim.time()
    }
    /// Warning messages (divergence resets) so far.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.sim.warnings().to_vec()
    }
    /// Joint names, len nv, in q order.
    fn joint_names(&self) -> Vec<String> {
        self.sim.joint_names()
    }
    /// Joint angles (rad), ndarray (nv,).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.sim.q())
    }
    #[setter(q)]
    fn set_q(&mut self, q: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let q = self.joint_vector("q", &q)?;
        self.sim.set_q(&q).map_err(value_error)
    }
    /// Joint velocities (rad/s), ndarray (nv,).
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.sim.qd())
    }
    #[setter(qd)]
    fn set_qd(&mut self, qd: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let qd = self.joint_vector("qd", &qd)?;
        self.sim.set_qd(&qd).map_err(value_error)
    }
    /// step(n=1): advance n physics steps (an integer in 1..=1_000_000).
    #[pyo3(signature = (n = None))]
    fn step(&mut self, n: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let steps = match n {
            None => 1,
            Some(obj) => match obj.extract::<i64>() {
                Ok(k) if (1..=MAX_STEPS_PER_CALL as i64).contains(&k) => k as u64,
                Ok(k) => {
                    return Err(PyValueError::new_err(format!(
                        "step: n must be an integer in 1..={MAX_STEPS_PER_CALL}, got {k}"
                    )))
                }
                Err(_) => match obj.extract::<f64>() {
                    Ok(x) => Simulation::steps_from_f64(x).map_err(value_error)?,
                    Err(_) => {
                        return Err(PyValueError::new_err(format!("step: n must be an integer, got {}", obj.repr()?)))
                    }
                },
            },
        };
        self.sim.step(steps).map_err(value_error)
    }
    /// Back to the starting pose at rest, time 0.
    fn reset(&mut self) {
        self.sim.reset();
    }
    /// Total mechanical energy (J): kinetic + gravitational + joint springs.
    fn energy(&mut self) -> f64 {
        self.sim.energy()
    }
    /// Hex digest of the exact state bits (time, q, q̇).
    fn state_digest(&self) -> String {
        format!("{:016x}", self.sim.state_digest())
    }
    /// rnea(q, qd, qdd) -> tau (N·m, (nv,)): inverse dynamics under gravity; state untouched.
    fn rnea<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<'_, f64>,
        qd: PyReadonlyArray1<'_, f64>,
        qdd: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, qd, qdd) = (self.joint_vector("q", &q)?, self.joint_vector("qd", &qd)?, self.joint_vector("qdd", &qdd)?);
        Ok(PyArray1::from_slice(py, rnea(self.sim.model(), &mut self.scratch, &q, &qd, &qdd)))
    }
    /// crba(q) -> M (kg·m², (nv, nv)): the joint-space mass matrix; state untouched.
    fn crba<'py>(&mut self, py: Python<'py>, q: PyReadonlyArray1<'_, f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.joint_vector("q", &q)?;
        let n = self.sim.nv();
        let m = crba(self.sim.model(), &mut self.scratch, &q);
        PyArray1::from_slice(py, m).reshape([n, n])
    }
    /// aba(q, qd, tau) -> qdd (rad/s², (nv,)): forward dynamics under gravity; state untouched.
    fn aba<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<'_, f64>,
        qd: PyReadonlyArray1<'_, f64>,
        tau: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, qd, tau) = (self.joint_vector("q", &q)?, self.joint_vector("qd", &qd)?, self.joint_vector("tau", &tau)?);
        Ok(PyArray1::from_slice(py, aba(self.sim.model(), &mut self.scratch, &q, &qd, &tau)))
    }
    /// The skeleton as URDF (for Pinocchio, RViz): joint names and q order match `joint_names()`.
    fn to_urdf(&self) -> String {
        crate::export::to_urdf(self.sim.model())
    }
    /// The skeleton and muscles as MJCF (for MuJoCo): joint names and q order match
    /// `joint_names()`; each muscle is a spatial tendon with a muscle actuator.
    fn to_mjcf(&self) -> String {
        crate::export::to_mjcf(self.sim.model(), Some(self.sim.muscles()))
    }
    /// World position (m, (3,)) of a limb's end effector; limb in {"left_arm", "right_arm",
    /// "left_leg", "right_leg"}.
    fn end_effector<'py>(&mut self, py: Python<'py>, limb: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = self.sim.end_effector(limb).map_err(value_error)?;
        Ok(PyArray1::from_slice(py, &p))
    }
    /// Number of contact points touching the seat or the floor after the last step.
    #[getter]
    fn contacts(&self) -> usize {
        self.sim.active_contacts()
    }
    fn __repr__(&self) -> String {
        format!("Human(seed={}, nv={}, t={:.3} s)", self.seed, self.sim.nv(), self.sim.time())
    }
}
