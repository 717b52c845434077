//! Forward kinematics: joint transforms, body placements in the world, body velocities.

use super::model::{Data, Model};
use crate::spatial::{axis_angle, Motion, Transform, Vec3};

/// ʲX_J(q): the coordinate transform of a revolute joint turned by `q` (rad) about `axis`.
#[inline]
pub fn joint_transform(axis: &Vec3, q: f64) -> Transform {
    // The body frame is the joint frame rotated by q; coordinates rotate the opposite way.
    Transform::rotation(axis_angle(axis, q).transpose())
}

/// Fills `data.x_up` and `data.x_world` for joint angles `q` (rad, len nv).
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64]) {
    for (i, body) in model.bodies.iter().enumerate() {
        let x = joint_transform(&body.axis, q[i]).compose(&body.placement);
        data.x_up[i] = x;
        data.x_world[i] = match body.parent {
            Some(p) => x.compose(&data.x_world[p]),
            None => x,
        };
    }
}

/// Fills placements (as `forward_kinematics`) and body spatial velocities `data.v`
/// (body coordinates) for q (rad) and q̇ (rad/s).
pub fn forward_velocities(model: &Model, data: &mut Data, q: &[f64], qd: &[f64]) {
    forward_kinematics(model, data, q);
    for (i, body) in model.bodies.iter().enumerate() {
        let vj = Motion::new(body.axis * qd[i], Vec3::zeros());
        data.v[i] = match body.parent {
            Some(p) => data.x_up[i].apply_motion(&data.v[p]) + vj,
            None => vj,
        };
    }
}

/// World position of a point given in body `i`'s frame (m); needs `forward_kinematics` first.
pub fn point_in_world(data: &Data, i: usize, p_body: &Vec3) -> Vec3 {
    data.x_world[i].inv_apply_point(p_body)
}
