//! The limbs' synthesis teacher (control/synth.rs header): the oracle's activations with its
//! reflex sampled at the tick (`Simulation::held_reflex_activations`). At the target and at
//! rest the reflex adds nothing; away from it, it activates exactly the muscles that are longer
//! than at the target; the state is left as it was; and the arm driven so, with no reflex in
//! the step, reaches its synthesis targets.

mod common;

use common::natural_human;
use homunculus_sim::control::oracle::ORACLE_REFLEX_GAIN;
use homunculus_sim::control::synth::{EPISODE_TARGETS, TICKS_PER_TARGET};
use homunculus_sim::muscle::reflex::KP;
use homunculus_sim::Simulation;

#[test]
fn at_the_target_and_at_rest_the_reflex_adds_nothing() {
    let mut sim = natural_human();
    let m = sim.muscle_group("right_arm").unwrap().len();
    let voluntary: Vec<f64> = (0..m).map(|i| i as f64 / m as f64).collect();
    let q = sim.q().to_vec();
    let held = sim.held_reflex_activations("right_arm", &voluntary, &q).unwrap();
    for (h, a) in held.iter().zip(&voluntary) {
        assert!((h - a).abs() < 1e-12, "{h} against {a}");
    }
}

#[test]
fn away_from_the_target_the_muscles_longer_than_there_are_activated() {
    let mut sim = natural_human();
    let muscles = sim.muscle_group("right_arm").unwrap();
    let elbow = sim.joint_names().iter().position(|n| n == "right_elbow_flexion").unwrap();
    let mut target = sim.q().to_vec();
    target[elbow] += 0.5;
    let (before_q, before_qd) = (sim.q().to_vec(), sim.qd().to_vec());
    let held = sim.held_reflex_activations("right_arm", &vec![0.0; muscles.len()], &target).unwrap();
    assert!(sim.q() == &before_q[..] && sim.qd() == &before_qd[..], "the state changed");
    let now = sim.muscle_lengths();
    let rest: Vec<f64> = sim.muscles().params.iter().map(|p| p.rest_length).collect();
    let mut there_sim = natural_human();
    there_sim.set_q(&target).unwrap();
    let there = there_sim.muscle_lengths();
    let mut pulled = 0;
    for (c, &i) in muscles.iter().enumerate() {
        // At rest (ė = 0): a = clamp(s·kp·(e − e_d), 0, 1), e − e_d = (l_now − l_target) / l0.
        let expected = (ORACLE_REFLEX_GAIN * KP * (now[i] - there[i]) / rest[i]).clamp(0.0, 1.0);
        assert!((held[c] - expected).abs() < 1e-9, "muscle {i}: {} against {expected}", held[c]);
        pulled += usize::from(held[c] > 0.01);
    }
    assert!(pulled >= 2, "only {pulled} muscles pulled toward a 0.5 rad elbow flexion");
    let e = sim.held_reflex_activations("right_arm", &[0.0; 3], &target).unwrap_err();
    assert!(e.message.contains("3 activations"), "{}", e.message);
}

#[test]
fn driven_by_it_the_arm_reaches_its_synthesis_targets() {
    // Synthesis applies the held activations with no reflex in the step; by a target's last
    // tick (0.4 s) the hand is within about a centimetre of it.
    let sim = Simulation::new();
    let n = 20 * EPISODE_TARGETS * TICKS_PER_TARGET;
    let data = sim.synth_limb("right_arm", n, 2, 2, false).unwrap();
    let dim = data.input_dim;
    let mut last: Vec<f32> = (0..n)
        .filter(|r| r % TICKS_PER_TARGET == TICKS_PER_TARGET - 1)
        .map(|r| data.inputs[r * dim..r * dim + 3].iter().map(|v| v * v).sum::<f32>().sqrt())
        .collect();
    last.sort_by(f32::total_cmp);
    let median = last[last.len() / 2];
    println!("right arm: median {:.1} cm from the target after {TICKS_PER_TARGET} ticks ({} targets)", 100.0 * median, last.len());
    assert!(median < 0.012, "median {median} m");
}
