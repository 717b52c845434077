//! The ball: a kinematic sphere (position, velocity, radius). It moves in a straight line at
//! its velocity; ball physics (gravity, bounces, contact with the limbs) comes later.

use crate::error::{SimError, SimResult};
use crate::spatial::Vec3;

/// Default ball radius (m): the thesis's white ball.
pub const DEFAULT_BALL_RADIUS: f64 = 0.1;

/// A kinematic sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    /// Centre in the world (m).
    pub position: Vec3,
    /// Velocity (m/s).
    pub velocity: Vec3,
    /// Radius (m); 0 means no ball.
    pub radius: f64,
}

impl Default for Ball {
    /// At rest 2 m in front of the human, a little below eye level.
    fn default() -> Self {
        Self { position: Vec3::new(0.0, 1.1, 2.0), velocity: Vec3::zeros(), radius: DEFAULT_BALL_RADIUS }
    }
}

impl Ball {
    /// A ball from position (m), velocity (m/s) and radius (m), validated: every component
    /// finite, radius finite and ≥ 0. The error names the bad value.
    pub fn new(position: [f64; 3], velocity: [f64; 3], radius: f64) -> SimResult<Ball> {
        for (name, v) in [("ball position", position), ("ball velocity", velocity)] {
            if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(SimError::invalid(&format!("{name}[{i}]"), x, "finite"));
            }
        }
        if !(radius.is_finite() && radius >= 0.0) {
            return Err(SimError::invalid("ball radius", radius, "a finite number of metres ≥ 0"));
        }
        Ok(Ball { position: Vec3::from(position), velocity: Vec3::from(velocity), radius })
    }

    /// Moves the ball by velocity·dt (dt in s).
    pub fn advance(&mut self, dt: f64) {
        self.position += self.velocity * dt;
    }
}
