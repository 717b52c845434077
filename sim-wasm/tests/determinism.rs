//! Determinism and validation of the public `Simulation` API.
//!
//! The golden digest is the FNV-1a hash of the exact state bits after `GOLDEN_STEPS` steps of
//! the default human; `tests/wasm.rs` asserts the same constant inside a browser, so the two
//! together prove that native and wasm produce bit-identical trajectories.

use homunculus_sim::Simulation;

/// Steps and digest shared with `tests/wasm.rs` (update both together, deliberately).
pub const GOLDEN_STEPS: u64 = 10_000;
/// FNV-1a digest of (time, q, q̇) after `GOLDEN_STEPS` steps of `Simulation::new()`.
pub const GOLDEN_DIGEST: &str = include_str!("golden_digest.txt");

#[test]
fn golden_state_digest_after_ten_thousand_steps() {
    let mut sim = Simulation::new();
    sim.step(GOLDEN_STEPS).unwrap();
    let digest = format!("{:016x}", sim.state_digest());
    assert_eq!(digest, GOLDEN_DIGEST.trim(), "state digest changed: physics is no longer bit-identical to the golden run");
}

#[test]
fn same_inputs_same_bits() {
    let (mut a, mut b) = (Simulation::new(), Simulation::new());
    a.step(1234).unwrap();
    b.step(1000).unwrap();
    b.step(234).unwrap();
    assert_eq!(a.state_digest(), b.state_digest());
}

#[test]
fn runs_from_reset_replay_bit_for_bit_under_the_oracle() {
    // reset() must clear everything a run leaves behind that the next run reads: the last
    // step's contact torques, the oracle's tick phase and its IK seeds.
    let mut sim = Simulation::new();
    sim.set_controller("oracle").unwrap();
    sim.set_head_target(0.3, -0.1).unwrap();
    sim.set_limb_target("right_arm", Some([-0.25, 1.05, 0.35])).unwrap();
    let mut digests = Vec::new();
    for _ in 0..2 {
        sim.reset();
        sim.step(400).unwrap();
        digests.push(sim.state_digest());
    }
    assert_eq!(digests[0], digests[1]);
}

#[test]
fn bad_dt_is_rejected_and_state_kept() {
    let mut sim = Simulation::new();
    sim.step(10).unwrap();
    let before = (sim.state_digest(), sim.dt());
    for bad in [f64::NAN, -0.001, 0.0, f64::INFINITY, 1.0] {
        let err = sim.set_dt(bad).unwrap_err();
        assert!(err.message.contains(&format!("{bad}")), "message {:?} must name {bad}", err.message);
        assert_eq!((sim.state_digest(), sim.dt()), before);
    }
}

#[test]
fn bad_step_counts_are_rejected_and_state_kept() {
    let mut sim = Simulation::new();
    sim.step(5).unwrap();
    let before = sim.state_digest();
    for bad in [f64::NAN, -1.0, 0.0, 2.5, 1e7] {
        let err = Simulation::steps_from_f64(bad).unwrap_err();
        assert!(err.message.contains(&format!("{bad}")), "{:?}", err.message);
    }
    assert!(sim.step(0).is_err());
    assert_eq!(sim.state_digest(), before);
}

#[test]
fn non_finite_pose_is_rejected_and_state_kept() {
    let mut sim = Simulation::new();
    let mut q = sim.q().to_vec();
    q[3] = f64::NAN;
    let err = sim.set_q(&q).unwrap_err();
    assert!(err.message.contains("q[3]") && err.message.contains("NaN"), "{:?}", err.message);
    assert!(sim.set_q(&q[..2]).unwrap_err().message.contains('2'));
    assert!(sim.q().iter().all(|x| x.is_finite()));
}

#[test]
fn divergence_restores_the_last_good_pose_with_a_warning() {
    let mut sim = Simulation::new();
    sim.step(100).unwrap();
    let good = sim.q().to_vec();
    // A torque so large that one step sends a joint past the runaway threshold.
    let mut tau = vec![0.0; sim.nv()];
    tau[0] = 1e9;
    sim.set_joint_torques(&tau).unwrap();
    sim.step(1).unwrap();
    assert_eq!(sim.warnings().len(), 1, "{:?}", sim.warnings());
    assert_eq!(sim.q(), &good[..]);
    assert!(sim.qd().iter().all(|v| *v == 0.0));
}
