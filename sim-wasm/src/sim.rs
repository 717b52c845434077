//! `Simulation`: the stepped state of the human, with input validation and the divergence
//! guard. The wasm and Python bindings are thin wrappers over this type.

use crate::body::skeleton::{seated_human, Skeleton};
use crate::dynamics::energy::mechanical_energy;
use crate::dynamics::implicit_euler::{self, StepWork};
use crate::dynamics::kinematics::forward_kinematics;
use crate::dynamics::{Data, Model};
use crate::error::{SimError, SimResult};
use crate::muscle::{Muscles, DEFAULT_MUSCLES_JSON, GROUPS};
use crate::retina::Vision;
use crate::world::BallDynamics;

/// Default physics step (s).
pub const DEFAULT_DT: f64 = 0.001;
/// Largest accepted physics step (s); beyond it the explicit gravity/Coriolis terms lose accuracy.
pub const MAX_DT: f64 = 0.01;
/// Most steps accepted in one `step` call.
pub const MAX_STEPS_PER_CALL: u64 = 1_000_000;
/// Largest |q| (rad) `set_q` accepts: one turn. Every joint's range of motion is far inside it,
/// and beyond it the limit springs' torques grow without bound (to ∞ near f64::MAX).
pub const MAX_JOINT_ANGLE: f64 = std::f64::consts::TAU;
/// Reflex gain s used by `hold_pose` around the held pose.
pub const HOLD_REFLEX_GAIN: f64 = 1.0;
/// A joint speed above this (rad/s) counts as divergence.
pub const MAX_JOINT_SPEED: f64 = 500.0;

/// The simulated human and its state.
#[derive(Clone, Debug)]
pub struct Simulation {
    pub(crate) model: Model,
    pub(crate) data: Data,
    work: StepWork,
    initial_q: Vec<f64>,
    pub(crate) natural_q: Vec<f64>,
    pub(crate) muscles: Muscles,
    pub(crate) controller: crate::control::Controller,
    pub(crate) q: Vec<f64>,
    pub(crate) qd: Vec<f64>,
    tau: Vec<f64>,
    good_q: Vec<f64>,
    good_qd: Vec<f64>,
    pub(crate) time: f64,
    pub(crate) dt: f64,
    pub(crate) warnings: Vec<String>,
    /// Eyes, retinas, ball and room (`crate::retina::vision`); never read by the dynamics.
    pub(crate) vision: Vision,
    /// The ball's contacts, events and body-impulse workspace (`world::ball_data`; stepped by `world::ball_dynamics`).
    pub(crate) ball_dynamics: BallDynamics,
}

impl Default for Simulation {
    fn default() -> Self {
        Self::new()
    }
}

impl Simulation {
    /// The seated human in its starting pose with the default muscle set, dt = 1 ms.
    pub fn new() -> Self {
        let mut sim = Self::from_skeleton(seated_human());
        sim.load_muscles(DEFAULT_MUSCLES_JSON).expect("the default muscle file is valid");
        sim
    }

    /// A simulation of any skeleton, without muscles (tests use small chains).
    pub fn from_skeleton(skeleton: Skeleton) -> Self {
        let Skeleton { model, initial_q, natural_q } = skeleton;
        let n = model.nv();
        assert_eq!(initial_q.len(), n, "initial pose length");
        Self {
            data: Data::new(&model),
            work: StepWork::new(&model),
            q: initial_q.clone(),
            qd: vec![0.0; n],
            tau: vec![0.0; n],
            good_q: initial_q.clone(),
            good_qd: vec![0.0; n],
            initial_q,
            natural_q,
            muscles: Muscles::none(),
            controller: crate::control::Controller::new(n),
            vision: Vision::new(model.eyes.len(), 0),
            ball_dynamics: BallDynamics::new(&model),
            model,
            time: 0.0,
            dt: DEFAULT_DT,
            warnings: Vec::new(),
        }
    }

    /// The articulated model.
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// Number of degrees of freedom (nq = nv).
    pub fn nv(&self) -> usize {
        self.model.nv()
    }
    /// Physics step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Joint angles (rad), len nv.
    pub fn q(&self) -> &[f64] {
        &self.q
    }
    /// Joint velocities (rad/s), len nv.
    pub fn qd(&self) -> &[f64] {
        &self.qd
    }
    /// Warnings raised so far (divergence resets), oldest first.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
    /// The natural (relaxed seated) pose, where muscle rest lengths are measured (rad).
    pub fn natural_q(&self) -> &[f64] {
        &self.natural_q
    }
    /// Joint names in q order.
    pub fn joint_names(&self) -> Vec<String> {
        self.model.bodies.iter().map(|b| b.joint_name.clone()).collect()
    }

    /// Sets the physics step (s): finite, in (0, `MAX_DT`].
    pub fn set_dt(&mut self, dt: f64) -> SimResult<()> {
        if !(dt.is_finite() && dt > 0.0 && dt <= MAX_DT) {
            return Err(SimError::invalid("dt", dt, &format!("a finite number of seconds in (0, {MAX_DT}]")));
        }
        self.dt = dt;
        Ok(())
    }

    /// Sets the joint angles (rad, len nv, finite); velocities are kept.
    pub fn set_q(&mut self, q: &[f64]) -> SimResult<()> {
        self.check_joint_vector("q", q)?;
        if let Some((i, v)) = q.iter().enumerate().find(|(_, v)| v.abs() > MAX_JOINT_ANGLE) {
            return Err(SimError::invalid(&format!("q[{i}]"), v, &format!("an angle within ±{MAX_JOINT_ANGLE:.4} rad (one turn)")));
        }
        self.q.copy_from_slice(q);
        self.good_q.copy_from_slice(q);
        Ok(())
    }

    /// Sets the joint velocities (rad/s, len nv, finite).
    pub fn set_qd(&mut self, qd: &[f64]) -> SimResult<()> {
        self.check_joint_vector("qd", qd)?;
        self.qd.copy_from_slice(qd);
        self.good_qd.copy_from_slice(qd);
        Ok(())
    }

    /// Sets the applied joint torques (N·m, len nv, finite), held until changed.
    pub fn set_joint_torques(&mut self, tau: &[f64]) -> SimResult<()> {
        self.check_joint_vector("tau", tau)?;
        self.tau.copy_from_slice(tau);
        Ok(())
    }

    /// Checks that `x` (called `name` in messages) has length nv and only finite entries.
    pub fn check_joint_vector(&self, name: &str, x: &[f64]) -> SimResult<()> {
        if x.len() != self.nv() {
            return Err(SimError::invalid(&format!("{name} length"), x.len(), &format!("nv = {}", self.nv())));
        }
        if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SimError::invalid(&format!("{name}[{i}]"), v, "finite"));
        }
        Ok(())
    }

    /// Validates a step count given as a float (JavaScript numbers): an integer in 1..=`MAX_STEPS_PER_CALL`.
    pub fn steps_from_f64(n: f64) -> SimResult<u64> {
        if n.is_finite() && n.fract() == 0.0 && n >= 1.0 && n <= MAX_STEPS_PER_CALL as f64 {
            Ok(n as u64)
        } else {
            Err(SimError::invalid("step: n", n, &format!("an integer in 1..={MAX_STEPS_PER_CALL}")))
        }
    }

    /// Advances `n` physics steps (1 ≤ n ≤ `MAX_STEPS_PER_CALL`): the body, then the ball and
    /// its contacts with the body (`world::ball_dynamics`). A step that produces a
    /// non-finite or runaway state is undone: the last good pose is restored at rest and a
    /// warning is recorded.
    pub fn step(&mut self, n: u64) -> SimResult<()> {
        if n == 0 || n > MAX_STEPS_PER_CALL {
            return Err(SimError::invalid("step: n", n, &format!("an integer in 1..={MAX_STEPS_PER_CALL}")));
        }
        for _ in 0..n {
            if self.controller.kind == crate::control::ControllerKind::Oracle {
                if self.controller.steps % self.controller.period_steps == 0 {
                    self.oracle_tick();
                }
                self.controller.steps += 1;
            }
            let result = implicit_euler::step(
                &self.model,
                &mut self.data,
                &mut self.work,
                &mut self.q,
                &mut self.qd,
                &self.tau,
                Some(&mut self.muscles),
                self.dt,
            );
            self.time += self.dt;
            self.vision.advance(self.dt);
            // The ball after the body: its impulses on the body go into q̇ before the health check.
            self.step_ball();
            let healthy = result.is_ok()
                && self.q.iter().all(|x| x.is_finite())
                && self.qd.iter().all(|x| x.is_finite() && x.abs() < MAX_JOINT_SPEED);
            if healthy {
                self.good_q.copy_from_slice(&self.q);
                self.good_qd.copy_from_slice(&self.qd);
            } else {
                self.recover(result.err());
            }
        }
        Ok(())
    }

    fn recover(&mut self, bad_pivot: Option<usize>) {
        let cause = match bad_pivot {
            Some(i) => format!("system matrix not positive definite at joint {}", self.model.bodies[i].joint_name),
            None => "non-finite or runaway joint velocity".to_string(),
        };
        self.warnings.push(format!("diverged at t = {:.4} s ({cause}); restored the last good pose at rest", self.time));
        self.q.copy_from_slice(&self.good_q);
        self.qd.iter_mut().for_each(|v| *v = 0.0);
        self.good_qd.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Replaces the muscle set with the one described by `json` (format of
    /// `muscle::set`); on a malformed file the error names the muscle and field and the
    /// current set is kept. Activations start at 0.
    pub fn load_muscles(&mut self, json: &str) -> SimResult<()> {
        self.muscles = Muscles::from_json(json, &self.model, &self.natural_q)?;
        self.refresh_muscles();
        Ok(())
    }

    /// The muscles (definitions, state and last evaluation).
    pub fn muscles(&self) -> &Muscles {
        &self.muscles
    }

    /// Muscle names, in activation order.
    pub fn muscle_names(&self) -> Vec<String> {
        self.muscles.defs.iter().map(|d| d.name.clone()).collect()
    }

    /// Muscle indices per group (neck, left_arm, right_arm, left_leg, right_leg).
    pub fn muscle_groups(&self) -> Vec<(&'static str, Vec<usize>)> {
        GROUPS.iter().enumerate().map(|(g, name)| (*name, (0..self.muscles.len()).filter(|&i| self.muscles.defs[i].group == g).collect())).collect()
    }

    /// Voluntary activations a_f (len = number of muscles), as set.
    pub fn activations(&self) -> &[f64] {
        &self.muscles.excitation
    }

    /// Sets the voluntary activations, clipped to [0, 1]; NaN or a wrong length is rejected.
    pub fn set_activations(&mut self, a: &[f64]) -> SimResult<()> {
        self.muscles.set_excitation(a)
    }

    /// Sets the reflex gain s (≥ 0, finite; 0 turns the reflex off) of every muscle and takes
    /// the current strains as the reflex setpoint (the setpoint method, thesis §3.2.3).
    pub fn set_reflex(&mut self, gain: f64) -> SimResult<()> {
        let all: Vec<usize> = (0..self.muscles.len()).collect();
        self.set_reflex_for(&all, gain)
    }

    fn set_reflex_for(&mut self, muscles: &[usize], gain: f64) -> SimResult<()> {
        if !(gain.is_finite() && gain >= 0.0) {
            return Err(SimError::invalid("reflex gain", gain, "a finite number ≥ 0"));
        }
        self.refresh_muscles();
        let m = &mut self.muscles;
        for &i in muscles {
            let l0 = m.params[i].rest_length;
            m.reflex_gain[i] = gain;
            m.setpoint_strain[i] = (m.length[i] - l0) / l0;
            m.setpoint_rate[i] = 0.0;
        }
        Ok(())
    }

    /// Indices of the muscles of `group` (neck, left_arm, right_arm, left_leg, right_leg).
    pub fn muscle_group(&self, group: &str) -> SimResult<Vec<usize>> {
        let g = crate::muscle::set::group_index(group)?;
        Ok((0..self.muscles.len()).filter(|&i| self.muscles.defs[i].group == g).collect())
    }

    /// Switches a muscle group on or off. Off forces its activations (reflex included) to 0,
    /// as in the deactivation experiments of thesis §5.1.1; on restores what was set.
    pub fn set_group_active(&mut self, group: &str, active: bool) -> SimResult<()> {
        for i in self.muscle_group(group)? {
            self.muscles.deactivated[i] = !active;
        }
        Ok(())
    }

    /// A static holding pattern for `group` at the current pose: the least activations (QP,
    /// `muscle::optimisation`) whose forces, with the passive muscle forces and joint springs,
    /// balance gravity on the group's joints; sets them as the group's activations with a
    /// reflex (gain `HOLD_REFLEX_GAIN`) around the current pose for stability. Returns the
    /// largest torque residual (N·m).
    pub fn hold_pose(&mut self, group: &str) -> SimResult<f64> {
        let muscles = self.muscle_group(group)?;
        self.refresh_muscles();
        let zeros = vec![0.0; self.nv()];
        let gravity = crate::dynamics::rnea::rnea(&self.model, &mut self.data, &self.q, &zeros, &zeros).to_vec();
        let mut joints: Vec<usize> = muscles.iter().flat_map(|&i| self.muscles.paths[i].joints.clone()).collect();
        joints.sort_unstable();
        joints.dedup();
        let (rows, cols) = (joints.len(), muscles.len());
        let mut a = vec![0.0; rows * cols];
        let mut tau: Vec<f64> = joints.iter().map(|&j| gravity[j] - self.model.bodies[j].spring.torque(self.q[j], 0.0).0).collect();
        for (c, &i) in muscles.iter().enumerate() {
            let p = &self.muscles.params[i];
            let l = self.muscles.length[i];
            let f_passive = p.passive(l, 0.0);
            let f_active = p.force_length(l);
            for (&j, &arm) in self.muscles.paths[i].joints.iter().zip(&self.muscles.moment_arms[i]) {
                let r = joints.binary_search(&j).expect("joint listed");
                a[r * cols + c] = arm * f_active;
                tau[r] -= arm * f_passive;
            }
        }
        let solution = crate::muscle::optimisation::optimal_activations(&a, rows, cols, &tau, 0.0)?;
        let residual = solution.residual;
        for (c, &i) in muscles.iter().enumerate() {
            self.muscles.excitation[i] = solution.a[c];
            self.muscles.deactivated[i] = false;
        }
        self.set_reflex_for(&muscles, HOLD_REFLEX_GAIN)?;
        Ok(residual.iter().fold(0.0, |m: f64, r| m.max(r.abs())))
    }

    /// Recomputes muscle lengths, speeds and moment arms at the current state.
    pub(crate) fn refresh_muscles(&mut self) {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        self.muscles.update_geometry(&self.model, &self.data, &self.qd);
    }

    /// Muscle lengths (m) at the current pose.
    pub fn muscle_lengths(&mut self) -> Vec<f64> {
        self.refresh_muscles();
        self.muscles.length.clone()
    }

    /// Moment arms P = −∂l/∂q at the current pose: row-major (muscles × nv), m.
    pub fn moment_arms(&mut self) -> Vec<f64> {
        self.refresh_muscles();
        self.muscles.moment_arm_matrix(self.nv())
    }

    /// World positions (m) of every muscle path point, 3 per point, muscles in order.
    pub fn muscle_path_points(&mut self) -> Vec<f64> {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let mut out = Vec::new();
        for path in &self.muscles.paths {
            for k in 0..path.points.len() {
                out.extend_from_slice(path.world_point(&self.data, k).as_slice());
            }
        }
        out
    }

    /// Back to the starting pose at rest, time 0; warnings are kept.
    pub fn reset(&mut self) {
        self.q.copy_from_slice(&self.initial_q);
        self.qd.iter_mut().for_each(|v| *v = 0.0);
        self.good_q.copy_from_slice(&self.initial_q);
        self.good_qd.iter_mut().for_each(|v| *v = 0.0);
        self.tau.iter_mut().for_each(|v| *v = 0.0);
        self.time = 0.0;
        self.data.active_contacts = 0;
        // The oracle's first tick reads the last step's contact torques: a reset must not
        // carry them over, or two runs from reset() differ.
        self.data.contact_torque.iter_mut().for_each(|t| *t = 0.0);
        // Likewise the oracle's tick phase and its inverse-kinematics seeds (the targets the
        // user set are kept, as are activations and reflex settings).
        self.controller.steps = 0;
        self.controller.q_target_set = [false; 5];
        self.refresh_muscles();
        self.vision.reset();
        self.ball_dynamics.reset();
    }

    /// Total mechanical energy (J): kinetic + gravitational + joint-spring potential.
    pub fn energy(&mut self) -> f64 {
        mechanical_energy(&self.model, &mut self.data, &self.q, &self.qd)
    }

    /// Names of the limbs with end effectors (`control::LIMBS`).
    pub const LIMBS: [&'static str; 4] = crate::control::LIMBS;

    /// World position (m) of `limb`'s end effector (palm centre or ball of the foot).
    pub fn end_effector(&mut self, limb: &str) -> SimResult<[f64; 3]> {
        let e = self
            .model
            .end_effector(limb)
            .ok_or_else(|| SimError::invalid("limb", format!("'{limb}'"), "one of left_arm, right_arm, left_leg, right_leg"))?;
        let (body, point) = (e.body, e.point);
        forward_kinematics(&self.model, &mut self.data, &self.q);
        Ok(self.data.x_world[body].inv_apply_point(&point).into())
    }

    /// World centres (m) of the eyes, in `model().eyes` order.
    pub fn eye_centers(&mut self) -> Vec<[f64; 3]> {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        self.model.eyes.iter().map(|e| self.data.x_world[e.body].inv_apply_point(&e.center).into()).collect()
    }

    /// Contact points touching a support after the last step.
    pub fn active_contacts(&self) -> usize {
        self.data.active_contacts
    }

    /// Largest joint speed |q̇| (rad/s): a measure of how settled the body is.
    pub fn max_joint_speed(&self) -> f64 {
        self.qd.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Writes each body's world pose into `out` (len 7·nv): position (m) then the rotation
    /// body → world as a unit quaternion (x, y, z, w).
    pub fn body_poses(&mut self, out: &mut [f64]) {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        for (i, x) in self.data.x_world.iter().enumerate() {
            let rot = nalgebra::Rotation3::from_matrix_unchecked(x.rot.transpose());
            let quat = nalgebra::UnitQuaternion::from_rotation_matrix(&rot);
            let o = &mut out[7 * i..7 * i + 7];
            o[..3].copy_from_slice(x.trans.as_slice());
            o[3..].copy_from_slice(&[quat.i, quat.j, quat.k, quat.w]);
        }
    }

    /// A 64-bit FNV-1a digest of the exact bits of (time, q, q̇): equal digests mean
    /// bit-identical states (determinism across native and wasm).
    pub fn state_digest(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let words = std::iter::once(self.time).chain(self.q.iter().copied()).chain(self.qd.iter().copied());
        for x in words {
            for byte in x.to_bits().to_le_bytes() {
                h ^= byte as u64;
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        h
    }
}
