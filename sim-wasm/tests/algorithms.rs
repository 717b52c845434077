//! The rigid-body algorithms checked against each other, as Pinocchio's unit tests do:
//! M from CRBA equals the columns of RNEA(q, 0, e_j) − RNEA(q, 0, 0); ABA inverts RNEA; the
//! tree-sparse LᵀDL solve inverts M. On the human skeleton at random states.

mod common;

use common::Rng;
use homunculus_sim::body::seated_human;
use homunculus_sim::dynamics::{aba::aba, crba::crba, ltdl, rnea::rnea, Data};

#[test]
fn crba_matches_rnea_column_by_column() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let mut rng = Rng(7);
    for _ in 0..20 {
        let q = rng.vector(n, -1.5, 1.5);
        let zeros = vec![0.0; n];
        let bias = rnea(&model, &mut data, &q, &zeros, &zeros).to_vec();
        let m = crba(&model, &mut data, &q).to_vec();
        for j in 0..n {
            let mut e = zeros.clone();
            e[j] = 1.0;
            let col = rnea(&model, &mut data, &q, &zeros, &e).to_vec();
            for i in 0..n {
                let expected = col[i] - bias[i];
                assert!((m[i * n + j] - expected).abs() <= 1e-12 * (1.0 + expected.abs()), "M[{i}][{j}]");
            }
        }
    }
}

#[test]
fn aba_inverts_rnea() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let mut rng = Rng(11);
    for _ in 0..50 {
        let q = rng.vector(n, -1.5, 1.5);
        let qd = rng.vector(n, -3.0, 3.0);
        let qdd = rng.vector(n, -10.0, 10.0);
        let tau = rnea(&model, &mut data, &q, &qd, &qdd).to_vec();
        let back = aba(&model, &mut data, &q, &qd, &tau).to_vec();
        for i in 0..n {
            assert!((back[i] - qdd[i]).abs() <= 1e-8 * (1.0 + qdd[i].abs()), "qdd[{i}]: {} vs {}", back[i], qdd[i]);
        }
    }
}

#[test]
fn sparse_factorisation_solves_the_mass_matrix() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let mut rng = Rng(3);
    let q = rng.vector(n, -1.5, 1.5);
    let m = crba(&model, &mut data, &q).to_vec();
    let x_true = rng.vector(n, -1.0, 1.0);
    let mut x: Vec<f64> = (0..n).map(|i| (0..n).map(|j| m[i * n + j] * x_true[j]).sum()).collect();
    let mut h = m.clone();
    ltdl::factorise(&model, &mut h).expect("M is positive definite");
    ltdl::solve(&model, &h, &mut x);
    for i in 0..n {
        assert!((x[i] - x_true[i]).abs() < 1e-9, "x[{i}]");
    }
}

#[test]
fn arms_are_independent_chains() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let m = crba(&model, &mut data, &vec![0.3; n]).to_vec();
    let left = model.joint_index("left_elbow_flexion").unwrap();
    let right = model.joint_index("right_elbow_flexion").unwrap();
    assert_eq!(m[left * n + right], 0.0);
}
