//! Muscle optimisation: the least activations 0 ≤ a ≤ 1 whose forces produce given joint
//! torques (thesis §3.3, "a muscle optimization technique is applied to compute the minimal
//! muscle activations that can generate the desired torque"). A convex QP solved with
//! Clarabel (an interior-point conic solver). The torque equality carries a slack s that is
//! heavily penalised, so an infeasible request yields the best achievable activations:
//!   minimise  w_a·‖a − a_tone‖² + w_s·‖s‖²
//!   subject to  A a − s = τ,   0 ≤ a ≤ 1,
//! where A = P·diag(F_l·F_v) maps activations to joint torques (N·m per unit activation) and
//! a_tone is a small co-activation of all muscles, antagonists included, for stiffness.
//! With the slack as its own variable the Hessian is diagonal and the problem stays sparse
//! (A has only the joints each muscle crosses), which keeps a 216-muscle solve to a few ms.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};

use crate::error::SimError;

/// Weight of the activation effort ‖a − a_tone‖².
pub const EFFORT_WEIGHT: f64 = 1.0;
/// Weight of the torque slack ‖s‖² (per (N·m)²).
pub const TORQUE_WEIGHT: f64 = 1.0e4;

/// The result of a muscle optimisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Activations {
    /// Activations a ∈ [0, 1], one per column of A.
    pub a: Vec<f64>,
    /// Torque residual A a − τ (N·m), one per row of A.
    pub residual: Vec<f64>,
}

/// Solves for activations. `a` is the torque-per-activation matrix, row-major `rows × cols`
/// (joints × muscles); `tau` the required torques (N·m, len rows); `tone` the co-activation
/// floor the effort is measured from (0 for the plain minimal activations). The torques are
/// first requested exactly (A a = τ as a hard equality); only if that is infeasible does the
/// penalised slack take over, giving the best achievable activations.
pub fn optimal_activations(a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64) -> Result<Activations, SimError> {
    match solve(a, rows, cols, tau, tone, false) {
        Ok(exact) => Ok(exact),
        Err(_) => solve(a, rows, cols, tau, tone, true),
    }
}

fn solve(a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64, with_slack: bool) -> Result<Activations, SimError> {
    assert_eq!(a.len(), rows * cols);
    assert_eq!(tau.len(), rows);
    let slacks = if with_slack { rows } else { 0 };
    let n = cols + slacks; // variables: activations, then slacks
    // P = 2·diag(w_a …, w_s …); q = −2 w_a a_tone for the activations.
    let p = CscMatrix::new(n, n, (0..=n).collect(), (0..n).collect(), (0..n).map(|k| if k < cols { 2.0 * EFFORT_WEIGHT } else { 2.0 * TORQUE_WEIGHT }).collect());
    let q: Vec<f64> = (0..n).map(|k| if k < cols { -2.0 * EFFORT_WEIGHT * tone } else { 0.0 }).collect();
    // Constraint rows: [A −I] x = τ (zero cone, `rows`), then a ≤ 1 and −a ≤ 0 (nonnegative cone).
    let (mut colptr, mut rowval, mut nzval) = (vec![0usize], Vec::new(), Vec::new());
    for j in 0..cols {
        for r in 0..rows {
            let v = a[r * cols + j];
            if v != 0.0 {
                rowval.push(r);
                nzval.push(v);
            }
        }
        rowval.extend([rows + j, rows + cols + j]);
        nzval.extend([1.0, -1.0]);
        colptr.push(rowval.len());
    }
    for r in 0..slacks {
        rowval.push(r);
        nzval.push(-1.0);
        colptr.push(rowval.len());
    }
    let constraints = CscMatrix::new(rows + 2 * cols, n, colptr, rowval, nzval);
    let mut b = tau.to_vec();
    b.extend(std::iter::repeat(1.0).take(cols));
    b.extend(std::iter::repeat(0.0).take(cols));
    let cones = [ZeroConeT(rows), NonnegativeConeT(2 * cols)];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(150)
        .tol_gap_abs(1e-9)
        .tol_gap_rel(1e-9)
        .build()
        .map_err(|e| SimError { message: format!("muscle optimisation settings: {e:?}") })?;
    let mut solver = DefaultSolver::new(&p, &q, &constraints, &b, &cones, settings).map_err(|e| SimError { message: format!("muscle optimisation: {e:?}") })?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {}
        status => return Err(SimError { message: format!("muscle optimisation did not converge ({status:?})") }),
    }
    let x: Vec<f64> = solver.solution.x[..cols].iter().map(|v| v.clamp(0.0, 1.0)).collect();
    let residual = (0..rows).map(|r| (0..cols).map(|j| a[r * cols + j] * x[j]).sum::<f64>() - tau[r]).collect();
    Ok(Activations { a: x, residual })
}
