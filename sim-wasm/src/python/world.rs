//! World methods of `Human` (a third `#[pymethods]` block): the ball's dynamics and events and
//! the cannon. Bad arguments raise ValueError naming the value and leave the state untouched.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::human::{value_error, Human};

#[pymethods]
impl Human {
    /// fire_cannon(speed, yaw, pitch): speed (m/s, in (0, 30]), yaw (rad, |yaw| ≤ π/2; > 0 toward
    /// the human's left, +X), pitch (rad, in [-0.5, 1.3]; > 0 up). The barrel turns to that aim
    /// and the ball leaves its muzzle; opens a new shot for the miss rule.
    fn fire_cannon(&mut self, speed: f64, yaw: f64, pitch: f64) -> PyResult<()> {
        self.sim.fire_cannon(speed, yaw, pitch).map_err(value_error)
    }
    /// aim_cannon_at(point, speed) -> (yaw, pitch): the aim (rad) whose shot at speed (m/s) passes
    /// through point (3,) (m) in free flight (the flatter trajectory); turns the barrel, does not fire.
    fn aim_cannon_at(&mut self, point: Vec<f64>, speed: f64) -> PyResult<(f64, f64)> {
        let p = <[f64; 3]>::try_from(point.as_slice()).map_err(|_| PyValueError::new_err(format!("aim point must have 3 entries, got {}", point.len())))?;
        self.sim.aim_cannon_at(p, speed).map_err(value_error)
    }
    /// cannon_shapes() -> (4, 7): capsules ax, ay, az, bx, by, bz, radius (m, world): two crossed
    /// feet, the post, the barrel.
    fn cannon_shapes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let c = self.sim.cannon_capsules();
        let k = c.len();
        PyArray1::from_vec(py, c.concat()).reshape([k, 7])
    }
    /// cannon_pose() -> dict: base (3,) m, yaw and pitch (rad), muzzle (3,) m.
    fn cannon_pose<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = self.sim.cannon();
        let d = PyDict::new(py);
        d.set_item("base", c.base.as_slice().to_vec())?;
        d.set_item("yaw", c.yaw)?;
        d.set_item("pitch", c.pitch)?;
        d.set_item("muzzle", c.muzzle().as_slice().to_vec())?;
        Ok(d)
    }
    /// Whether the cannon is in the scene (seen by the retina and collided with).
    #[getter]
    fn cannon_present(&self) -> bool {
        self.sim.cannon().present
    }
    #[setter]
    fn set_cannon_present(&mut self, present: bool) {
        self.sim.set_cannon_present(present);
    }
    /// take_ball_events() -> list[dict]: the queued ball events, oldest first, removed. Keys:
    /// kind ("contact" | "miss"), time (s), segment, part, reason, point [x, y, z] (m),
    /// speed (m/s), impulse [x, y, z] (N·s), shot (int).
    fn take_ball_events<'py>(&mut self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.sim
            .take_ball_events()
            .into_iter()
            .map(|e| {
                let d = PyDict::new(py);
                d.set_item("kind", e.kind)?;
                d.set_item("time", e.time)?;
                d.set_item("segment", e.segment)?;
                d.set_item("part", e.part)?;
                d.set_item("reason", e.reason)?;
                d.set_item("point", e.point.to_vec())?;
                d.set_item("speed", e.speed)?;
                d.set_item("impulse", e.impulse.to_vec())?;
                d.set_item("shot", e.shot)?;
                Ok(d)
            })
            .collect()
    }
    /// Ball events dropped because 256 were queued untaken.
    #[getter]
    fn ball_events_dropped(&self) -> u64 {
        self.sim.ball_events_dropped()
    }
    /// The ball's mass (kg).
    #[getter]
    fn ball_mass(&self) -> f64 {
        crate::world::ball::BALL_MASS
    }
}
