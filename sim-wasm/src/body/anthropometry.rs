//! Segment parameters of a 1.75 m, 75 kg adult male.
//!
//! Source: P. de Leva, "Adjustments to Zatsiorsky–Seluyanov's segment inertia parameters",
//! *Journal of Biomechanics* 29(9):1223–1230, 1996, Table 4 (males): mass fractions of body
//! mass, segment lengths for a 1.741 m reference stature (scaled here by 1.75/1.741), centre
//! of mass as a fraction of length from the proximal joint, and radii of gyration as
//! fractions of length about the sagittal (mediolateral), transverse (anteroposterior) and
//! longitudinal axes.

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

impl Segment {
    /// Length scaled to `STATURE` (m).
    pub fn length(&self) -> f64 {
        self.reference_length * STATURE / REFERENCE_STATURE
    }
    /// Mass for `BODY_MASS` (kg).
    pub fn mass(&self) -> f64 {
        self.mass_fraction * BODY_MASS
    }
    /// Inertia of a segment hanging from its proximal joint along −Y, in a body frame whose
    /// origin is that joint: centre of mass at −com·L·Ŷ, principal axes along X, Y, Z.
    pub fn inertia_hanging(&self) -> RigidInertia {
        let (l, m) = (self.length(), self.mass());
        let [ks, kt, kl] = self.gyration;
        RigidInertia {
            mass: m,
            com: Vec3::new(0.0, -self.com_fraction * l, 0.0),
            inertia_com: Mat3::from_diagonal(&Vec3::new(m * (ks * l).powi(2), m * (kl * l).powi(2), m * (kt * l).powi(2))),
        }
    }
}
