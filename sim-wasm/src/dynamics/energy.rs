//! Mechanical energy of the tree: kinetic ½q̇ᵀMq̇, gravitational and joint-spring potential.

use super::kinematics::{forward_velocities, point_in_world};
use super::model::{Data, Model};

/// Total mechanical energy (J) at (`q` rad, `qd` rad/s): kinetic + gravity + joint springs.
/// Uses `data` as workspace.
pub fn mechanical_energy(model: &Model, data: &mut Data, q: &[f64], qd: &[f64]) -> f64 {
    forward_velocities(model, data, q, qd);
    let mut e = 0.0;
    for (i, body) in model.bodies.iter().enumerate() {
        let v = data.v[i];
        // ½ vᵀ I v for the spatial inertia about the body origin.
        e += 0.5 * v.dot(&model.spatial_inertia[i].mul_motion(&v));
        let com = point_in_world(data, i, &body.inertia.com);
        e -= body.inertia.mass * model.gravity.dot(&com);
        e += body.spring.energy(q[i]);
    }
    e
}
