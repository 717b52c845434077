//! JavaScript API of the teacher (`control::teacher`): one tick of the cycle's oracle
//! targeting, and the intercept geometry and limb-choice rule the networks' hand-written
//! stages share with it. Points and vectors are flat [x, y, z] (m, m/s); limbs are indices
//! into [left_arm, right_arm, left_leg, right_leg], −1 for none. Bad arguments throw an
//! `Error` naming the value; the state is kept.

use wasm_bindgen::prelude::*;

use super::simulation::{js_error, Simulation};
use crate::control::teacher::{self, ChoiceParams, LimbChoice, LimbReach, TeacherParams};

/// Numbers in a teacher tick's settings, in `teacher_tick`'s order.
const TEACHER_PARAMS: usize = 8;

#[wasm_bindgen]
impl Simulation {
    /// One teacher tick: sets the eye, head and limb targets from the true ball (the oracle's
    /// control then follows them). `params` = [near plane z, far plane z, reach share, hand
    /// speed, flight minimum speed, leg height, maximum reach, switch margin], `limb_choice`
    /// "rule" or "nearest". Returns [reaching limb or −1, 1 if the ball is seen else 0, left
    /// eye θ, φ, α, β, right eye θ, φ, α, β, the four aims (12), the four end effectors (12)].
    pub fn teacher_tick(&mut self, params: &[f64], limb_choice: &str) -> Result<Vec<f64>, JsError> {
        let params = teacher_params(params, limb_choice)?;
        let tick = self.teacher.tick(&mut self.core, &params).map_err(js_error)?;
        let mut out = vec![tick.reaching.map_or(-1.0, |k| k as f64), if tick.eyes.is_some() { 1.0 } else { 0.0 }];
        for ((theta, phi), (alpha, beta)) in tick.eyes.unwrap_or_default() {
            out.extend([theta, phi, alpha, beta]);
        }
        out.extend(tick.aims.iter().flatten());
        out.extend(tick.effectors.iter().flatten());
        Ok(out)
    }
    /// Forgets the teacher's planes and the limb reaching (a new scene or mode).
    pub fn teacher_reset(&mut self) {
        self.teacher.reset();
    }
}

/// The reaching limb (or −1) for each limb's aimed point `aimed` (12 numbers, m) by the
/// limb-choice rule or its ablation (`limb_choice`: "rule" or "nearest"): `rest` the limbs' end
/// effectors at their rest posture (12), `effectors` where they are now (12; only "nearest" reads
/// them), `kept` the limb reaching now (or −1), and the rule's settings (m).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)] // the rule's three settings and its name, as CycleParams spells them
pub fn choose_limb(aimed: &[f64], rest: &[f64], effectors: Option<Vec<f64>>, kept: i32, leg_height: f64, max_reach: f64, switch_margin: f64, limb_choice: &str) -> Result<i32, JsError> {
    let (aimed, rest) = (four_points("aimed points", aimed)?, four_points("rest end effectors", rest)?);
    let effectors = effectors.map(|e| four_points("end effectors", &e)).transpose()?;
    let kept = match kept {
        -1 => None,
        0..=3 => Some(kept as usize),
        _ => return Err(JsError::new(&format!("kept limb must be −1 or 0…3, got {kept}"))),
    };
    let choice = ChoiceParams { leg_height, max_reach, switch_margin, choice: LimbChoice::parse(limb_choice).map_err(js_error)? };
    choice.check().map_err(js_error)?;
    Ok(teacher::choose_limb(&aimed, &rest, effectors.as_ref(), kept, &choice).map_err(js_error)?.map_or(-1, |k| k as i32))
}

/// Where a ball at `pos` with velocity `vel` crosses the plane z = `plane_z` under `gravity`
/// (m/s², −Y), or `pos` when it is not faster than `min_speed`, coming, and in front of it.
#[wasm_bindgen]
pub fn intercept_point(pos: &[f64], vel: &[f64], plane_z: f64, gravity: f64, min_speed: f64) -> Result<Vec<f64>, JsError> {
    Ok(teacher::intercept_point(point("ball position", pos)?, point("ball velocity", vel)?, plane_z, gravity, min_speed).to_vec())
}

/// The plane z the teacher meets a flying ball on with a limb whose root is `root`, reach
/// `reach` (m), end effector `effector` and speed `hand_speed` (m/s): the farthest in
/// [near_z, far_z] in reach and in time, searched in steps of `step_z`; near_z when none is.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)] // the geometry of one limb and one ball, as the TS caller spells it
pub fn intercept_plane_z(pos: &[f64], vel: &[f64], root: &[f64], reach: f64, effector: &[f64], hand_speed: f64, near_z: f64, far_z: f64, gravity: f64, step_z: f64) -> Result<f64, JsError> {
    if !(step_z > 0.0 && step_z.is_finite()) {
        return Err(JsError::new(&format!("plane step must be a finite distance > 0 (m), got {step_z}")));
    }
    let limb = LimbReach { root: point("limb root", root)?, reach, effector: point("end effector", effector)?, hand_speed };
    Ok(teacher::intercept_plane_z(point("ball position", pos)?, point("ball velocity", vel)?, &limb, near_z, far_z, gravity, step_z))
}

fn teacher_params(p: &[f64], limb_choice: &str) -> Result<TeacherParams, JsError> {
    if p.len() != TEACHER_PARAMS {
        return Err(JsError::new(&format!("teacher settings must have {TEACHER_PARAMS} numbers, got {}", p.len())));
    }
    let choice = ChoiceParams { leg_height: p[5], max_reach: p[6], switch_margin: p[7], choice: LimbChoice::parse(limb_choice).map_err(js_error)? };
    Ok(TeacherParams { near_z: p[0], far_z: p[1], reach_share: p[2], hand_speed: p[3], flight_min_speed: p[4], choice })
}

fn point(name: &str, xyz: &[f64]) -> Result<[f64; 3], JsError> {
    <[f64; 3]>::try_from(xyz).map_err(|_| JsError::new(&format!("{name} must have 3 entries (x, y, z), got {}", xyz.len())))
}

fn four_points(name: &str, xyz: &[f64]) -> Result<[[f64; 3]; 4], JsError> {
    if xyz.len() != 12 {
        return Err(JsError::new(&format!("{name} must have 12 entries (x, y, z per limb), got {}", xyz.len())));
    }
    Ok(std::array::from_fn(|k| [xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]]))
}
