//! Perception training data (thesis §4.3) for Python: a third `#[pymethods]` block of `Human`.
//! `retina::synth` documents the sampling, the label frames and the u8 ONV coding.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::human::{value_error, Human};
use crate::retina::synth::PerceptionTask;

type Perception<'py> = (Bound<'py, PyArray2<u8>>, Bound<'py, PyArray2<u8>>, Bound<'py, PyArray2<f32>>);
type LimbPerception<'py> = (Bound<'py, PyArray2<u8>>, Bound<'py, PyArray2<u8>>, Bound<'py, PyArray2<f32>>, Bound<'py, PyArray2<f32>>);

/// Runs a perception synthesis with the GIL released (`jobs` = 0: every core) and returns
/// (ONV_left, ONV_right, labels, postures).
fn perception<'py>(human: &Human, py: Python<'py>, task: PerceptionTask, n: usize, seed: u64, start: u64, jobs: usize, progress: bool) -> PyResult<LimbPerception<'py>> {
    let threads = if jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { jobs };
    let sim = &human.sim;
    let s = py.detach(|| sim.synth_perception(task, start, n, seed, threads, progress)).map_err(value_error)?;
    let [left, right] = s.onv;
    let left = PyArray1::from_vec(py, left).reshape([n, s.onv_len])?;
    let right = PyArray1::from_vec(py, right).reshape([n, s.onv_len])?;
    let labels = PyArray1::from_vec(py, s.labels).reshape([n, s.label_dim])?;
    let posture = PyArray1::from_vec(py, s.posture).reshape([n, s.posture_dim])?;
    Ok((left, right, labels, posture))
}

#[pymethods]
impl Human {
    /// synth_foveation(n, seed, start=0, jobs=0, progress=False) -> (onv_left, onv_right, Y):
    /// samples start … start+n−1 of the foveation set of `seed` (each reproducible on its
    /// own). ONVs (n, 10800) uint8 = round(255·v); Y (n, 4) float32 = Δθ_L, Δφ_L, Δθ_R, Δφ_R
    /// (rad): where the ball lies on each retina, the retinal angles an eye at (0, 0) would
    /// turn by in the eye's own frame (`Eye::retinal_angles`). The state is unchanged.
    #[pyo3(signature = (n, seed, start = 0, jobs = 0, progress = false))]
    fn synth_foveation<'py>(&self, py: Python<'py>, n: usize, seed: u64, start: u64, jobs: usize, progress: bool) -> PyResult<Perception<'py>> {
        let (left, right, labels, _) = perception(self, py, PerceptionTask::Foveation, n, seed, start, jobs, progress)?;
        Ok((left, right, labels))
    }
    /// synth_limb_perception(n, seed, start=0, jobs=0, progress=False) -> (onv_left,
    /// onv_right, Y, posture): the ball foveated, the limbs at rest, on the way or at random
    /// poses; Y (n, 12) float32 = end effector → ball (m, skull frame: +X left, +Y up,
    /// +Z forward) for left_arm, right_arm, left_leg, right_leg; posture (n, 4 + nv) float32
    /// = [θ_L, φ_L, θ_R, φ_R, q…] (rad: eye_angles of both eyes, then q in joint_names
    /// order) as the scene was rendered. The state is unchanged.
    #[pyo3(signature = (n, seed, start = 0, jobs = 0, progress = false))]
    fn synth_limb_perception<'py>(&self, py: Python<'py>, n: usize, seed: u64, start: u64, jobs: usize, progress: bool) -> PyResult<LimbPerception<'py>> {
        perception(self, py, PerceptionTask::Limbs, n, seed, start, jobs, progress)
    }
    /// synth_interception(shots, seed, start=0, jobs=0, progress=False) -> dict: the samples
    /// of cannon shots start … start+shots−1 of `seed` met by the teacher (each shot
    /// reproducible on its own; `control::interception` documents the shots): "onv_left",
    /// "onv_right", "onv_left_before", "onv_right_before" (n, 10800) uint8 = round(255·v), now and
    /// one tick before; "posture", "posture_before" (n, 4 + nv) float32 = [θ_L, φ_L, θ_R, φ_R, q…]
    /// (rad); "aims" (n, 12) float32 = end effector → the teacher's aim per limb (m, skull frame)
    /// for left_arm, right_arm, left_leg, right_leg; "reaching" (n,) uint8 = the limb the
    /// teacher sends, 0…3, or 4 for none; "ball" (n, 6) float32 = the true ball's position (m)
    /// and velocity (m/s), world; "shot" (n,) uint32. The state is unchanged.
    #[pyo3(signature = (shots, seed, start = 0, jobs = 0, progress = false))]
    fn synth_interception<'py>(&self, py: Python<'py>, shots: usize, seed: u64, start: u64, jobs: usize, progress: bool) -> PyResult<Bound<'py, PyDict>> {
        let threads = if jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { jobs };
        let sim = &self.sim;
        let s = py.detach(|| sim.synth_interception(start, shots, seed, threads, progress)).map_err(value_error)?;
        let n = s.len();
        let out = PyDict::new(py);
        let [left, right] = s.onv;
        let [left_before, right_before] = s.onv_before;
        for (key, rows) in [("onv_left", left), ("onv_right", right), ("onv_left_before", left_before), ("onv_right_before", right_before)] {
            out.set_item(key, PyArray1::from_vec(py, rows).reshape([n, s.onv_len])?)?;
        }
        out.set_item("posture", PyArray1::from_vec(py, s.posture).reshape([n, s.posture_dim])?)?;
        out.set_item("posture_before", PyArray1::from_vec(py, s.posture_before).reshape([n, s.posture_dim])?)?;
        out.set_item("aims", PyArray1::from_vec(py, s.aims).reshape([n, 12])?)?;
        out.set_item("reaching", PyArray1::from_vec(py, s.reaching))?;
        out.set_item("ball", PyArray1::from_vec(py, s.ball).reshape([n, 6])?)?;
        out.set_item("shot", PyArray1::from_vec(py, s.shot))?;
        Ok(out)
    }
}
