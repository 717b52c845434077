//! The teacher's targeting: where the cycle's oracle sends the eyes, the head and the limbs for
//! a ball it sees exactly (thesis 3.3 gives the oracle a target; this chooses the targets), and
//! the geometry and the limb-choice rule it shares with the networks' hand-written stages.
//!
//! - **Where a flying ball crosses a plane** (`intercept_point`): its ballistic path under
//!   gravity (no drag, no bounce) met with z = const in front of the knees and the chest.
//! - **Which plane a limb meets it on** (`intercept_plane_z`): the farthest z in
//!   [`INTERCEPT_Z`, `TEACHER_FAR_Z`] whose crossing lies within reach of the limb's root and
//!   which the end effector, moving straight at `TEACHER_HAND_SPEED`, gets to before the ball.
//!   Met farther out, a slowed ball has farther to fall before the trunk. Chosen once per throw,
//!   so the target does not run back and forth as the limb nears it.
//! - **Which limb reaches** (`choose_limb`): by the aimed points' mean height the arms or the
//!   legs; of those the one whose rest end effector is nearest its aim, within `MAX_REACH`;
//!   hysteresis `SWITCH_MARGIN` (docs/controllers.md, stage 6). `LimbChoice::Nearest` is the
//!   rule's ablation: the limb whose current end effector is nearest its aim.
//! - **A tick** (`Teacher::tick`): the eyes aimed exactly at the ball, the head looking at it,
//!   each limb's aim where the ball's true path crosses its plane (the ball itself when it is
//!   not flying at the human), the chosen limb sent there and the others back to rest. The Rust
//!   oracle then turns those targets into activations (`oracle.rs`).
//!
//! The page's cycle runs its oracle mode through `Teacher` (via wasm), and training synthesises
//! from it, so the teacher is written once. Units: SI (m, m/s, s); world frame +Y up, the human
//! faces +Z.

use super::controller::LIMBS;
use crate::error::{SimError, SimResult};
use crate::sim::Simulation;

/// The plane z (m) the limbs meet a flying ball on by default, and the nearest the teacher
/// takes: in front of the knees and the chest.
pub const INTERCEPT_Z: f64 = 0.3;
/// The farthest plane z (m) the teacher meets a ball on: a ball slowed farther out has farther
/// to fall before it reaches the trunk.
pub const TEACHER_FAR_Z: f64 = 0.6;
/// The share of a limb's length (root to rest end effector) within which the teacher's
/// crossing must lie: at full stretch the muscles barely hold the limb.
pub const TEACHER_REACH_SHARE: f64 = 0.9;
/// The end effector's speed (m/s) the teacher assumes to decide whether a plane is reached in
/// time: what its limbs average from rest at the cycle's oracle pace.
pub const TEACHER_HAND_SPEED: f64 = 3.0;
/// A ball slower than this (m/s) is not flying: the limbs aim at the ball itself.
pub const FLIGHT_MIN_SPEED: f64 = 0.5;
/// Aimed points higher than this on average (m) are the arms' to reach, lower the legs'.
pub const LEG_HEIGHT: f64 = 0.6;
/// A ball farther than this (m) from every candidate's rest end effector is left alone.
pub const MAX_REACH: f64 = 1.5;
/// The limb reaching keeps reaching while its distance is within this (m) of the best one's.
pub const SWITCH_MARGIN: f64 = 0.05;
/// Step (m) of the search for a limb's plane, from the far plane toward the near one.
pub const PLANE_STEP: f64 = 0.02;

/// The body whose joint is each limb's root (shoulder or hip), in `LIMBS` order.
const LIMB_ROOT_BODY: [&str; 4] = ["left_upper_arm", "right_upper_arm", "left_thigh", "right_thigh"];

/// Whether a ball at `pos` with velocity `vel` is flying at the human: faster than
/// `min_speed`, coming (v_z < 0) and still in front of the plane z = `plane_z`.
pub fn is_flying(pos: [f64; 3], vel: [f64; 3], plane_z: f64, min_speed: f64) -> bool {
    norm(vel) > min_speed && vel[2] < 0.0 && pos[2] > plane_z
}

/// Where a ball at `pos` (m) with velocity `vel` (m/s) crosses the plane z = `plane_z` on its
/// ballistic path under `gravity` (m/s², −Y) — or `pos` itself when it is not flying at the
/// human (`is_flying` with `min_speed`). The crossing's height is kept ≥ 0 (the floor).
pub fn intercept_point(pos: [f64; 3], vel: [f64; 3], plane_z: f64, gravity: f64, min_speed: f64) -> [f64; 3] {
    if !is_flying(pos, vel, plane_z, min_speed) {
        return pos;
    }
    let t = (plane_z - pos[2]) / vel[2];
    [pos[0] + vel[0] * t, (pos[1] + vel[1] * t - 0.5 * gravity * t * t).max(0.0), plane_z]
}

/// How a limb meets a flying ball: where it is (`root`: shoulder or hip, `effector`: its end
/// effector; world, m) and how far (`reach`, m) and fast (`hand_speed`, m/s) it goes.
#[derive(Clone, Copy, Debug)]
pub struct LimbReach {
    /// The shoulder or hip (world, m).
    pub root: [f64; 3],
    /// How far from the root a crossing may lie (m).
    pub reach: f64,
    /// The end effector now (world, m).
    pub effector: [f64; 3],
    /// Its assumed speed in a straight line (m/s).
    pub hand_speed: f64,
}

/// The plane z the teacher meets a flying ball on with one limb (module header): the farthest
/// z in [near_z, far_z], searched from far_z down in steps of `step_z`, whose crossing is
/// within `limb.reach` of `limb.root` and reached by the end effector in time; `near_z` when
/// none is.
pub fn intercept_plane_z(pos: [f64; 3], vel: [f64; 3], limb: &LimbReach, near_z: f64, far_z: f64, gravity: f64, step_z: f64) -> f64 {
    let mut k = 0;
    loop {
        let z = far_z - k as f64 * step_z;
        if !(z > near_z) {
            return near_z;
        }
        k += 1;
        if !(vel[2] < 0.0 && pos[2] > z) {
            continue;
        }
        let p = intercept_point(pos, vel, z, gravity, 0.0);
        let in_reach = distance(p, limb.root) <= limb.reach;
        let in_time = (pos[2] - z) / -vel[2] >= distance(p, limb.effector) / limb.hand_speed;
        if in_reach && in_time {
            return z;
        }
    }
}

/// How the reaching limb is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimbChoice {
    /// The height split, the reach limit and the hysteresis (module header).
    Rule,
    /// The limb whose current end effector is nearest its aim, every tick (the rule's ablation).
    Nearest,
}

impl LimbChoice {
    /// The API name: "rule" or "nearest".
    pub fn name(self) -> &'static str {
        match self {
            LimbChoice::Rule => "rule",
            LimbChoice::Nearest => "nearest",
        }
    }
    /// Parses an API name; errors naming a bad one.
    pub fn parse(name: &str) -> SimResult<Self> {
        match name {
            "rule" => Ok(LimbChoice::Rule),
            "nearest" => Ok(LimbChoice::Nearest),
            _ => Err(SimError::invalid("limb choice", format!("'{name}'"), "rule or nearest")),
        }
    }
}

/// The limb-choice rule's settings (m).
#[derive(Clone, Copy, Debug)]
pub struct ChoiceParams {
    /// Above this mean aimed height (m) the arms are the candidates, below it the legs.
    pub leg_height: f64,
    /// A candidate farther than this (m) from its aim at rest does not reach.
    pub max_reach: f64,
    /// The hysteresis (m).
    pub switch_margin: f64,
    /// The rule or its ablation.
    pub choice: LimbChoice,
}

impl Default for ChoiceParams {
    fn default() -> Self {
        Self { leg_height: LEG_HEIGHT, max_reach: MAX_REACH, switch_margin: SWITCH_MARGIN, choice: LimbChoice::Rule }
    }
}

impl ChoiceParams {
    /// Errors naming the first setting out of its range.
    pub fn check(&self) -> SimResult<()> {
        if !self.leg_height.is_finite() {
            return Err(SimError::invalid("leg height", self.leg_height, "a finite number"));
        }
        if !(self.max_reach > 0.0) {
            return Err(SimError::invalid("maximum reach", self.max_reach, "a distance > 0 (m)"));
        }
        if !(self.switch_margin >= 0.0 && self.switch_margin.is_finite()) {
            return Err(SimError::invalid("switch margin", self.switch_margin, "a finite distance ≥ 0 (m)"));
        }
        Ok(())
    }
}

/// The reaching limb (an index into `LIMBS`) for each limb's aimed point `aimed` (world, m), or
/// None (module header). `rest[k]` is limb k's end effector at its rest posture, `kept` the
/// limb reaching now. `effector[k]`, where limb k's end effector is now, only the 'nearest'
/// ablation reads; it errors without them.
pub fn choose_limb(aimed: &[[f64; 3]; 4], rest: &[[f64; 3]; 4], effector: Option<&[[f64; 3]; 4]>, kept: Option<usize>, params: &ChoiceParams) -> SimResult<Option<usize>> {
    if params.choice == LimbChoice::Nearest {
        let effector = effector.ok_or_else(|| SimError { message: "the 'nearest' limb choice needs the end effectors where they are now".into() })?;
        return Ok(Some(nearest(|k| distance(aimed[k], effector[k]))));
    }
    let height = aimed.iter().map(|p| p[1]).sum::<f64>() / 4.0;
    let candidates: [usize; 2] = if height >= params.leg_height { [0, 1] } else { [2, 3] };
    let away = |k: usize| distance(aimed[k], rest[k]);
    let best = if away(candidates[1]) < away(candidates[0]) { candidates[1] } else { candidates[0] };
    if !(away(best) <= params.max_reach) {
        return Ok(None);
    }
    Ok(match kept {
        Some(k) if candidates.contains(&k) && away(k) <= away(best) + params.switch_margin => Some(k),
        _ => Some(best),
    })
}

/// The index in 0..4 with the least `cost` (the first on a tie).
fn nearest(cost: impl Fn(usize) -> f64) -> usize {
    (1..4).fold(0, |best, k| if cost(k) < cost(best) { k } else { best })
}

/// The teacher's settings: the planes, the limbs' reach and speed, the flight threshold and
/// the limb choice. `Default` is the cycle's default (the constants above).
#[derive(Clone, Copy, Debug)]
pub struct TeacherParams {
    /// The nearest plane z (m).
    pub near_z: f64,
    /// The farthest plane z (m).
    pub far_z: f64,
    /// The share of a limb's length its crossing must lie within.
    pub reach_share: f64,
    /// The end effector's assumed speed (m/s).
    pub hand_speed: f64,
    /// Below this speed (m/s) a ball is not flying.
    pub flight_min_speed: f64,
    /// The limb choice.
    pub choice: ChoiceParams,
}

impl Default for TeacherParams {
    fn default() -> Self {
        Self {
            near_z: INTERCEPT_Z,
            far_z: TEACHER_FAR_Z,
            reach_share: TEACHER_REACH_SHARE,
            hand_speed: TEACHER_HAND_SPEED,
            flight_min_speed: FLIGHT_MIN_SPEED,
            choice: ChoiceParams::default(),
        }
    }
}

impl TeacherParams {
    /// Errors naming the first setting out of its range.
    pub fn check(&self) -> SimResult<()> {
        let finite = |name: &str, v: f64| if v.is_finite() { Ok(()) } else { Err(SimError::invalid(name, v, "a finite number")) };
        finite("teacher near plane z", self.near_z)?;
        if !(self.far_z.is_finite() && self.far_z >= self.near_z) {
            return Err(SimError::invalid("teacher far plane z", self.far_z, &format!("a finite z ≥ the near plane's {}", self.near_z)));
        }
        if !(self.reach_share > 0.0 && self.reach_share <= 2.0) {
            return Err(SimError::invalid("teacher reach share", self.reach_share, "a share in (0, 2]"));
        }
        if !(self.hand_speed > 0.0 && self.hand_speed.is_finite()) {
            return Err(SimError::invalid("teacher hand speed", self.hand_speed, "a finite speed > 0 (m/s)"));
        }
        if !(self.flight_min_speed >= 0.0 && self.flight_min_speed.is_finite()) {
            return Err(SimError::invalid("flight minimum speed", self.flight_min_speed, "a finite speed ≥ 0 (m/s)"));
        }
        self.choice.check()
    }
}

/// What one teacher tick set.
#[derive(Clone, Debug, PartialEq)]
pub struct TeacherTick {
    /// Each limb's aim (world, m), in `LIMBS` order.
    pub aims: [[f64; 3]; 4],
    /// Each limb's end effector when the tick began (world, m).
    pub effectors: [[f64; 3]; 4],
    /// The limb sent to its aim (an index into `LIMBS`), or None.
    pub reaching: Option<usize>,
    /// Per eye (left, right): the saccade target (θ, φ; rad) and where the ball lay on the
    /// retina (α, β; rad); None when there is no ball.
    pub eyes: Option<[((f64, f64), (f64, f64)); 2]>,
}

/// The teacher's state between ticks: each limb's plane for the ball in flight and the limb
/// reaching (module header).
#[derive(Clone, Debug, Default)]
pub struct Teacher {
    planes: [Option<f64>; 4],
    reaching: Option<usize>,
}

impl Teacher {
    /// A teacher with no ball in flight.
    pub fn new() -> Self {
        Self::default()
    }

    /// Forgets the planes and the limb reaching (a new scene).
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The limb reaching after the last tick (an index into `LIMBS`).
    pub fn reaching(&self) -> Option<usize> {
        self.reaching
    }

    /// One tick (module header): sets `sim`'s eye, head and limb targets from the true ball.
    /// Errors naming a bad setting (nothing changes then) or a body without a limb's root.
    pub fn tick(&mut self, sim: &mut Simulation, params: &TeacherParams) -> SimResult<TeacherTick> {
        params.check()?;
        let ball = sim.ball().clone();
        let (pos, vel) = (ball.position.into(), ball.velocity.into());
        let flying = is_flying(pos, vel, params.near_z, params.flight_min_speed);
        // The ball flies under the model's gravity (world::ball `fly`), −Y.
        let gravity = -sim.model.gravity[1];
        let mut effectors = [[0.0; 3]; 4];
        let rest = sim.rest_end_effectors()?;
        let mut aims = [[0.0; 3]; 4];
        for (k, limb) in LIMBS.iter().enumerate() {
            effectors[k] = sim.end_effector(limb)?;
            if !flying {
                self.planes[k] = None;
            } else if self.planes[k].is_none() {
                let root = limb_root(sim, k)?;
                let reach = LimbReach { root, reach: params.reach_share * distance(rest[k], root), effector: effectors[k], hand_speed: params.hand_speed };
                self.planes[k] = Some(intercept_plane_z(pos, vel, &reach, params.near_z, params.far_z, gravity, PLANE_STEP));
            }
            aims[k] = intercept_point(pos, vel, self.planes[k].unwrap_or(params.near_z), gravity, params.flight_min_speed);
        }
        let mut reaching = None;
        let mut eyes = None;
        if ball.radius > 0.0 {
            let mut seen = [((0.0, 0.0), (0.0, 0.0)); 2];
            for (i, eye) in ["left", "right"].iter().enumerate() {
                let target = sim.eye_angles_toward(eye, pos)?;
                sim.set_eye_target(eye, target.0, target.1)?;
                seen[i] = (target, sim.retinal_angles_toward(eye, pos)?);
            }
            eyes = Some(seen);
            // The ball at the eyes gives no direction to look in: the last head target stays.
            let _ = sim.set_head_target_toward(pos);
            reaching = choose_limb(&aims, &rest, Some(&effectors), self.reaching, &params.choice)?;
        }
        for (k, limb) in LIMBS.iter().enumerate() {
            sim.set_limb_target(limb, (reaching == Some(k)).then_some(aims[k]))?;
        }
        self.reaching = reaching;
        Ok(TeacherTick { aims, effectors, reaching, eyes })
    }
}

/// Limb k's root: the origin of its shoulder's or hip's body (world, m). The trunk is fixed,
/// so it does not move.
fn limb_root(sim: &mut Simulation, k: usize) -> SimResult<[f64; 3]> {
    let name = LIMB_ROOT_BODY[k];
    let i = sim
        .model
        .bodies
        .iter()
        .position(|b| b.name == name)
        .ok_or_else(|| SimError { message: format!("the body has no segment '{name}' (the root of {})", LIMBS[k]) })?;
    crate::dynamics::kinematics::forward_kinematics(&sim.model, &mut sim.data, &sim.q);
    let t = &sim.data.x_world[i].trans;
    Ok([t[0], t[1], t[2]])
}

fn norm(v: [f64; 3]) -> f64 {
    v[0].hypot(v[1]).hypot(v[2])
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::GRAVITY;

    const G: f64 = GRAVITY;

    #[test]
    fn a_flying_ball_crosses_the_plane_on_its_parabola() {
        let (pos, vel) = ([0.1, 1.5, 3.0], [0.2, 1.0, -6.0]);
        let p = intercept_point(pos, vel, 0.3, G, 0.5);
        let t = (3.0 - 0.3) / 6.0;
        assert!((p[0] - (0.1 + 0.2 * t)).abs() < 1e-12 && (p[1] - (1.5 + t - 0.5 * G * t * t)).abs() < 1e-12 && p[2] == 0.3);
        // Slow, going away or past the plane: the ball itself.
        assert_eq!(intercept_point(pos, [0.0, 0.0, -0.4], 0.3, G, 0.5), pos);
        assert_eq!(intercept_point(pos, [0.0, 0.0, 6.0], 0.3, G, 0.5), pos);
        assert_eq!(intercept_point([0.0, 1.0, 0.2], vel, 0.3, G, 0.5), [0.0, 1.0, 0.2]);
        // A crossing below the floor is on the floor.
        assert_eq!(intercept_point([0.0, 0.1, 5.0], [0.0, -3.0, -2.0], 0.3, G, 0.5)[1], 0.0);
    }

    #[test]
    fn the_plane_is_the_farthest_in_reach_and_in_time() {
        let limb = LimbReach { root: [0.2, 1.2, 0.0], reach: 0.65, effector: [0.2, 0.6, 0.05], hand_speed: 3.0 };
        // A slow ball straight at the shoulder: every plane is in time, the farthest in reach wins.
        let z = intercept_plane_z([0.2, 1.2, 4.0], [0.0, 0.0, -2.0], &limb, 0.3, 0.6, 0.0, 0.02);
        assert!((z - 0.6).abs() < 1e-9, "{z}");
        // Out of reach everywhere: the near plane.
        let far = LimbReach { reach: 0.1, ..limb };
        assert_eq!(intercept_plane_z([0.2, 1.2, 4.0], [0.0, 0.0, -2.0], &far, 0.3, 0.6, 0.0, 0.02), 0.3);
        // Too fast for any plane: the near one.
        assert_eq!(intercept_plane_z([0.2, 1.2, 4.0], [0.0, 0.0, -20.0], &limb, 0.3, 0.6, 0.0, 0.02), 0.3);
        // Too fast for the far planes: the farthest the hand gets to first, one step nearer
        // than the first it would be late for.
        let late = |z: f64| (4.0 - z) / 14.0 < distance([0.2, 1.2, z], limb.effector) / 3.0;
        let z = intercept_plane_z([0.2, 1.2, 4.0], [0.0, 0.0, -14.0], &limb, 0.3, 0.6, 0.0, 0.02);
        assert!(z > 0.3 && z < 0.6 && !late(z) && late(z + 0.02), "{z}");
    }

    fn limbs_at(points: [[f64; 3]; 4]) -> [[f64; 3]; 4] {
        points
    }

    #[test]
    fn the_rule_splits_by_height_limits_the_reach_and_keeps_its_choice() {
        let rest = limbs_at([[0.2, 0.7, 0.1], [-0.2, 0.7, 0.1], [0.1, 0.1, 0.1], [-0.1, 0.1, 0.4]]);
        let p = ChoiceParams::default();
        let high = [[0.3, 1.0, 0.4]; 4];
        assert_eq!(choose_limb(&high, &rest, None, None, &p).unwrap(), Some(0));
        let low = [[-0.1, 0.2, 0.4]; 4];
        assert_eq!(choose_limb(&low, &rest, None, None, &p).unwrap(), Some(3));
        let far = [[5.0, 1.0, 4.0]; 4];
        assert_eq!(choose_limb(&far, &rest, None, None, &p).unwrap(), None);
        // The right arm is 2 cm worse than the left: kept within the margin, dropped beyond it.
        let nearly = [[0.01, 1.0, 0.4]; 4];
        let (l, r) = (distance(nearly[0], rest[0]), distance(nearly[1], rest[1]));
        assert!(l < r && r - l < p.switch_margin);
        assert_eq!(choose_limb(&nearly, &rest, None, Some(1), &p).unwrap(), Some(1));
        assert_eq!(choose_limb(&nearly, &rest, None, Some(1), &ChoiceParams { switch_margin: 0.0, ..p }).unwrap(), Some(0));
        // A kept leg does not stay when the ball is the arms'.
        assert_eq!(choose_limb(&high, &rest, None, Some(2), &p).unwrap(), Some(0));
        // Nearest: the current end effectors, no split or limit.
        let now = limbs_at([[9.0; 3], [9.0; 3], [5.0, 1.0, 4.1], [9.0; 3]]);
        let nearest = ChoiceParams { choice: LimbChoice::Nearest, ..p };
        assert_eq!(choose_limb(&far, &rest, Some(&now), None, &nearest).unwrap(), Some(2));
        assert!(choose_limb(&far, &rest, None, None, &nearest).unwrap_err().message.contains("end effectors"));
    }

    #[test]
    fn a_tick_sends_the_chosen_arm_to_the_crossing_of_its_plane_and_keeps_the_plane() {
        let mut sim = Simulation::new();
        sim.set_controller("oracle").unwrap();
        let (pos, vel) = ([0.15, 1.0, 4.0], [0.0, 1.5, -8.0]);
        sim.set_ball(pos, vel, 0.06).unwrap();
        let mut teacher = Teacher::new();
        let params = TeacherParams::default();
        let first = teacher.tick(&mut sim, &params).unwrap();
        let k = first.reaching.expect("an arm reaches");
        assert!(k < 2, "a ball at chest height is an arm's, got {}", LIMBS[k]);
        let aim = first.aims[k];
        assert!(aim[2] >= INTERCEPT_Z && aim[2] <= TEACHER_FAR_Z, "{aim:?}");
        assert_eq!(aim, intercept_point(pos, vel, aim[2], GRAVITY, 0.0));
        for (j, target) in sim.controller.limb_targets.iter().enumerate() {
            assert_eq!(*target, (j == k).then(|| aim.into()), "{}", LIMBS[j]);
        }
        // The eyes go to the ball; the ball lies where the retinal angles say.
        let ((theta, phi), (alpha, beta)) = first.eyes.unwrap()[0];
        assert_eq!((theta, phi), sim.eye_angles_toward("left", pos).unwrap());
        assert_eq!((alpha, beta), sim.retinal_angles_toward("left", pos).unwrap());
        // Ticks later, with the arm on its way and the ball nearer, the plane is the same.
        sim.step(100).unwrap();
        let ball = sim.ball().clone();
        let later = teacher.tick(&mut sim, &params).unwrap();
        assert_eq!(later.reaching, Some(k));
        assert!(later.effectors[k] != first.effectors[k]);
        assert_eq!(later.aims[k][2], aim[2]);
        assert_eq!(later.aims[k], intercept_point(ball.position.into(), ball.velocity.into(), aim[2], GRAVITY, 0.0));
        // A still ball out of reach: every aim is the ball, no limb reaches, all rest.
        sim.set_ball([0.0, 1.0, 3.0], [0.0; 3], 0.06).unwrap();
        let still = teacher.tick(&mut sim, &params).unwrap();
        assert!(still.aims.iter().all(|a| *a == [0.0, 1.0, 3.0]) && still.reaching.is_none());
        assert!(sim.controller.limb_targets.iter().all(Option::is_none));
        // No ball: no eye targets, no limb.
        sim.set_ball([0.0, 1.0, 3.0], [0.0; 3], 0.0).unwrap();
        let none = teacher.tick(&mut sim, &params).unwrap();
        assert!(none.eyes.is_none() && none.reaching.is_none());
    }

    #[test]
    fn bad_settings_are_named() {
        let bad = [
            (TeacherParams { far_z: 0.1, ..Default::default() }, "teacher far plane z"),
            (TeacherParams { hand_speed: 0.0, ..Default::default() }, "teacher hand speed"),
            (TeacherParams { flight_min_speed: f64::NAN, ..Default::default() }, "flight minimum speed"),
            (TeacherParams { choice: ChoiceParams { max_reach: -1.0, ..Default::default() }, ..Default::default() }, "maximum reach"),
        ];
        for (params, name) in bad {
            let e = params.check().unwrap_err();
            assert!(e.message.contains(name), "{}", e.message);
        }
        assert!(TeacherParams::default().check().is_ok());
        assert!(LimbChoice::parse("closest").unwrap_err().message.contains("'closest'"));
    }
}
