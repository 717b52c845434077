//! Spatial (6-D) vector algebra after Featherstone, *Rigid Body Dynamics Algorithms* (2008), ch. 2.
//!
//! Convention, stated once for the whole crate: spatial vectors are ordered
//! **[angular; linear]**. A motion vector is (ω, v) — angular velocity and the linear velocity
//! of the body-fixed point at the frame origin; a force vector is (n, f) — moment about the
//! frame origin and force. Coordinates change with Plücker transforms (`Transform`).
//! Everything is f64 and fixed-size: nothing here allocates.

use nalgebra::{Matrix3, Vector3};

/// 3-vector (m, m/s, rad/s, N or N·m depending on use).
pub type Vec3 = Vector3<f64>;
/// 3×3 matrix (rotations, rotational inertias in kg·m²).
pub type Mat3 = Matrix3<f64>;

/// The cross-product matrix [a]×, so that `skew(a) * b == a.cross(&b)`.
#[inline]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rotation matrix for a right-handed rotation by `angle` (rad) about the unit `axis`
/// (Rodrigues). Uses `libm` so the bits are identical natively and in wasm.
#[inline]
pub fn axis_angle(axis: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = (libm::sin(angle), libm::cos(angle));
    let k = skew(axis);
    Mat3::identity() + k * s + k * k * (1.0 - c)
}

/// A spatial motion vector (ω; v): rad/s and m/s.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// Angular part ω.
    pub w: Vec3,
    /// Linear part v (velocity of the point at the frame origin).
    pub v: Vec3,
}

/// A spatial force vector (n; f): N·m about the frame origin and N.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Moment n about the frame origin.
    pub n: Vec3,
    /// Linear force f.
    pub f: Vec3,
}

impl Motion {
    /// The zero motion.
    pub fn zero() -> Self {
        Self::default()
    }
    /// (ω; v) from parts.
    pub fn new(w: Vec3, v: Vec3) -> Self {
        Self { w, v }
    }
    /// Spatial cross product for motions, `self ×  m`.
    #[inline]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion { w: self.w.cross(&m.w), v: self.w.cross(&m.v) + self.v.cross(&m.w) }
    }
    /// Spatial cross product for forces, `self ×* f`.
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
    /// Scalar product with a force (power, W).
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    fn add(self, o: Motion) -> Motion {
        Motion { w: self.w + o.w, v: self.v + o.v }
    }
}
impl std::ops::Mul<f64> for Motion {
    type Output = Motion;
    fn mul(self, s: f64) -> Motion {
        Motion { w: self.w * s, v: self.v * s }
    }
}

impl Force {
    /// The zero force.
    pub fn zero() -> Self {
        Self::default()
    }
}
impl std::ops::Add for Force {
    type Output = Force;
    fn add(self, o: Force) -> Force {
        Force { n: self.n + o.n, f: self.f + o.f }
    }
}
impl std::ops::Sub for Force {
    type Output = Force;
    fn sub(self, o: Force) -> Force {
        Force { n: self.n - o.n, f: self.f - o.f }
    }
}
impl std::ops::Mul<f64> for Force {
    type Output = Force;
    fn mul(self, s: f64) -> Force {
        Force { n: self.n * s, f: self.f * s }
    }
}

/// Plücker coordinate transform ᴮX_A from frame A to frame B:
/// X = [E 0; −E[r]× E], with `rot` = E (rotates A coordinates into B coordinates) and
/// `trans` = r (the origin of B expressed in A, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// E: A-coordinates → B-coordinates rotation.
    pub rot: Mat3,
    /// r: position of B's origin in A coordinates (m).
    pub trans: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::identity()
    }
}

impl Transform {
    /// The identity transform.
    pub fn identity() -> Self {
        Self { rot: Mat3::identity(), trans: Vec3::zeros() }
    }
    /// A pure translation: frame B is frame A moved by `r` (m).
    pub fn translation(r: Vec3) -> Self {
        Self { rot: Mat3::identity(), trans: r }
    }
    /// A pure rotation with coordinate rotation E (A → B).
    pub fn rotation(e: Mat3) -> Self {
        Self { rot: e, trans: Vec3::zeros() }
    }
    /// Composition ᶜX_A = ᶜX_B · ᴮX_A, i.e. `self` is ᶜX_B and `a_to_b` is ᴮX_A.
    #[inline]
    pub fn compose(&self, a_to_b: &Transform) -> Transform {
        Transform { rot: self.rot * a_to_b.rot, trans: a_to_b.trans + a_to_b.rot.transpose() * self.trans }
    }
    /// The inverse transform ᴬX_B.
    pub fn inverse(&self) -> Transform {
        Transform { rot: self.rot.transpose(), trans: -(self.rot * self.trans) }
    }
    /// A motion in A coordinates expressed in B: (Eω; E(v − r×ω)).
    #[inline]
    pub fn apply_motion(&self, m: &Motion) -> Motion {
        Motion { w: self.rot * m.w, v: self.rot * (m.v - self.trans.cross(&m.w)) }
    }
    /// A motion in B coordinates expressed in A (X⁻¹ m).
    #[inline]
    pub fn inv_apply_motion(&self, m: &Motion) -> Motion {
        let w = self.rot.tr_mul(&m.w);
        Motion { w, v: self.rot.tr_mul(&m.v) + self.trans.cross(&w) }
    }
    /// A force in A coordinates expressed in B (X* f): (E(n − r×f); Ef).
    #[inline]
    pub fn apply_force(&self, f: &Force) -> Force {
        Force { n: self.rot * (f.n - self.trans.cross(&f.f)), f: self.rot * f.f }
    }
    /// A force in B coordinates expressed in A (Xᵀ f).
    #[inline]
    pub fn inv_apply_force(&self, f: &Force) -> Force {
        let lin = self.rot.tr_mul(&f.f);
        Force { n: self.rot.tr_mul(&f.n) + self.trans.cross(&lin), f: lin }
    }
    /// A point given in A coordinates, expressed in B (m).
    #[inline]
    pub fn apply_point(&self, p: &Vec3) -> Vec3 {
        self.rot * (p - self.trans)
    }
    /// A point given in B coordinates, expressed in A (m).
    #[inline]
    pub fn inv_apply_point(&self, p: &Vec3) -> Vec3 {
        self.trans + self.rot.tr_mul(p)
    }
    /// Congruence Xᵀ I X: an inertia given in B coordinates expressed in A.
    #[inline]
    pub fn inv_apply_inertia(&self, i: &SpatialMatrix) -> SpatialMatrix {
        // Rotate into A-aligned axes, then shift the reference point by r:
        // X = [1 0; −r× 1]·diag(E, E)  ⇒  XᵀIX = Tᵀ (Eᵀ I E) T with T = [1 0; −r× 1].
        let (e, et) = (&self.rot, self.rot.transpose());
        let a = et * i.a * e;
        let b = et * i.b * e;
        let c = et * i.c * e;
        let rx = skew(&self.trans);
        let b_plus = b + rx * c;
        SpatialMatrix { a: a + rx * b.transpose() - b_plus * rx, b: b_plus, c }
    }
}

/// A symmetric 6×6 spatial matrix in 3×3 blocks, [A B; Bᵀ C] (rigid or articulated inertia):
/// `a` angular–angular (kg·m²), `b` angular–linear (kg·m), `c` linear–linear (kg).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialMatrix {
    /// Upper-left block (symmetric).
    pub a: Mat3,
    /// Upper-right block; the lower-left block is its transpose.
    pub b: Mat3,
    /// Lower-right block (symmetric).
    pub c: Mat3,
}

impl SpatialMatrix {
    /// The zero matrix (a massless body).
    pub fn zero() -> Self {
        Self { a: Mat3::zeros(), b: Mat3::zeros(), c: Mat3::zeros() }
    }
    /// The product with a motion vector: a force (n; f) = (A ω + B v; Bᵀ ω + C v).
    #[inline]
    pub fn mul_motion(&self, m: &Motion) -> Force {
        Force { n: self.a * m.w + self.b * m.v, f: self.b.tr_mul(&m.w) + self.c * m.v }
    }
    /// `self − u uᵀ / d` for a force-like 6-vector u (the articulated-inertia update of ABA).
    #[inline]
    pub fn sub_outer(&self, u: &Force, inv_d: f64) -> SpatialMatrix {
        SpatialMatrix {
            a: self.a - u.n * u.n.transpose() * inv_d,
            b: self.b - u.n * u.f.transpose() * inv_d,
            c: self.c - u.f * u.f.transpose() * inv_d,
        }
    }
}

impl std::ops::AddAssign for SpatialMatrix {
    fn add_assign(&mut self, o: SpatialMatrix) {
        self.a += o.a;
        self.b += o.b;
        self.c += o.c;
    }
}

/// Rigid-body inertia of one segment, expressed in its body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidInertia {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: Vec3,
    /// Rotational inertia about the centre of mass, body axes (kg·m²).
    pub inertia_com: Mat3,
}

impl RigidInertia {
    /// A massless body.
    pub fn zero() -> Self {
        Self { mass: 0.0, com: Vec3::zeros(), inertia_com: Mat3::zeros() }
    }
    /// The 6×6 spatial inertia about the frame origin:
    /// [I_c + m[c]×[c]×ᵀ, m[c]×; m[c]×ᵀ, m·1] (Featherstone eq. 2.63).
    pub fn spatial(&self) -> SpatialMatrix {
        let cx = skew(&self.com);
        SpatialMatrix {
            a: self.inertia_com + cx * cx.transpose() * self.mass,
            b: cx * self.mass,
            c: Mat3::identity() * self.mass,
        }
    }
}
