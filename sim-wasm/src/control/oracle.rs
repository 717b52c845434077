//! The oracle controller (thesis §3.3): every control tick, for each body part,
//!   1. inverse kinematics (damped least squares) for the joint-space target q* — the head's
//!      egocentric orientation target, a limb's end-effector target (seeded with the last
//!      tick's q*), or the natural posture;
//!   2. desired accelerations by the PD law q̈* = kp(q* − q) + kd(q̇* − q̇)   (eq. 3.12),
//!      kp = 2(1 − γ)/h², kd = 2/h, h = γ = 0.1, q̇* = 0;
//!   3. inverse dynamics (RNEA, gravity included) for the required joint torques, minus the
//!      passive joint and muscle forces and the last step's contact torques (seat, floor);
//!   4. muscle optimisation (`muscle::optimisation`): the least activations producing them,
//!      planned with the muscles' isometric force (the activations are held for a tick);
//!   5. reflex setpoints: the muscle strains at q* (the setpoint method, §3.2.3).
//! It is exact but expensive, generates the motor training data (`synth`) and stays in the
//! product as a baseline the app can switch to.

use super::ik::dls_step;
use super::task::{end_effector_jacobian, head_angles, head_jacobian};
use super::controller::{ControllerKind, CONTROL_RATE_HZ, LIMBS};
pub use super::controller::ORACLE_STEP_LIMIT;
use crate::dynamics::kinematics::forward_kinematics;
use crate::dynamics::rnea::rnea;
use crate::error::{SimError, SimResult};
use crate::muscle::optimisation::{optimal_activations, Activations};
use crate::muscle::set::group_index;
use crate::sim::Simulation;
use crate::spatial::Vec3;

/// Error-reduction rate γ and horizon h of the PD law (thesis: 0.1 and 0.1 s).
pub const GAMMA: f64 = 0.1;
/// Horizon h of the PD law (s).
pub const HORIZON: f64 = 0.1;
/// Proportional gain kp = 2(1 − γ)/h² (1/s²).
pub const KP: f64 = 2.0 * (1.0 - GAMMA) / (HORIZON * HORIZON);
/// Derivative gain kd = 2/h (1/s).
pub const KD: f64 = 2.0 / HORIZON;
/// Largest step limit `set_oracle_step_limit` accepts (rad).
pub const MAX_ORACLE_STEP_LIMIT: f64 = std::f64::consts::PI;
/// Co-activation floor of every controlled muscle (antagonists included), for stiffness.
pub const TONE: f64 = 0.01;
/// Reflex gain s while the oracle controls a group.
pub const ORACLE_REFLEX_GAIN: f64 = 0.2;
/// Largest head target: |θ| ≤ 80°, |φ| ≤ 60° (rad).
pub const HEAD_TARGET_LIMITS: (f64, f64) = (80.0 * std::f64::consts::PI / 180.0, 60.0 * std::f64::consts::PI / 180.0);
const IK_ITERATIONS: usize = 15;
/// End-effector error (m) below which the seeded limb inverse kinematics is accepted.
const IK_SEED_TOLERANCE: f64 = 1e-3;

impl Simulation {
    /// Chooses the controller: "none", "oracle" or "external".
    pub fn set_controller(&mut self, name: &str) -> SimResult<()> {
        let kind = ControllerKind::parse(name).ok_or_else(|| SimError::invalid("controller", format!("'{name}'"), "one of 'none', 'oracle', 'external'"))?;
        self.controller.kind = kind;
        self.controller.steps = 0;
        self.controller.period_steps = ((1.0 / (CONTROL_RATE_HZ * self.dt)).round() as u64).max(1);
        if kind != ControllerKind::Oracle {
            self.muscles.reflex_gain.iter_mut().for_each(|g| *g = 0.0);
        }
        Ok(())
    }

    /// The active controller's name.
    pub fn controller_name(&self) -> &'static str {
        self.controller.kind.name()
    }

    /// Sets the head's egocentric orientation target: θ yaw (+ toward the left), φ pitch (+ up), rad.
    pub fn set_head_target(&mut self, theta: f64, phi: f64) -> SimResult<()> {
        let (tl, pl) = HEAD_TARGET_LIMITS;
        if !(theta.is_finite() && theta.abs() <= tl) {
            return Err(SimError::invalid("head target theta", theta, &format!("a finite angle within ±{tl:.3} rad")));
        }
        if !(phi.is_finite() && phi.abs() <= pl) {
            return Err(SimError::invalid("head target phi", phi, &format!("a finite angle within ±{pl:.3} rad")));
        }
        self.controller.head_target = (theta, phi);
        Ok(())
    }

    /// Sets (Some) or clears (None) a limb's end-effector target (world point, m).
    pub fn set_limb_target(&mut self, limb: &str, target: Option<[f64; 3]>) -> SimResult<()> {
        let k = LIMBS.iter().position(|l| *l == limb).ok_or_else(|| SimError::invalid("limb", format!("'{limb}'"), "one of left_arm, right_arm, left_leg, right_leg"))?;
        if let Some(t) = target {
            if let Some(v) = t.iter().find(|v| !v.is_finite()) {
                return Err(SimError::invalid(&format!("{limb} target"), v, "a finite point (m)"));
            }
        }
        self.controller.limb_targets[k] = target.map(Vec3::from);
        Ok(())
    }

    /// Restricts the oracle to the given muscle groups (the others keep their activations).
    pub fn set_oracle_groups(&mut self, groups: &[&str]) -> SimResult<()> {
        let mut mask = [false; 5];
        for g in groups {
            let k = group_index(g)?;
            mask[k] = true;
        }
        self.controller.groups = mask;
        Ok(())
    }

    /// Sets the largest joint-space error (rad, in (0, π]) the oracle's PD law acts on per
    /// tick for one muscle group (a limb or "neck"): the group's pace (ORACLE_STEP_LIMIT by default).
    /// `reset` keeps it, as it keeps the targets.
    pub fn set_oracle_step_limit(&mut self, group: &str, rad: f64) -> SimResult<()> {
        let k = group_index(group)?;
        if !(rad.is_finite() && rad > 0.0 && rad <= MAX_ORACLE_STEP_LIMIT) {
            return Err(SimError::invalid(&format!("{group} step limit"), rad, &format!("a finite angle in (0, {MAX_ORACLE_STEP_LIMIT:.4}] rad")));
        }
        self.controller.step_limit[k] = rad;
        Ok(())
    }

    /// A muscle group's oracle step limit (rad).
    pub fn oracle_step_limit(&self, group: &str) -> SimResult<f64> {
        let k = group_index(group)?;
        Ok(self.controller.step_limit[k])
    }

    /// The head's current egocentric orientation (θ yaw, φ pitch), rad.
    pub fn head_orientation(&mut self) -> (f64, f64) {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let (t, p, _) = head_angles(&self.data, self.skull());
        (t, p)
    }

    pub(crate) fn skull(&self) -> usize {
        self.model.eyes.first().map(|e| e.body).unwrap_or(self.model.nv() - 1)
    }

    /// The joints moved by a muscle group's muscles, root first.
    pub fn group_joints(&self, group: &str) -> SimResult<Vec<usize>> {
        let mut joints: Vec<usize> = self.muscle_group(group)?.iter().flat_map(|&i| self.muscles.paths[i].joints.clone()).collect();
        joints.sort_unstable();
        joints.dedup();
        Ok(joints)
    }

    /// Joint-space target for the head orientation (θ, φ) with level roll, by damped least
    /// squares from the current pose over the neck joints (rad, len nv).
    pub fn head_ik(&mut self, theta: f64, phi: f64) -> SimResult<Vec<f64>> {
        let joints = self.group_joints("neck")?;
        let skull = self.skull();
        let n = self.nv();
        let mut q = self.q.clone();
        let (mut rows, mut wa, mut wl) = ([vec![0.0; n], vec![0.0; n], vec![0.0; n]], vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
        for _ in 0..IK_ITERATIONS {
            forward_kinematics(&self.model, &mut self.data, &q);
            let (t, p, roll) = head_angles(&self.data, skull);
            let e = [theta - t, phi - p, -roll];
            if e.iter().all(|x| x.abs() < 1e-6) {
                break;
            }
            head_jacobian(&self.model, &self.data, skull, &mut rows, &mut wa, &mut wl);
            let dq = dls_step(&joints, &rows, &e, &q, &self.natural_q);
            self.apply_clamped(&joints, &dq, &mut q);
        }
        Ok(q)
    }

    /// Joint-space target bringing `limb`'s end effector to `target` (world, m), by damped
    /// least squares from the current pose.
    pub fn limb_ik(&mut self, limb: &str, target: [f64; 3]) -> SimResult<Vec<f64>> {
        let q = self.q.clone();
        Ok(self.limb_ik_from(limb, target, q)?.0)
    }

    /// Damped least squares for `limb` from the pose `q` (len nv): the joint-space target and
    /// its remaining end-effector error (m).
    fn limb_ik_from(&mut self, limb: &str, target: [f64; 3], mut q: Vec<f64>) -> SimResult<(Vec<f64>, f64)> {
        let joints = self.group_joints(limb)?;
        let e = self.model.end_effector(limb).ok_or_else(|| SimError::invalid("limb", format!("'{limb}'"), "a limb with an end effector"))?;
        let (body, point) = (e.body, e.point);
        let n = self.nv();
        let goal = Vec3::from(target);
        let (mut rows, mut scratch) = ([vec![0.0; n], vec![0.0; n], vec![0.0; n]], vec![Vec3::zeros(); n]);
        let mut error = f64::INFINITY;
        for _ in 0..IK_ITERATIONS * 2 {
            forward_kinematics(&self.model, &mut self.data, &q);
            let p = end_effector_jacobian(&self.model, &self.data, body, &point, &mut rows, &mut scratch);
            let err = goal - p;
            error = err.norm();
            if error < 1e-5 {
                break;
            }
            let dq = dls_step(&joints, &rows, err.as_slice(), &q, &self.natural_q);
            self.apply_clamped(&joints, &dq, &mut q);
        }
        Ok((q, error))
    }

    /// The oracle's limb target: inverse kinematics seeded with the last tick's solution, so
    /// successive ticks pursue one configuration of the redundant limb instead of flipping
    /// between solutions found from the moving pose; from the current pose on the first tick,
    /// or when the seeded solve ends farther than `IK_SEED_TOLERANCE` from the target.
    fn limb_ik_seeded(&mut self, limb: &str, target: [f64; 3]) -> SimResult<Vec<f64>> {
        let g = crate::muscle::GROUPS.iter().position(|x| *x == limb).expect("limb is a group");
        let current = self.q.clone();
        if self.controller.q_target_set[g] {
            let mut seed = current.clone();
            for j in self.group_joints(limb)? {
                seed[j] = self.controller.q_target[j];
            }
            let (q, error) = self.limb_ik_from(limb, target, seed)?;
            if error <= IK_SEED_TOLERANCE {
                return Ok(q);
            }
            let (fresh, fresh_error) = self.limb_ik_from(limb, target, current)?;
            return Ok(if fresh_error < error { fresh } else { q });
        }
        Ok(self.limb_ik_from(limb, target, current)?.0)
    }

    fn apply_clamped(&self, joints: &[usize], dq: &[f64], q: &mut [f64]) {
        for (&j, d) in joints.iter().zip(dq) {
            let s = &self.model.bodies[j].spring;
            q[j] = (q[j] + d).clamp(s.lower, s.upper);
        }
    }

    /// Steps 2–4 of the oracle for one muscle group toward the joint-space target `q_target`
    /// (len nv): the desired activations of the group's muscles (in group order) and the
    /// torque residual. Does not change the state.
    pub fn oracle_activations(&mut self, group: &str, q_target: &[f64]) -> SimResult<Activations> {
        let muscles = self.muscle_group(group)?;
        let joints = self.group_joints(group)?;
        let n = self.nv();
        let mut qdd = vec![0.0; n];
        let g = crate::muscle::GROUPS.iter().position(|x| *x == group).expect("a muscle group");
        let limit = self.controller.step_limit[g];
        for &j in &joints {
            // The target is approached at most the group's step limit ahead (a moving
            // setpoint), so far targets do not demand accelerations the muscles cannot give.
            let error = (q_target[j] - self.q[j]).clamp(-limit, limit);
            qdd[j] = KP * error - KD * self.qd[j];
        }
        let tau = rnea(&self.model, &mut self.data, &self.q, &self.qd, &qdd).to_vec();
        forward_kinematics(&self.model, &mut self.data, &self.q);
        self.muscles.update_geometry(&self.model, &self.data, &self.qd);
        let (rows, cols) = (joints.len(), muscles.len());
        // Passive joint torques and the seat/floor contact torques of the last step help.
        let mut required: Vec<f64> = joints.iter().map(|&j| tau[j] - self.model.bodies[j].spring.torque(self.q[j], self.qd[j]).0 - self.data.contact_torque[j]).collect();
        let mut a = vec![0.0; rows * cols];
        for (c, &i) in muscles.iter().enumerate() {
            let p = &self.muscles.params[i];
            let (l, v) = (self.muscles.length[i], self.muscles.velocity[i]);
            // The activations are held for a whole control period, over which the speeds
            // change: planning with the force-velocity factor F_v of this instant would boost
            // the shortening muscles, whose force then overshoots as they slow down — a
            // sustained oscillation of light segments such as the foot about its long axis.
            // So the plan uses the isometric force a·F_l, and F_v acts as intrinsic damping.
            let (active, passive) = (p.force_length(l), p.passive(l, v));
            for (&j, &arm) in self.muscles.paths[i].joints.iter().zip(&self.muscles.moment_arms[i]) {
                let r = joints.binary_search(&j).expect("group joint");
                a[r * cols + c] = arm * active;
                required[r] -= arm * passive;
            }
        }
        optimal_activations(&a, rows, cols, &required, TONE)
    }

    /// The joint-space target the oracle pursues for a group at the current state.
    pub fn oracle_target(&mut self, group: &str) -> SimResult<Vec<f64>> {
        match group {
            "neck" => {
                let (t, p) = self.controller.head_target;
                self.head_ik(t, p)
            }
            limb => {
                let k = LIMBS.iter().position(|l| *l == limb).ok_or_else(|| SimError::invalid("muscle group", format!("'{limb}'"), "a muscle group"))?;
                match self.controller.limb_targets[k] {
                    Some(t) => self.limb_ik_seeded(limb, t.into()),
                    None => {
                        let mut q = self.q.clone();
                        for j in self.group_joints(limb)? {
                            q[j] = self.natural_q[j];
                        }
                        Ok(q)
                    }
                }
            }
        }
    }

    /// Applies an oracle result to a group: voluntary activations and reflex setpoints at q*.
    pub fn apply_group_activations(&mut self, group: &str, activations: &[f64], q_target: &[f64]) -> SimResult<()> {
        let muscles = self.muscle_group(group)?;
        forward_kinematics(&self.model, &mut self.data, q_target);
        for (c, &i) in muscles.iter().enumerate() {
            let p = &self.muscles.params[i];
            let l = self.muscles.paths[i].length(&self.data);
            self.muscles.excitation[i] = activations[c];
            self.muscles.setpoint_strain[i] = (l - p.rest_length) / p.rest_length;
            self.muscles.setpoint_rate[i] = 0.0;
            self.muscles.reflex_gain[i] = ORACLE_REFLEX_GAIN;
        }
        self.remember_target(group, q_target)
    }

    /// The oracle's activations with its reflex sampled at the tick: per muscle of `group`,
    /// a = clamp(a_f + s·(kp_r(e − e_d) + kd_r·sat(ė)), 0, 1) (eq. 3.8, `muscle::reflex`), a_f
    /// the group's `activations`, e and ė the strain and strain rate at the current state, e_d
    /// the strain at `q_target`, s = ORACLE_REFLEX_GAIN. Held for the tick with no reflex, it
    /// is what a network (which gives activations at the tick and has no q*) can give; the
    /// reflex's pull toward q* is what makes the oracle fast on a long move (synth.rs header).
    /// Does not change the state.
    pub fn held_reflex_activations(&mut self, group: &str, activations: &[f64], q_target: &[f64]) -> SimResult<Vec<f64>> {
        let muscles = self.muscle_group(group)?;
        if activations.len() != muscles.len() || q_target.len() != self.q.len() {
            return Err(SimError::invalid("held reflex input", format!("{} activations, q of {}", activations.len(), q_target.len()), &format!("{} activations, q of {}", muscles.len(), self.q.len())));
        }
        let set = &self.muscles;
        let mut arms = Vec::new();
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let now: Vec<(f64, f64)> = muscles
            .iter()
            .map(|&i| {
                let path = &set.paths[i];
                arms.resize(path.joints.len(), 0.0);
                let l = path.length_and_moment_arms(&self.model, &self.data, &mut arms);
                (l, path.speed(&arms, &self.qd))
            })
            .collect();
        forward_kinematics(&self.model, &mut self.data, q_target);
        let held = muscles
            .iter()
            .zip(activations)
            .zip(&now)
            .map(|((&i, &a), &(l, ldot))| {
                let l0 = set.params[i].rest_length;
                let e_d = (set.paths[i].length(&self.data) - l0) / l0;
                crate::muscle::reflex::activation(a, ORACLE_REFLEX_GAIN, (l - l0) / l0, ldot / l0, e_d, 0.0)
            })
            .collect();
        forward_kinematics(&self.model, &mut self.data, &self.q); // leave the workspace at the state
        Ok(held)
    }

    /// Keeps q* of a group's joints: the next tick's limb IK starts from it (`limb_ik_seeded`).
    pub(crate) fn remember_target(&mut self, group: &str, q_target: &[f64]) -> SimResult<()> {
        for j in self.group_joints(group)? {
            self.controller.q_target[j] = q_target[j];
        }
        let g = crate::muscle::GROUPS.iter().position(|x| *x == group).expect("group exists");
        self.controller.q_target_set[g] = true;
        Ok(())
    }

    /// One oracle tick for every muscle group (called by `step` every `period_steps`).
    pub(crate) fn oracle_tick(&mut self) {
        for (g, group) in crate::muscle::GROUPS.iter().enumerate() {
            if !self.controller.groups[g] {
                continue;
            }
            let result = self.oracle_target(group).and_then(|q_target| {
                let solution = self.oracle_activations(group, &q_target)?;
                self.apply_group_activations(group, &solution.a, &q_target)
            });
            if let Err(e) = result {
                self.controller.last_error = Some(e.message);
            }
        }
    }
}

