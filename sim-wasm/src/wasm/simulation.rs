//! The JavaScript `Simulation` class: a thin wasm-bindgen wrapper over the core. Every
//! argument from JavaScript is validated by the core; errors become JS `Error`s whose
//! message names the bad value, and the simulation keeps its state. With the `gpu` feature,
//! `gpu.rs` adds the WebGPU retina as Promise-returning methods.

use wasm_bindgen::prelude::*;

use crate::control::teacher::Teacher;
use crate::dynamics::{aba::aba, crba::crba, rnea::rnea, Data};
use crate::error::SimError;
use crate::sim::Simulation as Core;

/// A core error as a JavaScript `Error` with the same message.
pub(crate) fn js_error(e: SimError) -> JsError {
    JsError::new(&e.message)
}

/// The simulated human, as seen from JavaScript.
#[wasm_bindgen]
pub struct Simulation {
    pub(crate) core: Core,
    poses: Vec<f64>,
    /// Workspace for the explicit-argument algorithms, apart from the state's.
    scratch: Data,
    /// The cycle's oracle targeting between ticks (`teacher_tick`).
    pub(crate) teacher: Teacher,
}

#[wasm_bindgen]
impl Simulation {
    /// The seated human in its starting pose (dt = 1 ms).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Simulation {
        let core = Core::new();
        let poses = vec![0.0; 7 * core.nv()];
        let scratch = Data::new(core.model());
        Simulation { core, poses, scratch, teacher: Teacher::new() }
    }

    /// The skeleton alone, without muscles (benchmarks, "arm without muscles" studies).
    pub fn skeleton_only() -> Simulation {
        let core = Core::from_skeleton(crate::body::seated_human());
        let poses = vec![0.0; 7 * core.nv()];
        let scratch = Data::new(core.model());
        Simulation { core, poses, scratch, teacher: Teacher::new() }
    }

    /// Physics step (s).
    #[wasm_bindgen(getter)]
    pub fn dt(&self) -> f64 {
        self.core.dt()
    }
    /// Sets the physics step (s); throws on NaN, ≤ 0 or > 0.01, keeping the state.
    pub fn set_dt(&mut self, dt: f64) -> Result<(), JsError> {
        self.core.set_dt(dt).map_err(js_error)
    }
    /// Simulated time (s).
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.core.time()
    }
    /// Degrees of freedom.
    #[wasm_bindgen(getter)]
    pub fn nv(&self) -> usize {
        self.core.nv()
    }
    /// Number of divergence resets so far.
    #[wasm_bindgen(getter)]
    pub fn warnings(&self) -> usize {
        self.core.warnings().len()
    }
    /// Warning messages so far, oldest first.
    pub fn warning_messages(&self) -> Vec<String> {
        self.core.warnings().to_vec()
    }
    /// Advances `n` physics steps; `n` must be an integer in 1..=1e6 (a JS number).
    pub fn step(&mut self, n: f64) -> Result<(), JsError> {
        let n = Core::steps_from_f64(n).map_err(js_error)?;
        self.core.step(n).map_err(js_error)
    }
    /// Back to the starting pose at rest, time 0 (the teacher forgets its ball too).
    pub fn reset(&mut self) {
        self.core.reset();
        self.teacher.reset();
    }
    /// Joint names in q order.
    pub fn joint_names(&self) -> Vec<String> {
        self.core.joint_names()
    }
    /// Joint angles (rad), len nv.
    pub fn q(&self) -> Vec<f64> {
        self.core.q().to_vec()
    }
    /// Joint velocities (rad/s), len nv.
    pub fn qd(&self) -> Vec<f64> {
        self.core.qd().to_vec()
    }
    /// Sets the joint angles (rad); throws on a wrong length or a non-finite entry.
    pub fn set_q(&mut self, q: &[f64]) -> Result<(), JsError> {
        self.core.set_q(q).map_err(js_error)
    }
    /// Sets the joint velocities (rad/s); throws on a wrong length or a non-finite entry.
    pub fn set_qd(&mut self, qd: &[f64]) -> Result<(), JsError> {
        self.core.set_qd(qd).map_err(js_error)
    }
    /// Number of moving bodies (= nv; intermediate bodies of 3-DOF joints have no shape).
    pub fn body_count(&self) -> usize {
        self.core.nv()
    }
    /// Body names in body order.
    pub fn body_names(&self) -> Vec<String> {
        self.core.model().bodies.iter().map(|b| b.name.clone()).collect()
    }
    /// World poses, 7 per body: px, py, pz (m), qx, qy, qz, qw (body → world).
    pub fn body_poses(&mut self) -> Vec<f64> {
        self.core.body_poses(&mut self.poses);
        self.poses.clone()
    }
    /// Capsules in body frames, 7 per body: ax, ay, az, bx, by, bz, radius (m); radius 0 = no shape.
    pub fn body_shapes(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(7 * self.core.nv());
        for body in &self.core.model().bodies {
            match body.shape {
                Some(c) => out.extend([c.a.x, c.a.y, c.a.z, c.b.x, c.b.y, c.b.z, c.radius]),
                None => out.extend([0.0; 7]),
            }
        }
        out
    }
    /// Fixed capsules (torso, pelvis, ...) in world coordinates, 7 per shape as `body_shapes`.
    pub fn fixed_shapes(&self) -> Vec<f64> {
        self.core.model().fixed_shapes.iter().flat_map(|c| [c.a.x, c.a.y, c.a.z, c.b.x, c.b.y, c.b.z, c.radius]).collect()
    }
    /// Horizontal supports, 4 per support: height, centre x, centre z, radius (m; Infinity for the floor).
    pub fn supports(&self) -> Vec<f64> {
        self.core.model().supports.iter().flat_map(|s| [s.height, s.center_x, s.center_z, s.extent]).collect()
    }
    /// World position (m) of a limb's end effector: limb is "left_arm", "right_arm",
    /// "left_leg" or "right_leg"; throws on anything else.
    pub fn end_effector(&mut self, limb: &str) -> Result<Vec<f64>, JsError> {
        self.core.end_effector(limb).map(|p| p.to_vec()).map_err(js_error)
    }
    /// Eye centres and radii, 4 per eye (left, right): x, y, z (m, world), radius (m).
    pub fn eyes(&mut self) -> Vec<f64> {
        let radii: Vec<f64> = self.core.model().eyes.iter().map(|e| e.radius).collect();
        self.core.eye_centers().iter().zip(radii).flat_map(|(c, r)| [c[0], c[1], c[2], r]).collect()
    }
    /// Contact points touching the seat or floor after the last step.
    #[wasm_bindgen(getter)]
    pub fn contacts(&self) -> usize {
        self.core.active_contacts()
    }
    /// Largest joint speed (rad/s).
    pub fn max_joint_speed(&self) -> f64 {
        self.core.max_joint_speed()
    }
    /// Inverse dynamics τ = RNEA(q, q̇, q̈) (N·m) under gravity; the state is untouched.
    pub fn rnea(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Vec<f64>, JsError> {
        for (name, x) in [("q", q), ("qd", qd), ("qdd", qdd)] {
            self.core.check_joint_vector(name, x).map_err(js_error)?;
        }
        Ok(rnea(self.core.model(), &mut self.scratch, q, qd, qdd).to_vec())
    }
    /// Mass matrix M(q) (kg·m²), row-major nv × nv; the state is untouched.
    pub fn crba(&mut self, q: &[f64]) -> Result<Vec<f64>, JsError> {
        self.core.check_joint_vector("q", q).map_err(js_error)?;
        Ok(crba(self.core.model(), &mut self.scratch, q).to_vec())
    }
    /// Forward dynamics q̈ = ABA(q, q̇, τ) (rad/s²) under gravity; the state is untouched.
    pub fn aba(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<Vec<f64>, JsError> {
        for (name, x) in [("q", q), ("qd", qd), ("tau", tau)] {
            self.core.check_joint_vector(name, x).map_err(js_error)?;
        }
        Ok(aba(self.core.model(), &mut self.scratch, q, qd, tau).to_vec())
    }
    /// Benchmark hook: runs `algorithm` ("rnea", "crba" or "aba") `iterations` times at the
    /// current state, without copying across the JS boundary, so a caller can time it.
    /// Returns a checksum of the last result (keeps the work from being optimised away).
    pub fn run_algorithm(&mut self, algorithm: &str, iterations: u32) -> Result<f64, JsError> {
        let model = self.core.model();
        let (q, qd) = (self.core.q(), self.core.qd());
        let zeros = vec![0.0; model.nv()];
        let mut sum = 0.0;
        for _ in 0..iterations {
            let out = match algorithm {
                "rnea" => rnea(model, &mut self.scratch, q, qd, &zeros),
                "crba" => crba(model, &mut self.scratch, q),
                "aba" => aba(model, &mut self.scratch, q, qd, &zeros),
                other => return Err(JsError::new(&format!("algorithm must be one of rnea, crba, aba, got '{other}'"))),
            };
            sum = out[0];
        }
        Ok(sum)
    }
    /// Total mechanical energy (J).
    pub fn energy(&mut self) -> f64 {
        self.core.energy()
    }
    /// Hex FNV-1a digest of the exact state bits (time, q, q̇).
    pub fn state_digest(&self) -> String {
        format!("{:016x}", self.core.state_digest())
    }
}

impl Default for Simulation {
    fn default() -> Self {
        Self::new()
    }
}
