//! Vision methods of `Human` (a second `#[pymethods]` block): the ball, the eyes, retinas and
//! optic nerve vectors (docs/api.md). Eyes are "left" / "right"; bad arguments
//! raise ValueError naming the value and leave the state untouched.

use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use super::human::{value_error, Human};
use crate::retina::RetinaParams;

fn triple(name: &str, v: &[f64]) -> PyResult<[f64; 3]> {
    <[f64; 3]>::try_from(v).map_err(|_| PyValueError::new_err(format!("{name} must have 3 entries, got {}", v.len())))
}

#[pymethods]
impl Human {
    /// set_ball(pos, vel=(0, 0, 0), radius=0.1): ball centre (m), velocity (m/s), radius (m, ≥ 0;
    /// 0 = no ball). From there it flies under gravity and bounces off the room,
    /// the cannon and the body; a non-zero velocity opens a new shot (see take_ball_events).
    #[pyo3(signature = (pos, vel = None, radius = 0.1))]
    fn set_ball(&mut self, pos: Vec<f64>, vel: Option<Vec<f64>>, radius: f64) -> PyResult<()> {
        let p = triple("ball position", &pos)?;
        let v = triple("ball velocity", &vel.unwrap_or_else(|| vec![0.0; 3]))?;
        self.sim.set_ball(p, v, radius).map_err(value_error)
    }
    /// ball() -> (pos (3,), vel (3,)): centre (m) and velocity (m/s).
    fn ball<'py>(&self, py: Python<'py>) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let b = self.sim.ball();
        (PyArray1::from_slice(py, b.position.as_slice()), PyArray1::from_slice(py, b.velocity.as_slice()))
    }
    /// Ball radius (m).
    #[getter]
    fn ball_radius(&self) -> f64 {
        self.sim.ball().radius
    }
    /// Ball colour (r, g, b), each in [0, 1] (default red); kept across set_ball and reset.
    #[getter]
    fn ball_color(&self) -> [f64; 3] {
        self.sim.ball().color
    }
    #[setter]
    fn set_ball_color(&mut self, rgb: Vec<f64>) -> PyResult<()> {
        let c = triple("ball color", &rgb)?;
        self.sim.set_ball_color(c).map_err(value_error)
    }
    /// eye_angles(eye) -> (theta, phi) (rad): theta toward the human's left, phi up.
    fn eye_angles(&self, eye: &str) -> PyResult<(f64, f64)> {
        self.sim.eye_angles(eye).map_err(value_error)
    }
    /// set_eye_angles(eye, theta, phi): turn the eye at once (rad, each within ±π/2).
    fn set_eye_angles(&mut self, eye: &str, theta: f64, phi: f64) -> PyResult<()> {
        self.sim.set_eye_angles(eye, theta, phi).map_err(value_error)
    }
    /// set_eye_target(eye, theta, phi): saccade target (rad); the steps move the eye there by
    /// the eye motion (at ≤ 900°/s by default; set_eye_motion).
    fn set_eye_target(&mut self, eye: &str, theta: f64, phi: f64) -> PyResult<()> {
        self.sim.set_eye_target(eye, theta, phi).map_err(value_error)
    }
    /// eye_motion() -> str: how the eyes move to their targets, "thesis" (constant 900°/s,
    /// the default) or "main_sequence" (main-sequence saccades).
    fn eye_motion(&self) -> &'static str {
        self.sim.eye_motion().name()
    }
    /// set_eye_motion(motion): "thesis" or "main_sequence"; kept by reset.
    fn set_eye_motion(&mut self, motion: &str) -> PyResult<()> {
        self.sim.set_eye_motion(crate::retina::EyeMotion::parse(motion).map_err(value_error)?);
        Ok(())
    }
    /// set_retina(rings=40, angles=90): redraw both retinas with these counts from the Human's seed.
    #[pyo3(signature = (rings = 40, angles = 90))]
    fn set_retina(&mut self, rings: usize, angles: usize) -> PyResult<()> {
        self.sim.set_retina(RetinaParams::with_counts(rings, angles), self.seed).map_err(value_error)
    }
    /// retina_seed(eye) -> int: the recorded seed of that eye's photoreceptor jitter.
    fn retina_seed(&self, eye: &str) -> PyResult<u64> {
        Ok(self.sim.retina_layout(eye).map_err(value_error)?.seed)
    }
    /// retina_layout(eye) -> (n, 2): photoreceptor positions on the retina (1 = edge of the
    /// 167.5° field of view), ring-major (k = ring·angles + angle).
    fn retina_layout<'py>(&self, py: Python<'py>, eye: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let layout = self.sim.retina_layout(eye).map_err(value_error)?;
        let flat: Vec<f64> = layout.positions.iter().flatten().copied().collect();
        PyArray1::from_vec(py, flat).reshape([layout.len(), 2])
    }
    /// onv(eye) -> (3n,) float32: the Optic Nerve Vector, RGB in [0, 1] interleaved per photoreceptor.
    fn onv<'py>(&mut self, py: Python<'py>, eye: &str) -> PyResult<Bound<'py, PyArray1<f32>>> {
        Ok(PyArray1::from_vec(py, self.sim.onv(eye).map_err(value_error)?))
    }
    /// cortical_map(eye) -> (rings, angles, 3) float32: the ONV as the retino-cortical image.
    fn cortical_map<'py>(&mut self, py: Python<'py>, eye: &str) -> PyResult<Bound<'py, PyArray3<f32>>> {
        let params = self.sim.retina_layout(eye).map_err(value_error)?.params;
        let onv = self.sim.onv(eye).map_err(value_error)?;
        PyArray1::from_vec(py, onv).reshape([params.rings, params.angles, 3])
    }
    /// photoreceptor_directions(eye, stride=1) -> (m, 3): world unit ray directions of every stride-th photoreceptor.
    #[pyo3(signature = (eye, stride = 1))]
    fn photoreceptor_directions<'py>(&mut self, py: Python<'py>, eye: &str, stride: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let d = self.sim.photoreceptor_directions(eye, stride).map_err(value_error)?;
        let m = d.len() / 3;
        PyArray1::from_vec(py, d).reshape([m, 3])
    }
    /// pupil(eye) -> (3,): the pinhole's world position (m).
    fn pupil<'py>(&mut self, py: Python<'py>, eye: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(PyArray1::from_slice(py, &self.sim.pupil(eye).map_err(value_error)?))
    }
    /// gaze(eye) -> (3,): the optical axis, world unit vector.
    fn gaze<'py>(&mut self, py: Python<'py>, eye: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(PyArray1::from_slice(py, &self.sim.gaze(eye).map_err(value_error)?))
    }
    /// Hex digest of both ONVs' exact bits (equal natively, in wasm and here).
    fn onv_digest(&mut self) -> PyResult<String> {
        self.sim.onv_digest().map(|d| format!("{d:016x}")).map_err(value_error)
    }
}
