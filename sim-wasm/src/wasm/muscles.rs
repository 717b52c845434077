//! JavaScript API of the muscles: names, groups, activations, lengths, tensions, and the
//! world-space muscle paths for drawing.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};
use crate::muscle::GROUPS;

#[wasm_bindgen]
impl Simulation {
    /// Number of muscles.
    #[wasm_bindgen(getter)]
    pub fn muscle_count(&self) -> usize {
        self.core.muscles().len()
    }
    /// Muscle names in activation order.
    pub fn muscle_names(&self) -> Vec<String> {
        self.core.muscle_names()
    }
    /// The group names, indexed by `muscle_group_ids`.
    pub fn muscle_group_names(&self) -> Vec<String> {
        GROUPS.iter().map(|g| g.to_string()).collect()
    }
    /// Group index of each muscle (into `muscle_group_names`).
    pub fn muscle_group_ids(&self) -> Vec<u32> {
        self.core.muscles().defs.iter().map(|d| d.group as u32).collect()
    }
    /// Voluntary activations as set (len = muscle_count).
    pub fn activations(&self) -> Vec<f64> {
        self.core.activations().to_vec()
    }
    /// Total activations after the reflex, from the last step.
    pub fn effective_activations(&self) -> Vec<f64> {
        self.core.muscles().activation.clone()
    }
    /// Sets the voluntary activations, clipped to [0, 1]; throws on NaN or a wrong length.
    pub fn set_activations(&mut self, a: &[f64]) -> Result<(), JsError> {
        self.core.set_activations(a).map_err(js_error)
    }
    /// Muscle lengths (m) at the current pose.
    pub fn muscle_lengths(&mut self) -> Vec<f64> {
        self.core.muscle_lengths()
    }
    /// Muscle tensions (N) from the last step.
    pub fn muscle_tensions(&self) -> Vec<f64> {
        self.core.muscles().tension.clone()
    }
    /// Start index of each muscle's points in `muscle_paths()` (len muscle_count + 1).
    pub fn muscle_path_offsets(&self) -> Vec<u32> {
        let mut offsets = vec![0u32];
        for p in &self.core.muscles().paths {
            offsets.push(offsets.last().unwrap() + p.points.len() as u32);
        }
        offsets
    }
    /// World positions of all muscle path points (m), 3 per point, at the current pose.
    pub fn muscle_paths(&mut self) -> Vec<f64> {
        self.core.muscle_path_points()
    }
    /// Sets the reflex gain s (≥ 0) and takes the current strains as setpoints.
    pub fn set_reflex(&mut self, gain: f64) -> Result<(), JsError> {
        self.core.set_reflex(gain).map_err(js_error)
    }
    /// A static holding pattern for a muscle group at the current pose (least activations
    /// balancing gravity, plus a reflex around it); returns the largest torque residual (N·m).
    pub fn hold_pose(&mut self, group: &str) -> Result<f64, JsError> {
        self.core.hold_pose(group).map_err(js_error)
    }
    /// Switches a muscle group off (activations forced to 0) or back on.
    pub fn set_group_active(&mut self, group: &str, active: bool) -> Result<(), JsError> {
        self.core.set_group_active(group, active).map_err(js_error)
    }
    /// Replaces the muscle set from a muscle file's text; throws naming the muscle and field.
    pub fn load_muscles(&mut self, json: &str) -> Result<(), JsError> {
        self.core.load_muscles(json).map_err(js_error)
    }
}
