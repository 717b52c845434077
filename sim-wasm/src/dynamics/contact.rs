//! Penalty contacts between body points and the horizontal supports (floor, stool seat).
//!
//! A contact point of radius r at height y touches a support of height h when the depth
//! d = h + r − y is positive; the normal force is f = k·d − c·ẏ, never pulling, and viscous
//! friction opposes the sliding velocity, bounded by μ·f. Forces enter the joints as Jᵀf and
//! their stiffness and damping are linearised into the implicit step (K = k·JₙᵀJₙ,
//! D = c·JₙᵀJₙ + c_t·JₜᵀJₜ), as the joint springs are; since a point's Jacobian only has
//! entries on its own chain, the tree sparsity of the system matrix is kept.

use super::jacobian::point_jacobian;
use super::kinematics::point_in_world;
use super::model::{Data, Model};
use crate::spatial::Vec3;

/// Normal stiffness (N/m).
pub const CONTACT_STIFFNESS: f64 = 2.0e4;
/// Normal damping (N·s/m).
pub const CONTACT_DAMPING: f64 = 400.0;
/// Viscous friction coefficient (N·s/m), before the Coulomb bound.
pub const FRICTION_DAMPING: f64 = 400.0;
/// Coulomb friction coefficient.
pub const FRICTION_COEFFICIENT: f64 = 0.8;

/// Adds the contact torques Jᵀf to `tau` and the implicit terms to `data.mass_matrix`
/// (Δt·D + ½Δt²·K, and −½Δt·K q̇ to `tau`), for the state (`q`, `qd`) at which
/// `forward_kinematics` was last run. Sets `data.active_contacts`.
pub fn accumulate(model: &Model, data: &mut Data, qd: &[f64], dt: f64, tau: &mut [f64]) {
    let n = model.nv();
    let half = 0.5 * dt;
    let mut active = 0;
    let mut chain = [0usize; 64];
    // Moved out for the loop so it can be filled while `data` is borrowed (no allocation).
    let mut jac = std::mem::take(&mut data.jacobian);
    data.contact_torque.iter_mut().for_each(|t| *t = 0.0);
    for contact in &model.contacts {
        let p = point_in_world(data, contact.body, &contact.point);
        let Some(support) = model.supports.iter().filter(|s| s.covers(&p)).map(|s| s.height).reduce(f64::max) else {
            continue;
        };
        let depth = support + contact.radius - p.y;
        if depth <= 0.0 {
            continue;
        }
        point_jacobian(model, data, contact.body, &p, &mut jac);
        let mut len = 0;
        let mut j = Some(contact.body);
        while let Some(jj) = j {
            chain[len] = jj;
            len += 1;
            j = model.parent(jj);
        }
        let chain = &chain[..len];
        let v: Vec3 = chain.iter().map(|&j| jac[j] * qd[j]).sum();
        let normal = CONTACT_STIFFNESS * depth - CONTACT_DAMPING * v.y;
        if normal <= 0.0 {
            continue;
        }
        active += 1;
        let slip = (v.x * v.x + v.z * v.z).sqrt();
        let friction = if slip > 1e-9 { FRICTION_DAMPING.min(FRICTION_COEFFICIENT * normal / slip) } else { FRICTION_DAMPING };
        let force = Vec3::new(-friction * v.x, normal, -friction * v.z);
        // Jᵀf, the −½Δt·K q̇ term, and the implicit matrix terms on this chain.
        let kn_vy = CONTACT_STIFFNESS * v.y;
        for &j in chain {
            let col = jac[j];
            let jt_f = col.dot(&force);
            tau[j] += jt_f - half * kn_vy * col.y;
            data.contact_torque[j] += jt_f;
        }
        let normal_gain = dt * CONTACT_DAMPING + half * dt * CONTACT_STIFFNESS;
        let tangent_gain = dt * friction;
        for &j in chain {
            let cj = jac[j];
            for &k in chain {
                let ck = jac[k];
                data.mass_matrix[j * n + k] += normal_gain * cj.y * ck.y + tangent_gain * (cj.x * ck.x + cj.z * ck.z);
            }
        }
    }
    data.jacobian = jac;
    data.active_contacts = active;
}
