//! The muscle reflex layer of thesis §3.2.3 (eqs. 3.8–3.10): a spinal-like feedback that adds
//! to the voluntary activation a_f the reflex term
//!   a_b = s·(kp(e − e_d) + kd·sat_m(ė − ė_d)),   a = min(1, max(0, a_f + a_b)),
//! where e, ė are the muscle's strain and strain rate and (e_d, ė_d) the setpoint given by the
//! voluntary controller (the setpoint method: the strain the muscle has at the target pose).

/// Proportional gain kp (thesis: 8).
pub const KP: f64 = 8.0;
/// Derivative gain kd (thesis: 0.05).
pub const KD: f64 = 0.05;
/// Saturation bound m of the derivative term (thesis: 2.0).
pub const SATURATION: f64 = 2.0;

/// sat_m(x): x clipped to [−m, m] (eq. 3.10).
#[inline]
pub fn saturate(x: f64, m: f64) -> f64 {
    x.clamp(-m, m)
}

/// Total activation (eq. 3.8) from the voluntary activation `a_f`, the feedback gain `s`, the
/// current strain and strain rate (`e`, `edot` 1/s) and the setpoint (`e_d`, `edot_d`).
#[inline]
pub fn activation(a_f: f64, s: f64, e: f64, edot: f64, e_d: f64, edot_d: f64) -> f64 {
    let a_b = s * (KP * (e - e_d) + KD * saturate(edot - edot_d, SATURATION));
    (a_f + a_b).clamp(0.0, 1.0)
}
