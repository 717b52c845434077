//! The constants that other languages need, in one place: the web app reads them through the
//! wasm function `shared_constants()` and training through the Python function
//! `homunculus_sim.shared_constants()`; neither types a copy. Each key is the Rust constant's
//! own name and each value is read from the constant where it is defined (tuples and arrays
//! become JSON arrays), so changing a constant changes what every reader sees.

use serde_json::{Map, Value};

use crate::control::{controller, oracle, sensorimotor, synth as motor, teacher};
use crate::dynamics::model;
use crate::retina::{eye, layout, synth as perception};
use crate::sim;
use crate::world::{ball, ball_data, ball_dynamics, cannon};

/// `module::NAME, …` → a JSON object {"NAME": value, …}: the key is the constant's own name.
macro_rules! constants_object {
    ($($module:ident :: $name:ident),* $(,)?) => {{
        let mut object = Map::new();
        $(object.insert(stringify!($name).to_string(), serde_json::json!($module::$name));)*
        Value::Object(object)
    }};
}

/// The shared constants as one JSON object: name → number or (nested) array of numbers.
///
/// Groups: the perception synthesis ranges (`retina::synth`), the motor synthesis ranges and
/// the control rate (`control`), the reflex gains, gravity, the physics step, the retina's
/// counts and the eye's limits, the ball and its shots, the cannon (`world`).
pub fn shared_constants() -> Value {
    constants_object![
        // Perception training data (retina::synth).
        perception::FOVEATION_ECCENTRICITY_DEG,
        perception::FOVEATION_NEAR_GAZE_SHARE,
        perception::FOVEATION_NEAR_GAZE_DEG,
        perception::FOVEATION_NO_BALL_FRACTION,
        perception::BALL_DISTANCE,
        perception::NEAR_BALL_SHARE,
        perception::NEAR_BALL_DISTANCE,
        perception::BALL_RADIUS,
        perception::EYE_RANGE_DEG,
        perception::VERGENCE_DEG,
        perception::LIMB_BALL_BOX,
        perception::LIMB_FAR_BALL_SHARE,
        perception::LIMB_FAR_BALL_BOX,
        perception::HEAD_AIM_NOISE_DEG,
        perception::FOVEATION_NOISE_DEG,
        perception::NECK_JITTER_DEG,
        perception::LIMB_POSTURE_SHARES,
        perception::REST_JITTER_DEG,
        // Motor training data (control::synth) and the control loop.
        motor::HEAD_RANGE_DEG,
        motor::ARM_RANGES_DEG,
        motor::LEG_RANGES_DEG,
        motor::TICKS_PER_TARGET,
        motor::EPISODE_TARGETS,
        motor::HOLDABLE_RESIDUAL,
        motor::PATH_CHECKS,
        motor::MIN_FOOT_HEIGHT,
        controller::CONTROL_RATE_HZ,
        sensorimotor::DNN_REFLEX_GAIN,
        oracle::ORACLE_REFLEX_GAIN,
        controller::ORACLE_STEP_LIMIT,
        oracle::MAX_ORACLE_STEP_LIMIT,
        sim::HOLD_REFLEX_GAIN,
        // The teacher's targeting and the limb choice (control::teacher).
        teacher::INTERCEPT_Z,
        teacher::TEACHER_FAR_Z,
        teacher::TEACHER_REACH_SHARE,
        teacher::TEACHER_HAND_SPEED,
        teacher::FLIGHT_MIN_SPEED,
        teacher::LEG_HEIGHT,
        teacher::MAX_REACH,
        teacher::SWITCH_MARGIN,
        teacher::PLANE_STEP,
        // Physics.
        model::GRAVITY,
        sim::DEFAULT_DT,
        sim::MAX_DT,
        sim::MAX_STEPS_PER_CALL,
        // Retina and eyes.
        layout::RETINA_RINGS,
        layout::RETINA_ANGLES,
        eye::EYE_RADIUS,
        eye::MAX_SACCADE_SPEED,
        eye::MAX_EYE_ANGLE,
        // The ball and its shots (world::ball, world::ball_dynamics).
        ball::DEFAULT_BALL_RADIUS,
        ball::BALL_MASS,
        ball_dynamics::MISS_PLANE_Z,
        ball_dynamics::MAX_SHOT_TIME,
        ball_data::EVENT_CAPACITY,
        // The cannon (world::cannon).
        cannon::CANNON_BASE,
        cannon::CANNON_PIVOT_HEIGHT,
        cannon::BARREL_BACK,
        cannon::BARREL_FRONT,
        cannon::BARREL_RADIUS,
        cannon::MAX_CANNON_SPEED,
        cannon::MAX_YAW,
        cannon::PITCH_RANGE,
        cannon::MUZZLE_CLEARANCE,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(c: &Value, key: &str) -> f64 {
        c.get(key).unwrap_or_else(|| panic!("{key} missing")).as_f64().unwrap_or_else(|| panic!("{key} is not a number"))
    }
    fn numbers(c: &Value, key: &str) -> Vec<f64> {
        c.get(key).unwrap_or_else(|| panic!("{key} missing")).as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
    }
    fn pairs(c: &Value, key: &str) -> Vec<(f64, f64)> {
        c.get(key)
            .unwrap_or_else(|| panic!("{key} missing"))
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let p = p.as_array().unwrap();
                assert_eq!(p.len(), 2, "{key}: {p:?}");
                (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
            })
            .collect()
    }

    #[test]
    fn every_value_equals_its_constant() {
        let c = shared_constants();
        let scalars = [
            ("FOVEATION_ECCENTRICITY_DEG", perception::FOVEATION_ECCENTRICITY_DEG),
            ("FOVEATION_NEAR_GAZE_SHARE", perception::FOVEATION_NEAR_GAZE_SHARE),
            ("FOVEATION_NEAR_GAZE_DEG", perception::FOVEATION_NEAR_GAZE_DEG),
            ("FOVEATION_NO_BALL_FRACTION", perception::FOVEATION_NO_BALL_FRACTION),
            ("NEAR_BALL_SHARE", perception::NEAR_BALL_SHARE),
            ("EYE_RANGE_DEG", perception::EYE_RANGE_DEG),
            ("VERGENCE_DEG", perception::VERGENCE_DEG),
            ("LIMB_FAR_BALL_SHARE", perception::LIMB_FAR_BALL_SHARE),
            ("HEAD_AIM_NOISE_DEG", perception::HEAD_AIM_NOISE_DEG),
            ("FOVEATION_NOISE_DEG", perception::FOVEATION_NOISE_DEG),
            ("NECK_JITTER_DEG", perception::NECK_JITTER_DEG),
            ("REST_JITTER_DEG", perception::REST_JITTER_DEG),
            ("TICKS_PER_TARGET", motor::TICKS_PER_TARGET as f64),
            ("EPISODE_TARGETS", motor::EPISODE_TARGETS as f64),
            ("HOLDABLE_RESIDUAL", motor::HOLDABLE_RESIDUAL),
            ("PATH_CHECKS", motor::PATH_CHECKS as f64),
            ("MIN_FOOT_HEIGHT", motor::MIN_FOOT_HEIGHT),
            ("CONTROL_RATE_HZ", controller::CONTROL_RATE_HZ),
            ("DNN_REFLEX_GAIN", sensorimotor::DNN_REFLEX_GAIN),
            ("ORACLE_REFLEX_GAIN", oracle::ORACLE_REFLEX_GAIN),
            ("ORACLE_STEP_LIMIT", controller::ORACLE_STEP_LIMIT),
            ("MAX_ORACLE_STEP_LIMIT", oracle::MAX_ORACLE_STEP_LIMIT),
            ("HOLD_REFLEX_GAIN", sim::HOLD_REFLEX_GAIN),
            ("INTERCEPT_Z", teacher::INTERCEPT_Z),
            ("TEACHER_FAR_Z", teacher::TEACHER_FAR_Z),
            ("TEACHER_REACH_SHARE", teacher::TEACHER_REACH_SHARE),
            ("TEACHER_HAND_SPEED", teacher::TEACHER_HAND_SPEED),
            ("FLIGHT_MIN_SPEED", teacher::FLIGHT_MIN_SPEED),
            ("LEG_HEIGHT", teacher::LEG_HEIGHT),
            ("MAX_REACH", teacher::MAX_REACH),
            ("SWITCH_MARGIN", teacher::SWITCH_MARGIN),
            ("PLANE_STEP", teacher::PLANE_STEP),
            ("GRAVITY", model::GRAVITY),
            ("DEFAULT_DT", sim::DEFAULT_DT),
            ("MAX_DT", sim::MAX_DT),
            ("MAX_STEPS_PER_CALL", sim::MAX_STEPS_PER_CALL as f64),
            ("RETINA_RINGS", layout::RETINA_RINGS as f64),
            ("RETINA_ANGLES", layout::RETINA_ANGLES as f64),
            ("EYE_RADIUS", eye::EYE_RADIUS),
            ("MAX_SACCADE_SPEED", eye::MAX_SACCADE_SPEED),
            ("MAX_EYE_ANGLE", eye::MAX_EYE_ANGLE),
            ("DEFAULT_BALL_RADIUS", ball::DEFAULT_BALL_RADIUS),
            ("BALL_MASS", ball::BALL_MASS),
            ("MISS_PLANE_Z", ball_dynamics::MISS_PLANE_Z),
            ("MAX_SHOT_TIME", ball_dynamics::MAX_SHOT_TIME),
            ("EVENT_CAPACITY", ball_data::EVENT_CAPACITY as f64),
            ("CANNON_PIVOT_HEIGHT", cannon::CANNON_PIVOT_HEIGHT),
            ("BARREL_BACK", cannon::BARREL_BACK),
            ("BARREL_FRONT", cannon::BARREL_FRONT),
            ("BARREL_RADIUS", cannon::BARREL_RADIUS),
            ("MAX_CANNON_SPEED", cannon::MAX_CANNON_SPEED),
            ("MAX_YAW", cannon::MAX_YAW),
            ("MUZZLE_CLEARANCE", cannon::MUZZLE_CLEARANCE),
        ];
        for (key, value) in scalars {
            assert_eq!(number(&c, key).to_bits(), value.to_bits(), "{key}");
        }
        let ranges = [
            ("BALL_DISTANCE", perception::BALL_DISTANCE),
            ("NEAR_BALL_DISTANCE", perception::NEAR_BALL_DISTANCE),
            ("BALL_RADIUS", perception::BALL_RADIUS),
            ("HEAD_RANGE_DEG", motor::HEAD_RANGE_DEG),
            ("PITCH_RANGE", cannon::PITCH_RANGE),
        ];
        for (key, value) in ranges {
            assert_eq!(number_pair(&c, key), value, "{key}");
        }
        assert_eq!(pairs(&c, "LIMB_BALL_BOX"), perception::LIMB_BALL_BOX);
        assert_eq!(pairs(&c, "LIMB_FAR_BALL_BOX"), perception::LIMB_FAR_BALL_BOX);
        assert_eq!(pairs(&c, "ARM_RANGES_DEG"), motor::ARM_RANGES_DEG);
        assert_eq!(pairs(&c, "LEG_RANGES_DEG"), motor::LEG_RANGES_DEG);
        let shares = perception::LIMB_POSTURE_SHARES;
        assert_eq!(numbers(&c, "LIMB_POSTURE_SHARES"), [shares.0, shares.1, shares.2]);
        assert_eq!(numbers(&c, "CANNON_BASE"), cannon::CANNON_BASE);
        // Every key is checked above: a new key needs its check.
        assert_eq!(c.as_object().unwrap().len(), scalars.len() + ranges.len() + 6);
    }

    fn number_pair(c: &Value, key: &str) -> (f64, f64) {
        let v = numbers(c, key);
        assert_eq!(v.len(), 2, "{key}: {v:?}");
        (v[0], v[1])
    }

    /// Integer constants stay integers in JSON (Python reads them as int, not float).
    #[test]
    fn counts_are_integers() {
        let c = shared_constants();
        for key in ["RETINA_RINGS", "RETINA_ANGLES", "TICKS_PER_TARGET", "EPISODE_TARGETS", "PATH_CHECKS", "EVENT_CAPACITY"] {
            assert!(c[key].is_u64(), "{key}: {}", c[key]);
        }
    }
}
