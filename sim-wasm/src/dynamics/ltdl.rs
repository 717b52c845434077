//! Tree-sparse LᵀDL factorisation of a joint-space matrix and the matching solve,
//! Featherstone (2008), Tables 6.3 and 6.4. Cost O(n·d²) for tree depth d; entries between
//! different branches are never touched, so the block-diagonal structure costs nothing.
//!
//! The matrix must have the sparsity of the tree: H_ij ≠ 0 only if i and j lie on one
//! root-to-leaf path. The mass matrix has it, and so do the implicit-integration terms as long
//! as each coupling (joint spring, muscle spanning joints) stays within one chain.

use super::model::Model;

/// Factorises the row-major nv × nv matrix `h` in place into H = LᵀDL: D on the diagonal,
/// L (unit lower triangular) below it, using only ancestor–descendant entries.
/// Returns `Err(i)` if a pivot D_i is not strictly positive (not positive definite).
pub fn factorise(model: &Model, h: &mut [f64]) -> Result<(), usize> {
    let n = model.nv();
    for k in (0..n).rev() {
        let hkk = h[k * n + k];
        if !(hkk > 0.0) {
            return Err(k);
        }
        let mut i = model.parent(k);
        while let Some(ii) = i {
            let a = h[k * n + ii] / hkk;
            let mut j = Some(ii);
            while let Some(jj) = j {
                h[ii * n + jj] -= a * h[k * n + jj];
                j = model.parent(jj);
            }
            h[k * n + ii] = a;
            i = model.parent(ii);
        }
    }
    Ok(())
}

/// Solves H x = b in place (`x` holds b on entry) with the factors from `factorise`.
pub fn solve(model: &Model, h: &[f64], x: &mut [f64]) {
    let n = model.nv();
    for i in (0..n).rev() {
        let mut j = model.parent(i);
        while let Some(jj) = j {
            x[jj] -= h[i * n + jj] * x[i];
            j = model.parent(jj);
        }
    }
    for i in 0..n {
        x[i] /= h[i * n + i];
    }
    for i in 0..n {
        let mut j = model.parent(i);
        while let Some(jj) = j {
            x[i] -= h[i * n + jj] * x[jj];
            j = model.parent(jj);
        }
    }
}
