//! Which controller drives the muscles (`ControllerKind`), the targets it pursues and the
//! control rate (`Controller`, kept inside `Simulation`).

use crate::spatial::Vec3;

/// The limbs, in the order used by targets and synthesis.
pub const LIMBS: [&str; 4] = ["left_arm", "right_arm", "left_leg", "right_leg"];

/// Which controller sets the voluntary activations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// Activations stay as set by the user.
    None,
    /// Inverse kinematics + inverse dynamics + muscle optimisation every control tick.
    Oracle,
    /// Activations are set from outside every tick (the DNN controller in the browser).
    External,
}

impl ControllerKind {
    /// The API name: "none", "oracle" or "external".
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::None => "none",
            ControllerKind::Oracle => "oracle",
            ControllerKind::External => "external",
        }
    }
    /// Parses an API name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "none" => Some(ControllerKind::None),
            "oracle" => Some(ControllerKind::Oracle),
            "external" => Some(ControllerKind::External),
            _ => None,
        }
    }
}

/// Controller choice, targets and rate.
#[derive(Clone, Debug)]
pub struct Controller {
    /// The active controller.
    pub kind: ControllerKind,
    /// Head orientation target (θ yaw toward the left, φ pitch up; rad, egocentric).
    pub head_target: (f64, f64),
    /// End-effector target per limb (world, m); None holds the natural posture.
    pub limb_targets: [Option<Vec3>; 4],
    /// Physics steps per control tick.
    pub period_steps: u64,
    /// Physics steps taken since the controller was chosen.
    pub steps: u64,
    /// Joint-space targets q* of the last tick (rad, len nv).
    pub q_target: Vec<f64>,
    /// Per group (in `muscle::GROUPS` order): whether `q_target` holds an oracle solution
    /// for that group's joints, which seeds the next tick's inverse kinematics.
    pub q_target_set: [bool; 5],
    /// Last error message of the oracle (e.g. a solver failure), if any.
    pub last_error: Option<String>,
    /// Which muscle groups (in `muscle::GROUPS` order) the oracle drives; the others keep
    /// their activations (e.g. a holding pattern) — synthesis drives one group at a time.
    pub groups: [bool; 5],
    /// Per group (in `muscle::GROUPS` order): the largest joint-space error (rad) the oracle's
    /// PD law acts on per tick, which sets how fast the group moves (`ORACLE_STEP_LIMIT` by
    /// default; `Simulation::set_oracle_step_limit`).
    pub step_limit: [f64; 5],
}

/// Largest joint-space error the PD law acts on per tick (rad), by default: with kp and kd
/// it caps a joint's speed near kp·ORACLE_STEP_LIMIT/kd = 2.7 rad/s, the unhurried pace of the motor
/// training data. A group's limit can be raised (`Simulation::set_oracle_step_limit`) for fast movements.
pub const ORACLE_STEP_LIMIT: f64 = 0.3;

/// Control ticks per second of the oracle (physics steps per tick = 1 / (rate·dt)).
pub const CONTROL_RATE_HZ: f64 = 50.0;

impl Controller {
    /// No controller, neutral targets, for `nv` joints.
    pub fn new(nv: usize) -> Self {
        Self {
            kind: ControllerKind::None,
            head_target: (0.0, 0.0),
            limb_targets: [None; 4],
            period_steps: 20,
            steps: 0,
            q_target: vec![0.0; nv],
            q_target_set: [false; 5],
            last_error: None,
            groups: [true; 5],
            step_limit: [ORACLE_STEP_LIMIT; 5],
        }
    }
}
