//! The oracle controller (thesis §3.3) in closed loop, with fixed seeds: the muscle QP meets
//! its constraints and reproduces feasible torques; the head reaches random targets over the
//! visual field and holds them in gravity; the hands and the feet reach random reachable
//! points; the head is lifted back after a deactivation; a synthesised dataset depends on
//! (n, seed) only, not on the thread count.
//! Targets run on both cores (each from a fresh copy of one settled template).

use homunculus_sim::control::synth::{sample_head_target, CHUNK};
use homunculus_sim::muscle::optimisation::optimal_activations;
use homunculus_sim::retina::layout::SplitMix64;
use homunculus_sim::Simulation;

/// The human at its natural pose, all groups holding it, under the oracle.
fn template() -> Simulation {
    let mut sim = Simulation::new();
    let natural = sim.natural_q().to_vec();
    sim.set_q(&natural).unwrap();
    sim.set_controller("oracle").unwrap();
    sim.step(300).unwrap();
    sim
}

/// Runs `trial` for seeds 0..n on two threads; returns the fraction that succeeded.
fn success_rate(n: u64, trial: impl Fn(u64) -> bool + Sync) -> f64 {
    let trial = &trial;
    let ok: u64 = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2u64).map(|t| s.spawn(move || (0..n).filter(|k| k % 2 == t).filter(|&k| trial(k)).count() as u64)).collect();
        handles.into_iter().map(|h| h.join().unwrap()).sum()
    });
    ok as f64 / n as f64
}

#[test]
fn qp_meets_constraints_and_reproduces_feasible_torques() {
    let mut rng = SplitMix64(4);
    let (rows, cols) = (6, 30);
    let a: Vec<f64> = (0..rows * cols).map(|_| 40.0 * (rng.uniform() - 0.5)).collect();
    let truth: Vec<f64> = (0..cols).map(|_| 0.1 + 0.8 * rng.uniform()).collect();
    let tau: Vec<f64> = (0..rows).map(|r| (0..cols).map(|c| a[r * cols + c] * truth[c]).sum()).collect();
    let sol = optimal_activations(&a, rows, cols, &tau, 0.0).unwrap();
    assert!(sol.a.iter().all(|x| (0.0..=1.0).contains(x)));
    let scale = tau.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    let worst = sol.residual.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    assert!(worst <= 1e-6 * scale, "relative residual {}", worst / scale);
    // The minimal activations use no more effort than the ones that generated τ.
    assert!(sol.a.iter().map(|x| x * x).sum::<f64>() <= truth.iter().map(|x| x * x).sum::<f64>() + 1e-9);
    // Infeasible: the best achievable, still within bounds.
    let far: Vec<f64> = tau.iter().map(|t| t * 100.0).collect();
    let best = optimal_activations(&a, rows, cols, &far, 0.0).unwrap();
    assert!(best.a.iter().all(|x| (0.0..=1.0).contains(x)));
    assert!(best.residual.iter().any(|r| r.abs() > 1.0));
}

#[test]
fn head_reaches_and_holds_random_targets() {
    let base = template();
    let rate = success_rate(200, |k| {
        let mut sim = base.clone();
        sim.set_oracle_groups(&["neck"]).unwrap();
        let (theta, phi) = sample_head_target(&mut SplitMix64(1000 + k));
        sim.set_head_target(theta, phi).unwrap();
        sim.step(1000).unwrap();
        (0..=20).all(|_| {
            let (t, p) = sim.head_orientation();
            let ok = (t - theta).abs().to_degrees() <= 1.0 && (p - phi).abs().to_degrees() <= 1.0;
            sim.step(100).unwrap();
            ok
        })
    });
    println!("head: {:.1}% of 200 targets reached within 1° after 1 s and held for 2 s", 100.0 * rate);
    assert!(rate >= 0.95, "head success rate {rate}");
}

/// The fraction of 100 reachable targets (`sample_limb_target`, seeds `seed`..`seed` + 100)
/// that `limb`'s end effector reaches within 1 cm after 1 s under the oracle.
fn reach_rate(base: &Simulation, limb: &str, seed: u64) -> f64 {
    success_rate(100, |k| {
        let mut sim = base.clone();
        sim.set_oracle_groups(&[limb]).unwrap();
        let target = sim.sample_limb_target(limb, &mut SplitMix64(seed + k)).unwrap();
        sim.set_limb_target(limb, Some(target)).unwrap();
        sim.step(1000).unwrap();
        let p = sim.end_effector(limb).unwrap();
        ((p[0] - target[0]).powi(2) + (p[1] - target[1]).powi(2) + (p[2] - target[2]).powi(2)).sqrt() <= 0.01
    })
}

#[test]
fn hands_reach_random_reachable_points() {
    let base = template();
    for limb in ["left_arm", "right_arm"] {
        let rate = reach_rate(&base, limb, 2000);
        println!("{limb}: {:.0}% of 100 reachable points within 1 cm after 1 s", 100.0 * rate);
        assert!(rate >= 0.9, "{limb} success rate {rate}");
    }
}

#[test]
fn feet_reach_random_reachable_points() {
    let base = template();
    for limb in ["left_leg", "right_leg"] {
        let rate = reach_rate(&base, limb, 3000);
        println!("{limb}: {:.0}% of 100 reachable points within 1 cm after 1 s", 100.0 * rate);
        assert!(rate >= 0.9, "{limb} success rate {rate}");
    }
}

#[test]
fn oracle_lifts_the_head_back_after_deactivation() {
    let mut sim = template();
    sim.step(500).unwrap();
    sim.set_group_active("neck", false).unwrap();
    sim.step(1000).unwrap();
    let (_, dropped) = sim.head_orientation();
    assert!(dropped.to_degrees().abs() > 15.0, "head dropped only {:.1}°", dropped.to_degrees());
    sim.set_group_active("neck", true).unwrap();
    sim.step(1500).unwrap();
    let (t, p) = sim.head_orientation();
    assert!(t.to_degrees().abs() < 2.0 && p.to_degrees().abs() < 2.0, "head at ({:.2}°, {:.2}°) 1.5 s after reactivation", t.to_degrees(), p.to_degrees());
}

#[test]
fn synthesis_does_not_depend_on_the_thread_count() {
    let sim = Simulation::new();
    let n = 2 * CHUNK + 50; // three chunks of random streams, the last one short
    let one = sim.synth_neck(n, 5, 1, false).unwrap();
    let two = sim.synth_neck(n, 5, 2, false).unwrap();
    assert_eq!(one.inputs.len(), n * one.input_dim);
    assert!(one.inputs == two.inputs && one.outputs == two.outputs, "datasets differ between 1 and 2 threads");
}

/// A hard state must not abort a long synthesis: this seed (the tiny config's left_leg piece 0
/// with `--seed 3`) reaches a tick whose muscle QP does not converge ("muscle optimisation did
/// not converge (MaxIterations)"); the episode ends there and the chunk carries on, producing
/// every sample asked for.
#[test]
fn synthesis_survives_an_oracle_failure() {
    let sim = Simulation::new();
    let data = sim.synth_limb("left_leg", 1000, 3_196_620, 2, false).unwrap();
    assert_eq!(data.inputs.len(), 1000 * data.input_dim);
    assert_eq!(data.outputs.len(), 1000 * data.output_dim);
    assert!(data.inputs.iter().chain(&data.outputs).all(|v| v.is_finite()));
}

/// Steps until `limb`'s end effector is within `within` (m) of `target`, at most `max` steps;
/// returns the steps taken (max when it never gets there).
fn steps_to_reach(sim: &mut Simulation, limb: &str, target: [f64; 3], within: f64, max: u64) -> u64 {
    for k in 0..max {
        let p = sim.end_effector(limb).unwrap();
        if ((p[0] - target[0]).powi(2) + (p[1] - target[1]).powi(2) + (p[2] - target[2]).powi(2)).sqrt() <= within {
            return k;
        }
        sim.step(1).unwrap();
    }
    max
}

#[test]
fn a_raised_step_limit_makes_the_hand_faster_and_still_holds() {
    use homunculus_sim::control::oracle::ORACLE_STEP_LIMIT;
    let base = template();
    assert_eq!(base.oracle_step_limit("right_arm").unwrap(), ORACLE_STEP_LIMIT);
    // A punch-like target in front of the chest, far from the hanging hand.
    let target = [-0.1, 1.1, 0.45];
    let mut slow = base.clone();
    slow.set_oracle_groups(&["right_arm"]).unwrap();
    slow.set_limb_target("right_arm", Some(target)).unwrap();
    let mut fast = slow.clone();
    fast.set_oracle_step_limit("right_arm", 1.0).unwrap();
    let slow_steps = steps_to_reach(&mut slow, "right_arm", target, 0.05, 1500);
    let fast_steps = steps_to_reach(&mut fast, "right_arm", target, 0.05, 1500);
    println!("within 5 cm after {slow_steps} steps at {ORACLE_STEP_LIMIT} rad, {fast_steps} at 1.0 rad");
    assert!(fast_steps < 1500 && (fast_steps as f64) < 0.75 * slow_steps as f64, "slow {slow_steps}, fast {fast_steps}");
    fast.step(1000).unwrap();
    let p = fast.end_effector("right_arm").unwrap();
    let miss = ((p[0] - target[0]).powi(2) + (p[1] - target[1]).powi(2) + (p[2] - target[2]).powi(2)).sqrt();
    assert!(miss <= 0.01, "held {miss} m from the target");
    // reset keeps the pace, as it keeps the targets.
    fast.reset();
    assert_eq!(fast.oracle_step_limit("right_arm").unwrap(), 1.0);
}

#[test]
fn a_bad_step_limit_is_refused_naming_it() {
    let mut sim = Simulation::new();
    for bad in [0.0, -0.1, f64::NAN, f64::INFINITY, 4.0] {
        let message = sim.set_oracle_step_limit("left_arm", bad).unwrap_err().to_string();
        assert!(message.contains("left_arm step limit"), "{message}");
    }
    let message = sim.set_oracle_step_limit("tail", 0.5).unwrap_err().to_string();
    assert!(message.contains("'tail'"), "{message}");
    assert_eq!(sim.oracle_step_limit("left_arm").unwrap(), homunculus_sim::control::oracle::ORACLE_STEP_LIMIT);
}
