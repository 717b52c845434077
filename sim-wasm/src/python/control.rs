//! Python API of the controllers and the training-data synthesis (docs/api.md).

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use super::human::{value_error, Human};
use crate::control::policy::{Activation, Layer, MotorPolicy};

fn point3(v: &PyReadonlyArray1<'_, f64>, what: &str) -> PyResult<[f64; 3]> {
    let s = v.as_slice().map_err(|e| PyValueError::new_err(format!("{what}: {e}")))?;
    if s.len() != 3 {
        return Err(PyValueError::new_err(format!("{what} must have 3 entries (x, y, z), got {}", s.len())));
    }
    Ok([s[0], s[1], s[2]])
}

type Samples<'py> = (Bound<'py, PyArray2<f32>>, Bound<'py, PyArray2<f32>>);

/// Runs a synthesis with the GIL released (`jobs` = 0: every core) and returns (X, Y).
fn synthesise<'py>(py: Python<'py>, n: usize, jobs: usize, run: impl FnOnce(usize) -> crate::SimResult<crate::control::synth::MotorSamples> + Send) -> PyResult<Samples<'py>> {
    let threads = if jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { jobs };
    let samples = py.detach(|| run(threads)).map_err(value_error)?;
    let x = PyArray1::from_vec(py, samples.inputs).reshape([n, samples.input_dim])?;
    let y = PyArray1::from_vec(py, samples.outputs).reshape([n, samples.output_dim])?;
    Ok((x, y))
}

#[pymethods]
impl Human {
    /// The active controller: "none" (activations as set), "oracle" (IK + ID + muscle
    /// optimisation every control tick) or "external" (set from outside every tick).
    #[getter]
    fn controller(&self) -> &'static str {
        self.sim.controller_name()
    }
    #[setter]
    fn set_controller(&mut self, name: &str) -> PyResult<()> {
        self.sim.set_controller(name).map_err(value_error)
    }
    /// set_head_target(theta, phi): egocentric gaze-direction target (rad; θ yaw + left, φ pitch + up).
    fn set_head_target(&mut self, theta: f64, phi: f64) -> PyResult<()> {
        self.sim.set_head_target(theta, phi).map_err(value_error)
    }
    /// set_limb_target(limb, xyz): a world point (m) for the limb's end effector; None clears it.
    #[pyo3(signature = (limb, xyz = None))]
    fn set_limb_target(&mut self, limb: &str, xyz: Option<PyReadonlyArray1<'_, f64>>) -> PyResult<()> {
        let target = match xyz {
            Some(v) => Some(point3(&v, &format!("{limb} target"))?),
            None => None,
        };
        self.sim.set_limb_target(limb, target).map_err(value_error)
    }
    /// set_oracle_step_limit(group, rad): the largest joint-space error (rad, in (0, π]) the
    /// oracle's PD law acts on per tick for a muscle group, its pace (0.3 by default).
    fn set_oracle_step_limit(&mut self, group: &str, rad: f64) -> PyResult<()> {
        self.sim.set_oracle_step_limit(group, rad).map_err(value_error)
    }
    /// oracle_step_limit(group) -> float: a muscle group's oracle step limit (rad).
    fn oracle_step_limit(&self, group: &str) -> PyResult<f64> {
        self.sim.oracle_step_limit(group).map_err(value_error)
    }
    /// head_orientation() -> (theta, phi): the head's egocentric orientation (rad).
    fn head_orientation(&mut self) -> (f64, f64) {
        self.sim.head_orientation()
    }
    /// proprioception(group) -> array: the angles (rad) of the joints the group's muscles
    /// cross, root first, then their speeds (rad/s); the motor networks' last inputs.
    fn proprioception<'py>(&self, py: Python<'py>, group: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(PyArray1::from_vec(py, self.sim.proprioception(group).map_err(value_error)?))
    }
    /// set_group_voluntary(group, activations, reflex_gain): one group's voluntary activations
    /// (muscle_groups()[group] order, clipped to [0, 1]) with a reflex of gain reflex_gain
    /// around the current pose — how the DNN controller drives the muscles (controller
    /// "external").
    fn set_group_voluntary(&mut self, group: &str, activations: PyReadonlyArray1<'_, f64>, reflex_gain: f64) -> PyResult<()> {
        let a = activations.as_slice().map_err(|e| PyValueError::new_err(format!("{group} activations: {e}")))?;
        self.sim.set_group_voluntary(group, a, reflex_gain).map_err(value_error)
    }
    /// synth_neck(n, seed, jobs=0, progress=False) -> (X, Y): n training pairs of eq. 3.11 for
    /// the neck network, X (n, 266) = [Δθ, Δφ, a_neck (216), q_neck (24), q̇_neck (24)],
    /// Y (n, 216) = Δa, float32. jobs = 0 uses every core.
    #[pyo3(signature = (n, seed, jobs = 0, progress = false))]
    fn synth_neck<'py>(&self, py: Python<'py>, n: usize, seed: u64, jobs: usize, progress: bool) -> PyResult<Samples<'py>> {
        let sim = &self.sim;
        synthesise(py, n, jobs, |threads| sim.synth_neck(n, seed, threads, progress))
    }
    /// synth_limb(limb, n, seed, jobs=0, progress=False) -> (X, Y): X (n, 3 + m + 2j) = [Δx,
    /// Δy, Δz, a_limb, q_limb, q̇_limb], Y (n, m) = Δa, float32, m = 29 (arms) or 39 (legs),
    /// j = 7 (arms) or 6 (legs).
    #[pyo3(signature = (limb, n, seed, jobs = 0, progress = false))]
    fn synth_limb<'py>(&self, py: Python<'py>, limb: &str, n: usize, seed: u64, jobs: usize, progress: bool) -> PyResult<Samples<'py>> {
        let sim = &self.sim;
        synthesise(py, n, jobs, |threads| sim.synth_limb(limb, n, seed, threads, progress))
    }
    /// synth_dagger(group, n, seed, weights, biases, normalisation, current=None,
    /// activation="relu", beta=0.0, jobs=0, progress=False) -> (X, Y): n pairs of the
    /// synth_neck / synth_limb layout for `group`, made with a trained motor network driving
    /// the group (blend beta·oracle + (1 − beta)·network) and labelled by the oracle at the
    /// states it reaches (DAgger). The network: `weights` (float32 (out, in) per layer, torch
    /// nn.Linear order), `biases` (float32 (out,) per layer), `normalisation` = (in_mean,
    /// in_std, out_mean, out_std) float32, `current` = (start, stop) input columns its output
    /// is taken relative to (model.MLP.current) or None, ReLU or tanh between layers.
    #[pyo3(signature = (group, n, seed, weights, biases, normalisation, current = None, activation = "relu", beta = 0.0, jobs = 0, progress = false))]
    #[allow(clippy::too_many_arguments)]
    fn synth_dagger<'py>(
        &self,
        py: Python<'py>,
        group: &str,
        n: usize,
        seed: u64,
        weights: Vec<PyReadonlyArray2<'_, f32>>,
        biases: Vec<PyReadonlyArray1<'_, f32>>,
        normalisation: [PyReadonlyArray1<'_, f32>; 4],
        current: Option<(usize, usize)>,
        activation: &str,
        beta: f64,
        jobs: usize,
        progress: bool,
    ) -> PyResult<Samples<'py>> {
        if weights.len() != biases.len() {
            return Err(PyValueError::new_err(format!("policy: {} weight matrices but {} bias vectors", weights.len(), biases.len())));
        }
        let layers = weights
            .iter()
            .zip(&biases)
            .map(|(w, b)| Layer { weight: w.as_array().iter().copied().collect(), bias: b.as_array().iter().copied().collect() })
            .collect();
        let norm = normalisation.map(|v| v.as_array().iter().copied().collect::<Vec<f32>>());
        let policy = MotorPolicy::new(layers, norm, Activation::parse(activation).map_err(value_error)?, current).map_err(value_error)?;
        let sim = &self.sim;
        synthesise(py, n, jobs, |threads| sim.synth_dagger(group, n, seed, &policy, beta, threads, progress))
    }
}
