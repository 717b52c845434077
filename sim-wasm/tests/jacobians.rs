//! Point and frame Jacobians against central finite differences of forward kinematics, at
//! random poses of the seated human, for every body that carries mass; and Jᵀf against the
//! virtual work of the same force.

mod common;

use common::Rng;
use homunculus_sim::body::seated_human;
use homunculus_sim::dynamics::jacobian::{add_point_force, frame_jacobian, point_jacobian};
use homunculus_sim::dynamics::kinematics::{forward_kinematics, point_in_world};
use homunculus_sim::dynamics::Data;
use homunculus_sim::spatial::Vec3;

#[test]
fn jacobians_match_finite_differences() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let mut rng = Rng(5);
    let h = 1e-6;
    let (mut lin, mut ang, mut pj) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
    for _ in 0..10 {
        let q = rng.vector(n, -1.2, 1.2);
        for body in (0..n).filter(|&i| model.bodies[i].inertia.mass > 0.0) {
            let p_body = Vec3::new(rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.0), rng.uniform(-0.05, 0.05));
            forward_kinematics(&model, &mut data, &q);
            let p = point_in_world(&data, body, &p_body);
            point_jacobian(&model, &data, body, &p, &mut pj);
            frame_jacobian(&model, &data, body, &p, &mut ang, &mut lin);
            for j in 0..n {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += h;
                qm[j] -= h;
                forward_kinematics(&model, &mut data, &qp);
                let (pp, rp) = (point_in_world(&data, body, &p_body), data.x_world[body].rot);
                forward_kinematics(&model, &mut data, &qm);
                let (pm, rm) = (point_in_world(&data, body, &p_body), data.x_world[body].rot);
                let dp = (pp - pm) / (2.0 * h);
                // x_world.rot is world → body, so the body → world rotation is its transpose;
                // ΔR = R(q+h)R(q−h)ᵀ ≈ I + 2h[ω]×, read from its skew part (acos loses
                // precision at such small angles).
                let dr = rp.transpose() * rm;
                let omega = Vec3::new(dr[(2, 1)] - dr[(1, 2)], dr[(0, 2)] - dr[(2, 0)], dr[(1, 0)] - dr[(0, 1)]) / (4.0 * h);
                assert!((dp - pj[j]).norm() < 1e-7, "point Jacobian body {body} joint {j}: {dp} vs {}", pj[j]);
                assert!((dp - lin[j]).norm() < 1e-7, "frame Jacobian (linear) body {body} joint {j}");
                assert!((omega - ang[j]).norm() < 1e-7, "frame Jacobian (angular) body {body} joint {j}: {omega} vs {}", ang[j]);
            }
        }
    }
}

#[test]
fn point_force_maps_through_the_transposed_jacobian() {
    let model = seated_human().model;
    let n = model.nv();
    let mut data = Data::new(&model);
    let q = Rng(9).vector(n, -1.0, 1.0);
    forward_kinematics(&model, &mut data, &q);
    let hand = model.bodies.iter().position(|b| b.name == "right_hand").unwrap();
    let p = point_in_world(&data, hand, &Vec3::new(0.0, -0.1, 0.0));
    let f = Vec3::new(3.0, -2.0, 5.0);
    let mut tau = vec![0.0; n];
    add_point_force(&model, &data, hand, &p, &f, &mut tau);
    let mut jac = vec![Vec3::zeros(); n];
    point_jacobian(&model, &data, hand, &p, &mut jac);
    for j in 0..n {
        assert!((tau[j] - jac[j].dot(&f)).abs() < 1e-12);
    }
    // Only the right arm's joints feel a force on the right hand.
    for (j, body) in model.bodies.iter().enumerate() {
        if !body.joint_name.starts_with("right_") || body.joint_name.contains("hip") || body.joint_name.contains("knee") || body.joint_name.contains("ankle") {
            assert_eq!(tau[j], 0.0, "{}", body.joint_name);
        }
    }
}
