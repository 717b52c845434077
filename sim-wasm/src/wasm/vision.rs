//! wasm-bindgen glue for vision: the ball, the eyes and their optic nerve vectors. Eyes are
//! named "left" or "right"; bad arguments throw an `Error` naming the value, state kept.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};
use crate::error::SimError;
use crate::retina::RetinaParams;

fn triple(name: &str, v: &[f64]) -> Result<[f64; 3], JsError> {
    <[f64; 3]>::try_from(v).map_err(|_| js_error(SimError::invalid(&format!("{name} length"), v.len(), "3")))
}

#[wasm_bindgen]
impl Simulation {
    /// Places the ball: position [x, y, z] (m), velocity [vx, vy, vz] (m/s), radius (m, ≥ 0; 0 = none).
    pub fn set_ball(&mut self, pos: &[f64], vel: &[f64], radius: f64) -> Result<(), JsError> {
        let (p, v) = (triple("ball position", pos)?, triple("ball velocity", vel)?);
        self.core.set_ball(p, v, radius).map_err(js_error)
    }
    /// The ball: [x, y, z, vx, vy, vz, radius] (m, m/s, m).
    pub fn ball(&self) -> Vec<f64> {
        let b = self.core.ball();
        vec![b.position.x, b.position.y, b.position.z, b.velocity.x, b.velocity.y, b.velocity.z, b.radius]
    }
    /// Sets the ball's colour [r, g, b] (each in [0, 1]); kept across set_ball and reset.
    pub fn set_ball_color(&mut self, rgb: &[f64]) -> Result<(), JsError> {
        self.core.set_ball_color(triple("ball color", rgb)?).map_err(js_error)
    }
    /// The ball's colour [r, g, b] in [0, 1].
    pub fn ball_color(&self) -> Vec<f64> {
        self.core.ball().color.to_vec()
    }
    /// [θ, φ] (rad) of `eye`: θ toward the human's left, φ up.
    pub fn eye_angles(&self, eye: &str) -> Result<Vec<f64>, JsError> {
        self.core.eye_angles(eye).map(|(t, p)| vec![t, p]).map_err(js_error)
    }
    /// Turns `eye` to (θ, φ) (rad, within ±π/2) at once.
    pub fn set_eye_angles(&mut self, eye: &str, theta: f64, phi: f64) -> Result<(), JsError> {
        self.core.set_eye_angles(eye, theta, phi).map_err(js_error)
    }
    /// Saccade target of `eye` (rad); the physics steps move the eye there by the eye motion
    /// (at ≤ 900°/s by default; `set_eye_motion`).
    pub fn set_eye_target(&mut self, eye: &str, theta: f64, phi: f64) -> Result<(), JsError> {
        self.core.set_eye_target(eye, theta, phi).map_err(js_error)
    }
    /// How the eyes move to their targets: "thesis" (constant 900°/s, the default) or
    /// "main_sequence" (retina/saccade.rs); kept by `reset`.
    pub fn eye_motion(&self) -> String {
        self.core.eye_motion().name().to_string()
    }
    /// Sets the eye motion by name; a bad name is an error naming it and the choices.
    pub fn set_eye_motion(&mut self, motion: &str) -> Result<(), JsError> {
        self.core.set_eye_motion(crate::retina::EyeMotion::parse(motion).map_err(js_error)?);
        Ok(())
    }
    /// Retinal positions of `eye`'s photoreceptors, 2 per photoreceptor (normalised: 1 = edge of the field of view).
    pub fn retina_layout(&self, eye: &str) -> Result<Vec<f64>, JsError> {
        Ok(self.core.retina_layout(eye).map_err(js_error)?.positions.iter().flatten().copied().collect())
    }
    /// Redraws both retinas with `rings` × `angles` photoreceptors (default 40 × 90; e.g.
    /// 320 × 320 for the GPU path) from the current seed; throws on < 2 rings, < 3 angles or
    /// more than 4,000,000 in all, keeping the old retinas.
    pub fn set_retina(&mut self, rings: usize, angles: usize) -> Result<(), JsError> {
        let seed = self.core.vision.seed;
        self.core.set_retina(RetinaParams::with_counts(rings, angles), seed).map_err(js_error)
    }
    /// Optic Nerve Vector of `eye`: Float32Array of RGB per photoreceptor (10,800), ring-major.
    pub fn onv(&mut self, eye: &str) -> Result<Vec<f32>, JsError> {
        self.core.onv(eye).map_err(js_error)
    }
    /// Retino-cortical map of `eye`: the ONV as a rings × angles × 3 image (40 × 90 × 3), row-major.
    pub fn cortical_map(&mut self, eye: &str) -> Result<Vec<f32>, JsError> {
        self.core.onv(eye).map_err(js_error)
    }
    /// World unit ray directions of every `stride`-th photoreceptor of `eye`, 3 each (for drawing rays).
    pub fn photoreceptor_directions(&mut self, eye: &str, stride: usize) -> Result<Vec<f64>, JsError> {
        self.core.photoreceptor_directions(eye, stride).map_err(js_error)
    }
    /// World position (m) of `eye`'s pupil, where its rays start.
    pub fn pupil(&mut self, eye: &str) -> Result<Vec<f64>, JsError> {
        self.core.pupil(eye).map(|p| p.to_vec()).map_err(js_error)
    }
    /// Hex FNV-1a digest of both ONVs' bits (native and wasm agree).
    pub fn onv_digest(&mut self) -> Result<String, JsError> {
        self.core.onv_digest().map(|d| format!("{d:016x}")).map_err(js_error)
    }
    /// Benchmark hook: renders both eyes' ONVs `iterations` times without copying to JS;
    /// returns the last left ONV's first value.
    pub fn run_raycast(&mut self, iterations: u32) -> Result<f32, JsError> {
        let n = 3 * self.core.retina_layout("left").map_err(js_error)?.len();
        let mut out = vec![0.0f32; n];
        for _ in 0..iterations {
            self.core.render_onv("right", &mut out).map_err(js_error)?;
            self.core.render_onv("left", &mut out).map_err(js_error)?;
        }
        Ok(out[0])
    }
}
