//! Energy behaviour of the linearised implicit Euler integrator (thesis eqs. 3.4–3.5).
//!
//! Invariants: with no damping the scheme is symplectic for the explicit forces, so the
//! energy error stays bounded (no drift) over 10 s; with joint damping the energy of a
//! passive system must never rise; and the error shrinks with dt.

mod common;

use homunculus_sim::dynamics::model::GRAVITY;
use homunculus_sim::Simulation;

/// Energy of `sim` sampled after every step for `seconds`.
fn energy_trace(sim: &mut Simulation, seconds: f64) -> Vec<f64> {
    let steps = (seconds / sim.dt()).round() as usize;
    let mut trace = Vec::with_capacity(steps + 1);
    trace.push(sim.energy());
    for _ in 0..steps {
        sim.step(1).unwrap();
        trace.push(sim.energy());
    }
    trace
}

#[test]
fn undamped_pendulum_energy_drift_is_bounded_over_ten_seconds() {
    let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.0, 0.0));
    let trace = energy_trace(&mut sim, 10.0);
    let e0 = trace[0];
    let swing = trace.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
    // Stated bound: |E(t) − E(0)| ≤ 1e-4 of the pendulum's energy scale m g ℓ (≈ 8.8 J), i.e.
    // 0.9 mJ, at dt = 1 ms over 10 s of fast (≈ 18 rad/s) chaotic swinging.
    let scale = 3.0 * GRAVITY * 0.3;
    assert!(swing <= 1e-4 * scale, "energy error {swing:.3e} J exceeds bound {:.3e} J", 1e-4 * scale);
    // No secular drift: the last second's mean is as close to E0 as the bound.
    let tail = &trace[trace.len() - 1000..];
    let tail_mean = tail.iter().sum::<f64>() / tail.len() as f64;
    assert!((tail_mean - e0).abs() <= 1e-4 * scale, "drift {:.3e} J", tail_mean - e0);
    assert!(sim.warnings().is_empty());
}

#[test]
fn damped_pendulum_energy_never_rises() {
    let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.5, 0.0));
    let trace = energy_trace(&mut sim, 10.0);
    for (k, pair) in trace.windows(2).enumerate() {
        assert!(pair[1] <= pair[0] + 1e-12, "energy rose at step {k}: {} → {}", pair[0], pair[1]);
    }
    assert!(trace[trace.len() - 1] < trace[0] - 1.0, "damping must remove energy");
}

#[test]
fn damped_spring_system_energy_never_rises() {
    let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.5, 20.0));
    let trace = energy_trace(&mut sim, 5.0);
    for (k, pair) in trace.windows(2).enumerate() {
        assert!(pair[1] <= pair[0] + 1e-12, "energy rose at step {k}: {} → {}", pair[0], pair[1]);
    }
}

#[test]
fn energy_error_shrinks_with_dt() {
    let mut errors = Vec::new();
    for dt in [0.002, 0.001, 0.0005] {
        let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.0, 0.0));
        sim.set_dt(dt).unwrap();
        let trace = energy_trace(&mut sim, 2.0);
        errors.push(trace.iter().map(|e| (e - trace[0]).abs()).fold(0.0, f64::max));
    }
    // Second order: halving dt should cut the error about fourfold; require at least 2.5×.
    assert!(errors[1] < errors[0] / 2.5 && errors[2] < errors[1] / 2.5, "errors {errors:?}");
}

#[test]
fn human_arms_swing_down_and_settle() {
    let mut sim = Simulation::new();
    let e0 = sim.energy();
    sim.step(20_000).unwrap();
    assert!(sim.energy() < e0 - 5.0, "arms must lose potential energy");
    let max_speed = sim.qd().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(max_speed < 0.5, "arms still moving at {max_speed} rad/s after 20 s");
    assert!(sim.warnings().is_empty(), "{:?}", sim.warnings());
}
