//! Muscle optimisation: the least activations 0 ≤ a ≤ 1 whose forces produce given joint
//! torques (thesis §3.3, "a muscle optimization technique is applied to compute the minimal
//! muscle activations that can generate the desired torque"). A convex QP, solved with
//! Clarabel (an interior-point conic solver), with the torque equality relaxed into a heavily
//! weighted penalty so that an infeasible request yields the best achievable activations:
//!   minimise  w_a·‖a‖² + w_τ·‖A a − τ‖²   subject to  0 ≤ a ≤ 1,
//! where A = P·diag(F_l·F_v) maps activations to joint torques (N·m per unit activation).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};

use crate::error::SimError;

/// Weight of the activation effort ‖a‖².
pub const EFFORT_WEIGHT: f64 = 1.0;
/// Weight of the torque residual ‖A a − τ‖² (per (N·m)²): the slack on the equality.
pub const TORQUE_WEIGHT: f64 = 1.0e4;

/// Solves for activations. `a` is the torque-per-activation matrix, row-major `rows × cols`
/// (joints × muscles); `tau` the required torques (N·m, len rows). Returns the activations
/// (len cols) and the torque residual A a − τ (len rows).
pub fn optimal_activations(a: &[f64], rows: usize, cols: usize, tau: &[f64]) -> Result<(Vec<f64>, Vec<f64>), SimError> {
    assert_eq!(a.len(), rows * cols);
    assert_eq!(tau.len(), rows);
    // P = 2(w_a I + w_τ AᵀA), upper triangle in CSC; q = −2 w_τ Aᵀτ.
    let mut colptr = vec![0usize];
    let (mut rowval, mut nzval) = (Vec::new(), Vec::new());
    for j in 0..cols {
        for i in 0..=j {
            let mut v: f64 = (0..rows).map(|r| a[r * cols + i] * a[r * cols + j]).sum::<f64>() * 2.0 * TORQUE_WEIGHT;
            if i == j {
                v += 2.0 * EFFORT_WEIGHT;
            }
            if v != 0.0 {
                rowval.push(i);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    let p = CscMatrix::new(cols, cols, colptr, rowval, nzval);
    let q: Vec<f64> = (0..cols).map(|j| -2.0 * TORQUE_WEIGHT * (0..rows).map(|r| a[r * cols + j] * tau[r]).sum::<f64>()).collect();
    // Box 0 ≤ a ≤ 1 as [I; −I] a + s = [1; 0], s ≥ 0.
    let colptr: Vec<usize> = (0..=cols).map(|j| 2 * j).collect();
    let rowval: Vec<usize> = (0..cols).flat_map(|j| [j, cols + j]).collect();
    let nzval: Vec<f64> = (0..cols).flat_map(|_| [1.0, -1.0]).collect();
    let constraints = CscMatrix::new(2 * cols, cols, colptr, rowval, nzval);
    let b: Vec<f64> = (0..2 * cols).map(|k| if k < cols { 1.0 } else { 0.0 }).collect();
    let cones = [NonnegativeConeT(2 * cols)];
    let settings = DefaultSettingsBuilder::default().verbose(false).max_iter(100).build().map_err(|e| SimError { message: format!("muscle optimisation settings: {e:?}") })?;
    let mut solver = DefaultSolver::new(&p, &q, &constraints, &b, &cones, settings).map_err(|e| SimError { message: format!("muscle optimisation: {e:?}") })?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {}
        status => return Err(SimError { message: format!("muscle optimisation did not converge ({status:?})") }),
    }
    let x: Vec<f64> = solver.solution.x.iter().map(|v| v.clamp(0.0, 1.0)).collect();
    let residual = (0..rows).map(|r| (0..cols).map(|j| a[r * cols + j] * x[j]).sum::<f64>() - tau[r]).collect();
    Ok((x, residual))
}
