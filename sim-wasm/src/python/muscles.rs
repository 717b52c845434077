//! Python API of the muscles (docs/api.md): names, groups, activations, lengths, moment arms.

use std::collections::HashMap;

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use super::human::{value_error, Human};

#[pymethods]
impl Human {
    /// Muscle names, len 352, in activation order.
    fn muscle_names(&self) -> Vec<String> {
        self.sim.muscle_names()
    }
    /// {group: [muscle indices]} for neck, left_arm, right_arm, left_leg, right_leg.
    fn muscle_groups(&self) -> HashMap<String, Vec<usize>> {
        self.sim.muscle_groups().into_iter().map(|(g, idx)| (g.to_string(), idx)).collect()
    }
    /// The joints a muscle group moves (indices into `joint_names()`, root first): the order of
    /// the group's proprioception and of the synthesis ranges (ARM_RANGES_DEG, LEG_RANGES_DEG).
    /// ValueError for an unknown group.
    fn group_joints(&self, group: &str) -> PyResult<Vec<usize>> {
        self.sim.group_joints(group).map_err(value_error)
    }
    /// Voluntary muscle activations, ndarray (352,), each clipped to [0, 1] when set.
    #[getter]
    fn activations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.sim.activations())
    }
    #[setter]
    fn set_activations(&mut self, a: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let a = a.as_slice().map_err(|e| PyValueError::new_err(format!("activations: {e}")))?.to_vec();
        self.sim.set_activations(&a).map_err(value_error)
    }
    /// Muscle lengths (m), ndarray (352,), at the current pose.
    fn muscle_lengths<'py>(&mut self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.sim.muscle_lengths())
    }
    /// Muscle rest lengths l0 (m), ndarray (352,).
    fn muscle_rest_lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.sim.muscles().params.iter().map(|p| p.rest_length).collect())
    }
    /// Muscle tensions f = f_P + f_C (N), ndarray (352,), from the last step.
    fn muscle_tensions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.sim.muscles().tension)
    }
    /// Moment arms P = −∂l/∂q (m), ndarray (352, nv), at the current pose.
    fn moment_arms<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (m, n) = (self.sim.muscles().len(), self.sim.nv());
        PyArray1::from_vec(py, self.sim.moment_arms()).reshape([m, n])
    }
    /// Reflex feedback gain s (eq. 3.9); setting it takes the current strains as setpoints.
    #[getter]
    fn reflex_gain(&self) -> f64 {
        self.sim.muscles().reflex_gain.iter().copied().fold(0.0, f64::max)
    }
    #[setter]
    fn set_reflex_gain(&mut self, gain: f64) -> PyResult<()> {
        self.sim.set_reflex(gain).map_err(value_error)
    }
    /// hold_pose(group) -> float: a static holding pattern for a muscle group at the current
    /// pose (least activations balancing gravity, plus a reflex around the pose); returns the
    /// largest torque residual (N·m).
    fn hold_pose(&mut self, group: &str) -> PyResult<f64> {
        self.sim.hold_pose(group).map_err(value_error)
    }
    /// set_group_active(group, active): switch a muscle group off (activations forced to 0)
    /// or back on (thesis §5.1.1 deactivation experiments).
    fn set_group_active(&mut self, group: &str, active: bool) -> PyResult<()> {
        self.sim.set_group_active(group, active).map_err(value_error)
    }
    /// load_muscles(text): replace the muscle set with a muscle file's contents (JSON, format
    /// "homunculus-muscles"); a malformed file raises ValueError naming the muscle and field.
    fn load_muscles(&mut self, text: &str) -> PyResult<()> {
        self.sim.load_muscles(text).map_err(value_error)
    }
}
