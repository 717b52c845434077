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
//!
//! The same problems are first solved through their dual (`dual_newton`, some 50× faster);
//! Clarabel, the reference, decides what the dual method leaves open: an exact request on
//! which Newton did not converge is infeasible only if Farkas' lemma certifies it (an unmet
//! torque direction y with yᵀτ > max over the box of yᵀA a) or Clarabel finds no solution.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};

use super::dual_newton;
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
    assert_eq!(a.len(), rows * cols);
    assert_eq!(tau.len(), rows);
    if let Some(exact) = dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, None) {
        return Ok(with_residual(a, rows, cols, tau, exact.a));
    }
    let slack = match dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, Some(TORQUE_WEIGHT)) {
        Some(s) => with_residual(a, rows, cols, tau, s.a),
        None => solve(a, rows, cols, tau, tone, true)?,
    };
    if certified_infeasible(a, rows, cols, tau, &slack.residual) {
        return Ok(slack);
    }
    Ok(solve(a, rows, cols, tau, tone, false).unwrap_or(slack))
}

/// The activations `x` with their torque residual A x − τ.
fn with_residual(a: &[f64], rows: usize, cols: usize, tau: &[f64], x: Vec<f64>) -> Activations {
    let residual = (0..rows).map(|r| (0..cols).map(|j| a[r * cols + j] * x[j]).sum::<f64>() - tau[r]).collect();
    Activations { a: x, residual }
}

/// Farkas' lemma for A a = τ, 0 ≤ a ≤ 1: infeasible if some y has yᵀτ > Σ max(0, (Aᵀy)_j).
/// The certificate tried is y = τ − A a of the slack solution (`residual` = A a − τ), the unmet torques.
fn certified_infeasible(a: &[f64], rows: usize, cols: usize, tau: &[f64], residual: &[f64]) -> bool {
    let y: Vec<f64> = residual.iter().map(|r| -r).collect();
    let demand: f64 = y.iter().zip(tau).map(|(y, t)| y * t).sum();
    let reach: f64 = (0..cols).map(|j| (0..rows).map(|r| y[r] * a[r * cols + j]).sum::<f64>().max(0.0)).sum();
    let scale = y.iter().map(|v| v.abs()).sum::<f64>() * tau.iter().fold(1.0f64, |m, t| m.max(t.abs()));
    demand > reach + 1e-9 * scale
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

#[cfg(test)]
mod tests {
    //! The dual Newton path and Clarabel find the same optimum, feasible or not.
    use super::*;
    use crate::retina::layout::SplitMix64;

    /// A random joints × muscles problem with the sparsity of a muscle set (each muscle
    /// crossing 1–4 neighbouring joints) and torques `stretch` × those of random activations.
    fn problem(rng: &mut SplitMix64, rows: usize, cols: usize, stretch: f64) -> (Vec<f64>, Vec<f64>) {
        let mut a = vec![0.0; rows * cols];
        for c in 0..cols {
            let first = (rng.uniform() * rows as f64) as usize % rows;
            let span = 1 + (rng.uniform() * 4.0) as usize;
            for r in first..(first + span).min(rows) {
                a[r * cols + c] = 30.0 * (rng.uniform() - 0.5);
            }
        }
        let truth: Vec<f64> = (0..cols).map(|_| rng.uniform()).collect();
        let tau = (0..rows).map(|r| stretch * (0..cols).map(|c| a[r * cols + c] * truth[c]).sum::<f64>()).collect();
        (a, tau)
    }

    #[test]
    fn dual_newton_matches_clarabel() {
        let mut rng = SplitMix64(11);
        for k in 0..60 {
            let (rows, cols) = if k % 2 == 0 { (24, 216) } else { (7, 29) };
            let stretch = [0.3, 1.0, 3.0][k % 3];
            let (a, tau) = problem(&mut rng, rows, cols, stretch);
            let fast = optimal_activations(&a, rows, cols, &tau, 0.01).unwrap();
            let reference = solve(&a, rows, cols, &tau, 0.01, false).or_else(|_| solve(&a, rows, cols, &tau, 0.01, true)).unwrap();
            let worst = fast.a.iter().zip(&reference.a).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            let cost = |x: &Activations| EFFORT_WEIGHT * x.a.iter().map(|v| (v - 0.01).powi(2)).sum::<f64>() + TORQUE_WEIGHT * x.residual.iter().map(|r| r * r).sum::<f64>();
            // Where they differ (Clarabel stops at a relative gap of 1e-9 on objectives of up to
            // 1e7 when the slack is large), the dual Newton solution must be the better one.
            assert!(worst <= 1e-5 || cost(&fast) <= cost(&reference), "problem {k} ({rows}×{cols}, ×{stretch}): activations differ by {worst}, costs {} vs {}", cost(&fast), cost(&reference));
        }
    }
}
