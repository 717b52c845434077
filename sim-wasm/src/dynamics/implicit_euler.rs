//! One step of the linearised implicit Euler integrator (thesis eqs. 3.4–3.5).
//!
//! The stiff terms — joint springs K and damping D (and, later, muscle passive stiffness and
//! damping) — are linearised and treated implicitly as in eq. 3.5, ∂τ/∂q = −K, ∂τ/∂q̇ = −D.
//! The smooth terms (gravity, Coriolis and centrifugal forces, the configuration dependence
//! of M) are evaluated at the step's midpoint: position q½ = q + ½Δt·q̇ and velocity
//! q̇ + ½δq̇, the latter from one predictor pass that reuses the factorisation. Per step:
//!   q½ = q + ½Δt q̇,   A = M(q½) + Δt·D + ½Δt²·K   (factorised once, tree-sparse LᵀDL)
//!   A δ₁ = Δt (τ(q½, q̇) − C(q½, q̇) − ½Δt·K q̇)              predictor
//!   A δq̇ = Δt (τ(q½, q̇) − C(q½, q̇ + ½δ₁) − ½Δt·K q̇)        corrector
//!   q̇ ← q̇ + δq̇,   q ← q½ + ½Δt q̇
//! K includes the range-of-motion limit springs and the contact stiffness, D the joint and
//! contact damping (see `contact`).
//! Why: evaluating C at the start of the step (plain semi-implicit Euler) makes the energy of
//! an undamped chain drift upward at first order in Δt — measured +0.67 J over 10 s on the
//! fast 3-link test pendulum at Δt = 1 ms. The midpoint evaluation is second order; the cost
//! is one extra RNEA per step.

use super::contact;
use super::crba::crba;
use super::kinematics::forward_kinematics;
use super::ltdl;
use super::model::{Data, Model};
use super::rnea::rnea;
use crate::muscle::Muscles;

/// Preallocated vectors for `step`, len nv each.
#[derive(Clone, Debug)]
pub struct StepWork {
    zeros: Vec<f64>,
    explicit: Vec<f64>,
    delta: Vec<f64>,
    qd_mid: Vec<f64>,
}

impl StepWork {
    /// Work vectors sized for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        Self { zeros: vec![0.0; n], explicit: vec![0.0; n], delta: vec![0.0; n], qd_mid: vec![0.0; n] }
    }
}

/// Advances (`q` rad, `qd` rad/s) by `dt` seconds under gravity, the joint springs, the
/// contacts, the muscles (if given) and the applied joint torques `tau_applied` (N·m, len nv). Returns `Err(i)` if the system matrix is
/// not positive definite at joint `i` (the state is then left unchanged).
pub fn step(
    model: &Model,
    data: &mut Data,
    work: &mut StepWork,
    q: &mut [f64],
    qd: &mut [f64],
    tau_applied: &[f64],
    muscles: Option<&mut Muscles>,
    dt: f64,
) -> Result<(), usize> {
    let n = model.nv();
    let half = 0.5 * dt;
    for i in 0..n {
        q[i] += half * qd[i];
    }
    // Applied, spring, limit and damping torques, and the implicit correction −½Δt·K q̇.
    crba(model, data, q);
    for (i, body) in model.bodies.iter().enumerate() {
        let (tau_passive, k) = body.spring.torque(q[i], qd[i]);
        work.explicit[i] = tau_applied[i] + tau_passive - half * k * qd[i];
        data.mass_matrix[i * n + i] += dt * body.spring.damping + half * dt * k;
    }
    let muscles = muscles.filter(|m| !m.is_empty());
    if !model.contacts.is_empty() || muscles.is_some() {
        forward_kinematics(model, data, q);
        contact::accumulate(model, data, qd, dt, &mut work.explicit);
        if let Some(m) = muscles {
            m.accumulate(model, data, qd, dt, &mut work.explicit);
        }
    }
    if let Err(i) = ltdl::factorise(model, &mut data.mass_matrix) {
        for j in 0..n {
            q[j] -= half * qd[j];
        }
        return Err(i);
    }
    // Predictor with C(q½, q̇), then corrector with C at the midpoint velocity.
    work.qd_mid.copy_from_slice(qd);
    for pass in 0..2 {
        rnea(model, data, q, &work.qd_mid, &work.zeros);
        for i in 0..n {
            work.delta[i] = dt * (work.explicit[i] - data.tau[i]);
        }
        ltdl::solve(model, &data.mass_matrix, &mut work.delta);
        if pass == 0 {
            for i in 0..n {
                work.qd_mid[i] = qd[i] + 0.5 * work.delta[i];
            }
        }
    }
    for i in 0..n {
        qd[i] += work.delta[i];
        q[i] += half * qd[i];
    }
    Ok(())
}
