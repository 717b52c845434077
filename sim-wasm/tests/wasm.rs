//! The same physics in a real browser (run by `wasm-pack test --headless --chrome`): the
//! state after `GOLDEN_STEPS` steps must be bit-identical to the native run, whose digest
//! `tests/determinism.rs` pins in `golden_digest.txt`. Also checks that bad input through the
//! JavaScript-facing API is rejected with a message naming the value and the state is kept.
#![cfg(target_arch = "wasm32")]

use homunculus_sim::Simulation;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const GOLDEN_STEPS: u64 = 10_000;
const GOLDEN_DIGEST: &str = include_str!("golden_digest.txt");

#[wasm_bindgen_test]
fn golden_digest_matches_native() {
    let mut sim = Simulation::new();
    sim.step(GOLDEN_STEPS).unwrap();
    assert_eq!(format!("{:016x}", sim.state_digest()), GOLDEN_DIGEST.trim());
}

#[wasm_bindgen_test]
fn bad_input_is_rejected_and_state_kept() {
    let mut sim = Simulation::new();
    sim.step(10).unwrap();
    let before = sim.state_digest();
    let err = sim.set_dt(f64::NAN).unwrap_err();
    assert!(err.message.contains("NaN"), "{}", err.message);
    let err = sim.set_dt(-0.001).unwrap_err();
    assert!(err.message.contains("-0.001"), "{}", err.message);
    let err = Simulation::steps_from_f64(f64::NAN).unwrap_err();
    assert!(err.message.contains("NaN"), "{}", err.message);
    assert_eq!(sim.state_digest(), before);
}

const GOLDEN_ONV_DIGEST: &str = include_str!("golden_onv_digest.txt");

/// The retina's bits in the browser equal the native ones (`tests/retina.rs`, `golden_onv_scene`).
#[wasm_bindgen_test]
fn onv_digest_matches_native() {
    let mut sim = Simulation::new();
    sim.set_ball([0.15, 1.05, 1.2], [-0.2, 0.1, -0.5], 0.1).unwrap();
    sim.set_eye_angles("left", 0.05, -0.1).unwrap();
    sim.set_eye_target("right", -0.1, -0.2).unwrap();
    sim.step(300).unwrap();
    assert_eq!(format!("{:016x}", sim.onv_digest().unwrap()), GOLDEN_ONV_DIGEST.trim());
}
