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
//! `Method` names the two: `solve_by` runs one alone, `optimal_activations_by` says which one
//! produced its answer (the tests compare them by name).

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

/// The two methods that solve the optimisation, named so that a caller (the tests) can ask
/// for one alone and see which one produced an answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// `dual_newton::solve`: Newton on the dual, the exact request first, then the penalised slack.
    DualNewton,
    /// Clarabel on the primal QP, the exact request first, then the penalised slack.
    Clarabel,
}

/// Solves for activations. `a` is the torque-per-activation matrix, row-major `rows × cols`
/// (joints × muscles); `tau` the required torques (N·m, len rows); `tone` the co-activation
/// floor the effort is measured from (0 for the plain minimal activations). The torques are
/// first requested exactly (A a = τ as a hard equality); only if that is infeasible does the
/// penalised slack take over, giving the best achievable activations.
pub fn optimal_activations(a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64) -> Result<Activations, SimError> {
    optimal_activations_by(a, rows, cols, tau, tone).map(|(solution, _)| solution)
}

/// `optimal_activations` and the method whose solution it returns: the dual Newton path
/// where it converges and its answer stands, Clarabel where the module header's fallback
/// decides.
pub fn optimal_activations_by(a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64) -> Result<(Activations, Method), SimError> {
    assert_eq!(a.len(), rows * cols);
    assert_eq!(tau.len(), rows);
    if let Some(exact) = dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, None) {
        return Ok((with_residual(a, rows, cols, tau, exact.a), Method::DualNewton));
    }
    let slack = match dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, Some(TORQUE_WEIGHT)) {
        Some(s) => (with_residual(a, rows, cols, tau, s.a), Method::DualNewton),
        None => (solve(a, rows, cols, tau, tone, true)?, Method::Clarabel),
    };
    if certified_infeasible(a, rows, cols, tau, &slack.0.residual) {
        return Ok(slack);
    }
    Ok(solve(a, rows, cols, tau, tone, false).map(|exact| (exact, Method::Clarabel)).unwrap_or(slack))
}

/// The optimisation solved by `method` alone, with no fallback to the other: the exact
/// request, else the penalised slack. Err where that method finds neither (dual Newton not
/// converging on either form, Clarabel failing on both).
pub fn solve_by(method: Method, a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64) -> Result<Activations, SimError> {
    match method {
        Method::DualNewton => dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, None)
            .or_else(|| dual_newton::solve(a, rows, cols, tau, tone, EFFORT_WEIGHT, Some(TORQUE_WEIGHT)))
            .map(|s| with_residual(a, rows, cols, tau, s.a))
            .ok_or_else(|| SimError { message: "muscle optimisation: dual Newton did not converge".into() }),
        Method::Clarabel => solve(a, rows, cols, tau, tone, false).or_else(|_| solve(a, rows, cols, tau, tone, true)),
    }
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
    //! The dual Newton path and Clarabel, each run by name, find the same optimum wherever dual
    //! Newton converges, feasible or not; where it does not, callers get Clarabel's answer.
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

    /// Infeasible (×3) problems of the 20 on which dual Newton converges on the slack form:
    /// the 7×29 ones mostly; on the 24×216 ones it stops at `MAX_ITERATIONS` and Clarabel answers.
    const INFEASIBLE_SOLVED_BY_DUAL_NEWTON: usize = 7;

    #[test]
    fn dual_newton_matches_clarabel() {
        let mut rng = SplitMix64(11);
        let (mut compared, mut compared_infeasible, mut fell_back) = (0, 0, 0);
        for k in 0..60 {
            let (rows, cols) = if k % 2 == 0 { (24, 216) } else { (7, 29) };
            let stretch = [0.3, 1.0, 3.0][k % 3];
            let (a, tau) = problem(&mut rng, rows, cols, stretch);
            let label = format!("problem {k} ({rows}×{cols}, ×{stretch})");
            // Each method by name, so that the comparison is never Clarabel against itself.
            let reference = solve_by(Method::Clarabel, &a, rows, cols, &tau, 0.01).unwrap_or_else(|e| panic!("{label}: {}", e.message));
            let (used, method) = optimal_activations_by(&a, rows, cols, &tau, 0.01).unwrap();
            let fast = match solve_by(Method::DualNewton, &a, rows, cols, &tau, 0.01) {
                Ok(fast) => fast,
                Err(e) => {
                    // Only an infeasible request may leave dual Newton without an answer; callers then get Clarabel's.
                    assert!(stretch > 1.0, "{label}: {} on a feasible request", e.message);
                    assert_eq!((method, &used), (Method::Clarabel, &reference), "{label}: dual Newton failed, so the answer must be Clarabel's");
                    fell_back += 1;
                    continue;
                }
            };
            // Where dual Newton converges, callers get its answer, not a fallback to Clarabel.
            assert_eq!(method, Method::DualNewton, "{label}: optimal_activations fell back to Clarabel although dual Newton converged");
            assert_eq!(used, fast, "{label}: optimal_activations returned another answer than the dual Newton path");
            let worst = fast.a.iter().zip(&reference.a).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            let cost = |x: &Activations| EFFORT_WEIGHT * x.a.iter().map(|v| (v - 0.01).powi(2)).sum::<f64>() + TORQUE_WEIGHT * x.residual.iter().map(|r| r * r).sum::<f64>();
            // Where they differ (Clarabel stops at a relative gap of 1e-9 on objectives of up to
            // 1e7 when the slack is large), the dual Newton solution must be the better one.
            assert!(worst <= 1e-5 || cost(&fast) <= cost(&reference), "{label}: activations differ by {worst}, costs {} vs {}", cost(&fast), cost(&reference));
            compared += 1;
            compared_infeasible += usize::from(stretch > 1.0);
        }
        eprintln!("dual Newton against Clarabel: {compared} of 60 problems compared ({compared_infeasible} infeasible), {fell_back} answered by Clarabel");
        assert_eq!(compared - compared_infeasible, 40, "every feasible problem is solved by dual Newton");
        assert!(compared_infeasible >= INFEASIBLE_SOLVED_BY_DUAL_NEWTON, "dual Newton solved only {compared_infeasible} of the 20 infeasible problems");
    }
}
