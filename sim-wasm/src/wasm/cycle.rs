//! JavaScript API of the sensorimotor cycle (web/src/cycle/sensorimotor_cycle.ts): the
//! skull's orientation, foveating eye angles, rest end effectors, a group's proprioception
//! and one group's voluntary activations. Bad arguments throw an `Error` naming the value; the state is kept.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};

#[wasm_bindgen]
impl Simulation {
    /// Skull → world rotation, row-major 3 × 3 (9 numbers): world = R · skull-frame vector.
    pub fn skull_rotation(&mut self) -> Vec<f64> {
        self.core.skull_rotation().to_vec()
    }
    /// The [θ, φ] (rad, in the skull, clamped to ±π/2) that put world point `xyz` (m, 3
    /// numbers) on `eye`'s optical axis through its centre (the oracle's saccade target).
    pub fn foveating_angles(&mut self, eye: &str, xyz: &[f64]) -> Result<Vec<f64>, JsError> {
        let (t, p) = self.core.eye_angles_toward(eye, point3(xyz)?).map_err(js_error)?;
        Ok(vec![t, p])
    }
    /// The [α, β] (rad) at which world point `xyz` (m, 3 numbers) lies on `eye`'s retina: the
    /// foveation labels' definition (`retinal_angles_toward`).
    pub fn retinal_angles(&mut self, eye: &str, xyz: &[f64]) -> Result<Vec<f64>, JsError> {
        let (a, b) = self.core.retinal_angles_toward(eye, point3(xyz)?).map_err(js_error)?;
        Ok(vec![a, b])
    }
    /// Each limb's end effector at its natural posture (world, m; 12 numbers in LIMBS order).
    pub fn rest_end_effectors(&mut self) -> Result<Vec<f64>, JsError> {
        self.core.rest_end_effectors().map(|p| p.iter().flatten().copied().collect()).map_err(js_error)
    }
    /// A muscle group's proprioception: its joints' angles (rad), then their speeds (rad/s)
    /// (the motor networks' last inputs).
    pub fn proprioception(&self, group: &str) -> Result<Vec<f64>, JsError> {
        self.core.proprioception(group).map_err(js_error)
    }
    /// Voluntary activations of one muscle group (its muscles in `muscle_group_ids` order),
    /// clipped to [0, 1], with a reflex of gain `reflex_gain` (≥ 0) around the current pose.
    pub fn set_group_voluntary(&mut self, group: &str, activations: &[f64], reflex_gain: f64) -> Result<(), JsError> {
        self.core.set_group_voluntary(group, activations, reflex_gain).map_err(js_error)
    }
}

fn point3(xyz: &[f64]) -> Result<[f64; 3], JsError> {
    <[f64; 3]>::try_from(xyz).map_err(|_| JsError::new(&format!("foveation point must have 3 entries (x, y, z), got {}", xyz.len())))
}
