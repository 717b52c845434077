//! Task-space quantities and their Jacobians: the head's egocentric orientation (θ, φ) and
//! roll, and a limb's end-effector position. All need `forward_kinematics` first.

use crate::dynamics::jacobian::{frame_jacobian, point_jacobian};
use crate::dynamics::kinematics::point_in_world;
use crate::dynamics::{Data, Model};
use crate::spatial::Vec3;

/// Head orientation of the skull body: θ (yaw, + toward the human's left), φ (pitch, + up),
/// and roll r (the vertical component of the skull's left axis; 0 when level).
pub fn head_angles(data: &Data, skull: usize) -> (f64, f64, f64) {
    let rot = data.x_world[skull].rot.transpose(); // skull → world
    let f = rot * Vec3::z();
    let left = rot * Vec3::x();
    let h = (f.x * f.x + f.z * f.z).sqrt();
    (libm::atan2(f.x, f.z), libm::atan2(f.y, h), left.y)
}

/// Rows (θ, φ, roll) of the head-orientation Jacobian (rad/rad), each len nv, written into
/// `rows`. `scratch_a`, `scratch_l` are len-nv workspaces.
pub fn head_jacobian(model: &Model, data: &Data, skull: usize, rows: &mut [Vec<f64>; 3], scratch_a: &mut [Vec3], scratch_l: &mut [Vec3]) {
    let rot = data.x_world[skull].rot.transpose();
    let (f, left) = (rot * Vec3::z(), rot * Vec3::x());
    let p = data.x_world[skull].trans;
    frame_jacobian(model, data, skull, &p, scratch_a, scratch_l);
    let h2 = f.x * f.x + f.z * f.z;
    let h = h2.sqrt();
    for j in 0..model.nv() {
        let w = scratch_a[j];
        let df = w.cross(&f);
        let dl = w.cross(&left);
        rows[0][j] = if h2 > 1e-12 { (f.z * df.x - f.x * df.z) / h2 } else { 0.0 };
        let dh = if h > 1e-9 { (f.x * df.x + f.z * df.z) / h } else { 0.0 };
        rows[1][j] = (h * df.y - f.y * dh) / (h2 + f.y * f.y);
        rows[2][j] = dl.y;
    }
}

/// World position of an end effector and its 3 × nv Jacobian rows (x, y, z).
pub fn end_effector_jacobian(model: &Model, data: &Data, body: usize, point: &Vec3, rows: &mut [Vec<f64>; 3], scratch: &mut [Vec3]) -> Vec3 {
    let p = point_in_world(data, body, point);
    point_jacobian(model, data, body, &p, scratch);
    for j in 0..model.nv() {
        rows[0][j] = scratch[j].x;
        rows[1][j] = scratch[j].y;
        rows[2][j] = scratch[j].z;
    }
    p
}
