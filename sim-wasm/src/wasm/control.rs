//! JavaScript API of the controllers: choose one, set head and limb targets.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};

#[wasm_bindgen]
impl Simulation {
    /// Chooses the controller: "none", "oracle" or "external"; throws on anything else.
    pub fn set_controller(&mut self, name: &str) -> Result<(), JsError> {
        self.core.set_controller(name).map_err(js_error)
    }
    /// The active controller's name.
    #[wasm_bindgen(getter)]
    pub fn controller(&self) -> String {
        self.core.controller_name().to_string()
    }
    /// Egocentric head target (rad): θ yaw (+ toward the left), φ pitch (+ up).
    pub fn set_head_target(&mut self, theta: f64, phi: f64) -> Result<(), JsError> {
        self.core.set_head_target(theta, phi).map_err(js_error)
    }
    /// A world point (m, 3 numbers) for a limb's end effector.
    pub fn set_limb_target(&mut self, limb: &str, xyz: &[f64]) -> Result<(), JsError> {
        if xyz.len() != 3 {
            return Err(JsError::new(&format!("{limb} target must have 3 entries (x, y, z), got {}", xyz.len())));
        }
        self.core.set_limb_target(limb, Some([xyz[0], xyz[1], xyz[2]])).map_err(js_error)
    }
    /// Points the head at a world point (m, 3 numbers) from the eye midpoint: sets and
    /// returns the head target [θ, φ] (rad, clamped to the head-target limits). Throws
    /// naming a non-finite or too-near point; the previous target is kept.
    pub fn set_head_target_toward(&mut self, xyz: &[f64]) -> Result<Vec<f64>, JsError> {
        let point = look_at_point(xyz)?;
        let (t, p) = self.core.set_head_target_toward(point).map_err(js_error)?;
        Ok(vec![t, p])
    }
    /// The head target [θ, φ] (rad) that would look at a world point (m), without setting it.
    pub fn head_angles_toward(&mut self, xyz: &[f64]) -> Result<Vec<f64>, JsError> {
        let point = look_at_point(xyz)?;
        let (t, p) = self.core.head_angles_toward(point).map_err(js_error)?;
        Ok(vec![t, p])
    }
    /// The current head target [θ, φ] (rad).
    pub fn head_target(&self) -> Vec<f64> {
        let (t, p) = self.core.controller.head_target;
        vec![t, p]
    }
    /// The largest joint-space error (rad, in (0, π]) the oracle's PD law acts on per tick for
    /// a muscle group: its pace (0.3 by default). Throws naming a bad group or angle.
    pub fn set_oracle_step_limit(&mut self, group: &str, rad: f64) -> Result<(), JsError> {
        self.core.set_oracle_step_limit(group, rad).map_err(js_error)
    }
    /// A muscle group's oracle step limit (rad).
    pub fn oracle_step_limit(&self, group: &str) -> Result<f64, JsError> {
        self.core.oracle_step_limit(group).map_err(js_error)
    }
    /// Clears a limb's target: it returns to its natural posture under the oracle.
    pub fn clear_limb_target(&mut self, limb: &str) -> Result<(), JsError> {
        self.core.set_limb_target(limb, None).map_err(js_error)
    }
    /// The head's egocentric orientation [θ, φ] (rad).
    pub fn head_orientation(&mut self) -> Vec<f64> {
        let (t, p) = self.core.head_orientation();
        vec![t, p]
    }
}

fn look_at_point(xyz: &[f64]) -> Result<[f64; 3], JsError> {
    match xyz {
        [x, y, z] => Ok([*x, *y, *z]),
        _ => Err(JsError::new(&format!("look-at point must have 3 entries (x, y, z), got {}", xyz.len()))),
    }
}
