//! The muscle optimisation of `optimisation` solved through its dual by a semismooth Newton
//! method — the fast path; Clarabel stays the reference and the fallback.
//!
//! With a diagonal effort the activations are, for multipliers λ of the torque rows,
//!   a(λ) = clamp(a_tone + Aᵀλ / (2 w_a), 0, 1),
//! and the dual function g(λ) = w_a‖a(λ) − a_tone‖² + w_s‖s(λ)‖² − λᵀ(A a(λ) − s(λ) − τ) is
//! concave and piecewise quadratic, with ∇g = −F(λ), F(λ) = A a(λ) − s(λ) − τ. The exact
//! problem has no slack (s = 0); the slack problem has s(λ) = −λ / (2 w_s). Newton steps
//! (J + μI) d = −F with J = A D Aᵀ / (2 w_a) (+ I / (2 w_s)), D = 1 on the muscles strictly
//! inside their bounds, and an Armijo backtracking line search on g, find the optimum in a few
//! steps; each step is one pass over the sparse A and a rows × rows Cholesky (rows ≤ 24), where
//! an interior-point solve factors a (muscles + rows + 2·muscles)-sized system some 12 times.

use nalgebra::{DMatrix, DVector};

/// Newton steps before giving up (an exact request that the muscles cannot meet never
/// converges: its dual is unbounded).
const MAX_ITERATIONS: usize = 60;
/// Convergence: ‖F‖∞ ≤ TOLERANCE · max(1, ‖τ‖∞) (N·m).
const TOLERANCE: f64 = 1e-10;

/// A solved problem: the activations and the multipliers λ (N·m⁻¹ scale, len rows).
pub struct DualSolution {
    /// Activations a ∈ [0, 1], len cols.
    pub a: Vec<f64>,
    /// The torque multipliers λ, len rows.
    pub multipliers: Vec<f64>,
}

/// Solves min w_a‖a − a_tone‖² (+ w_s‖s‖²) subject to A a − s = τ, 0 ≤ a ≤ 1, with s = 0 when
/// `slack_weight` is None. `a` is row-major `rows × cols` (N·m per unit activation), `tau`
/// len rows (N·m). Returns None if Newton does not converge within `MAX_ITERATIONS`, which
/// for the exact problem usually means it is infeasible.
pub fn solve(a: &[f64], rows: usize, cols: usize, tau: &[f64], tone: f64, effort_weight: f64, slack_weight: Option<f64>) -> Option<DualSolution> {
    // The columns of A as (row, value) lists: each muscle crosses a few joints.
    let mut columns: Vec<Vec<(usize, f64)>> = vec![Vec::new(); cols];
    for r in 0..rows {
        for (c, column) in columns.iter_mut().enumerate() {
            let v = a[r * cols + c];
            if v != 0.0 {
                column.push((r, v));
            }
        }
    }
    let tol = TOLERANCE * tau.iter().fold(1.0f64, |m, t| m.max(t.abs()));
    let half_inv_wa = 0.5 / effort_weight;
    let slack_gain = slack_weight.map_or(0.0, |ws| 0.5 / ws); // −s = λ / (2 w_s)
    // The dual at λ: (g, F, activations, free mask).
    let evaluate = |lambda: &[f64], x: &mut Vec<f64>, free: &mut Vec<bool>, f: &mut Vec<f64>| -> f64 {
        f.iter_mut().zip(tau).zip(lambda).for_each(|((fr, t), l)| *fr = slack_gain * l - t);
        let mut effort = 0.0;
        for (c, column) in columns.iter().enumerate() {
            let z = tone + half_inv_wa * column.iter().map(|&(r, v)| v * lambda[r]).sum::<f64>();
            let ac = z.clamp(0.0, 1.0);
            x[c] = ac;
            free[c] = z > 0.0 && z < 1.0;
            effort += (ac - tone) * (ac - tone);
            for &(r, v) in column {
                f[r] += v * ac;
            }
        }
        // w_s‖s‖² = w_s·(λ/(2 w_s))² = slack_gain/2 · ‖λ‖²
        let slack_cost = 0.5 * slack_gain * lambda.iter().map(|l| l * l).sum::<f64>();
        effort_weight * effort + slack_cost - lambda.iter().zip(f.iter()).map(|(l, fr)| l * fr).sum::<f64>()
    };
    let mut lambda = vec![0.0; rows];
    let (mut x, mut free, mut f) = (vec![0.0; cols], vec![false; cols], vec![0.0; rows]);
    let (mut x_try, mut free_try, mut f_try) = (x.clone(), free.clone(), f.clone());
    let mut g = evaluate(&lambda, &mut x, &mut free, &mut f);
    for _ in 0..MAX_ITERATIONS {
        if f.iter().all(|v| v.abs() <= tol) {
            return Some(DualSolution { a: x, multipliers: lambda });
        }
        let mut j = DMatrix::<f64>::zeros(rows, rows);
        for (c, column) in columns.iter().enumerate() {
            if free[c] {
                for &(r1, v1) in column {
                    for &(r2, v2) in column {
                        j[(r1, r2)] += half_inv_wa * v1 * v2;
                    }
                }
            }
        }
        let scale = (0..rows).fold(0.0f64, |m, r| m.max(j[(r, r)]));
        for r in 0..rows {
            j[(r, r)] += slack_gain + 1e-12 * scale + 1e-14;
        }
        let d = j.cholesky()?.solve(&DVector::from_iterator(rows, f.iter().map(|v| -v)));
        // Armijo on the concave g along d; ∇g·d = −F·d > 0 for a Newton direction.
        let slope: f64 = -f.iter().zip(d.iter()).map(|(a, b)| a * b).sum::<f64>();
        if slope <= 0.0 {
            return None;
        }
        let mut step = 1.0;
        let trial: Vec<f64> = loop {
            let trial: Vec<f64> = lambda.iter().zip(d.iter()).map(|(l, dl)| l + step * dl).collect();
            let g_try = evaluate(&trial, &mut x_try, &mut free_try, &mut f_try);
            if g_try >= g + 1e-4 * step * slope {
                g = g_try;
                break trial;
            }
            step *= 0.5;
            if step < 1e-10 {
                return None;
            }
        };
        lambda = trial;
        std::mem::swap(&mut x, &mut x_try);
        std::mem::swap(&mut free, &mut free_try);
        std::mem::swap(&mut f, &mut f_try);
    }
    None
}
