//! What the sensorimotor cycle (thesis Fig. 4.13) needs from the body besides the ONVs: the
//! skull's orientation (the limb-perception networks answer in the skull frame), the eye
//! angles that foveate a point (the oracle's saccade targets, the same definition as the
//! foveation labels of `retina::synth`), each limb's rest end effector (where a limb that is
//! not reaching returns), a muscle group's proprioception (its joints' angles and speeds, part
//! of the motor networks' input) and a way to hand one muscle group's voluntary activations
//! to the muscles with a reflex around the current pose (the DNN controller has no
//! joint-space target q* for the setpoint method, so it holds the pose it has at each control
//! tick; the motor training data are made under the same reflex, `control::synth`).

use super::controller::LIMBS;
use crate::dynamics::kinematics::forward_kinematics;
use crate::error::{SimError, SimResult};
use crate::retina::eye::{angles_of, MAX_EYE_ANGLE};
use crate::sim::Simulation;
use crate::spatial::{Mat3, Vec3};

/// The reflex gain under the DNN controller (the page's default `reflexGain`, read through
/// `shared_constants`), and so in the motor training data (`control::synth`): 0, no reflex.
/// A reflex around the pose at the tick brakes every movement, and the DNN has no q* to set
/// the reflex toward.
pub const DNN_REFLEX_GAIN: f64 = 0.0;

impl Simulation {
    /// Skull → world rotation at the current pose, row-major 3 × 3: a skull-frame vector v
    /// (+X toward the human's left, +Y up, +Z forward when the head is level) is R·v in the
    /// world frame.
    pub fn skull_rotation(&mut self) -> [f64; 9] {
        let r = self.skull_to_world();
        [r[(0, 0)], r[(0, 1)], r[(0, 2)], r[(1, 0)], r[(1, 1)], r[(1, 2)], r[(2, 0)], r[(2, 1)], r[(2, 2)]]
    }

    fn skull_to_world(&mut self) -> Mat3 {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        self.data.x_world[self.skull()].rot.transpose()
    }

    /// The eye angles (θ toward the human's left, φ up; rad, in the skull) that put world
    /// point `point` (m) on eye `eye`'s optical axis through its centre — the oracle's saccade
    /// target — clamped to the eye's ±π/2. Errors naming a bad eye, a non-finite point or a
    /// point at the eye's centre. The state is unchanged.
    pub fn eye_angles_toward(&mut self, eye: &str, point: [f64; 3]) -> SimResult<(f64, f64)> {
        let (theta, phi) = angles_of(&self.skull_direction(eye, point)?.1);
        Ok((theta.clamp(-MAX_EYE_ANGLE, MAX_EYE_ANGLE), phi.clamp(-MAX_EYE_ANGLE, MAX_EYE_ANGLE)))
    }

    /// Where world point `point` (m) lies as seen by eye `eye` — the definition of the
    /// foveation labels (`retina::synth`): the angles (α toward the eye's left, β up; rad) an
    /// eye looking straight ahead in the eye's own frame would turn to put the point on its
    /// optical axis, `Eye::retinal_angles`. At eye angles (0, 0) they are the saccade
    /// `eye_angles_toward` − the eye angles; elsewhere the saccade target composes them with
    /// the eye's rotation (`Eye::target_after`), which the retina alone does not see. Errors
    /// as `eye_angles_toward`. The state is unchanged.
    pub fn retinal_angles_toward(&mut self, eye: &str, point: [f64; 3]) -> SimResult<(f64, f64)> {
        let (i, d) = self.skull_direction(eye, point)?;
        Ok(self.vision.eyes[i].retinal_angles(&d))
    }

    /// Eye `eye`'s index and the skull-frame direction from its centre to world point `point`
    /// (the vector itself, or scaled down to a largest component of 1 where it is longer, so a
    /// far point near ±f64::MAX does not overflow in the rotation; only its direction is read).
    fn skull_direction(&mut self, eye: &str, point: [f64; 3]) -> SimResult<(usize, Vec3)> {
        let i = self.eye_index(eye)?;
        if let Some(v) = point.iter().find(|v| !v.is_finite()) {
            return Err(SimError::invalid("foveation point", format!("[{}, {}, {}] (component {v})", point[0], point[1], point[2]), "a finite point (m)"));
        }
        let head = self.skull_to_world();
        let e = &self.model.eyes[i];
        let centre = self.data.x_world[e.body].inv_apply_point(&e.center);
        let w = Vec3::from(point) - centre;
        let largest = w.amax();
        if largest < 1e-6 && w.norm() < 1e-6 {
            return Err(SimError::invalid("foveation point", format!("[{}, {}, {}]", point[0], point[1], point[2]), &format!("a point away from the {eye} eye's centre")));
        }
        let d = head.transpose() * if largest > 1.0 { w / largest } else { w };
        Ok((i, d))
    }

    /// Each limb's end effector at the natural (rest) posture (world, m), in `LIMBS` order: one
    /// forward-kinematics pass for all four (the teacher reads them every tick). The limbs are
    /// independent chains on the fixed torso, so a limb's does not depend on the others' poses.
    pub fn rest_end_effectors(&mut self) -> SimResult<[[f64; 3]; 4]> {
        let mut ends = Vec::with_capacity(4);
        for limb in LIMBS {
            let e = self.model.end_effector(limb).ok_or_else(|| SimError { message: format!("the body has no end effector for {limb}") })?;
            ends.push((e.body, e.point));
        }
        let natural = self.natural_q.clone();
        forward_kinematics(&self.model, &mut self.data, &natural);
        let mut points = [[0.0; 3]; 4];
        for (k, (body, point)) in ends.iter().enumerate() {
            points[k] = self.data.x_world[*body].inv_apply_point(point).into();
        }
        forward_kinematics(&self.model, &mut self.data, &self.q); // leave the workspace at the state
        Ok(points)
    }

    /// Proprioception of a muscle group: the angles (rad) of the joints its muscles cross, in
    /// `group_joints` order (root first), then their speeds (rad/s) — 2 × 24 values for the
    /// neck, 2 × 7 for an arm, 2 × 6 for a leg. The motor networks read it after [error, a]
    /// (`control::synth`): the oracle's answer depends on the pose and its speed (the PD law),
    /// which the error and the activations alone do not tell. Errors naming a bad group.
    pub fn proprioception(&self, group: &str) -> SimResult<Vec<f64>> {
        let joints = self.group_joints(group)?;
        Ok(joints.iter().map(|&j| self.q[j]).chain(joints.iter().map(|&j| self.qd[j])).collect())
    }

    /// Voluntary activations of one muscle group's muscles (len = the group's count, in
    /// `muscle_group(group)` order), clipped to [0, 1], and the reflex (eqs. 3.8–3.10) of
    /// gain `reflex_gain` (≥ 0; 0 = off) around the strains of the current pose, strain-rate
    /// setpoint 0. The other groups are untouched. Errors naming a bad group, length, value
    /// or gain; nothing changes then.
    pub fn set_group_voluntary(&mut self, group: &str, activations: &[f64], reflex_gain: f64) -> SimResult<()> {
        let muscles = self.muscle_group(group)?;
        if activations.len() != muscles.len() {
            return Err(SimError::invalid(&format!("{group} activations length"), activations.len(), &format!("{} (the group's muscles)", muscles.len())));
        }
        if let Some((k, v)) = activations.iter().enumerate().find(|(_, v)| v.is_nan()) {
            return Err(SimError::invalid(&format!("{group} activations[{k}]"), v, "a number in [0, 1]"));
        }
        if !(reflex_gain.is_finite() && reflex_gain >= 0.0) {
            return Err(SimError::invalid("reflex gain", reflex_gain, "a finite number ≥ 0"));
        }
        forward_kinematics(&self.model, &mut self.data, &self.q);
        for (&i, &a) in muscles.iter().zip(activations) {
            let m = &mut self.muscles;
            let l0 = m.params[i].rest_length;
            let l = m.paths[i].length(&self.data);
            m.excitation[i] = a.clamp(0.0, 1.0);
            m.setpoint_strain[i] = (l - l0) / l0;
            m.setpoint_rate[i] = 0.0;
            m.reflex_gain[i] = reflex_gain;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    //! The cycle's body queries agree with the geometry: the skull rotation is orthonormal
    //! and maps the forward axis to the gaze of a level head; foveating angles put the point
    //! on the optical axis (as the foveation labels do); the rest end effector is the
    //! end effector at the natural pose; a group's voluntary activations land on its muscles only.
    use super::*;

    #[test]
    fn proprioception_is_the_groups_joint_angles_then_speeds() {
        let mut sim = Simulation::new();
        let mut qd = vec![0.0; sim.nv()];
        qd.iter_mut().enumerate().for_each(|(i, v)| *v = 0.01 * i as f64);
        sim.set_qd(&qd).unwrap();
        for (group, count) in [("neck", 24), ("right_arm", 7), ("left_leg", 6)] {
            let joints = sim.group_joints(group).unwrap();
            assert_eq!(joints.len(), count, "{group}");
            let p = sim.proprioception(group).unwrap();
            let expected: Vec<f64> = joints.iter().map(|&j| sim.q[j]).chain(joints.iter().map(|&j| sim.qd[j])).collect();
            assert_eq!(p, expected, "{group}");
        }
        assert!(sim.proprioception("tail").unwrap_err().message.contains("'tail'"));
    }

    #[test]
    fn skull_rotation_is_a_rotation() {
        let mut sim = Simulation::new();
        let r = sim.skull_rotation();
        let m = Mat3::new(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]);
        assert!((m * m.transpose() - Mat3::identity()).norm() < 1e-9);
        assert!((m.determinant() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn far_points_give_finite_angles_in_their_direction() {
        // A point near ±f64::MAX overflowed in the rotation (∞ − ∞); scaled, it looks where a
        // near point in the same direction does.
        let mut sim = Simulation::new();
        for eye in ["left", "right"] {
            let near = sim.retinal_angles_toward(eye, [0.0, 1.2, 5.0]).unwrap();
            for far in [[f64::MAX, f64::MAX, f64::MAX], [-f64::MAX, 0.0, f64::MAX], [0.0, -f64::MAX, 1.0]] {
                let (a, b) = sim.retinal_angles_toward(eye, far).unwrap();
                let (t, p) = sim.eye_angles_toward(eye, far).unwrap();
                assert!(a.is_finite() && b.is_finite() && t.is_finite() && p.is_finite(), "{eye} {far:?}: ({a}, {b}), ({t}, {p})");
            }
            // Straight ahead from far away: the same angles as a point 5 m ahead, to within the eye's offset.
            let (a, b) = sim.retinal_angles_toward(eye, [0.0, 1.2 * 1e300, 5.0 * 1e300]).unwrap();
            let (a0, b0) = sim.retinal_angles_toward(eye, [0.0, 1.2 * 1e6, 5.0 * 1e6]).unwrap();
            assert!((a - a0).abs() < 1e-6 && (b - b0).abs() < 1e-6, "({a}, {b}) vs ({a0}, {b0}); near {near:?}");
        }
    }

    #[test]
    fn foveating_angles_put_the_point_on_the_optical_axis() {
        let mut sim = Simulation::new();
        for point in [[0.3, 1.4, 1.0], [-0.5, 0.9, 0.8], [0.0, 1.2, 2.0]] {
            for eye in ["left", "right"] {
                let (t, p) = sim.eye_angles_toward(eye, point).unwrap();
                sim.set_eye_angles(eye, t, p).unwrap();
                let centre = {
                    let i = sim.eye_index(eye).unwrap();
                    forward_kinematics(&sim.model, &mut sim.data, &sim.q);
                    let e = &sim.model.eyes[i];
                    sim.data.x_world[e.body].inv_apply_point(&e.center)
                };
                let gaze = Vec3::from(sim.gaze(eye).unwrap());
                let to_point = (Vec3::from(point) - centre).normalize();
                assert!(gaze.dot(&to_point) > (1e-6f64).cos(), "{eye} eye misses {point:?}");
            }
        }
        assert!(sim.eye_angles_toward("middle", [0.0, 1.0, 1.0]).unwrap_err().message.contains("'middle'"));
        assert!(sim.eye_angles_toward("left", [0.0, f64::NAN, 1.0]).unwrap_err().message.contains("NaN"));
    }

    #[test]
    fn rest_end_effectors_are_the_natural_pose() {
        let mut sim = Simulation::new();
        let natural = sim.natural_q().to_vec();
        let before = sim.q().to_vec();
        let rest = sim.rest_end_effectors().unwrap();
        assert_eq!(sim.q(), &before[..]);
        sim.set_q(&natural).unwrap();
        for (k, limb) in LIMBS.iter().enumerate() {
            let p = sim.end_effector(limb).unwrap();
            for c in 0..3 {
                assert!((p[c] - rest[k][c]).abs() < 1e-12, "{limb}");
            }
        }
    }

    #[test]
    fn group_voluntary_sets_only_that_group() {
        let mut sim = Simulation::new();
        let arm = sim.muscle_group("right_arm").unwrap();
        let a: Vec<f64> = (0..arm.len()).map(|k| k as f64 / 10.0).collect();
        sim.set_group_voluntary("right_arm", &a, 0.2).unwrap();
        for (k, &i) in arm.iter().enumerate() {
            assert_eq!(sim.activations()[i], a[k].min(1.0));
        }
        let neck = sim.muscle_group("neck").unwrap();
        assert!(neck.iter().all(|&i| sim.activations()[i] == 0.0));
        assert!(sim.set_group_voluntary("right_arm", &[0.1], 0.2).unwrap_err().message.contains("length"));
        assert!(sim.set_group_voluntary("right_arm", &a, -1.0).is_err());
        sim.step(50).unwrap();
        assert!(sim.q().iter().all(|x| x.is_finite()));
    }
}
