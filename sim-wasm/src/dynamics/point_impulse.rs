//! An impulse at a body point: the body's inverse inertia seen at that point,
//! W = J M⁻¹ Jᵀ (3 × 3, 1/kg), and the velocity jump Δq̇ = M⁻¹ Jᵀ p of an impulse p (N·s).
//!
//! This is how the ball's contacts enter the body: an impact of a few milliseconds is one
//! impulse, applied to q̇ between implicit steps (the time integral of Jᵀf over the contact).
//! Being a velocity jump it adds no stiffness to the implicit step, and the generalised
//! momentum the body gains, M Δq̇ = Jᵀ p, is exactly the impulse the ball loses.

use super::crba::crba;
use super::jacobian::point_jacobian;
use super::ltdl;
use super::model::{Data, Model};
use crate::spatial::{Mat3, Vec3};

/// Preallocated workspace: the factorised mass matrix and one point's Jacobian and M⁻¹Jᵀ.
#[derive(Clone, Debug)]
pub struct PointImpulse {
    /// LᵀDL factors of M(q), row-major nv × nv.
    factor: Vec<f64>,
    /// Jacobian columns of the current point (m/rad), len nv.
    jacobian: Vec<Vec3>,
    /// M⁻¹Jᵀ, one row of len nv per world axis x, y, z.
    minv_jt: [Vec<f64>; 3],
}

impl PointImpulse {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        Self { factor: vec![0.0; n * n], jacobian: vec![Vec3::zeros(); n], minv_jt: [vec![0.0; n], vec![0.0; n], vec![0.0; n]] }
    }

    /// Factorises M(q) (q in rad, len nv); call once per state before `at_point`.
    /// `Err(i)`: M is not positive definite at joint i.
    pub fn factorise(&mut self, model: &Model, data: &mut Data, q: &[f64]) -> Result<(), usize> {
        self.factor.copy_from_slice(crba(model, data, q));
        ltdl::factorise(model, &mut self.factor)
    }

    /// For the point `p` (world, m) fixed to `body`: its velocity J q̇ (m/s) and the inverse
    /// inertia W = J M⁻¹ Jᵀ (1/kg) the body shows there. Needs `forward_kinematics` and
    /// `factorise` at the same q; keeps M⁻¹Jᵀ for `apply`.
    pub fn at_point(&mut self, model: &Model, data: &Data, body: usize, p: &Vec3, qd: &[f64]) -> (Vec3, Mat3) {
        point_jacobian(model, data, body, p, &mut self.jacobian);
        let mut velocity = Vec3::zeros();
        for (c, v) in self.jacobian.iter().zip(qd) {
            velocity += c * *v;
        }
        let mut w = Mat3::zeros();
        for k in 0..3 {
            let row = &mut self.minv_jt[k];
            for (r, c) in row.iter_mut().zip(&self.jacobian) {
                *r = c[k];
            }
            ltdl::solve(model, &self.factor, row);
            for (c, r) in self.jacobian.iter().zip(row.iter()) {
                for i in 0..3 {
                    w[(i, k)] += c[i] * r;
                }
            }
        }
        (velocity, w)
    }

    /// Applies the impulse `p` (N·s, world) at the point of the last `at_point`: q̇ += M⁻¹Jᵀp.
    pub fn apply(&self, p: &Vec3, qd: &mut [f64]) {
        for (k, row) in self.minv_jt.iter().enumerate() {
            for (v, r) in qd.iter_mut().zip(row) {
                *v += r * p[k];
            }
        }
    }
}
