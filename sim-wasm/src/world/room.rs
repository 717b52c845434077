//! The room the human sits in: the floor (y = 0), the stool (seat disc + four splayed legs,
//! on the model's seat support), optional sloped planes, the ball and the cannon.

use super::ball::Ball;
use super::cannon::Cannon;
use super::geometry::Shape;
use crate::body::skeleton::{SEAT_DISC, SEAT_HEIGHT};
use crate::error::{SimError, SimResult};
use crate::spatial::Vec3;

/// Seat thickness (m): the seat is the cylinder SEAT_HEIGHT − this ≤ y ≤ SEAT_HEIGHT.
pub const SEAT_THICKNESS: f64 = 0.045;
/// Stool leg radius (m).
pub const LEG_RADIUS: f64 = 0.016;
/// Legs meet the seat on this circle about the seat centre (m) ...
pub const LEG_TOP_RING: f64 = 0.13;
/// ... and stand on the floor on this wider one (m), at azimuths 45°, 135°, 225°, 315°.
pub const LEG_FOOT_RING: f64 = 0.18;

/// Everything in the scene that is not the human.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct World {
    /// The ball.
    pub ball: Ball,
    /// Extra planes (ramps, walls), each `Shape::Plane`, seen from their front side.
    pub slopes: Vec<Shape>,
    /// The ball cannon in front of the human.
    pub cannon: Cannon,
}

impl World {
    /// Adds a plane n·x = offset (n any finite non-zero vector, normalised here; offset in m),
    /// solid on the side n·x < offset.
    pub fn add_slope(&mut self, normal: [f64; 3], offset: f64) -> SimResult<()> {
        let n = Vec3::from(normal);
        let len = n.norm();
        if !(len.is_finite() && len > 0.0) {
            return Err(SimError::invalid("slope normal", format!("{normal:?}"), "a finite non-zero vector"));
        }
        if !offset.is_finite() {
            return Err(SimError::invalid("slope offset", offset, "finite (m)"));
        }
        self.slopes.push(Shape::Plane { normal: n / len, offset: offset / len });
        Ok(())
    }
}

/// The floor: the plane y = 0 seen from above.
pub fn floor() -> Shape {
    Shape::Plane { normal: Vec3::new(0.0, 1.0, 0.0), offset: 0.0 }
}

/// The stool: the seat cylinder first, then the four leg capsules (world, m).
pub fn stool() -> [Shape; 5] {
    let (cx, cz, r) = SEAT_DISC;
    let seat = Shape::Cylinder { cx, cz, y0: SEAT_HEIGHT - SEAT_THICKNESS, y1: SEAT_HEIGHT, radius: r };
    let leg = |k: usize| {
        let angle = (k as f64 + 0.5) * std::f64::consts::FRAC_PI_2;
        let (s, c) = (libm::sin(angle), libm::cos(angle));
        Shape::Capsule {
            a: Vec3::new(cx + c * LEG_TOP_RING, SEAT_HEIGHT - SEAT_THICKNESS, cz + s * LEG_TOP_RING),
            b: Vec3::new(cx + c * LEG_FOOT_RING, LEG_RADIUS, cz + s * LEG_FOOT_RING),
            radius: LEG_RADIUS,
        }
    };
    [seat, leg(0), leg(1), leg(2), leg(3)]
}
