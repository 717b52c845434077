//! The articulated-body model (constant) and its preallocated workspace `Data` (mutable),
//! after Pinocchio's `Model` / `Data` split: algorithms read the model and write only `Data`.
//!
//! Every joint is a 1-DOF revolute joint; a 3-DOF joint is three revolute joints meeting at
//! one point with massless intermediate bodies. Body `i` carries joint `i`, so nq = nv = the
//! number of bodies, and parents always precede children (`parent[i] < i`), which the
//! recursive algorithms and the tree-sparse factorisation rely on.

use super::support::{ContactPoint, Support};
use crate::spatial::{Force, Motion, RigidInertia, SpatialMatrix, Transform, Vec3};

/// Stiffness of the smooth range-of-motion limits (N·m/rad): beyond a joint's anatomical range
/// a stiff linear spring pushes it back (force continuous at the boundary, implicit like the
/// joint springs so it stays stable at Δt = 1 ms).
pub const LIMIT_STIFFNESS: f64 = 300.0;

/// Gravitational acceleration (m/s²), its magnitude along −Y (world +Y is up).
pub const GRAVITY: f64 = 9.81;

/// Passive joint behaviour: a damped rotational spring τ = −ks(q − q0) − kd·q̇ (thesis eq. 3.1)
/// plus the range-of-motion limit spring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSpring {
    /// Stiffness ks (N·m/rad).
    pub stiffness: f64,
    /// Damping kd (N·m·s/rad).
    pub damping: f64,
    /// Rest angle q0 (rad).
    pub rest: f64,
    /// Lower end of the anatomical range (rad).
    pub lower: f64,
    /// Upper end of the anatomical range (rad).
    pub upper: f64,
}

impl JointSpring {
    /// No spring, no damping, no limits.
    pub const FREE: JointSpring =
        JointSpring { stiffness: 0.0, damping: 0.0, rest: 0.0, lower: f64::NEG_INFINITY, upper: f64::INFINITY };

    /// Passive torque (N·m) at (q rad, q̇ rad/s) and its stiffness −∂τ/∂q (N·m/rad).
    #[inline]
    pub fn torque(&self, q: f64, qd: f64) -> (f64, f64) {
        let mut tau = -self.stiffness * (q - self.rest) - self.damping * qd;
        let mut k = self.stiffness;
        if q < self.lower {
            tau -= LIMIT_STIFFNESS * (q - self.lower);
            k += LIMIT_STIFFNESS;
        } else if q > self.upper {
            tau -= LIMIT_STIFFNESS * (q - self.upper);
            k += LIMIT_STIFFNESS;
        }
        (tau, k)
    }

    /// Potential energy stored in the spring and the limit spring (J).
    pub fn energy(&self, q: f64) -> f64 {
        let over = if q < self.lower { q - self.lower } else if q > self.upper { q - self.upper } else { 0.0 };
        0.5 * self.stiffness * (q - self.rest).powi(2) + 0.5 * LIMIT_STIFFNESS * over * over
    }
}

/// A capsule from `a` to `b` (body frame, m) of `radius` (m): the drawn and ray-traced bone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// First end, body frame (m).
    pub a: Vec3,
    /// Second end, body frame (m).
    pub b: Vec3,
    /// Radius (m).
    pub radius: f64,
}

/// One body of the tree together with the joint that connects it to its parent.
#[derive(Clone, Debug)]
pub struct Body {
    /// Body name, unique.
    pub name: String,
    /// Joint name, unique (e.g. "left_shoulder_flexion").
    pub joint_name: String,
    /// Parent body, or `None` for a joint on the fixed torso/world.
    pub parent: Option<usize>,
    /// ᴶX_P: from the parent body frame (or world) to this joint's frame at q = 0.
    pub placement: Transform,
    /// Unit joint axis in the joint frame; motion subspace S = [axis; 0].
    pub axis: Vec3,
    /// Segment inertia in this body's frame (zero for intermediate bodies).
    pub inertia: RigidInertia,
    /// Passive spring and damping of the joint.
    pub spring: JointSpring,
    /// Visual / collision shape, if the body has one.
    pub shape: Option<Capsule>,
}

/// The constant description of an articulated system on a fixed base.
#[derive(Clone, Debug)]
pub struct Model {
    /// Bodies in topological order (parents first).
    pub bodies: Vec<Body>,
    /// Gravity acceleration in world coordinates (m/s²).
    pub gravity: Vec3,
    /// Spatial inertia of each body about its frame origin (cached from `bodies`).
    pub spatial_inertia: Vec<SpatialMatrix>,
    /// Fixed shapes in world coordinates (torso, pelvis...) for drawing and ray casting.
    pub fixed_shapes: Vec<Capsule>,
    /// Body points that can touch the supports (seat, floor).
    pub contacts: Vec<ContactPoint>,
    /// Horizontal support surfaces.
    pub supports: Vec<Support>,
    /// Where the eyes sit in their body (the skull).
    pub eyes: Vec<EyeMount>,
    /// The limbs' end effectors (hands, feet).
    pub end_effectors: Vec<EndEffector>,
}

/// A limb's end effector: a point fixed in a body (the palm of a hand, the ball of a foot).
#[derive(Clone, Debug, PartialEq)]
pub struct EndEffector {
    /// "left_arm", "right_arm", "left_leg" or "right_leg".
    pub limb: String,
    /// The body carrying it.
    pub body: usize,
    /// The point in that body's frame (m).
    pub point: Vec3,
}

/// An eye, kinematic: its centre is fixed in a body (the skull) and it turns by (θ, φ)
/// without entering the dynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct EyeMount {
    /// "left" or "right".
    pub name: String,
    /// The body the eye sits in.
    pub body: usize,
    /// Eye centre in that body's frame (m).
    pub center: Vec3,
    /// Eyeball radius (m).
    pub radius: f64,
}

impl Model {
    /// Number of velocity degrees of freedom (= number of bodies = nq).
    pub fn nv(&self) -> usize {
        self.bodies.len()
    }
    /// Parent index of body `i`, if any.
    #[inline]
    pub fn parent(&self, i: usize) -> Option<usize> {
        self.bodies[i].parent
    }
    /// Index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.joint_name == name)
    }
    /// The end effector of `limb` ("left_arm", "right_arm", "left_leg", "right_leg").
    pub fn end_effector(&self, limb: &str) -> Option<&EndEffector> {
        self.end_effectors.iter().find(|e| e.limb == limb)
    }
    /// Total mass (kg).
    pub fn mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.inertia.mass).sum()
    }
}

/// Builds a `Model` body by body, enforcing parents-before-children.
#[derive(Default)]
pub struct ModelBuilder {
    bodies: Vec<Body>,
    fixed_shapes: Vec<Capsule>,
    contacts: Vec<ContactPoint>,
    supports: Vec<Support>,
    eyes: Vec<EyeMount>,
    end_effectors: Vec<EndEffector>,
}

impl ModelBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }
    /// Adds a body and returns its index. Panics on a bad parent or a non-unit axis: models are
    /// built from tables in this crate, so either is a programming error, not user input.
    pub fn add(&mut self, body: Body) -> usize {
        if let Some(p) = body.parent {
            assert!(p < self.bodies.len(), "parent {p} of {} not yet added", body.name);
        }
        assert!((body.axis.norm() - 1.0).abs() < 1e-12, "axis of {} is not unit", body.joint_name);
        self.bodies.push(body);
        self.bodies.len() - 1
    }
    /// Adds a fixed shape in world coordinates.
    pub fn add_fixed_shape(&mut self, shape: Capsule) {
        self.fixed_shapes.push(shape);
    }
    /// Adds a body point that can touch the supports.
    pub fn add_contact(&mut self, contact: ContactPoint) {
        assert!(contact.body < self.bodies.len());
        self.contacts.push(contact);
    }
    /// Adds a horizontal support surface.
    pub fn add_support(&mut self, support: Support) {
        self.supports.push(support);
    }
    /// Adds an eye.
    pub fn add_eye(&mut self, eye: EyeMount) {
        assert!(eye.body < self.bodies.len());
        self.eyes.push(eye);
    }
    /// Adds a limb's end effector.
    pub fn add_end_effector(&mut self, e: EndEffector) {
        assert!(e.body < self.bodies.len());
        self.end_effectors.push(e);
    }
    /// The finished model, with gravity `GRAVITY` (m/s²) along −Y.
    pub fn build(self) -> Model {
        let spatial_inertia = self.bodies.iter().map(|b| b.inertia.spatial()).collect();
        Model {
            bodies: self.bodies,
            gravity: Vec3::new(0.0, -GRAVITY, 0.0),
            spatial_inertia,
            fixed_shapes: self.fixed_shapes,
            contacts: self.contacts,
            supports: self.supports,
            eyes: self.eyes,
            end_effectors: self.end_effectors,
        }
    }
}

/// Preallocated workspace for all algorithms; sized once from the model. Nothing in a step allocates.
#[derive(Clone, Debug)]
pub struct Data {
    /// ᶦX_λ(i): parent (or world) → body i at the current q.
    pub x_up: Vec<Transform>,
    /// ᶦX_0: world → body i.
    pub x_world: Vec<Transform>,
    /// Body spatial velocities (body coordinates).
    pub v: Vec<Motion>,
    /// Body spatial accelerations (body coordinates).
    pub a: Vec<Motion>,
    /// Velocity-product accelerations c_i = v_i × S_i q̇_i.
    pub c: Vec<Motion>,
    /// Body forces (RNEA) or articulated bias forces (ABA).
    pub f: Vec<Force>,
    /// Composite (CRBA) or articulated (ABA) inertias.
    pub inertia: Vec<SpatialMatrix>,
    /// ABA: U_i = Iᴬ_i S_i.
    pub u_vec: Vec<Force>,
    /// ABA: D_i = S_iᵀ U_i.
    pub d: Vec<f64>,
    /// ABA: u_i = τ_i − S_iᵀ pᴬ_i.
    pub u: Vec<f64>,
    /// Joint torques out of RNEA (N·m), len nv.
    pub tau: Vec<f64>,
    /// Joint accelerations out of ABA (rad/s²), len nv.
    pub qdd: Vec<f64>,
    /// Joint-space mass matrix out of CRBA, row-major nv × nv (kg·m²).
    pub mass_matrix: Vec<f64>,
    /// Scratch Jacobian columns, len nv.
    pub jacobian: Vec<Vec3>,
    /// Number of contact points touching a support after the last step.
    pub active_contacts: usize,
    /// Joint torques of the contact forces, Jᵀf, at the last step (N·m, len nv).
    pub contact_torque: Vec<f64>,
}

impl Data {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        Self {
            x_up: vec![Transform::identity(); n],
            x_world: vec![Transform::identity(); n],
            v: vec![Motion::zero(); n],
            a: vec![Motion::zero(); n],
            c: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            inertia: vec![SpatialMatrix::zero(); n],
            u_vec: vec![Force::zero(); n],
            d: vec![0.0; n],
            u: vec![0.0; n],
            tau: vec![0.0; n],
            qdd: vec![0.0; n],
            mass_matrix: vec![0.0; n * n],
            jacobian: vec![Vec3::zeros(); n],
            active_contacts: 0,
            contact_torque: vec![0.0; n],
        }
    }
}
