//! Segment parameters of a 1.75 m, 75 kg adult male.
//!
//! Source: P. de Leva, "Adjustments to Zatsiorsky–Seluyanov's segment inertia parameters",
//! *Journal of Biomechanics* 29(9):1223–1230, 1996, Table 4 (males): mass fractions of body
//! mass, segment lengths for a 1.741 m reference stature (scaled here by 1.75/1.741), centre
//! of mass as a fraction of length from the proximal joint, and radii of gyration as
//! fractions of length about the sagittal (mediolateral), transverse (anteroposterior) and
//! longitudinal axes. The neck-head masses and joint stiffnesses are the thesis's table B.2
//! (after Lee & Terzopoulos 2006).

use crate::spatial::{Mat3, RigidInertia, Vec3};

/// Body mass (kg) and stature (m) of the modelled adult.
pub const BODY_MASS: f64 = 75.0;
/// Stature of the modelled adult (m).
pub const STATURE: f64 = 1.75;
const REFERENCE_STATURE: f64 = 1.741;

/// de Leva's parameters of one segment.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    /// Segment mass / body mass.
    pub mass_fraction: f64,
    /// Segment length at the reference stature (m).
    pub reference_length: f64,
    /// Centre of mass from the proximal end / length.
    pub com_fraction: f64,
    /// Radii of gyration / length: sagittal (about X), transverse (about Z), longitudinal (about Y).
    pub gyration: [f64; 3],
}

/// Upper arm: shoulder joint centre → elbow joint centre.
pub const UPPER_ARM: Segment =
    Segment { mass_fraction: 0.0271, reference_length: 0.2817, com_fraction: 0.5772, gyration: [0.285, 0.269, 0.158] };
/// Forearm: elbow joint centre → wrist joint centre (stylion).
pub const FOREARM: Segment =
    Segment { mass_fraction: 0.0162, reference_length: 0.2689, com_fraction: 0.4574, gyration: [0.276, 0.265, 0.121] };
/// Hand: wrist joint centre → third metacarpale (the length de Leva uses for its ratios).
pub const HAND: Segment =
    Segment { mass_fraction: 0.0061, reference_length: 0.0862, com_fraction: 0.7900, gyration: [0.628, 0.513, 0.401] };

/// Thigh: hip joint centre → knee joint centre.
pub const THIGH: Segment =
    Segment { mass_fraction: 0.1416, reference_length: 0.4222, com_fraction: 0.4095, gyration: [0.329, 0.329, 0.149] };
/// Shank: knee joint centre → lateral malleolus (ankle).
pub const SHANK: Segment =
    Segment { mass_fraction: 0.0433, reference_length: 0.4340, com_fraction: 0.4459, gyration: [0.255, 0.249, 0.103] };
/// Foot: heel → tip of the longest toe (centre of mass measured from the heel).
pub const FOOT: Segment =
    Segment { mass_fraction: 0.0137, reference_length: 0.2581, com_fraction: 0.4415, gyration: [0.257, 0.245, 0.124] };

/// Neck-head masses of thesis table B.2 (kg): the skull and each cervical vertebra C1–C7.
pub const SKULL_MASS: f64 = 3.5;
/// Mass of each cervical vertebra (kg), thesis table B.2.
pub const VERTEBRA_MASS: f64 = 0.21;
/// Joint stiffness of table B.2 (N·m/rad) for the C1–skull joint: (flexion and lateral
/// bending about x and z, axial rotation about y).
pub const SKULL_JOINT_STIFFNESS: (f64, f64) = (50.0, 25.0);
/// Joint stiffness of table B.2 (N·m/rad) for the joints below C1 … C7.
pub const VERTEBRA_JOINT_STIFFNESS: (f64, f64) = (60.0, 30.0);

impl Segment {
    /// Length scaled to `STATURE` (m).
    pub fn length(&self) -> f64 {
        self.reference_length * STATURE / REFERENCE_STATURE
    }
    /// Mass for `BODY_MASS` (kg).
    pub fn mass(&self) -> f64 {
        self.mass_fraction * BODY_MASS
    }
    /// Principal moments of inertia about the centre of mass (kg·m²) about the segment's
    /// sagittal, longitudinal and transverse axes, in that order.
    pub fn principal_moments(&self) -> [f64; 3] {
        let (l, m) = (self.length(), self.mass());
        let [ks, kt, kl] = self.gyration;
        [m * (ks * l).powi(2), m * (kl * l).powi(2), m * (kt * l).powi(2)]
    }
    /// Inertia of a segment hanging from its proximal joint along −Y, in a body frame whose
    /// origin is that joint: centre of mass at −com·L·Ŷ, principal axes along X, Y, Z.
    pub fn inertia_hanging(&self) -> RigidInertia {
        let [ix, iy, iz] = self.principal_moments();
        RigidInertia {
            mass: self.mass(),
            com: Vec3::new(0.0, -self.com_fraction * self.length(), 0.0),
            inertia_com: Mat3::from_diagonal(&Vec3::new(ix, iy, iz)),
        }
    }
}
