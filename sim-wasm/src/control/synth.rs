//! Training-data synthesis for the motor networks (thesis §3.3, eq. 3.11): the oracle drives
//! one body part toward random targets along trajectories, and every control tick yields one
//! pair — input [e, a_c, q_g, q̇_g] (the task error, the current activations and the group's
//! proprioception, `Simulation::proprioception`), output Δa = a_d − a_c.
//!
//! **Proprioception in the input.** The thesis's input is [e, a_c]; the oracle's a_d also
//! depends on the pose and its speed (its PD law), so without q_g and q̇_g the pairs do not
//! determine Δa.
//!
//! **Applied as the DNN applies them.** The oracle's activations go to the muscles through
//! `set_group_voluntary` with `DNN_REFLEX_GAIN` (no reflex), not through the oracle's reflex
//! setpoints at its q*: the DNN has no q*, and a pull that is in the data's dynamics but absent
//! under the DNN leaves the nets short of the target. For the limbs the reflex is sampled at
//! the tick instead: the recorded and applied activations are `held_reflex_activations` — a_f
//! plus the reflex term toward q* at the tick's state, held for the tick — which a network can
//! give, and which keeps the oracle fast enough for a cannon ball. The neck's data keep a_f
//! alone: its target moves slowly.
//!
//! **Targets and episodes.** Targets are drawn over the visual field (head: `HEAD_RANGE_DEG`)
//! or the comfortable reachable workspace (limbs: forward kinematics of random joint angles
//! inside `ARM_RANGES_DEG` / `LEG_RANGES_DEG`, kept if the limb can statically hold the pose and
//! the poses on the way to it from rest). Every `EPISODE_TARGETS` targets the part restarts
//! from a perturbed pose with random activations, so the data cover varied states.
//!
//! **Reproducibility.** Natively the work is split into fixed chunks run on all cores; the
//! chunking, not the thread count, fixes the random streams, so a dataset depends only on
//! (n, seed). A tick whose oracle fails (the muscle QP not converging, no reachable target
//! found) ends its episode: the pairs before it stand, nothing is recorded for it, and a new
//! episode starts from the same random stream, so one hard state never aborts a long
//! synthesis. More than `MAX_FAILED_EPISODES_PER_CHUNK` such failures in one chunk is an error.
//!
//! **DAgger** (Ross, Gordon & Bagnell 2011; `synth_dagger`): a net trained on the oracle's
//! trajectories meets states the oracle never visits — its own small errors add up — and
//! there it has no data. `synth_dagger` runs the same episodes with the network driving the
//! group (`MotorPolicy`; blend β·oracle + (1 − β)·network) and records at every tick the
//! oracle's answer for the state the network reached; training on the union teaches the
//! corrections.
//!
//! The measurements behind these choices are in docs/journal/simulator-notes.md.

use super::policy::MotorPolicy;
use super::sensorimotor::DNN_REFLEX_GAIN;
use super::controller::{ControllerKind, CONTROL_RATE_HZ, LIMBS};
use crate::error::{SimError, SimResult};
use crate::retina::layout::SplitMix64;
use crate::sim::Simulation;

/// Control ticks spent on each target (at 50 Hz: 0.4 s).
pub const TICKS_PER_TARGET: usize = 20;
/// Targets per episode before the part restarts from a perturbed pose.
pub const EPISODE_TARGETS: usize = 4;
/// Samples per chunk of work (the unit of parallelism and of the random streams).
pub const CHUNK: usize = 200;
/// Failed oracle ticks tolerated per chunk (each ends its episode) before synthesis fails.
pub const MAX_FAILED_EPISODES_PER_CHUNK: usize = 20;
/// Head targets: |yaw| ≤ 45°, |pitch| ≤ 35° (deg).
pub const HEAD_RANGE_DEG: (f64, f64) = (45.0, 35.0);
/// Comfortable arm ranges (deg) in joint order: shoulder flexion, abduction, rotation, elbow,
/// pronation, wrist flexion, deviation.
pub const ARM_RANGES_DEG: [(f64, f64); 7] = [(0.0, 110.0), (0.0, 60.0), (-30.0, 30.0), (20.0, 110.0), (0.0, 90.0), (-20.0, 20.0), (-10.0, 10.0)];
/// Comfortable leg ranges (deg): hip flexion, abduction, rotation, knee, dorsiflexion, inversion.
pub const LEG_RANGES_DEG: [(f64, f64); 6] = [(92.0, 112.0), (-10.0, 15.0), (-15.0, 15.0), (40.0, 100.0), (-20.0, 10.0), (-10.0, 10.0)];

/// The comfortable joint ranges of `limb` (deg, in `group_joints` order): an arm's or a leg's.
pub fn comfortable_ranges(limb: &str) -> &'static [(f64, f64)] {
    if limb.ends_with("arm") { &ARM_RANGES_DEG } else { &LEG_RANGES_DEG }
}

/// Largest static torque residual (N·m) for a limb target to count as reachable.
pub const HOLDABLE_RESIDUAL: f64 = 0.5;
/// Poses checked for holdability on the way from the natural posture to a limb target (the
/// target included).
pub const PATH_CHECKS: usize = 8;
/// Lowest foot target above the floor (m): the ball of the foot clear of it.
pub const MIN_FOOT_HEIGHT: f64 = 0.08;

/// A motor training set: row-major inputs (n × input_dim) and outputs (n × output_dim).
#[derive(Clone, Debug, Default)]
pub struct MotorSamples {
    /// Rows [e, a_c, q_g, q̇_g].
    pub inputs: Vec<f32>,
    /// Rows Δa = a_d − a_c.
    pub outputs: Vec<f32>,
    /// 2 + m + 2·j (neck) or 3 + m + 2·j (limbs), j the group's joint count.
    pub input_dim: usize,
    /// m, the group's muscle count.
    pub output_dim: usize,
}

fn uniform(rng: &mut SplitMix64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.uniform()
}

/// A random head target (θ, φ) over the visual field (rad).
pub fn sample_head_target(rng: &mut SplitMix64) -> (f64, f64) {
    let (y, p) = HEAD_RANGE_DEG;
    (uniform(rng, -y, y).to_radians(), uniform(rng, -p, p).to_radians())
}

impl Simulation {
    /// A random reachable target for `limb` (world, m): the end effector at random joint
    /// angles q_s inside the comfortable ranges, kept only if the limb can get there and stay:
    /// the static muscle optimisation leaves at most `HOLDABLE_RESIDUAL` N·m at q_s and at
    /// `PATH_CHECKS` − 1 evenly spaced poses on the joint-space line from the natural posture
    /// to q_s (a quasi-static route from rest exists; the muscles' holdable set is not convex,
    /// so a holdable pose may lie beyond poses the limb cannot hold), by the muscles alone (no
    /// seat or floor support) — and, for a foot, if the target is clear of the floor. The
    /// state is unchanged.
    pub fn sample_limb_target(&mut self, limb: &str, rng: &mut SplitMix64) -> SimResult<[f64; 3]> {
        let joints = self.group_joints(limb)?;
        let ranges = comfortable_ranges(limb);
        let (saved_q, saved_qd) = (self.q.clone(), self.qd.clone());
        // Held by the muscles alone: the last step's seat and floor torques belong to the
        // current pose, not to the poses checked here.
        let zeros = vec![0.0; self.nv()];
        let saved_contact = std::mem::replace(&mut self.data.contact_torque, zeros);
        let mut rest = saved_q.clone();
        for &j in &joints {
            rest[j] = self.natural_q[j];
        }
        let mut result = None;
        for _ in 0..100 {
            let mut q = saved_q.clone();
            for (&j, &(lo, hi)) in joints.iter().zip(ranges) {
                q[j] = uniform(rng, lo, hi).to_radians();
            }
            self.q.copy_from_slice(&q);
            self.qd.iter_mut().for_each(|v| *v = 0.0);
            let p = self.end_effector(limb)?;
            let clear = limb.ends_with("arm") || p[1] > MIN_FOOT_HEIGHT;
            // The target first (most draws that fail, fail there), then the route to it.
            let reachable = clear
                && (0..PATH_CHECKS).rev().all(|k| {
                    let f = (k + 1) as f64 / PATH_CHECKS as f64;
                    for &j in &joints {
                        self.q[j] = rest[j] + f * (q[j] - rest[j]);
                    }
                    let pose = self.q.clone();
                    self.oracle_activations(limb, &pose).is_ok_and(|s| s.residual.iter().all(|r| r.abs() <= HOLDABLE_RESIDUAL))
                });
            if reachable {
                result = Some(p);
                break;
            }
        }
        self.q.copy_from_slice(&saved_q);
        self.qd.copy_from_slice(&saved_qd);
        self.data.contact_torque = saved_contact;
        result.ok_or_else(|| SimError { message: format!("no reachable target found for {limb} in 100 draws") })
    }

    /// `n` neck samples (input 2 + 216 + 2·24, output 216) from seed `seed`, on `threads` threads.
    pub fn synth_neck(&self, n: usize, seed: u64, threads: usize, progress: bool) -> SimResult<MotorSamples> {
        self.synth("neck", n, seed, threads, progress)
    }

    /// `n` samples for `limb` (input 3 + m + 2·j, output m) from seed `seed`, on `threads` threads.
    pub fn synth_limb(&self, limb: &str, n: usize, seed: u64, threads: usize, progress: bool) -> SimResult<MotorSamples> {
        if !LIMBS.contains(&limb) {
            return Err(SimError::invalid("limb", format!("'{limb}'"), "one of left_arm, right_arm, left_leg, right_leg"));
        }
        self.synth(limb, n, seed, threads, progress)
    }

    /// `n` DAgger samples for `group` ("neck" or a limb) from seed `seed`: the episodes of
    /// `synth_neck` / `synth_limb`, but the applied activations are β·a_oracle + (1 − β)·
    /// (a_c + `policy`'s Δa) (β in [0, 1]; 0 = the network alone), the recorded pairs the same
    /// [e, a_c, q_g, q̇_g] → Δa of the ORACLE at the state reached (module header). Errors name
    /// a bad group, β, or a policy whose input or output counts are not the group's.
    #[allow(clippy::too_many_arguments)] // synth_limb's arguments and the driver (policy, β)
    pub fn synth_dagger(&self, group: &str, n: usize, seed: u64, policy: &MotorPolicy, beta: f64, threads: usize, progress: bool) -> SimResult<MotorSamples> {
        if group != "neck" && !LIMBS.contains(&group) {
            return Err(SimError::invalid("group", format!("'{group}'"), "neck, left_arm, right_arm, left_leg or right_leg"));
        }
        if !(0.0..=1.0).contains(&beta) {
            return Err(SimError::invalid("beta", beta, "a number in [0, 1]"));
        }
        let (input_dim, m) = self.motor_dims(group)?;
        if policy.inputs() != input_dim || policy.outputs() != m {
            return Err(SimError::invalid(&format!("{group} policy shape"), format!("{} inputs → {} outputs", policy.inputs(), policy.outputs()), &format!("{input_dim} → {m}")));
        }
        self.synth_with(group, n, seed, threads, progress, Some((policy, beta)))
    }

    fn synth(&self, group: &str, n: usize, seed: u64, threads: usize, progress: bool) -> SimResult<MotorSamples> {
        self.synth_with(group, n, seed, threads, progress, None)
    }

    /// A motor pair's (input, output) widths for `group`: (2 or 3 + m + 2·j, m).
    fn motor_dims(&self, group: &str) -> SimResult<(usize, usize)> {
        let m = self.muscle_group(group)?.len();
        Ok((if group == "neck" { 2 } else { 3 } + m + 2 * self.group_joints(group)?.len(), m))
    }

    fn synth_with(&self, group: &str, n: usize, seed: u64, threads: usize, progress: bool, rollout: Rollout) -> SimResult<MotorSamples> {
        if n == 0 || n > 50_000_000 {
            return Err(SimError::invalid("n", n, "a sample count in 1..=50000000"));
        }
        // The template: the human at its natural pose, every other group holding it.
        let mut template = self.clone();
        template.reset();
        let natural = template.natural_q.clone();
        template.set_q(&natural)?;
        for g in crate::muscle::GROUPS {
            template.hold_pose(g)?;
        }
        let (input_dim, m) = template.motor_dims(group)?;
        let chunks = n.div_ceil(CHUNK);
        let run = |k: usize| synth_chunk(&template, group, CHUNK.min(n - k * CHUNK), seed.wrapping_mul(0x9e37_79b9).wrapping_add(k as u64), rollout);
        let label = format!("synth {group}{}", if rollout.is_some() { " (DAgger)" } else { "" });
        let results = crate::parallel::run_chunks(chunks, threads, progress.then_some((label.as_str(), CHUNK, n)), &run)?;
        let mut out = MotorSamples { inputs: Vec::with_capacity(n * input_dim), outputs: Vec::with_capacity(n * m), input_dim, output_dim: m };
        for (x, y) in results {
            out.inputs.extend(x);
            out.outputs.extend(y);
        }
        Ok(out)
    }
}

type Chunk = (Vec<f32>, Vec<f32>);

/// Who drives the group during synthesis: None = the oracle; Some((policy, β)) = the blend
/// β·oracle + (1 − β)·policy (`synth_dagger`).
type Rollout<'a> = Option<(&'a MotorPolicy, f64)>;

/// One chunk: `count` samples along trajectories from `template` (oracle or `rollout`).
fn synth_chunk(template: &Simulation, group: &str, count: usize, seed: u64, rollout: Rollout) -> SimResult<Chunk> {
    let mut sim = template.clone();
    let mut rng = SplitMix64(seed);
    let muscles = sim.muscle_group(group)?;
    let joints = sim.group_joints(group)?;
    let natural = sim.natural_q.clone();
    sim.controller.kind = ControllerKind::None; // ticks are driven here, one sample each
    let period = ((1.0 / (CONTROL_RATE_HZ * sim.dt)).round() as u64).max(1);
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    let (mut produced, mut failures) = (0, 0);
    while produced < count {
        match synth_episode(&mut sim, group, &muscles, &joints, &natural, period, &mut rng, count - produced, rollout, &mut xs, &mut ys) {
            Ok(n) => produced += n,
            Err((n, error)) => {
                produced += n;
                failures += 1;
                if failures > MAX_FAILED_EPISODES_PER_CHUNK {
                    return Err(SimError { message: format!("{group} synthesis: {failures} oracle failures in one chunk of {count} samples (last: {})", error.message) });
                }
            }
        }
    }
    Ok((xs, ys))
}

/// One episode: a perturbed start, then `EPISODE_TARGETS` targets of `TICKS_PER_TARGET`
/// ticks, one pair per tick, at most `wanted` pairs. Returns the pairs recorded, with the
/// error that ended the episode early if one did.
#[allow(clippy::too_many_arguments)]
fn synth_episode(
    sim: &mut Simulation,
    group: &str,
    muscles: &[usize],
    joints: &[usize],
    natural: &[f64],
    period: u64,
    rng: &mut SplitMix64,
    wanted: usize,
    rollout: Rollout,
    xs: &mut Vec<f32>,
    ys: &mut Vec<f32>,
) -> Result<usize, (usize, SimError)> {
    let mut produced = 0;
    let mut run = |produced: &mut usize| -> SimResult<()> {
        // A perturbed starting pose at rest, with random voluntary activations.
        let mut q = sim.q.clone();
        for &j in joints {
            let s = &sim.model.bodies[j].spring;
            let spread = if group == "neck" { 0.06 } else { 0.25 };
            q[j] = (natural[j] + uniform(rng, -spread, spread)).clamp(s.lower, s.upper);
        }
        sim.set_q(&q)?;
        sim.set_qd(&vec![0.0; sim.nv()])?;
        for &i in muscles {
            sim.muscles.excitation[i] = uniform(rng, 0.0, 0.2);
        }
        for _ in 0..EPISODE_TARGETS {
            if group == "neck" {
                let (t, p) = sample_head_target(rng);
                sim.set_head_target(t, p)?;
            } else {
                let target = sim.sample_limb_target(group, rng)?;
                sim.set_limb_target(group, Some(target))?;
            }
            for _ in 0..TICKS_PER_TARGET {
                let error: Vec<f64> = if group == "neck" {
                    let (t, p) = sim.head_orientation();
                    let (tt, tp) = sim.controller.head_target;
                    vec![tt - t, tp - p]
                } else {
                    let k = LIMBS.iter().position(|l| *l == group).expect("limb");
                    let target = sim.controller.limb_targets[k].expect("target set");
                    let p = sim.end_effector(group)?;
                    (0..3).map(|i| target[i] - p[i]).collect()
                };
                let current: Vec<f64> = muscles.iter().map(|&i| sim.muscles.excitation[i]).collect();
                let q_target = sim.oracle_target(group)?;
                let voluntary = sim.oracle_activations(group, &q_target)?.a;
                let desired = if group == "neck" { voluntary } else { sim.held_reflex_activations(group, &voluntary, &q_target)? };
                let proprioception = sim.proprioception(group)?;
                let input: Vec<f64> = error.iter().chain(&current).chain(&proprioception).copied().collect();
                // Under a rollout, the blend of the oracle's and the network's activations.
                let blend = match rollout {
                    None => None,
                    Some((policy, beta)) => {
                        let delta = policy.delta(&input)?;
                        Some(desired.iter().zip(current.iter().zip(&delta)).map(|(d, (c, dn))| beta * d + (1.0 - beta) * (c + dn)).collect::<Vec<f64>>())
                    }
                };
                xs.extend(input.iter().map(|&v| v as f32));
                ys.extend(desired.iter().zip(&current).map(|(d, c)| (d - c) as f32));
                *produced += 1;
                sim.set_group_voluntary(group, blend.as_deref().unwrap_or(&desired), DNN_REFLEX_GAIN)?;
                sim.remember_target(group, &q_target)?;
                sim.step(period)?;
                if *produced == wanted {
                    return Ok(());
                }
            }
        }
        Ok(())
    };
    match run(&mut produced) {
        Ok(()) => Ok(produced),
        Err(error) => Err((produced, error)),
    }
}
