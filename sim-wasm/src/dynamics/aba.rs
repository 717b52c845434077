//! Articulated-body algorithm: forward dynamics q̈ = M⁻¹(τ − C) in O(n).
//! Featherstone (2008), Table 7.1.

use super::kinematics::joint_transform;
use super::model::{Data, Model};
use crate::spatial::{Force, Motion, Vec3};

/// Joint accelerations (rad/s², len nv) for torques `tau` (N·m) at state (`q` rad, `qd` rad/s)
/// under gravity. Result in `data.qdd`, also returned.
pub fn aba<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], tau: &[f64]) -> &'a [f64] {
    let n = model.nv();
    // Pass 1 (root → leaves): velocities, velocity-product terms, rigid inertias and bias forces.
    for (i, body) in model.bodies.iter().enumerate() {
        let x = joint_transform(&body.axis, q[i]).compose(&body.placement);
        data.x_up[i] = x;
        let vj = Motion::new(body.axis * qd[i], Vec3::zeros());
        let v = match body.parent {
            Some(p) => x.apply_motion(&data.v[p]) + vj,
            None => vj,
        };
        data.v[i] = v;
        data.c[i] = v.cross_motion(&vj);
        let inertia = model.spatial_inertia[i];
        data.inertia[i] = inertia;
        data.f[i] = v.cross_force(&inertia.mul_motion(&v));
    }
    // Pass 2 (leaves → root): articulated inertias Iᴬ and bias forces pᴬ.
    for i in (0..n).rev() {
        let axis = model.bodies[i].axis;
        let ia = data.inertia[i];
        let u_vec = Force { n: ia.a * axis, f: ia.b.tr_mul(&axis) };
        let d = axis.dot(&u_vec.n);
        let u = tau[i] - axis.dot(&data.f[i].n);
        data.u_vec[i] = u_vec;
        data.d[i] = d;
        data.u[i] = u;
        if let Some(p) = model.bodies[i].parent {
            let inv_d = 1.0 / d;
            let ia_proj = ia.sub_outer(&u_vec, inv_d);
            let pa = data.f[i] + ia_proj.mul_motion(&data.c[i]) + u_vec * (u * inv_d);
            let x = data.x_up[i];
            data.inertia[p] += x.inv_apply_inertia(&ia_proj);
            data.f[p] = data.f[p] + x.inv_apply_force(&pa);
        }
    }
    // Pass 3 (root → leaves): accelerations.
    let a_base = Motion::new(Vec3::zeros(), -model.gravity);
    for (i, body) in model.bodies.iter().enumerate() {
        let a_parent = match body.parent {
            Some(p) => data.a[p],
            None => a_base,
        };
        let a = data.x_up[i].apply_motion(&a_parent) + data.c[i];
        let qdd = (data.u[i] - a.dot(&data.u_vec[i])) / data.d[i];
        data.qdd[i] = qdd;
        data.a[i] = a + Motion::new(body.axis * qdd, Vec3::zeros());
    }
    &data.qdd
}
