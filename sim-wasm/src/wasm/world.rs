//! wasm-bindgen glue for the world: the ball's dynamics and events and the cannon. Bad
//! arguments throw an `Error` naming the value; the simulation keeps its state.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};
use crate::error::SimError;

#[wasm_bindgen]
impl Simulation {
    /// Fires the cannon: `speed` (m/s, in (0, 30]), `yaw` (rad, |yaw| ≤ π/2; > 0 toward the
    /// human's left, +X) and `pitch` (rad, in [−0.5, 1.3]; > 0 up). The barrel turns to that aim
    /// and the ball leaves its muzzle; opens a new shot for the miss rule.
    pub fn fire_cannon(&mut self, speed: f64, yaw: f64, pitch: f64) -> Result<(), JsError> {
        self.core.fire_cannon(speed, yaw, pitch).map_err(js_error)
    }
    /// [yaw, pitch] (rad) that sends a ball fired at `speed` (m/s) through `point` [x, y, z]
    /// (m) in free flight (the flatter trajectory); turns the barrel there without firing.
    /// Throws when the point is unreachable at that speed.
    pub fn aim_cannon_at(&mut self, point: &[f64], speed: f64) -> Result<Vec<f64>, JsError> {
        let p = <[f64; 3]>::try_from(point).map_err(|_| js_error(SimError::invalid("aim point length", point.len(), "3")))?;
        self.core.aim_cannon_at(p, speed).map(|(y, p)| vec![y, p]).map_err(js_error)
    }
    /// The cannon's capsules in world coordinates, 7 per capsule: ax, ay, az, bx, by, bz,
    /// radius (m) — two crossed feet, the post, then the barrel (which turns with the aim).
    pub fn cannon_shapes(&self) -> Vec<f64> {
        self.core.cannon_capsules().concat()
    }
    /// The cannon's pose: [base x, y, z (m), yaw, pitch (rad), muzzle x, y, z (m)].
    pub fn cannon_pose(&self) -> Vec<f64> {
        let c = self.core.cannon();
        let m = c.muzzle();
        vec![c.base.x, c.base.y, c.base.z, c.yaw, c.pitch, m.x, m.y, m.z]
    }
    /// Whether the cannon is in the scene (seen by the retina and collided with).
    #[wasm_bindgen(getter)]
    pub fn cannon_present(&self) -> bool {
        self.core.cannon().present
    }
    /// Puts the cannon in the scene or takes it out; `fire_cannon` works either way.
    #[wasm_bindgen(setter)]
    pub fn set_cannon_present(&mut self, present: bool) {
        self.core.set_cannon_present(present);
    }
    /// Removes and returns the queued ball events, oldest first, as an array of plain objects
    /// `{kind: "contact"|"miss", time, segment, part, reason, point: [x, y, z], speed,
    /// impulse: [x, y, z], shot}` (units s, m, m/s, N·s; see `world::ball_event`).
    pub fn take_ball_events(&mut self) -> Result<JsValue, JsError> {
        js_sys::JSON::parse(&self.core.take_ball_events_json()).map_err(|_| JsError::new("ball events: JSON.parse failed"))
    }
    /// `take_ball_events` as a JSON string.
    pub fn take_ball_events_json(&mut self) -> String {
        self.core.take_ball_events_json()
    }
    /// Ball events dropped because 256 were queued untaken.
    #[wasm_bindgen(getter)]
    pub fn ball_events_dropped(&self) -> f64 {
        self.core.ball_events_dropped() as f64
    }
    /// Number of surfaces and segments the ball touched in the last step.
    #[wasm_bindgen(getter)]
    pub fn ball_touching(&self) -> usize {
        self.core.ball_touching()
    }
    /// The ball's mass (kg).
    #[wasm_bindgen(getter)]
    pub fn ball_mass(&self) -> f64 {
        crate::world::ball::BALL_MASS
    }
}
