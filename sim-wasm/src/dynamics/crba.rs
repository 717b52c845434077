//! Composite-rigid-body algorithm: the joint-space mass matrix M(q). Featherstone (2008), Table 6.2.

use super::kinematics::joint_transform;
use super::model::{Data, Model};
use crate::spatial::Force;

/// Fills `data.mass_matrix` (row-major nv × nv, kg·m²) with M(q) for `q` (rad).
/// Entries between joints of different branches are exactly zero (the five limb and neck
/// chains are independent, so M is block-diagonal).
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a [f64] {
    let n = model.nv();
    for (i, body) in model.bodies.iter().enumerate() {
        data.x_up[i] = joint_transform(&body.axis, q[i]).compose(&body.placement);
        data.inertia[i] = model.spatial_inertia[i];
    }
    data.mass_matrix.iter_mut().for_each(|m| *m = 0.0);
    for i in (0..n).rev() {
        if let Some(p) = model.bodies[i].parent {
            let ic = data.x_up[i].inv_apply_inertia(&data.inertia[i]);
            data.inertia[p] += ic;
        }
        let ic = &data.inertia[i];
        let axis = model.bodies[i].axis;
        // F = Iᶜ_i S_i with S_i = [axis; 0].
        let mut f = Force { n: ic.a * axis, f: ic.b.tr_mul(&axis) };
        data.mass_matrix[i * n + i] = axis.dot(&f.n);
        let mut j = i;
        while let Some(p) = model.bodies[j].parent {
            f = data.x_up[j].inv_apply_force(&f);
            j = p;
            let m = model.bodies[j].axis.dot(&f.n);
            data.mass_matrix[i * n + j] = m;
            data.mass_matrix[j * n + i] = m;
        }
    }
    &data.mass_matrix
}
