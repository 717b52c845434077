//! Training data for learned interception (issue 28): the teacher meets cannon balls, and
//! every control tick of a flight is a sample of what it saw and what it did.
//!
//! **A shot.** The body at its natural posture, every group holding it, the oracle in
//! control; `SETTLE_S` with no ball; then the cannon fires at a point drawn uniformly from
//! `AIM_BOX` (x, y at z = `AIM_Z`) at a speed uniform in `SPEED` (a draw the cannon cannot
//! reach on its flat trajectory is drawn again) — a box and a speed range around the
//! evaluation's (web/src/eval/shots.ts: x ∈ [−0.4, 0.4], y ∈ [0.3, 1.4], 6–8 m/s), so the
//! data cover its shots with a margin. Each control tick the teacher (`teacher.rs`) sets the
//! eye, head and limb targets from the true ball, and the oracle drives the muscles to them at
//! the cycle's pace (`set_oracle_step_limit` on the limbs, `TEACHER_STEP_LIMIT`). The eyes'
//! targets get a Gaussian error of σ `FOVEATION_NOISE_DEG` per angle, as the networks'
//! foveation leaves them off the ball. A shot gives `SAMPLES_PER_SHOT` samples, one per tick
//! from the first after firing; by the last the fastest ball has passed the body, where the
//! teacher aims at the ball itself, which the networks must answer too.
//!
//! **A sample** is one tick from the second after firing on, rendered before the tick's
//! physics: both eyes' ONVs now and one tick before (u8, round(255·v)), the posture now and
//! one tick before ([θ_L, φ_L, θ_R, φ_R, q…], `Simulation::posture`), and the teacher's answer:
//! for each limb (in `LIMBS` order) the vector from its end effector to the teacher's aim in
//! the skull frame (m; the limb-perception labels' frame, `retina::synth`), and which limb the
//! teacher sends (0…3, or 4 for none). Two ticks of ONVs show the ball's motion, which one
//! does not: the learned aim is where the ball WILL cross the limb's plane.
//!
//! **Reproducibility.** Shot `i` of seed `s` has its own random stream, so any range of shots
//! is reproducible on its own (the pipeline writes sets in resumable pieces of whole shots).

use super::controller::{CONTROL_RATE_HZ, LIMBS};
use super::teacher::{Teacher, TeacherParams};
use crate::error::{SimError, SimResult};
use crate::retina::eye::MAX_EYE_ANGLE;
use crate::retina::layout::SplitMix64;
use crate::retina::onv::render_onv;
use crate::retina::synth::FOVEATION_NOISE_DEG;
use crate::sim::Simulation;

/// The aim points' x and y ranges (m, world) at z = `AIM_Z`: the evaluation's box
/// (x ∈ [−0.4, 0.4], y ∈ [0.3, 1.4]) widened by 0.1 m each way.
pub const AIM_BOX: [(f64, f64); 2] = [(-0.5, 0.5), (0.2, 1.5)];
/// The plane of the aim points (m): the evaluation's, in front of the knees.
pub const AIM_Z: f64 = 0.45;
/// The cannon's speed range (m/s): the evaluation's 6–8 m/s widened by 0.5 m/s each way.
pub const SPEED: (f64, f64) = (5.5, 8.5);
/// Control with no ball before each shot (s): the evaluation's settling.
pub const SETTLE_S: f64 = 0.2;
/// The teacher's limb pace (rad of joint error per tick): the cycle's `oracleStepLimit`.
pub const TEACHER_STEP_LIMIT: f64 = 1.0;
/// Samples per shot, one per control tick from the first after firing (0.4 s at 50 Hz: the
/// ball crosses the aim plane 0.36–0.57 s after the muzzle at 8.5–5.5 m/s, and the limb's
/// decision and most of its reach fall before).
pub const SAMPLES_PER_SHOT: usize = 20;
/// Draws of the aim point and the speed before a shot is given up.
const MAX_DRAWS: usize = 1000;

/// Interception samples (module header), row-major.
#[derive(Clone, Debug, Default)]
pub struct InterceptionSamples {
    /// Both eyes' ONVs now (n × onv_len each).
    pub onv: [Vec<u8>; 2],
    /// Both eyes' ONVs one tick before (n × onv_len each).
    pub onv_before: [Vec<u8>; 2],
    /// The posture now (n × posture_dim).
    pub posture: Vec<f32>,
    /// The posture one tick before (n × posture_dim).
    pub posture_before: Vec<f32>,
    /// End effector → the teacher's aim per limb, skull frame (n × 12, m).
    pub aims: Vec<f32>,
    /// The limb the teacher sends (0…3) or 4 for none (n).
    pub reaching: Vec<u8>,
    /// The true ball (world): position (m) and velocity (m/s) (n × 6), for diagnostics.
    pub ball: Vec<f32>,
    /// The shot index each sample belongs to (n), so a split can keep shots apart.
    pub shot: Vec<u32>,
    /// 3 × photoreceptors.
    pub onv_len: usize,
    /// 4 + nv.
    pub posture_dim: usize,
}

impl InterceptionSamples {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.reaching.len()
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.reaching.is_empty()
    }
    fn append(&mut self, other: InterceptionSamples) {
        for e in 0..2 {
            self.onv[e].extend(&other.onv[e]);
            self.onv_before[e].extend(&other.onv_before[e]);
        }
        self.posture.extend(other.posture);
        self.posture_before.extend(other.posture_before);
        self.aims.extend(other.aims);
        self.reaching.extend(other.reaching);
        self.ball.extend(other.ball);
        self.shot.extend(other.shot);
    }
}

/// The random stream of shot `index` of seed `seed`.
fn shot_rng(seed: u64, index: u64) -> SplitMix64 {
    let mut mix = SplitMix64(seed ^ 0x4943_5054_5348_4f54);
    let base = mix.next_u64();
    SplitMix64(base ^ SplitMix64(index.wrapping_mul(0x9e37_79b9_7f4a_7c15)).next_u64())
}

impl Simulation {
    /// The samples of shots `start .. start + shots` of seed `seed` (module header), on
    /// `threads` threads. The state is unchanged. Errors on shots = 0 or > 100,000, a body
    /// without two eyes, or a shot the teacher or the oracle cannot run (naming it).
    pub fn synth_interception(&self, start: u64, shots: usize, seed: u64, threads: usize, progress: bool) -> SimResult<InterceptionSamples> {
        if shots == 0 || shots > 100_000 {
            return Err(SimError::invalid("shots", shots, "a shot count in 1..=100000 (write larger sets in pieces)"));
        }
        if self.model.eyes.len() != 2 {
            return Err(SimError { message: format!("interception data needs two eyes, the model has {}", self.model.eyes.len()) });
        }
        let mut template = self.clone();
        template.reset();
        let run = |k: usize| {
            let mut sim = template.clone();
            let index = start + k as u64;
            sim.interception_shot(index, &mut shot_rng(seed, index)).map_err(|e| SimError { message: format!("interception shot {index}: {}", e.message) })
        };
        let parts = crate::parallel::run_chunks(shots, threads, progress.then_some(("synth interception", 1, shots)), &run)?;
        let mut out = InterceptionSamples { onv_len: 3 * template.vision.layouts[0].len(), posture_dim: 4 + template.nv(), ..Default::default() };
        for p in parts {
            out.append(p);
        }
        Ok(out)
    }

    /// One shot from the natural posture (module header).
    fn interception_shot(&mut self, index: u64, rng: &mut SplitMix64) -> SimResult<InterceptionSamples> {
        let natural = self.natural_q.clone();
        self.set_q(&natural)?;
        self.set_qd(&vec![0.0; self.nv()])?;
        for g in crate::muscle::GROUPS {
            self.hold_pose(g)?;
        }
        self.set_controller("oracle")?;
        for limb in LIMBS {
            self.set_oracle_step_limit(limb, TEACHER_STEP_LIMIT)?;
        }
        let period = ((1.0 / (CONTROL_RATE_HZ * self.dt)).round() as u64).max(1);
        let mut teacher = Teacher::new();
        let params = TeacherParams::default();
        // Settle with no ball: the teacher sends every limb to rest.
        self.set_ball([0.0, 1.1, 2.0], [0.0; 3], 0.0)?;
        let settle_ticks = ((SETTLE_S * CONTROL_RATE_HZ).round() as usize).max(1);
        for _ in 0..settle_ticks {
            teacher.tick(self, &params)?;
            self.step(period)?;
        }
        self.fire_drawn_shot(rng)?;
        let onv_len = 3 * self.vision.layouts[0].len();
        let mut out = InterceptionSamples { onv_len, posture_dim: 4 + self.nv(), ..Default::default() };
        let mut before: Option<([Vec<u8>; 2], Vec<f64>)> = None;
        let noise = FOVEATION_NOISE_DEG.to_radians();
        for _ in 0..=SAMPLES_PER_SHOT {
            let ball = self.ball().clone();
            let tick = teacher.tick(self, &params)?;
            if let Some(eyes) = tick.eyes {
                for (i, eye) in ["left", "right"].iter().enumerate() {
                    let ((theta, phi), _) = eyes[i];
                    let (a, b) = rng.normal_pair();
                    let clamp = |v: f64| v.clamp(-MAX_EYE_ANGLE, MAX_EYE_ANGLE);
                    self.set_eye_target(eye, clamp(theta + noise * a), clamp(phi + noise * b))?;
                }
            }
            let now = (self.render_both_onvs(), self.posture()?);
            if let Some((onv_before, posture_before)) = before.take() {
                let r = self.skull_rotation();
                for k in 0..4 {
                    let w: [f64; 3] = std::array::from_fn(|c| tick.aims[k][c] - tick.effectors[k][c]);
                    // Skull frame: Rᵀ·w (R is skull → world, row-major).
                    out.aims.extend((0..3).map(|c| (r[c] * w[0] + r[3 + c] * w[1] + r[6 + c] * w[2]) as f32));
                }
                out.reaching.push(tick.reaching.map_or(4, |k| k as u8));
                for e in 0..2 {
                    out.onv[e].extend(&now.0[e]);
                    out.onv_before[e].extend(&onv_before[e]);
                }
                out.posture.extend(now.1.iter().map(|&v| v as f32));
                out.posture_before.extend(posture_before.iter().map(|&v| v as f32));
                out.ball.extend(ball.position.iter().chain(ball.velocity.iter()).map(|&v| v as f32));
                out.shot.push(index as u32);
            }
            before = Some(now);
            self.step(period)?;
        }
        Ok(out)
    }

    /// Aims the cannon at a point of `AIM_BOX` at a speed of `SPEED`, drawn again where the
    /// cannon cannot reach it, and fires.
    fn fire_drawn_shot(&mut self, rng: &mut SplitMix64) -> SimResult<()> {
        let lerp = |rng: &mut SplitMix64, (lo, hi): (f64, f64)| lo + (hi - lo) * rng.uniform();
        for _ in 0..MAX_DRAWS {
            let aim = [lerp(rng, AIM_BOX[0]), lerp(rng, AIM_BOX[1]), AIM_Z];
            let speed = lerp(rng, SPEED);
            if let Ok((yaw, pitch)) = self.aim_cannon_at(aim, speed) {
                return self.fire_cannon(speed, yaw, pitch);
            }
        }
        Err(SimError { message: format!("no shot the cannon can reach in {MAX_DRAWS} draws") })
    }

    /// Both eyes' ONVs as u8 (round(255·v)).
    fn render_both_onvs(&mut self) -> [Vec<u8>; 2] {
        let len = 3 * self.vision.layouts[0].len();
        let mut buffer = vec![0.0f32; len];
        [0, 1].map(|eye| {
            let v = self.prepare_view(eye);
            render_onv(v.scene, v.view, &v.eye_to_world, v.layout, v.ball, &mut buffer);
            buffer.iter().map(|&x| (x.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shot_gives_aligned_samples_whose_labels_are_the_teachers() {
        let sim = Simulation::new();
        let s = sim.synth_interception(0, 2, 7, 1, false).unwrap();
        let n = s.len();
        assert_eq!(n, 2 * SAMPLES_PER_SHOT);
        for e in 0..2 {
            assert_eq!(s.onv[e].len(), n * s.onv_len);
            assert_eq!(s.onv_before[e].len(), n * s.onv_len);
        }
        assert_eq!(s.posture.len(), n * s.posture_dim);
        assert_eq!(s.aims.len(), n * 12);
        assert_eq!(s.ball.len(), n * 6);
        assert!(s.shot.iter().all(|&k| k < 2) && s.shot.contains(&0) && s.shot.contains(&1));
        // The teacher sends a limb for most ticks of a flight, and the ball moves between the
        // two ONVs of a sample.
        let sent = s.reaching.iter().filter(|&&r| r < 4).count();
        assert!(sent * 2 > n, "{sent} of {n} ticks send a limb");
        let changed = (0..n).filter(|&i| s.onv[0][i * s.onv_len..(i + 1) * s.onv_len] != s.onv_before[0][i * s.onv_len..(i + 1) * s.onv_len]).count();
        assert!(changed * 10 > 9 * n, "{changed} of {n} samples see the ball move");
        // Reproducible shot by shot: shot 1 alone is the second part of the pair.
        let one = sim.synth_interception(1, 1, 7, 1, false).unwrap();
        let first = s.shot.iter().position(|&k| k == 1).unwrap();
        assert_eq!(one.aims, s.aims[first * 12..].to_vec());
        assert_eq!(one.reaching, s.reaching[first..].to_vec());
    }

    #[test]
    fn bad_counts_are_named() {
        let sim = Simulation::new();
        assert!(sim.synth_interception(0, 0, 1, 1, false).unwrap_err().message.contains("shots"));
    }
}
