//! The seated human skeleton: torso, pelvis and stool fixed; five articulated chains rooted on
//! them — the neck-head complex (T1 → C7 … C1 → skull, 8 joints × 3 DOF), two arms
//! (shoulder 3, elbow 1, forearm rotation 1, wrist 2; the hand is the end effector) and two
//! legs (hip 3, knee 1, ankle 2; the foot is the end effector) — and two kinematic eyes in the
//! skull. Every 3-DOF joint is three revolute axes through one point (massless intermediate
//! bodies), in the order named by its joints.
//!
//! Frames: world right-handed, +Y up, the human faces +Z, origin on the floor below the
//! pelvis; the human's left is +X. At q = 0 the neck is upright, the arms and legs hang
//! straight down (standing anatomical position, palms forward) and every body frame is
//! parallel to the world frame. Joint axes are chosen so that a positive angle is the
//! anatomical motion named (flexion, abduction, internal rotation, pronation, dorsiflexion,
//! inversion; for the neck: flexion, lateral bending and axial rotation toward the left).
//!
//! Ranges of motion (degrees, per joint, in the tables below) follow the clinical norms of the
//! American Academy of Orthopaedic Surgeons (Greene & Heckman 1994); the cervical ranges are
//! the totals of White & Panjabi (1990) shared among the eight joints, with most axial
//! rotation at C1–C2. They are enforced by the smooth limit springs of `JointSpring`.

use super::anthropometry::*;
use crate::dynamics::{Body, Capsule, ContactPoint, EndEffector, EyeMount, JointSpring, Model, ModelBuilder, Support};
use crate::spatial::{Mat3, RigidInertia, Transform, Vec3};

/// Height of the stool's seat above the floor (m).
pub const SEAT_HEIGHT: f64 = 0.43;
/// Seat disc: centre (x, z) and radius (m).
pub const SEAT_DISC: (f64, f64, f64) = (0.0, 0.15, 0.22);
/// Shoulder (glenohumeral) joint centre, left side (m); the right one mirrors x.
pub const LEFT_SHOULDER: [f64; 3] = [0.18, 1.00, 0.0];
/// Hip joint centre, left side (m).
pub const LEFT_HIP: [f64; 3] = [0.09, 0.52, 0.02];
/// The T1–C7 joint, base of the neck (m).
pub const T1: [f64; 3] = [0.0, 1.04, -0.04];
/// Forward inclination of the cervical column in the natural pose (dz per dy): the neck leans
/// forward from T1 (≈ 14°), putting the atlas ≈ 3.5 cm in front of T1, as in a relaxed seated posture.
pub const NECK_FORWARD_LEAN: f64 = 0.25;
/// Joint-to-joint spacing of the cervical spine (m).
pub const VERTEBRA_SPACING: f64 = 0.02;
/// Joint damping (N·m·s/rad) of the arms, legs and neck: passive tissue (not given by the thesis).
pub const ARM_JOINT_DAMPING: f64 = 0.25;
/// Leg joint damping (N·m·s/rad).
pub const LEG_JOINT_DAMPING: f64 = 0.5;
/// Neck joint damping (N·m·s/rad).
pub const NECK_JOINT_DAMPING: f64 = 0.3;

/// Body side. The human's left is +X.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The human's left (+X).
    Left,
    /// The human's right (−X).
    Right,
}

impl Side {
    /// "left" or "right".
    pub fn prefix(self) -> &'static str {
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
    /// The natural pose (rad): relaxed seated posture — neck upright, arms hanging with the
    /// elbows slightly bent, hips and knees at 90°. Muscle rest lengths are measured here.
    pub natural_q: Vec<f64>,
}

/// One revolute joint of a chain and, if it carries one, its segment.
struct JointDef {
    joint: String,
    placement: Transform,
    axis: Vec3,
    range_deg: (f64, f64),
    stiffness: f64,
    damping: f64,
    segment: Option<(String, RigidInertia, Capsule)>,
}

fn joint(joint: String, placement: Transform, axis: Vec3, range_deg: (f64, f64), stiffness: f64, damping: f64) -> JointDef {
    JointDef { joint, placement, axis, range_deg, stiffness, damping, segment: None }
}

impl JointDef {
    fn carrying(mut self, name: String, inertia: RigidInertia, shape: Capsule) -> Self {
        self.segment = Some((name, inertia, shape));
        self
    }
}

/// Adds a chain of joints rooted at `parent`; returns the body index of each joint.
fn add_chain(b: &mut ModelBuilder, parent: Option<usize>, joints: Vec<JointDef>) -> Vec<usize> {
    let mut parent = parent;
    let mut indices = Vec::with_capacity(joints.len());
    for j in joints {
        let (name, inertia, shape) = match j.segment {
            Some((name, inertia, shape)) => (name, inertia, Some(shape)),
            None => (format!("{}_link", j.joint), RigidInertia::zero(), None),
        };
        let spring = JointSpring {
            stiffness: j.stiffness,
            damping: j.damping,
            rest: 0.0,
            lower: j.range_deg.0.to_radians(),
            upper: j.range_deg.1.to_radians(),
        };
        let index = b.add(Body { name, joint_name: j.joint, parent, placement: j.placement, axis: j.axis, inertia, spring, shape });
        indices.push(index);
        parent = Some(index);
    }
    indices
}

fn capsule(a: [f64; 3], b: [f64; 3], radius: f64) -> Capsule {
    Capsule { a: Vec3::from(a), b: Vec3::from(b), radius }
}

fn inertia(mass: f64, com: [f64; 3], moments: [f64; 3]) -> RigidInertia {
    RigidInertia { mass, com: Vec3::from(com), inertia_com: Mat3::from_diagonal(&Vec3::from(moments)) }
}

/// Builds the seated human with its default starting pose: seated (hips and knees flexed,
/// feet on the floor), the neck upright, the left arm raised forward and the right arm
/// raised sideways, so that without muscles the arms swing down and the head droops.
pub fn seated_human() -> Skeleton {
    let mut b = ModelBuilder::new();
    add_fixed_body(&mut b);
    add_neck(&mut b);
    for side in [Side::Left, Side::Right] {
        add_arm(&mut b, side);
    }
    for side in [Side::Left, Side::Right] {
        add_leg(&mut b, side);
    }
    let model = b.build();
    let mut initial_q = vec![0.0; model.nv()];
    let pose = [
        ("left_shoulder_flexion", 1.4),
        ("left_elbow_flexion", 0.5),
        ("right_shoulder_abduction", 1.2),
        ("right_shoulder_rotation", 0.3),
        ("right_elbow_flexion", 0.8),
        ("left_hip_flexion", 1.5708),
        ("right_hip_flexion", 1.5708),
        ("left_knee_flexion", 1.5708),
        ("right_knee_flexion", 1.5708),
    ];
    for (name, angle) in pose {
        initial_q[model.joint_index(name).expect("joint exists")] = angle;
    }
    let mut natural_q = vec![0.0; model.nv()];
    for (name, angle) in [
        ("left_elbow_flexion", 0.35),
        ("right_elbow_flexion", 0.35),
        ("left_hip_flexion", 1.5708),
        ("right_hip_flexion", 1.5708),
        ("left_knee_flexion", 1.5708),
        ("right_knee_flexion", 1.5708),
    ] {
        natural_q[model.joint_index(name).expect("joint exists")] = angle;
    }
    Skeleton { model, initial_q, natural_q }
}

/// Trunk, shoulder girdle and pelvis (drawn and ray-traced, not simulated), floor and seat.
fn add_fixed_body(b: &mut ModelBuilder) {
    let [sx, sy, _] = LEFT_SHOULDER;
    b.add_fixed_shape(capsule([0.0, 0.62, -0.03], [0.0, 0.93, -0.03], 0.14)); // trunk
    b.add_fixed_shape(capsule([-sx + 0.04, sy + 0.02, -0.02], [sx - 0.04, sy + 0.02, -0.02], 0.055)); // shoulder girdle
    b.add_fixed_shape(capsule([-0.1, 0.55, -0.03], [0.1, 0.55, -0.03], 0.1)); // pelvis
    b.add_support(Support { height: 0.0, center_x: 0.0, center_z: 0.0, extent: f64::INFINITY });
    let (cx, cz, r) = SEAT_DISC;
    b.add_support(Support { height: SEAT_HEIGHT, center_x: cx, center_z: cz, extent: r });
}

/// Neck-head: 8 three-axis joints T1–C7, C7–C6, …, C2–C1, C1–skull, named after the bone they
/// move; masses and stiffnesses of thesis table B.2.
fn add_neck(b: &mut ModelBuilder) {
    let levels = ["c7", "c6", "c5", "c4", "c3", "c2", "c1", "skull"];
    let mut parent = None;
    for (k, level) in levels.iter().enumerate() {
        let placement = if k == 0 { Transform::translation(Vec3::from(T1)) } else { Transform::translation(Vec3::new(0.0, VERTEBRA_SPACING, NECK_FORWARD_LEAN * VERTEBRA_SPACING)) };
        let is_skull = *level == "skull";
        let (k_bend, k_twist) = if is_skull { SKULL_JOINT_STIFFNESS } else { VERTEBRA_JOINT_STIFFNESS };
        // Per-joint ranges: flexion/extension, lateral bending, axial rotation (most at C1–C2).
        let rotation_range = if *level == "c1" { 40.0 } else { 6.0 };
        let (segment_inertia, shape) = if is_skull {
            // Skull as a uniform ellipsoid of semi-axes 0.075 (x), 0.11 (y), 0.095 (z) m.
            let m = SKULL_MASS;
            let moments = [m / 5.0 * (0.11f64.powi(2) + 0.095f64.powi(2)), m / 5.0 * (0.075f64.powi(2) + 0.095f64.powi(2)), m / 5.0 * (0.075f64.powi(2) + 0.11f64.powi(2))];
            (inertia(m, [0.0, 0.05, 0.02], moments), capsule([0.0, 0.06, 0.005], [0.0, 0.08, 0.015], 0.092))
        } else {
            let m = VERTEBRA_MASS;
            (inertia(m, [0.0, 0.5 * VERTEBRA_SPACING, 0.0], [4e-5; 3]), capsule([-0.011, 0.5 * VERTEBRA_SPACING, 0.0], [0.011, 0.5 * VERTEBRA_SPACING, 0.0], 0.008))
        };
        let joints = vec![
            joint(format!("{level}_flexion"), placement, Vec3::new(1.0, 0.0, 0.0), (-10.0, 10.0), k_bend, NECK_JOINT_DAMPING),
            joint(format!("{level}_lateral_bending"), Transform::identity(), Vec3::new(0.0, 0.0, -1.0), (-6.0, 6.0), k_bend, NECK_JOINT_DAMPING),
            joint(format!("{level}_axial_rotation"), Transform::identity(), Vec3::new(0.0, 1.0, 0.0), (-rotation_range, rotation_range), k_twist, NECK_JOINT_DAMPING)
                .carrying(level.to_string(), segment_inertia, shape),
        ];
        parent = add_chain(b, parent, joints).last().copied();
    }
    let skull = parent.expect("neck has a skull");
    for (name, x) in [("left", 0.032), ("right", -0.032)] {
        b.add_eye(EyeMount { name: name.to_string(), body: skull, center: Vec3::new(x, 0.075, 0.08), radius: 0.012 });
    }
}

fn along_y(length: f64) -> Transform {
    Transform::translation(Vec3::new(0.0, -length, 0.0))
}

/// One arm: shoulder (flexion, abduction, rotation), elbow flexion, forearm pronation, wrist
/// (flexion, deviation); segments of de Leva (1996).
fn add_arm(b: &mut ModelBuilder, side: Side) {
    let s = side.prefix();
    let d = ARM_JOINT_DAMPING;
    let bone = |len: f64, radius: f64| capsule([0.0, 0.0, 0.0], [0.0, -len, 0.0], radius);
    let joints = vec![
        joint(format!("{s}_shoulder_flexion"), Transform::translation(side.point(LEFT_SHOULDER)), side.axis(-1.0, 0.0, 0.0), (-60.0, 180.0), 0.0, d),
        joint(format!("{s}_shoulder_abduction"), Transform::identity(), side.axis(0.0, 0.0, 1.0), (-30.0, 180.0), 0.0, d),
        joint(format!("{s}_shoulder_rotation"), Transform::identity(), side.axis(0.0, -1.0, 0.0), (-90.0, 70.0), 0.0, d)
            .carrying(format!("{s}_upper_arm"), UPPER_ARM.inertia_hanging(), bone(UPPER_ARM.length(), 0.04)),
        joint(format!("{s}_elbow_flexion"), along_y(UPPER_ARM.length()), side.axis(-1.0, 0.0, 0.0), (0.0, 145.0), 0.0, d),
        joint(format!("{s}_forearm_pronation"), Transform::identity(), side.axis(0.0, -1.0, 0.0), (-5.0, 160.0), 0.0, d)
            .carrying(format!("{s}_forearm"), FOREARM.inertia_hanging(), bone(FOREARM.length(), 0.032)),
        joint(format!("{s}_wrist_flexion"), along_y(FOREARM.length()), side.axis(-1.0, 0.0, 0.0), (-70.0, 80.0), 0.0, d),
        // The drawn hand reaches the fingertips (≈ 2.2 × the wrist–MET3 length).
        joint(format!("{s}_wrist_deviation"), Transform::identity(), side.axis(0.0, 0.0, 1.0), (-30.0, 20.0), 0.0, d)
            .carrying(format!("{s}_hand"), HAND.inertia_hanging(), bone(2.2 * HAND.length(), 0.03)),
    ];
    let hand = *add_chain(b, None, joints).last().expect("arm has a hand");
    // The palm centre: third metacarpale (de Leva's hand length), slightly palmar.
    b.add_end_effector(EndEffector { limb: format!("{s}_arm"), body: hand, point: Vec3::new(0.0, -HAND.length(), 0.01) });
}

/// One leg: hip (flexion, abduction, rotation), knee flexion, ankle (dorsiflexion, inversion);
/// segments of de Leva (1996). The thigh rests on the seat and the foot on the floor through
/// contact points.
fn add_leg(b: &mut ModelBuilder, side: Side) {
    let s = side.prefix();
    let d = LEG_JOINT_DAMPING;
    // The foot frame's origin is the ankle; the sole runs from the heel to the toe tip along +Z.
    let (heel, toe, sole) = ([0.0, -0.075, -0.05], FOOT.length() - 0.05, -0.075);
    let [fx, fy, fz] = FOOT.principal_moments();
    let foot_com = [0.0, -0.05, heel[2] + FOOT.com_fraction * FOOT.length()];
    let foot_inertia = inertia(FOOT.mass(), foot_com, [fx, fz, fy]); // long axis along z
    let joints = vec![
        joint(format!("{s}_hip_flexion"), Transform::translation(side.point(LEFT_HIP)), side.axis(-1.0, 0.0, 0.0), (-20.0, 125.0), 0.0, d),
        joint(format!("{s}_hip_abduction"), Transform::identity(), side.axis(0.0, 0.0, 1.0), (-30.0, 45.0), 0.0, d),
        joint(format!("{s}_hip_rotation"), Transform::identity(), side.axis(0.0, -1.0, 0.0), (-45.0, 40.0), 0.0, d)
            .carrying(format!("{s}_thigh"), THIGH.inertia_hanging(), capsule([0.0, 0.0, 0.0], [0.0, -THIGH.length(), 0.0], 0.06)),
        joint(format!("{s}_knee_flexion"), along_y(THIGH.length()), side.axis(1.0, 0.0, 0.0), (0.0, 140.0), 0.0, d)
            .carrying(format!("{s}_shank"), SHANK.inertia_hanging(), capsule([0.0, 0.0, 0.0], [0.0, -SHANK.length(), 0.0], 0.045)),
        joint(format!("{s}_ankle_dorsiflexion"), along_y(SHANK.length()), side.axis(-1.0, 0.0, 0.0), (-50.0, 20.0), 0.0, d),
        joint(format!("{s}_ankle_inversion"), Transform::identity(), side.axis(0.0, 0.0, -1.0), (-20.0, 35.0), 0.0, d)
            .carrying(format!("{s}_foot"), foot_inertia, capsule([0.0, sole + 0.025, heel[2] + 0.03], [0.0, sole + 0.02, toe - 0.02], 0.035)),
    ];
    let bodies = add_chain(b, None, joints);
    let (thigh, foot) = (bodies[2], bodies[5]);
    // The ball of the foot, on the sole under the metatarsal heads.
    b.add_end_effector(EndEffector { limb: format!("{s}_leg"), body: foot, point: Vec3::new(0.0, sole, toe - 0.06) });
    for along in [0.08, 0.30] {
        b.add_contact(ContactPoint { body: thigh, point: Vec3::new(0.0, -along, 0.0), radius: 0.09 });
    }
    for p in [[0.0, sole, heel[2] + 0.02], [0.03, sole, toe - 0.05], [-0.03, sole, toe - 0.05]] {
        b.add_contact(ContactPoint { body: foot, point: side.point(p), radius: 0.01 });
    }
}
