//! Recursive Newton–Euler algorithm: inverse dynamics τ = M(q)q̈ + C(q, q̇) (gravity included).
//! Featherstone (2008), Table 5.1.

use super::kinematics::joint_transform;
use super::model::{Data, Model};
use crate::spatial::{Motion, Vec3};

/// Joint torques (N·m, len nv) that produce accelerations `qdd` (rad/s²) at state (`q` rad,
/// `qd` rad/s) under gravity, with no external forces. Result in `data.tau`, also returned.
pub fn rnea<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], qdd: &[f64]) -> &'a [f64] {
    // Gravity enters as a fictitious upward acceleration of the fixed base.
    let a_base = Motion::new(Vec3::zeros(), -model.gravity);
    for (i, body) in model.bodies.iter().enumerate() {
        let x = joint_transform(&body.axis, q[i]).compose(&body.placement);
        data.x_up[i] = x;
        let vj = Motion::new(body.axis * qd[i], Vec3::zeros());
        let aj = Motion::new(body.axis * qdd[i], Vec3::zeros());
        let (v_parent, a_parent) = match body.parent {
            Some(p) => (data.v[p], data.a[p]),
            None => (Motion::zero(), a_base),
        };
        let v = x.apply_motion(&v_parent) + vj;
        let a = x.apply_motion(&a_parent) + aj + v.cross_motion(&vj);
        let inertia = &model.spatial_inertia[i];
        data.v[i] = v;
        data.a[i] = a;
        data.f[i] = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
    }
    for i in (0..model.nv()).rev() {
        let f = data.f[i];
        data.tau[i] = model.bodies[i].axis.dot(&f.n);
        if let Some(p) = model.bodies[i].parent {
            let fp = data.x_up[i].inv_apply_force(&f);
            data.f[p] = data.f[p] + fp;
        }
    }
    &data.tau
}
