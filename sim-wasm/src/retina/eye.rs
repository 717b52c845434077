//! The eye (thesis 4.2.1): a 12 mm sphere turning about its centre in the skull, with an
//! idealised pinhole at the pupil centre and a 167.5° field of view.
//!
//! **Angles.** θ turns the eye about the skull's vertical (+Y) axis, positive toward the
//! human's left (+X); φ turns it about its horizontal axis, positive upward. The gaze
//! direction in the skull frame is g = (sin θ cos φ, sin φ, cos θ cos φ), i.e. the eye's
//! rotation is R(θ, φ) = R_y(θ)·R_x(−φ); θ = φ = 0 looks straight ahead (+Z). The eye frame's
//! columns are (left, up, gaze) = R·(e_x, e_y, e_z).
//!
//! **Saccades.** `set_target` sets where the eye is going; each physics step moves (θ, φ)
//! toward it by at most 900°/s · Δt along the straight line in the (θ, φ) plane (thesis 4.3.1).

use crate::error::{SimError, SimResult};
use crate::spatial::{Mat3, Vec3};

/// Eyeball radius (m).
pub const EYE_RADIUS: f64 = 0.012;
/// Peak saccadic speed (rad/s): 900°/s.
pub const MAX_SACCADE_SPEED: f64 = 900.0 * std::f64::consts::PI / 180.0;
/// Accepted range of θ and φ (rad): ±90°.
pub const MAX_EYE_ANGLE: f64 = std::f64::consts::FRAC_PI_2;

/// The eye angles (θ, φ; rad, not clamped) whose gaze g = (sin θ cos φ, sin φ, cos θ cos φ)
/// points along `d` (any length, not zero).
pub fn angles_of(d: &Vec3) -> (f64, f64) {
    (libm::atan2(d.x, d.z), libm::atan2(d.y, (d.x * d.x + d.z * d.z).sqrt()))
}

/// One eye's orientation and saccade target.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Eye {
    /// Horizontal angle θ (rad), positive toward the human's left.
    pub theta: f64,
    /// Vertical angle φ (rad), positive upward.
    pub phi: f64,
    /// Target θ (rad).
    pub target_theta: f64,
    /// Target φ (rad).
    pub target_phi: f64,
}

/// Checks an eye angle pair: finite and within ±`MAX_EYE_ANGLE`.
pub fn check_angles(theta: f64, phi: f64) -> SimResult<()> {
    for (name, v) in [("eye theta", theta), ("eye phi", phi)] {
        if !(v.is_finite() && v.abs() <= MAX_EYE_ANGLE) {
            return Err(SimError::invalid(name, v, "a finite angle in [−π/2, π/2] rad"));
        }
    }
    Ok(())
}

impl Eye {
    /// Turns the eye to (θ, φ) at once (rad, validated) and makes that the target.
    pub fn set_angles(&mut self, theta: f64, phi: f64) -> SimResult<()> {
        check_angles(theta, phi)?;
        *self = Eye { theta, phi, target_theta: theta, target_phi: phi };
        Ok(())
    }

    /// Sets the saccade target (rad, validated); the eye gets there at ≤ 900°/s.
    pub fn set_target(&mut self, theta: f64, phi: f64) -> SimResult<()> {
        check_angles(theta, phi)?;
        self.target_theta = theta;
        self.target_phi = phi;
        Ok(())
    }

    /// One step of `dt` s toward the target, at most `MAX_SACCADE_SPEED`·dt (rad) of travel.
    pub fn advance(&mut self, dt: f64) {
        let (dth, dph) = (self.target_theta - self.theta, self.target_phi - self.phi);
        let dist = (dth * dth + dph * dph).sqrt();
        let reach = MAX_SACCADE_SPEED * dt;
        if dist <= reach {
            self.theta = self.target_theta;
            self.phi = self.target_phi;
        } else {
            self.theta += dth * (reach / dist);
            self.phi += dph * (reach / dist);
        }
    }

    /// The retinal angles (α, β; rad) of skull-frame direction `d`: the angles an eye at
    /// (0, 0) would turn to, applied in this eye's own frame — what the retina sees of where
    /// `d` lies, whatever the eye's angles. At (θ, φ) = (0, 0) they are the eye angles of `d`.
    pub fn retinal_angles(&self, d: &Vec3) -> (f64, f64) {
        angles_of(&(self.rotation().transpose() * d))
    }

    /// The eye angles (θ, φ; rad, in the skull, not clamped) that look along retinal angles
    /// (α, β) of this eye: the inverse of `retinal_angles`, the saccade target of a foveation
    /// answer (web: `saccadeTarget` in web/src/cycle/gaze.ts).
    pub fn target_after(&self, alpha: f64, beta: f64) -> (f64, f64) {
        let (sa, ca, sb, cb) = (libm::sin(alpha), libm::cos(alpha), libm::sin(beta), libm::cos(beta));
        angles_of(&(self.rotation() * Vec3::new(sa * cb, sb, ca * cb)))
    }

    /// R(θ, φ): eye frame → skull frame (columns: left, up, gaze).
    pub fn rotation(&self) -> Mat3 {
        let (st, ct) = (libm::sin(self.theta), libm::cos(self.theta));
        let (sp, cp) = (libm::sin(self.phi), libm::cos(self.phi));
        let left = Vec3::new(ct, 0.0, -st);
        let up = Vec3::new(-st * sp, cp, -ct * sp);
        let gaze = Vec3::new(st * cp, sp, ct * cp);
        Mat3::from_columns(&[left, up, gaze])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn retinal_angles_are_the_eye_angles_at_rest_and_target_after_inverts_them() {
        let rest = Eye::default();
        let mut eye = Eye::default();
        for (k, d) in [[0.3, 0.2, 1.0], [-0.8, -0.4, 0.5], [0.1, 0.9, 0.4], [-0.2, 0.1, -0.3]].iter().enumerate() {
            let d = Vec3::from(*d);
            let (t, p) = angles_of(&d);
            let (a, b) = rest.retinal_angles(&d);
            assert!((a - t).abs() < 1e-12 && (b - p).abs() < 1e-12, "direction {k}");
            for (theta, phi) in [(0.0, 0.0), (0.7, -0.3), (-1.0, 0.9), (0.2, 1.2)] {
                eye.set_angles(theta, phi).unwrap();
                let (a, b) = eye.retinal_angles(&d);
                let (t2, p2) = eye.target_after(a, b);
                assert!((t2 - t).abs() < 1e-9 && (p2 - p).abs() < 1e-9, "direction {k} from ({theta}, {phi}): ({t2}, {p2}) against ({t}, {p})");
            }
        }
        // Away from (0, 0) the retinal offset is not the change of angles: at φ = 60° a
        // horizontal retinal offset α needs about α / cos φ = 2α of θ.
        eye.set_angles(0.0, 60f64.to_radians()).unwrap();
        let (t, p) = eye.target_after(0.05, 0.0);
        assert!((t / 0.05 - 2.0).abs() < 0.01 && (p - 60f64.to_radians()).abs() < 5e-3, "({t}, {p})");
    }
}
