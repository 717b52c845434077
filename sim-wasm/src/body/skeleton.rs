//! The seated human skeleton: a fixed torso and pelvis on a stool, and the articulated chains
//! rooted on them. At this stage: both arms (shoulder 3 DOF, elbow 1, forearm rotation 1,
//! wrist 2; the hand is the end effector). The neck-head complex, legs and eyes slot in as
//! further chains on the same fixed base.
//!
//! Frames: world right-handed, +Y up, the human faces +Z, origin on the floor below the
//! pelvis; the human's left is +X. At q = 0 the arms hang straight down with the palms
//! facing forward (anatomical position) and every body frame is parallel to the world frame.

use super::anthropometry::{Segment, FOREARM, HAND, UPPER_ARM};
use crate::dynamics::{Body, Capsule, JointSpring, Model, ModelBuilder};
use crate::spatial::{RigidInertia, Transform, Vec3};

/// Height of the stool's seat above the floor (m).
pub const SEAT_HEIGHT: f64 = 0.46;
/// Shoulder (glenohumeral) joint centre, left side (m); the right one mirrors x.
pub const LEFT_SHOULDER: [f64; 3] = [0.18, 1.03, 0.0];
/// Damping of the arm joints (N·m·s/rad): passive tissue, so the swinging arms come to rest.
pub const ARM_JOINT_DAMPING: f64 = 0.15;

/// Body side. The human's left is +X.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The human's left (+X).
    Left,
    /// The human's right (−X).
    Right,
}

impl Side {
    fn prefix(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
    /// Mirrors an axial vector (rotation axis) across the sagittal plane for the right side.
    fn axis(self, x: f64, y: f64, z: f64) -> Vec3 {
        match self {
            Side::Left => Vec3::new(x, y, z),
            Side::Right => Vec3::new(x, -y, -z),
        }
    }
    /// Mirrors a point across the sagittal plane for the right side.
    fn point(self, p: [f64; 3]) -> Vec3 {
        match self {
            Side::Left => Vec3::new(p[0], p[1], p[2]),
            Side::Right => Vec3::new(-p[0], p[1], p[2]),
        }
    }
}

/// The skeleton model and its starting pose.
#[derive(Clone, Debug)]
pub struct Skeleton {
    /// The articulated model.
    pub model: Model,
    /// Joint angles of the starting pose (rad), len nv.
    pub initial_q: Vec<f64>,
}

/// Builds the seated human with its default starting pose: the left arm raised forward, the
/// right arm raised sideways, so both swing down under gravity.
pub fn seated_human() -> Skeleton {
    let mut b = ModelBuilder::new();
    add_fixed_body(&mut b);
    add_arm(&mut b, Side::Left);
    add_arm(&mut b, Side::Right);
    let model = b.build();
    let mut initial_q = vec![0.0; model.nv()];
    for (name, angle) in [
        ("left_shoulder_flexion", 1.4),
        ("left_elbow_flexion", 0.5),
        ("right_shoulder_abduction", 1.2),
        ("right_shoulder_rotation", 0.3),
        ("right_elbow_flexion", 0.8),
    ] {
        initial_q[model.joint_index(name).expect("joint exists")] = angle;
    }
    Skeleton { model, initial_q }
}

/// Torso, shoulder girdle, pelvis and (for now static) legs: drawn and ray-traced, not simulated.
fn add_fixed_body(b: &mut ModelBuilder) {
    let cap = |a: [f64; 3], bb: [f64; 3], radius: f64| Capsule { a: Vec3::from(a), b: Vec3::from(bb), radius };
    let [sx, sy, _] = LEFT_SHOULDER;
    b.add_fixed_shape(cap([0.0, 0.62, -0.02], [0.0, 0.98, -0.02], 0.14)); // trunk
    b.add_fixed_shape(cap([-sx + 0.04, sy + 0.02, -0.01], [sx - 0.04, sy + 0.02, -0.01], 0.055)); // shoulder girdle
    b.add_fixed_shape(cap([0.0, 1.08, 0.0], [0.0, 1.16, 0.01], 0.05)); // neck (articulated in a later stage)
    b.add_fixed_shape(cap([0.0, 1.28, 0.02], [0.0, 1.28, 0.02], 0.10)); // head
    b.add_fixed_shape(cap([-0.11, 0.56, 0.0], [0.11, 0.56, 0.0], 0.09)); // pelvis
    for x in [0.095, -0.095] {
        b.add_fixed_shape(cap([x, 0.55, 0.02], [x, 0.55, 0.44], 0.07)); // thigh
        b.add_fixed_shape(cap([x, 0.55, 0.44], [x, 0.09, 0.46], 0.05)); // shank
        b.add_fixed_shape(cap([x, 0.05, 0.42], [x, 0.04, 0.62], 0.04)); // foot
    }
}

/// Adds one arm: seven revolute joints, three of them carrying the upper arm, forearm and hand.
fn add_arm(b: &mut ModelBuilder, side: Side) {
    let s = side.prefix();
    let damped = JointSpring { damping: ARM_JOINT_DAMPING, ..JointSpring::FREE };
    let shoulder = Transform::translation(side.point(LEFT_SHOULDER));
    let elbow = Transform::translation(Vec3::new(0.0, -UPPER_ARM.length(), 0.0));
    let wrist = Transform::translation(Vec3::new(0.0, -FOREARM.length(), 0.0));
    let bone = |seg: &Segment, radius: f64, extra: f64| Capsule {
        a: Vec3::zeros(),
        b: Vec3::new(0.0, -(seg.length() + extra), 0.0),
        radius,
    };
    // Joint axes chosen so that a positive angle is the anatomical motion named.
    let joints: [(&str, Transform, Vec3, Option<(&Segment, Capsule)>); 7] = [
        ("shoulder_flexion", shoulder, side.axis(-1.0, 0.0, 0.0), None),
        ("shoulder_abduction", Transform::identity(), side.axis(0.0, 0.0, 1.0), None),
        ("shoulder_rotation", Transform::identity(), side.axis(0.0, -1.0, 0.0), Some((&UPPER_ARM, bone(&UPPER_ARM, 0.04, 0.0)))),
        ("elbow_flexion", elbow, side.axis(-1.0, 0.0, 0.0), None),
        ("forearm_pronation", Transform::identity(), side.axis(0.0, -1.0, 0.0), Some((&FOREARM, bone(&FOREARM, 0.032, 0.0)))),
        ("wrist_flexion", wrist, side.axis(-1.0, 0.0, 0.0), None),
        // The drawn hand reaches the fingertips (≈ 2.2 × the wrist–MET3 length).
        ("wrist_deviation", Transform::identity(), side.axis(0.0, 0.0, 1.0), Some((&HAND, bone(&HAND, 0.03, 1.2 * HAND.length())))),
    ];
    let mut parent = None;
    for (joint, placement, axis, segment) in joints {
        let (inertia, shape) = match segment {
            Some((seg, capsule)) => (seg.inertia_hanging(), Some(capsule)),
            None => (RigidInertia::zero(), None),
        };
        let body_name = match joint {
            "shoulder_rotation" => format!("{s}_upper_arm"),
            "forearm_pronation" => format!("{s}_forearm"),
            "wrist_deviation" => format!("{s}_hand"),
            j => format!("{s}_{j}_link"),
        };
        let index = b.add(Body {
            name: body_name,
            joint_name: format!("{s}_{joint}"),
            parent,
            placement,
            axis,
            inertia,
            spring: damped,
            shape,
        });
        parent = Some(index);
    }
}
