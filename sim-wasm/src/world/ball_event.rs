//! The ball's events, queued per step and taken by the bindings: `contact` (one per new
//! contact with a segment or surface, not one per step) and `miss` (a shot passed the human
//! without touching a limb; the rule is in `world::ball_dynamics`).

use crate::spatial::Vec3;

/// What the ball touched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Collider {
    /// A moving body's capsule (`model.bodies` index).
    Body(usize),
    /// A fixed body capsule (`model.fixed_shapes` index: trunk, shoulder girdle, pelvis).
    Torso(usize),
    /// The stool: 0 the seat, 1–4 the legs.
    Stool(usize),
    /// The floor.
    Floor,
    /// A sloped plane (`world.slopes` index).
    Slope(usize),
    /// A cannon capsule (`Cannon::shapes` index).
    Cannon(usize),
}

/// Why a shot counts as a miss.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MissReason {
    /// The ball's centre crossed behind the human's back (z < `MISS_PLANE_Z`).
    Behind,
    /// The ball came to rest on something without having touched a limb.
    Rest,
    /// The ball left the region around the human and the cannon.
    OutOfBounds,
    /// The shot was still unresolved `MAX_SHOT_TIME` after it was fired.
    Timeout,
}

impl MissReason {
    /// "behind", "rest", "out_of_bounds" or "timeout".
    pub fn as_str(self) -> &'static str {
        match self {
            MissReason::Behind => "behind",
            MissReason::Rest => "rest",
            MissReason::OutOfBounds => "out_of_bounds",
            MissReason::Timeout => "timeout",
        }
    }
}

/// What happened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BallEventKind {
    /// A new contact with `Collider`.
    Contact(Collider),
    /// A shot missed.
    Miss(MissReason),
}

/// One event, as queued during the step (no strings: nothing allocates in a step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallEvent {
    /// What happened.
    pub kind: BallEventKind,
    /// Simulated time at the end of the step (s).
    pub time: f64,
    /// Contact: the point on the touched surface; miss: the ball's centre (world, m).
    pub point: Vec3,
    /// Contact: approach speed along the normal, −(v_ball − v_surface)·n (m/s); miss: |v_ball|.
    pub speed: f64,
    /// Contact: impulse the ball received at this first touch (N·s, world); the touched body
    /// received the opposite. Miss: zero.
    pub impulse: Vec3,
    /// Which shot (1, 2, ... counted by `fire_cannon` and by `set_ball` with a velocity); 0 before any.
    pub shot: u64,
}

/// An event with its names resolved, for the bindings.
#[derive(Clone, Debug, PartialEq)]
pub struct BallEventRecord {
    /// "contact" or "miss".
    pub kind: &'static str,
    /// Simulated time (s).
    pub time: f64,
    /// Contact: the segment (a body name such as "right_forearm" or "skull"; "torso",
    /// "stool_seat", "stool_leg", "floor", "slope", "cannon"); miss: "".
    pub segment: String,
    /// Contact: "left_arm", "right_arm", "left_leg", "right_leg", "head", "torso", "stool",
    /// "floor", "slope" or "cannon"; miss: "".
    pub part: &'static str,
    /// Miss: "behind", "rest", "out_of_bounds" or "timeout"; contact: "".
    pub reason: &'static str,
    /// See `BallEvent::point` (m).
    pub point: [f64; 3],
    /// See `BallEvent::speed` (m/s).
    pub speed: f64,
    /// See `BallEvent::impulse` (N·s).
    pub impulse: [f64; 3],
    /// See `BallEvent::shot`.
    pub shot: u64,
}

impl BallEventRecord {
    /// The record as a JSON object with every field: {kind, time, segment, part, reason,
    /// point, speed, impulse, shot}.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "kind": self.kind, "time": self.time, "segment": self.segment, "part": self.part, "reason": self.reason,
            "point": self.point, "speed": self.speed, "impulse": self.impulse, "shot": self.shot,
        })
    }
}
