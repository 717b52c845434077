//! Inverse kinematics by damped least squares with a posture term:
//!   Δq = argmin ‖J Δq − e‖² + λ²‖Δq‖² + μ²‖q + Δq − q_rest‖²
//!      = (JᵀJ + (λ² + μ²) I)⁻¹ (Jᵀ e + μ² (q_rest − q)),
//! over the joints of one chain, iterated with the joints kept inside their ranges.

use nalgebra::{DMatrix, DVector};

/// Damping λ of the least-squares step.
pub const DAMPING: f64 = 0.05;
/// Weight μ of the pull toward the rest posture (keeps redundant chains natural).
pub const POSTURE_WEIGHT: f64 = 0.02;

/// One damped-least-squares step on the joints `joints`: `rows` are the task Jacobian rows
/// (len nv each), `error` the task error (same count), `q` the current angles and `rest` the
/// posture (len nv). Returns Δq for `joints`.
pub fn dls_step(joints: &[usize], rows: &[Vec<f64>], error: &[f64], q: &[f64], rest: &[f64]) -> Vec<f64> {
    let n = joints.len();
    let m = rows.len();
    let j = DMatrix::from_fn(m, n, |r, c| rows[r][joints[c]]);
    let e = DVector::from_column_slice(error);
    let mu2 = POSTURE_WEIGHT * POSTURE_WEIGHT;
    let lhs = j.transpose() * &j + DMatrix::identity(n, n) * (DAMPING * DAMPING + mu2);
    let posture = DVector::from_fn(n, |c, _| mu2 * (rest[joints[c]] - q[joints[c]]));
    let rhs = j.transpose() * e + posture;
    match lhs.cholesky() {
        Some(ch) => ch.solve(&rhs).iter().copied().collect(),
        None => vec![0.0; n],
    }
}
