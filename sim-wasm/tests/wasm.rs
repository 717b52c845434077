//! The same physics in a real browser (run by `wasm-pack test --headless --chrome`): the
//! state after `GOLDEN_STEPS` steps must be bit-identical to the native run, whose digest
//! `tests/determinism.rs` pins in `golden_digest.txt`. Also checks that bad input through the
//! JavaScript-facing API is rejected with a message naming the value and the state is kept.
//! The ONV and the ball–body contact runs are compared with their native goldens too.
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
    // An angle beyond one turn: finite, but the joint springs' torques overflow near f64::MAX.
    let mut q = sim.q().to_vec();
    q[3] = f64::MAX;
    let err = sim.set_q(&q).unwrap_err();
    assert!(err.message.contains("q[3]") && err.message.contains("one turn"), "{}", err.message);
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

const GOLDEN_BALL_DIGEST: &str = include_str!("golden_ball_digest.txt");

/// Ball–body contact in the browser equals the native run (`tests/ball.rs`, `golden_ball_scene`).
#[wasm_bindgen_test]
fn ball_digest_matches_native() {
    let mut sim = Simulation::new();
    let q = sim.natural_q().to_vec();
    sim.set_q(&q).unwrap();
    sim.set_qd(&vec![0.0; sim.nv()]).unwrap();
    let (yaw, pitch) = sim.aim_cannon_at([-0.2, 0.8, 0.0], 9.0).unwrap();
    sim.fire_cannon(9.0, yaw, pitch).unwrap();
    sim.step(1500).unwrap();
    let p = sim.ball().position;
    let digest = format!("{:016x} {:016x}{:016x}{:016x}", sim.state_digest(), p.x.to_bits(), p.y.to_bits(), p.z.to_bits());
    assert_eq!(digest, GOLDEN_BALL_DIGEST.trim());
}

/// The constants the page reads arrive as a JSON string that parses to the Rust values.
#[wasm_bindgen_test]
fn shared_constants_parse_to_the_rust_values() {
    let text = homunculus_sim::wasm::shared_constants();
    let parsed: serde_json::Value = serde_json::from_str(&text).expect("shared_constants() is JSON");
    assert_same_numbers("shared_constants", &parsed, &homunculus_sim::constants::shared_constants());
    assert_eq!(parsed["CONTROL_RATE_HZ"].as_f64(), Some(homunculus_sim::control::CONTROL_RATE_HZ));
    assert_eq!(parsed["RETINA_RINGS"].as_u64(), Some(homunculus_sim::retina::layout::RETINA_RINGS as u64));
    assert_eq!(parsed["RETINA_ANGLES"].as_u64(), Some(homunculus_sim::retina::layout::RETINA_ANGLES as u64));
    assert_eq!(parsed["GRAVITY"].as_f64(), Some(homunculus_sim::dynamics::model::GRAVITY));
}

/// `a` and `b` have the same keys, shapes and numbers (serde_json's default float parser may
/// round a 17-digit number 1 ulp off; JSON.parse and Python's json read it exactly).
fn assert_same_numbers(path: &str, a: &serde_json::Value, b: &serde_json::Value) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>(), "{path}");
            for (k, v) in x {
                assert_same_numbers(&format!("{path}.{k}"), v, &y[k]);
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}");
            for (i, (u, v)) in x.iter().zip(y).enumerate() {
                assert_same_numbers(&format!("{path}[{i}]"), u, v);
            }
        }
        (Value::Number(x), Value::Number(y)) => {
            let (u, v) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((u - v).abs() <= 1e-15 * v.abs(), "{path}: {u} vs {v}");
            assert_eq!(x.is_u64(), y.is_u64(), "{path}: integer vs float");
        }
        _ => panic!("{path}: {a} vs {b}"),
    }
}
