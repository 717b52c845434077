//! Training data for the perception networks (thesis §4.3), rendered by the CPU raycaster.
//!
//! **Foveation** (§4.3.1): the head at a random orientation over the visual field, the eyes
//! at random angles in the head, the ball at a random place within
//! `FOVEATION_ECCENTRICITY_DEG` of the gaze (a share `FOVEATION_NEAR_GAZE_SHARE` within
//! `FOVEATION_NEAR_GAZE_DEG`), `BALL_DISTANCE` from the eyes (a share
//! `NEAR_BALL_SHARE` within reach, at `NEAR_BALL_DISTANCE`). Label per eye: (Δθ, Δφ) = where
//! the ball's centre lies on the retina, the retinal angles (rad) an eye at (0, 0) would turn
//! by to put it on the optical axis (the line through the eye's centre and pupil), taken in
//! the eye's own frame (`Eye::retinal_angles`): at eye angles (0, 0) the change of eye angles
//! that foveates the ball, elsewhere what the retina alone can tell (the saccade target
//! composes it with the eye's angles, `Eye::target_after`). One scene gives a sample for each eye. A share
//! `FOVEATION_NO_BALL_FRACTION` of the scenes has no ball, label (0, 0). The limbs are posed
//! as in limb-perception scenes (`LIMB_POSTURE_SHARES`, below).
//!
//! **Limb perception** (§4.3.2): the ball at a random place in front of the human
//! (`LIMB_BALL_BOX`), the head turned toward it (± `HEAD_AIM_NOISE_DEG`, each neck joint then
//! ± `NECK_JITTER_DEG`), each eye foveating it (ground truth ± `FOVEATION_NOISE_DEG`), each limb in one of the postures the closed loop
//! holds it in (`LIMB_POSTURE_SHARES`): at rest (the natural posture, where the cycle returns
//! every limb that is not reaching) ± `REST_JITTER_DEG`, on the joint-space line from rest to
//! a random pose (a reach under way), or at random joint angles inside the comfortable ranges
//! of the motor synthesis. Label: for each limb (in `LIMBS` order), the
//! vector from its end effector to the ball's centre in the **skull frame** (m) — axes +X
//! toward the human's left, +Y up, +Z forward when the head is level; the world vector is
//! R_skull · label. Both eyes share the label. Beside each sample's ONVs, its **posture**:
//! what the body knows of its own pose when it looks, [θ_L, φ_L, θ_R, φ_R (the eye angles in
//! the skull, rad), q (every joint angle, rad, `joint_names` order)] (`Simulation::posture`;
//! the page reads the same from `eyeAngles` and `q()`). The ONV alone tells where the ball lies
//! on each retina but hardly how far, nor where the limbs are that it does not see: the two
//! foveating gaze lines meet at the ball (vergence is depth), and the joint angles place the
//! limbs; the ONV adds most far away, where vergence is weak.
//!
//! In both, the other limbs and the head pose vary, the ball's radius varies over
//! `BALL_RADIUS`, and a draw whose ball centre is hidden from either pupil (inside or behind
//! the body) is redrawn. Sample `i` of seed `s` uses its own random stream, so any range of
//! samples is reproducible on its own: the pipeline writes datasets in resumable pieces.
//! ONVs are stored as u8 (round(255·v), v ∈ [0, 1]).

use super::eye::{angles_of, MAX_EYE_ANGLE};
use super::layout::SplitMix64;
use super::onv::render_onv;
use crate::control::look_at::direction_angles;
use crate::control::synth::{comfortable_ranges, sample_head_target};
use crate::control::LIMBS;
use crate::dynamics::kinematics::forward_kinematics;
use crate::error::{SimError, SimResult};
use crate::sim::Simulation;
use crate::spatial::{Mat3, Vec3};
use crate::world::geometry::Ray;

/// Largest angle between the gaze and the ball in foveation data (deg): the closed-loop
/// scenario places balls within 60°, and farther out a ball metres away lights the wide
/// peripheral apertures so faintly that its samples teach little and dominate the MSE; 65°
/// keeps a margin past 60°.
pub const FOVEATION_ECCENTRICITY_DEG: f64 = 65.0;
/// Share of the foveation balls drawn within `FOVEATION_NEAR_GAZE_DEG` of the gaze instead:
/// where a second saccade starts (a first saccade to a far-out ball lands a few degrees off),
/// which balls uniform over the whole eccentricity range leave too sparse to learn precisely.
pub const FOVEATION_NEAR_GAZE_SHARE: f64 = 0.3;
/// Largest angle between the gaze and the ball of that share (deg).
pub const FOVEATION_NEAR_GAZE_DEG: f64 = 15.0;
/// Share of foveation samples with no ball in the scene (radius 0), labelled (0, 0): with
/// nothing to look at, hold the gaze, rather than drift by a constant answer every tick to the
/// eyes' limits.
pub const FOVEATION_NO_BALL_FRACTION: f64 = 0.1;
/// Ball distance from the eyes in foveation data (m), but for the near share below.
pub const BALL_DISTANCE: (f64, f64) = (0.5, 4.0);
/// Share of foveation scenes whose ball is near, at `NEAR_BALL_DISTANCE` from the eyes: a ball
/// within reach (a reach target, a cannon ball at the intercept plane) is that close, and limb
/// perception needs it foveated.
pub const NEAR_BALL_SHARE: f64 = 0.15;
/// Ball distance from the eyes of the near share (m).
pub const NEAR_BALL_DISTANCE: (f64, f64) = (0.25, 0.5);
/// Ball radius range (m).
pub const BALL_RADIUS: (f64, f64) = (0.08, 0.12);
/// Eye-in-head angles of foveation data: |θ|, |φ| ≤ this (deg): a first saccade to a ball 60°
/// off leaves the eyes up to 45–60° in the head when the head does not follow, and the second
/// saccade starts from there.
pub const EYE_RANGE_DEG: f64 = 45.0;
/// Independent jitter of each eye around the shared angles (deg): vergence.
pub const VERGENCE_DEG: f64 = 2.0;
/// Ball positions of limb-perception data (world, m): x, y, z ranges, in front of the human.
pub const LIMB_BALL_BOX: [(f64, f64); 3] = [(-0.7, 0.7), (0.05, 1.5), (0.25, 1.2)];
/// Share of the limb-perception balls drawn in `LIMB_FAR_BALL_BOX` instead: a cannon ball
/// leaves the muzzle 2.9 m away, and its flight must be perceived from there for the intercept
/// to be fitted in time.
pub const LIMB_FAR_BALL_SHARE: f64 = 0.25;
/// Ball positions of that share (world, m): the cannon's corridor from the near box to the
/// muzzle, across the shots' aim box (web/src/eval/shots.ts: x ±0.4 m, y 0.3–1.4 m at z = 0.45 m).
pub const LIMB_FAR_BALL_BOX: [(f64, f64); 3] = [(-0.5, 0.5), (0.3, 1.5), (1.2, 3.0)];
/// Head aim error in limb-perception data: uniform within ± this of looking at the ball (deg).
pub const HEAD_AIM_NOISE_DEG: f64 = 10.0;
/// Foveation error in limb-perception data: Gaussian σ per angle (deg), about what the
/// foveation nets leave in closed loop, so that the nets read the ball's offset on the retina
/// rather than trust the eye angles as if foveation were exact.
pub const FOVEATION_NOISE_DEG: f64 = 1.5;
/// Jitter of each neck joint after the head is turned toward the ball in limb-perception
/// data: Gaussian σ (deg). The head IK puts the 24 neck joints on one smooth family of poses;
/// the neck motor net in closed loop does not, and the nets read the neck's joint angles to
/// place the limbs relative to the skull.
pub const NECK_JITTER_DEG: f64 = 1.5;
/// Shares of each limb's posture in perception data (foveation and limb scenes): (at rest
/// ± `REST_JITTER_DEG`, on the joint-space line from rest to a random pose at a uniform
/// fraction, at the random pose). The rest posture (arms hanging, at the edge of the
/// comfortable ranges) is where three of four limbs are in the closed loop and where every
/// foveation placement and cannon shot begins, so the data must hold it, and reaches under way.
pub const LIMB_POSTURE_SHARES: (f64, f64, f64) = (0.3, 0.3, 0.4);
/// Jitter of each joint around the natural posture in limb-perception data: Gaussian σ (deg).
pub const REST_JITTER_DEG: f64 = 4.0;
/// Samples per chunk of parallel work.
pub const CHUNK: usize = 64;

/// Which perception dataset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PerceptionTask {
    /// Labels (n × 4): Δθ_left, Δφ_left, Δθ_right, Δφ_right (rad).
    Foveation,
    /// Labels (n × 12): end effector → ball for left_arm, right_arm, left_leg, right_leg,
    /// each (x, y, z) in the skull frame (m); with each sample's posture (module header).
    Limbs,
}

impl PerceptionTask {
    /// Values per sample label.
    pub fn label_dim(self) -> usize {
        match self {
            PerceptionTask::Foveation => 4,
            PerceptionTask::Limbs => 12,
        }
    }
}

/// A perception dataset: both eyes' ONVs (u8, n × onv_len each), the labels and, for limb
/// perception, the postures.
#[derive(Clone, Debug, Default)]
pub struct PerceptionSamples {
    /// ONVs of the left and the right eye, row-major n × onv_len, round(255·v).
    pub onv: [Vec<u8>; 2],
    /// Row-major n × label_dim labels (see `PerceptionTask`).
    pub labels: Vec<f32>,
    /// Row-major n × posture_dim: [θ_L, φ_L, θ_R, φ_R, q…] (rad; module header); empty for foveation.
    pub posture: Vec<f32>,
    /// 3 × photoreceptors.
    pub onv_len: usize,
    /// 4 (foveation) or 12 (limbs).
    pub label_dim: usize,
    /// 0 (foveation) or 4 + nv (limbs).
    pub posture_dim: usize,
}

fn uniform(rng: &mut SplitMix64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.uniform()
}

/// The random stream of sample `index` of seed `seed`.
fn sample_rng(seed: u64, index: u64) -> SplitMix64 {
    let mut mix = SplitMix64(seed ^ 0x5045_5243_4550_5400);
    let base = mix.next_u64();
    SplitMix64(base ^ SplitMix64(index.wrapping_mul(0x9e37_79b9_7f4a_7c15)).next_u64())
}


impl Simulation {
    /// Samples `start .. start + n` of the perception dataset `task` for `seed`, rendered at
    /// the default lighting with the current retinas, on `threads` threads. The state is
    /// unchanged. Errors on n = 0 or n > 1,000,000 (one call; write big sets in pieces).
    pub fn synth_perception(&self, task: PerceptionTask, start: u64, n: usize, seed: u64, threads: usize, progress: bool) -> SimResult<PerceptionSamples> {
        if n == 0 || n > 1_000_000 {
            return Err(SimError::invalid("n", n, "a sample count in 1..=1000000 (write larger sets in pieces)"));
        }
        if self.model.eyes.len() != 2 {
            return Err(SimError { message: format!("perception data needs two eyes, the model has {}", self.model.eyes.len()) });
        }
        let mut template = self.clone();
        template.reset();
        let onv_len = 3 * template.vision.layouts[0].len();
        let posture_dim = if task == PerceptionTask::Limbs { 4 + template.nv() } else { 0 };
        let chunks = n.div_ceil(CHUNK);
        let label = match task {
            PerceptionTask::Foveation => "synth foveation",
            PerceptionTask::Limbs => "synth limb perception",
        };
        let run = |k: usize| {
            let mut sim = template.clone();
            let first = k * CHUNK;
            let count = CHUNK.min(n - first);
            let mut out = PerceptionSamples {
                onv: [vec![0; count * onv_len], vec![0; count * onv_len]],
                labels: Vec::with_capacity(count * task.label_dim()),
                posture: Vec::with_capacity(count * posture_dim),
                onv_len,
                label_dim: task.label_dim(),
                posture_dim,
            };
            let mut buffer = vec![0.0f32; onv_len];
            for s in 0..count {
                let mut rng = sample_rng(seed, start + (first + s) as u64);
                let labels = sim.draw_perception_scene(task, &mut rng)?;
                out.labels.extend(labels.iter().map(|&v| v as f32));
                if posture_dim > 0 {
                    out.posture.extend(sim.posture()?.iter().map(|&v| v as f32));
                }
                for eye in 0..2 {
                    let v = sim.prepare_view(eye);
                    render_onv(v.scene, v.view, &v.eye_to_world, v.layout, v.ball, &mut buffer);
                    for (dst, &x) in out.onv[eye][s * onv_len..(s + 1) * onv_len].iter_mut().zip(&buffer) {
                        *dst = (x.clamp(0.0, 1.0) * 255.0).round() as u8;
                    }
                }
            }
            Ok(out)
        };
        let parts = crate::parallel::run_chunks(chunks, threads, progress.then_some((label, CHUNK, n)), &run)?;
        let mut out = PerceptionSamples {
            onv: [Vec::with_capacity(n * onv_len), Vec::with_capacity(n * onv_len)],
            labels: Vec::with_capacity(n * task.label_dim()),
            posture: Vec::with_capacity(n * posture_dim),
            onv_len,
            label_dim: task.label_dim(),
            posture_dim,
        };
        for p in parts {
            out.onv[0].extend(p.onv[0].iter());
            out.onv[1].extend(p.onv[1].iter());
            out.labels.extend(p.labels);
            out.posture.extend(p.posture);
        }
        Ok(out)
    }

    /// What the body knows of its pose when it looks: [θ_L, φ_L, θ_R, φ_R, q…] (rad; the
    /// limb-perception nets' input beside the ONV, module header).
    pub fn posture(&self) -> SimResult<Vec<f64>> {
        let mut posture = Vec::with_capacity(4 + self.nv());
        for eye in ["left", "right"] {
            let (theta, phi) = self.eye_angles(eye)?;
            posture.extend([theta, phi]);
        }
        posture.extend(self.q.iter());
        Ok(posture)
    }

    /// Poses the body, the eyes and the ball for one sample of `task` and returns its label.
    fn draw_perception_scene(&mut self, task: PerceptionTask, rng: &mut SplitMix64) -> SimResult<Vec<f64>> {
        for _ in 0..100 {
            let found = match task {
                PerceptionTask::Foveation => {
                    self.pose_limbs_as_in_the_loop(rng)?;
                    self.draw_foveation(rng)?
                }
                PerceptionTask::Limbs => {
                    self.pose_limbs_as_in_the_loop(rng)?;
                    self.draw_limb_scene(rng)?
                }
            };
            if let Some(label) = found {
                return Ok(label);
            }
        }
        Err(SimError { message: "no visible ball placement found in 100 draws".into() })
    }

    /// Each limb at rest, on its way from rest to a random pose, or at that pose, in the shares
    /// `LIMB_POSTURE_SHARES` (the scenes of both perception tasks); the neck natural.
    fn pose_limbs_as_in_the_loop(&mut self, rng: &mut SplitMix64) -> SimResult<()> {
        let mut q = self.natural_q.clone();
        let (rest_share, transit_share, _) = LIMB_POSTURE_SHARES;
        let jitter = REST_JITTER_DEG.to_radians();
        for limb in LIMBS {
            let posture = rng.uniform();
            let at_rest = posture < rest_share;
            let fraction = if at_rest { 0.0 } else if posture < rest_share + transit_share { rng.uniform() } else { 1.0 };
            for (j, &(lo, hi)) in self.group_joints(limb)?.into_iter().zip(comfortable_ranges(limb)) {
                let rest = self.natural_q[j];
                q[j] = if at_rest {
                    rest + jitter * rng.normal_pair().0
                } else {
                    rest + fraction * (uniform(rng, lo, hi).to_radians() - rest)
                };
            }
        }
        self.set_q(&q)?;
        self.set_qd(&vec![0.0; self.nv()])
    }

    /// Turns the head to (θ, φ) by the oracle's head IK (from the current pose).
    fn turn_head(&mut self, theta: f64, phi: f64) -> SimResult<()> {
        let q = self.head_ik(theta, phi)?;
        self.set_q(&q)
    }

    /// Skull → world rotation and each eye's centre (world), at the current q.
    fn head_frame(&mut self) -> (Mat3, [Vec3; 2]) {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let skull = self.skull();
        let centers = [0, 1].map(|i| {
            let e = &self.model.eyes[i];
            self.data.x_world[e.body].inv_apply_point(&e.center)
        });
        (self.data.x_world[skull].rot.transpose(), centers)
    }

    /// The eye angles (in the skull) that put `point` on eye `i`'s optical axis.
    fn foveating_angles(&self, head: &Mat3, center: &Vec3, point: &Vec3) -> (f64, f64) {
        angles_of(&(head.transpose() * (point - center)))
    }

    /// Whether the ball's centre is the first thing seen from both pupils.
    fn ball_visible(&mut self) -> bool {
        (0..2).all(|eye| {
            let v = self.prepare_view(eye);
            let Some(ball) = v.ball else { return false };
            let Some(center) = v.scene.objects.get(ball).and_then(|o| o.bounds).map(|b| b.0) else { return false };
            let d = center - v.view.origin;
            let ray = Ray { origin: v.view.origin, dir: d / d.norm() };
            matches!(v.scene.first_hit(&ray), Some((index, _)) if index == ball)
        })
    }

    fn place_ball(&mut self, center: Vec3, rng: &mut SplitMix64) -> SimResult<()> {
        let radius = uniform(rng, BALL_RADIUS.0, BALL_RADIUS.1);
        self.set_ball(center.into(), [0.0; 3], radius)
    }

    fn draw_foveation(&mut self, rng: &mut SplitMix64) -> SimResult<Option<Vec<f64>>> {
        let (th, ph) = sample_head_target(rng);
        self.turn_head(th, ph)?;
        let r = EYE_RANGE_DEG.to_radians();
        let (te, pe) = (uniform(rng, -r, r), uniform(rng, -r, r));
        let v = VERGENCE_DEG.to_radians();
        for eye in 0..2 {
            let angles = (te + uniform(rng, -v, v), pe + uniform(rng, -v, v));
            self.vision.eyes[eye].set_angles(angles.0, angles.1)?;
        }
        let (head, centers) = self.head_frame();
        if rng.uniform() < FOVEATION_NO_BALL_FRACTION {
            self.set_ball([0.0, 1.1, 2.0], [0.0; 3], 0.0)?; // no ball: nothing to foveate
            return Ok(Some(vec![0.0; 4]));
        }
        // The ball around the shared gaze, seen from the eyes' midpoint.
        let mid = (centers[0] + centers[1]) * 0.5;
        let shared = crate::retina::Eye { theta: te, phi: pe, target_theta: te, target_phi: pe }.rotation();
        let frame = head * shared; // columns: left, up, gaze (world)
        let widest = if rng.uniform() < FOVEATION_NEAR_GAZE_SHARE { FOVEATION_NEAR_GAZE_DEG } else { FOVEATION_ECCENTRICITY_DEG };
        let eccentricity = uniform(rng, 0.0, widest.to_radians());
        let azimuth = uniform(rng, 0.0, std::f64::consts::TAU);
        let local = Vec3::new(eccentricity.sin() * azimuth.cos(), eccentricity.sin() * azimuth.sin(), eccentricity.cos());
        let (lo, hi) = if rng.uniform() < NEAR_BALL_SHARE { NEAR_BALL_DISTANCE } else { BALL_DISTANCE };
        let ball = mid + frame * local * uniform(rng, lo, hi);
        if ball.y < BALL_RADIUS.1 {
            return Ok(None);
        }
        self.place_ball(ball, rng)?;
        if !self.ball_visible() {
            return Ok(None);
        }
        // The label: where the ball lies on each retina (`Eye::retinal_angles`), not the change
        // of eye angles that foveates it — the retina does not see the eye's angles, and
        // away from (0, 0) the same retinal offset needs another change (1 / cos φ of it in θ).
        let mut label = Vec::with_capacity(4);
        for (eye, center) in centers.iter().enumerate() {
            let (a, b) = self.vision.eyes[eye].retinal_angles(&(head.transpose() * (ball - center)));
            label.extend([a, b]);
        }
        Ok(Some(label))
    }

    fn draw_limb_scene(&mut self, rng: &mut SplitMix64) -> SimResult<Option<Vec<f64>>> {
        let region = if rng.uniform() < LIMB_FAR_BALL_SHARE { LIMB_FAR_BALL_BOX } else { LIMB_BALL_BOX };
        let ball = Vec3::from(region.map(|(lo, hi)| uniform(rng, lo, hi)));
        let (_, centers) = self.head_frame();
        let (th, ph) = direction_angles(&(ball - (centers[0] + centers[1]) * 0.5));
        let n = HEAD_AIM_NOISE_DEG.to_radians();
        let (tl, pl) = crate::control::synth::HEAD_RANGE_DEG;
        let clamp = |v: f64, l: f64| v.clamp(-l.to_radians(), l.to_radians());
        self.turn_head(clamp(th + uniform(rng, -n, n), tl), clamp(ph + uniform(rng, -n, n), pl))?;
        let jitter = NECK_JITTER_DEG.to_radians();
        let mut q = self.q.clone();
        for j in self.group_joints("neck")? {
            q[j] += jitter * rng.normal_pair().0;
        }
        self.set_q(&q)?;
        let (head, centers) = self.head_frame();
        let sigma = FOVEATION_NOISE_DEG.to_radians();
        for (eye, center) in centers.iter().enumerate() {
            let (t, p) = self.foveating_angles(&head, center, &ball);
            let (nt, np) = rng.normal_pair();
            let (t, p) = (t + sigma * nt, p + sigma * np);
            if t.abs() > MAX_EYE_ANGLE || p.abs() > MAX_EYE_ANGLE {
                return Ok(None);
            }
            self.vision.eyes[eye].set_angles(t, p)?;
        }
        self.place_ball(ball, rng)?;
        if !self.ball_visible() {
            return Ok(None);
        }
        let mut label = Vec::with_capacity(12);
        for limb in LIMBS {
            let p = Vec3::from(self.end_effector(limb)?);
            label.extend((head.transpose() * (ball - p)).iter());
        }
        Ok(Some(label))
    }
}

#[cfg(test)]
#[path = "synth_tests.rs"]
mod tests;
