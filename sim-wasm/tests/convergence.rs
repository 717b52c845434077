//! Convergence in dt: the state after 1 s of a damped, sprung 3-link pendulum approaches a
//! reference computed with a 100× smaller step as dt shrinks.

mod common;

use homunculus_sim::Simulation;

fn state_after(dt: f64) -> Vec<f64> {
    let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.3, 5.0));
    sim.set_dt(dt).unwrap();
    sim.step((1.0 / dt).round() as u64).unwrap();
    sim.q().iter().chain(sim.qd()).copied().collect()
}

#[test]
fn step_error_shrinks_with_dt() {
    let reference = state_after(2e-5);
    let errors: Vec<f64> = [4e-3, 2e-3, 1e-3]
        .iter()
        .map(|&dt| state_after(dt).iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max))
        .collect();
    // First order overall (the implicit spring and damping terms are backward Euler):
    // halving dt must cut the error by ≥ 1.8× (measured 2.0×; 0.062 → 0.031 → 0.015).
    assert!(errors[1] < errors[0] / 1.8 && errors[2] < errors[1] / 1.8, "errors {errors:?}");
    assert!(errors[2] < 0.03, "error at dt = 1 ms: {}", errors[2]);
}
