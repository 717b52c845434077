//! The ball cannon of thesis §5.3.2: a fixed cannon on the floor in front of the human, its
//! barrel turned by (yaw, pitch), that launches the ball from its muzzle. Its geometry is a few
//! capsules, part of the world: the ball bounces off them and the retina sees them.
//!
//! Where: the base stands on the floor at `CANNON_BASE` = (0, 0, 3.5) m, 3.5 m in front of the
//! human (who faces +Z), the barrel pivots `CANNON_PIVOT_HEIGHT` above it. Aim: yaw = pitch = 0
//! fires horizontally straight at the human (−Z); yaw > 0 turns the shot toward +X (the human's
//! left), pitch > 0 raises it: direction = (sin ψ cos θ, sin θ, −cos ψ cos θ).

use super::geometry::Shape;
use crate::error::{SimError, SimResult};
use crate::spatial::Vec3;

/// Where the cannon stands on the floor (m).
pub const CANNON_BASE: [f64; 3] = [0.0, 0.0, 3.5];
/// Height of the barrel's pivot (trunnions) above the floor (m).
pub const CANNON_PIVOT_HEIGHT: f64 = 0.7;
/// Barrel: from this far behind the pivot (m) ...
pub const BARREL_BACK: f64 = 0.25;
/// ... to the muzzle this far in front of it (m).
pub const BARREL_FRONT: f64 = 0.45;
/// Barrel radius (m).
pub const BARREL_RADIUS: f64 = 0.12;
/// Fastest accepted shot (m/s).
pub const MAX_CANNON_SPEED: f64 = 30.0;
/// Accepted yaw range ± this (rad).
pub const MAX_YAW: f64 = std::f64::consts::FRAC_PI_2;
/// Accepted pitch range (rad): from slightly down to steeply up.
pub const PITCH_RANGE: (f64, f64) = (-0.5, 1.3);
/// The ball leaves this far (m) beyond the barrel's rounded end, clear of the barrel.
pub const MUZZLE_CLEARANCE: f64 = 0.005;
/// Number of capsules in `Cannon::shapes`.
pub const CANNON_SHAPE_COUNT: usize = 4;

/// The cannon's pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cannon {
    /// Base on the floor (m).
    pub base: Vec3,
    /// Barrel yaw ψ (rad).
    pub yaw: f64,
    /// Barrel pitch θ (rad).
    pub pitch: f64,
    /// Whether the cannon is in the scene (seen and collided with). A shot works either way.
    pub present: bool,
}

impl Default for Cannon {
    /// At `CANNON_BASE`, aimed level at the human.
    fn default() -> Self {
        Self { base: Vec3::from(CANNON_BASE), yaw: 0.0, pitch: 0.0, present: true }
    }
}

/// Unit firing direction for (yaw, pitch) (rad).
pub fn direction(yaw: f64, pitch: f64) -> Vec3 {
    let (cp, sp) = (libm::cos(pitch), libm::sin(pitch));
    Vec3::new(libm::sin(yaw) * cp, sp, -libm::cos(yaw) * cp)
}

/// Checks a shot: speed finite in (0, `MAX_CANNON_SPEED`] m/s, yaw within ±`MAX_YAW`, pitch in
/// `PITCH_RANGE` (rad). The error names the bad value.
pub fn check_shot(speed: f64, yaw: f64, pitch: f64) -> SimResult<()> {
    if !(speed.is_finite() && speed > 0.0 && speed <= MAX_CANNON_SPEED) {
        return Err(SimError::invalid("cannon speed", speed, &format!("a finite number of m/s in (0, {MAX_CANNON_SPEED}]")));
    }
    if !(yaw.is_finite() && yaw.abs() <= MAX_YAW) {
        return Err(SimError::invalid("cannon yaw", yaw, &format!("a finite angle in [-{MAX_YAW:.4}, {MAX_YAW:.4}] rad")));
    }
    if !(pitch.is_finite() && pitch >= PITCH_RANGE.0 && pitch <= PITCH_RANGE.1) {
        return Err(SimError::invalid("cannon pitch", pitch, &format!("a finite angle in [{}, {}] rad", PITCH_RANGE.0, PITCH_RANGE.1)));
    }
    Ok(())
}

impl Cannon {
    /// The barrel's pivot (m).
    pub fn pivot(&self) -> Vec3 {
        self.base + Vec3::new(0.0, CANNON_PIVOT_HEIGHT, 0.0)
    }
    /// Centre of the barrel's muzzle end (m).
    pub fn muzzle(&self) -> Vec3 {
        self.pivot() + direction(self.yaw, self.pitch) * BARREL_FRONT
    }
    /// Where a ball of `radius` (m) starts when fired at the current aim: just clear of the muzzle.
    pub fn launch_point(&self, radius: f64) -> Vec3 {
        self.muzzle() + direction(self.yaw, self.pitch) * (BARREL_RADIUS + radius + MUZZLE_CLEARANCE)
    }

    /// The cannon's capsules (world, m): two crossed feet on the floor, the post, the barrel.
    pub fn shapes(&self) -> [Shape; CANNON_SHAPE_COUNT] {
        let (b, pivot, d) = (self.base, self.pivot(), direction(self.yaw, self.pitch));
        let foot = 0.06;
        [
            Shape::Capsule { a: b + Vec3::new(-0.3, foot, 0.0), b: b + Vec3::new(0.3, foot, 0.0), radius: foot },
            Shape::Capsule { a: b + Vec3::new(0.0, foot, -0.3), b: b + Vec3::new(0.0, foot, 0.3), radius: foot },
            Shape::Capsule { a: b + Vec3::new(0.0, foot, 0.0), b: pivot - Vec3::new(0.0, 0.5 * BARREL_RADIUS, 0.0), radius: 0.07 },
            Shape::Capsule { a: pivot - d * BARREL_BACK, b: pivot + d * BARREL_FRONT, radius: BARREL_RADIUS },
        ]
    }

    /// The (yaw, pitch) (rad) whose shot at `speed` (m/s), from the launch point of a ball of
    /// `radius` (m), passes through `target` (m) in free flight under `gravity` (m/s², −Y):
    /// the flatter of the two ballistic solutions, tan θ = (v² − √(v⁴ − g(gD² + 2Hv²)))/(gD)
    /// for horizontal distance D and rise H. The launch point moves with the aim, so the
    /// solution is iterated to a fixed point. Errors name the unreachable target.
    pub fn aim_at(&self, target: [f64; 3], speed: f64, radius: f64, gravity: f64) -> SimResult<(f64, f64)> {
        if let Some((i, x)) = target.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(SimError::invalid(&format!("aim point[{i}]"), x, "finite (m)"));
        }
        check_shot(speed, 0.0, 0.0)?;
        let t = Vec3::from(target);
        let mut aim = Cannon { yaw: 0.0, pitch: 0.0, ..*self };
        let v2 = speed * speed;
        for _ in 0..50 {
            let d = t - aim.launch_point(radius);
            let horizontal = (d.x * d.x + d.z * d.z).sqrt();
            let disc = v2 * v2 - gravity * (gravity * horizontal * horizontal + 2.0 * d.y * v2);
            if !(disc >= 0.0) || horizontal < 1e-6 {
                return Err(SimError::invalid("aim point", format!("{target:?}"), &format!("reachable from the cannon at {speed} m/s (in front of and not above its muzzle)")));
            }
            let pitch = libm::atan((v2 - disc.sqrt()) / (gravity * horizontal));
            let yaw = libm::atan2(d.x, -d.z);
            let moved = (pitch - aim.pitch).abs() + (yaw - aim.yaw).abs();
            aim.pitch = pitch;
            aim.yaw = yaw;
            if moved < 1e-14 {
                break;
            }
        }
        check_shot(speed, aim.yaw, aim.pitch).map_err(|e| SimError { message: format!("aim point {target:?} needs an aim outside the cannon's range: {}", e.message) })?;
        Ok((aim.yaw, aim.pitch))
    }
}
