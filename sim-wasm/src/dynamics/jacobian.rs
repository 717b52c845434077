//! Point and frame Jacobians in world coordinates. Every joint is revolute, so the column of
//! joint j for a point p is (ω_j; v_j) = (â_j; â_j × (p − o_j)) with â_j the joint axis and o_j
//! its origin in the world, for the joints on the path from the root to the body; all other
//! columns are zero.

use super::model::{Data, Model};
use crate::spatial::Vec3;

/// World axis and origin of joint `j` (needs `forward_kinematics` first).
#[inline]
pub fn joint_axis_world(model: &Model, data: &Data, j: usize) -> (Vec3, Vec3) {
    let x = &data.x_world[j];
    (x.rot.tr_mul(&model.bodies[j].axis), x.trans)
}

/// Linear-velocity Jacobian of the point `p_world` (m) fixed to body `body`: writes column j
/// (m/rad) into `out[j]` (len nv; columns of joints not supporting the body are set to zero).
/// Needs `forward_kinematics` first.
pub fn point_jacobian(model: &Model, data: &Data, body: usize, p_world: &Vec3, out: &mut [Vec3]) {
    out.iter_mut().for_each(|c| *c = Vec3::zeros());
    let mut j = Some(body);
    while let Some(jj) = j {
        let (axis, origin) = joint_axis_world(model, data, jj);
        out[jj] = axis.cross(&(p_world - origin));
        j = model.parent(jj);
    }
}

/// Frame Jacobian of body `body` at the point `p_world`: angular columns (rad/rad) into
/// `angular[j]` and linear columns (m/rad) into `linear[j]`, world coordinates, len nv each.
/// Needs `forward_kinematics` first.
pub fn frame_jacobian(model: &Model, data: &Data, body: usize, p_world: &Vec3, angular: &mut [Vec3], linear: &mut [Vec3]) {
    angular.iter_mut().for_each(|c| *c = Vec3::zeros());
    linear.iter_mut().for_each(|c| *c = Vec3::zeros());
    let mut j = Some(body);
    while let Some(jj) = j {
        let (axis, origin) = joint_axis_world(model, data, jj);
        angular[jj] = axis;
        linear[jj] = axis.cross(&(p_world - origin));
        j = model.parent(jj);
    }
}

/// Joint torques (N·m) from a world force `f` (N) applied at `p_world` on body `body`:
/// τ += Jᵀ f, accumulated into `tau` (len nv). Needs `forward_kinematics` first.
pub fn add_point_force(model: &Model, data: &Data, body: usize, p_world: &Vec3, f: &Vec3, tau: &mut [f64]) {
    let mut j = Some(body);
    while let Some(jj) = j {
        let (axis, origin) = joint_axis_world(model, data, jj);
        tau[jj] += axis.cross(&(p_world - origin)).dot(f);
        j = model.parent(jj);
    }
}
