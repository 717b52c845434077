//! Look-at: the head target (θ, φ) that points the skull's forward axis at a world point,
//! as seen from the midpoint of the two eyes (the "cyclopean eye"). The eyes sit ahead of
//! the neck's joints, so they move when the head turns; the angles are refined against the
//! eye midpoint of the pose the oracle's head IK would reach (a short fixed-point
//! iteration), so the head ends up looking at the point, not past it.

use super::oracle::HEAD_TARGET_LIMITS;
use crate::dynamics::kinematics::forward_kinematics;
use crate::error::{SimError, SimResult};
use crate::retina::eye::angles_of;
use crate::sim::Simulation;
use crate::spatial::Vec3;

/// Refinements of the eye midpoint against the predicted head pose (each one head IK).
const REFINEMENTS: usize = 3;
/// Closest a look-at point may be to the eye midpoint (m): nearer, the direction is undefined.
pub const MIN_LOOK_DISTANCE: f64 = 0.01;

/// (θ, φ) of direction `d` (rad): θ yaw (+ toward the human's left, i.e. +X; the human
/// faces +Z), φ pitch (+ up), both clamped to `HEAD_TARGET_LIMITS`. Same convention as
/// `task::head_angles`.
pub fn direction_angles(d: &Vec3) -> (f64, f64) {
    let (tl, pl) = HEAD_TARGET_LIMITS;
    let (theta, phi) = angles_of(d);
    (theta.clamp(-tl, tl), phi.clamp(-pl, pl))
}

impl Simulation {
    /// The head target (θ yaw, φ pitch; rad, clamped to ±80°, ±60°) that points the skull's
    /// forward axis from the eye midpoint at `point` (world, m). Errors naming the value on
    /// a non-finite component or a point within `MIN_LOOK_DISTANCE` of the eyes. The state
    /// (q, q̇, targets) is unchanged.
    pub fn head_angles_toward(&mut self, point: [f64; 3]) -> SimResult<(f64, f64)> {
        if let Some(v) = point.iter().find(|v| !v.is_finite()) {
            return Err(SimError::invalid("look-at point", format!("[{}, {}, {}] (component {v})", point[0], point[1], point[2]), "a finite point (m)"));
        }
        let target = Vec3::from(point);
        let q = self.q.clone();
        let mut from = self.eye_midpoint(&q);
        let d = target - from;
        if d.norm() < MIN_LOOK_DISTANCE {
            return Err(SimError::invalid(
                "look-at point",
                format!("[{:.3}, {:.3}, {:.3}] ({:.4} m from the eyes)", point[0], point[1], point[2], d.norm()),
                &format!("at least {MIN_LOOK_DISTANCE} m from the eye midpoint"),
            ));
        }
        let mut angles = direction_angles(&d);
        for _ in 0..REFINEMENTS {
            let q_head = self.head_ik(angles.0, angles.1)?;
            from = self.eye_midpoint(&q_head);
            let d = target - from;
            if d.norm() < MIN_LOOK_DISTANCE {
                break; // the predicted eyes reach the point: keep the last good angles
            }
            angles = direction_angles(&d);
        }
        forward_kinematics(&self.model, &mut self.data, &self.q); // leave the workspace at the state
        Ok(angles)
    }

    /// Sets the head target to look at `point` (world, m; see `head_angles_toward`) and
    /// returns it (θ, φ; rad). On an error the previous target is kept.
    pub fn set_head_target_toward(&mut self, point: [f64; 3]) -> SimResult<(f64, f64)> {
        let (theta, phi) = self.head_angles_toward(point)?;
        self.set_head_target(theta, phi)?;
        Ok((theta, phi))
    }

    /// Midpoint of the eye centres (world, m) at joint positions `q` (len nv).
    fn eye_midpoint(&mut self, q: &[f64]) -> Vec3 {
        forward_kinematics(&self.model, &mut self.data, q);
        let mut sum = Vec3::zeros();
        for e in &self.model.eyes {
            sum += self.data.x_world[e.body].inv_apply_point(&e.center);
        }
        sum / self.model.eyes.len().max(1) as f64
    }
}

#[cfg(test)]
mod tests {
    //! The look-at angles agree with the geometry (ahead, left, up, out of range), reject
    //! bad points by name, and, tracked by the oracle, leave the skull's forward axis
    //! pointing at the point from the eyes.
    use super::*;
    use crate::control::task::head_angles;

    fn settled() -> Simulation {
        let mut sim = Simulation::new();
        let natural = sim.natural_q().to_vec();
        sim.set_q(&natural).unwrap();
        sim
    }

    fn eyes(sim: &mut Simulation) -> Vec3 {
        let q = sim.q.clone();
        sim.eye_midpoint(&q)
    }

    #[test]
    fn angles_follow_the_geometry() {
        let mut sim = settled();
        let m = eyes(&mut sim);
        let ahead = sim.head_angles_toward([m.x, m.y, m.z + 1.0]).unwrap();
        assert!(ahead.0.abs() < 0.02 && ahead.1.abs() < 0.05, "straight ahead: {ahead:?}");
        let left = sim.head_angles_toward([m.x + 0.5, m.y, m.z + 0.5]).unwrap();
        assert!(left.0 > 0.5 && left.0 < 1.0, "to the left: {left:?}");
        let right = sim.head_angles_toward([m.x - 0.5, m.y, m.z + 0.5]).unwrap();
        assert!(right.0 < -0.5, "to the right: {right:?}");
        let up = sim.head_angles_toward([m.x, m.y + 0.4, m.z + 0.6]).unwrap();
        assert!(up.1 > 0.4, "above: {up:?}");
        let (tl, pl) = HEAD_TARGET_LIMITS;
        let behind = sim.head_angles_toward([m.x + 0.1, m.y, m.z - 1.0]).unwrap();
        assert!((behind.0 - tl).abs() < 1e-12, "behind-left clamps θ: {behind:?}");
        let overhead = sim.head_angles_toward([m.x, m.y + 2.0, m.z + 0.01]).unwrap();
        assert!((overhead.1 - pl).abs() < 1e-12, "overhead clamps φ: {overhead:?}");
    }

    #[test]
    fn bad_points_are_named_and_change_nothing() {
        let mut sim = settled();
        sim.set_head_target(0.1, 0.2).unwrap();
        let q = sim.q.clone();
        let e = sim.set_head_target_toward([0.0, f64::NAN, 1.0]).unwrap_err();
        assert!(e.message.contains("look-at point") && e.message.contains("NaN"), "{}", e.message);
        let e = sim.set_head_target_toward([f64::INFINITY, 1.0, 1.0]).unwrap_err();
        assert!(e.message.contains("inf"), "{}", e.message);
        let m = eyes(&mut sim);
        let e = sim.set_head_target_toward([m.x, m.y, m.z + 0.001]).unwrap_err();
        assert!(e.message.contains("from the eye"), "{}", e.message);
        assert_eq!(sim.controller.head_target, (0.1, 0.2));
        assert_eq!(sim.q, q);
    }

    #[test]
    fn oracle_points_the_skull_at_the_point() {
        let mut sim = settled();
        sim.set_controller("oracle").unwrap();
        sim.set_oracle_groups(&["neck"]).unwrap();
        sim.step(300).unwrap();
        let m = eyes(&mut sim);
        let point = [m.x + 0.25, m.y - 0.2, m.z + 0.45]; // near, to the left and below
        let (theta, phi) = sim.set_head_target_toward(point).unwrap();
        assert!(theta > 0.3 && phi < -0.2, "({theta}, {phi})");
        sim.step(1500).unwrap();
        let from = eyes(&mut sim);
        forward_kinematics(&sim.model, &mut sim.data, &sim.q);
        let skull = sim.skull();
        let forward = sim.data.x_world[skull].rot.transpose() * Vec3::z();
        let to_point = (Vec3::from(point) - from).normalize();
        let miss = forward.dot(&to_point).clamp(-1.0, 1.0).acos().to_degrees();
        let (t, p, _) = head_angles(&sim.data, skull);
        println!("look-at: target ({theta:.3}, {phi:.3}) rad, head ({t:.3}, {p:.3}) rad, forward axis misses the point by {miss:.2}°");
        assert!(miss < 2.0, "the skull's forward axis misses the point by {miss:.2}°");
    }
}
