//! DAgger synthesis (`Simulation::synth_dagger`, control/synth.rs): with β = 1 the oracle drives
//! and the data are those of `synth_limb`; with a network that never changes the activations
//! the recorded activations stay as they were within an episode, while the labels are still
//! the oracle's corrections; a policy of another group's shape is refused by name.

use homunculus_sim::control::policy::{Activation, Layer, MotorPolicy};
use homunculus_sim::control::synth::{EPISODE_TARGETS, TICKS_PER_TARGET};
use homunculus_sim::Simulation;

/// A network answering Δa = 0 for every input: one zero layer, outputs not relative to a_c.
fn still_policy(inputs: usize, outputs: usize) -> MotorPolicy {
    let layer = Layer { weight: vec![0.0; inputs * outputs], bias: vec![0.0; outputs] };
    MotorPolicy::new(vec![layer], [vec![0.0; inputs], vec![1.0; inputs], vec![0.0; outputs], vec![1.0; outputs]], Activation::Relu, None).unwrap()
}

#[test]
fn beta_one_is_the_oracles_synthesis() {
    let sim = Simulation::new();
    let oracle = sim.synth_limb("right_arm", 120, 11, 2, false).unwrap();
    let policy = still_policy(oracle.input_dim, oracle.output_dim);
    let dagger = sim.synth_dagger("right_arm", 120, 11, &policy, 1.0, 2, false).unwrap();
    assert!(oracle.inputs == dagger.inputs && oracle.outputs == dagger.outputs);
}

#[test]
fn the_network_drives_and_the_oracle_labels() {
    let sim = Simulation::new();
    let (m, dim) = (29, 3 + 29 + 14);
    let data = sim.synth_dagger("right_arm", 160, 11, &still_policy(dim, m), 0.0, 1, false).unwrap();
    let activations = |row: usize| &data.inputs[row * dim + 3..row * dim + 3 + m];
    let episode = EPISODE_TARGETS * TICKS_PER_TARGET;
    for row in 1..160 {
        if row % episode != 0 {
            assert_eq!(activations(row), activations(row - 1), "row {row}: a network answering Δa = 0 held the activations");
        }
    }
    // The arm is not where the oracle would take it: its corrections are not zero.
    let largest = data.outputs.iter().fold(0.0f32, |a, v| a.max(v.abs()));
    assert!(largest > 0.05, "largest oracle correction {largest}");
    // Left alone, the arm sags and swings: the proprioceptive speeds are not all zero.
    assert!((0..160).any(|r| data.inputs[r * dim + 3 + m + 7..(r + 1) * dim].iter().any(|v| v.abs() > 0.01)));
}

#[test]
fn a_policy_of_another_shape_is_refused() {
    let sim = Simulation::new();
    let e = sim.synth_dagger("neck", 10, 1, &still_policy(46, 29), 0.0, 1, false).unwrap_err();
    assert!(e.message.contains("neck policy shape") && e.message.contains("46 inputs"), "{}", e.message);
    let e = sim.synth_dagger("right_arm", 10, 1, &still_policy(46, 29), 1.5, 1, false).unwrap_err();
    assert!(e.message.contains("beta"), "{}", e.message);
    assert!(sim.synth_dagger("tail", 10, 1, &still_policy(46, 29), 0.0, 1, false).unwrap_err().message.contains("'tail'"));
}
