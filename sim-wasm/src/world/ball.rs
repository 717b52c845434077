//! The ball: a rigid sphere (position, velocity, radius) of `BALL_MASS` under gravity. Free
//! flight is exact for constant gravity (`fly`); contacts with the room, the cannon and the
//! body are resolved by impulses in `world::ball_dynamics`. The ball does not spin: it is a
//! point mass with a radius, so on the floor it slides to rest under friction instead of rolling.

use crate::error::{SimError, SimResult};
use crate::spatial::Vec3;

/// Default ball radius (m).
pub const DEFAULT_BALL_RADIUS: f64 = 0.1;
/// Default ball colour (linear RGB in [0, 1], the page shows it as sRGB 0xe61f14): the thesis's
/// red ball (4.3.2). Against the bone-white body and the grey room a white ball (4.3.1) lights
/// only a few peripheral photoreceptors faintly; the red one stands out in every channel.
pub const DEFAULT_BALL_COLOR: [f64; 3] = [0.9, 0.12, 0.08];
/// Ball mass (kg): a 0.1 m-radius foam-rubber play ball (≈ 48 kg/m³).
pub const BALL_MASS: f64 = 0.2;
/// Coefficient of restitution against hard surfaces (floor, stool, slopes, cannon): a rubber
/// ball dropped on a hard floor returns to ≈ e² = 0.64 of its height.
pub const HARD_RESTITUTION: f64 = 0.8;
/// Coefficient of restitution against the body's segments (soft tissue absorbs more).
pub const BODY_RESTITUTION: f64 = 0.5;
/// Coulomb friction coefficient of the ball on every surface.
pub const BALL_FRICTION: f64 = 0.5;
/// Below this approach speed (m/s) a contact does not bounce (e = 0): resting contact, no chatter.
pub const BOUNCE_THRESHOLD: f64 = 0.15;

/// The ball's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    /// Centre in the world (m).
    pub position: Vec3,
    /// Velocity (m/s).
    pub velocity: Vec3,
    /// Radius (m); 0 means no ball.
    pub radius: f64,
    /// Surface colour (RGB in [0, 1]) that the retina sees.
    pub color: [f64; 3],
}

impl Default for Ball {
    /// At rest 2 m in front of the human, a little below eye level.
    fn default() -> Self {
        Self { position: Vec3::new(0.0, 1.1, 2.0), velocity: Vec3::zeros(), radius: DEFAULT_BALL_RADIUS, color: DEFAULT_BALL_COLOR }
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
        Ok(Ball { position: Vec3::from(position), velocity: Vec3::from(velocity), radius, color: DEFAULT_BALL_COLOR })
    }

    /// Checks a colour: three finite components in [0, 1]. The error names the bad one.
    pub fn check_color(color: [f64; 3]) -> SimResult<()> {
        match color.iter().enumerate().find(|(_, c)| !(c.is_finite() && (0.0..=1.0).contains(*c))) {
            Some((i, c)) => Err(SimError::invalid(&format!("ball color[{i}]"), c, "a number in [0, 1]")),
            None => Ok(()),
        }
    }

    /// Free flight over `dt` (s) under the constant acceleration `gravity` (m/s²), exact for
    /// the parabola: x += v·dt + ½g·dt², v += g·dt.
    #[inline]
    pub fn fly(&mut self, dt: f64, gravity: &Vec3) {
        self.position += self.velocity * dt + gravity * (0.5 * dt * dt);
        self.velocity += gravity * dt;
    }

    /// Momentum (kg·m/s).
    pub fn momentum(&self) -> Vec3 {
        self.velocity * BALL_MASS
    }
}
