//! The Hill-type muscle model of thesis §3.2.2 (after Lee et al. 2009), exactly:
//!   f = f_P + f_C
//!   f_P = max(0, ks(exp(kc·e) − 1) + kd·ė)          (3.6)   passive element
//!   f_C = a·F_l(l)·F_v(l̇)                           (3.7)   contractile element
//!   F_l(l) = max(0, kmax(l − lm)),  F_v(l̇) = max(0, 1 + min(l̇, 0)/vm)
//! with strain e = (l − l0)/l0, kc = 7, lm = 0.5·l0, vm = l0 per second, and ks, kd, kmax
//! proportional to the muscle's strength weight.

/// Exponential shape factor of the passive element (thesis: 7 for all muscles).
pub const KC: f64 = 7.0;
/// Specific tension (N per cm² of the strength weight = PCSA): the contractile force at
/// rest length and full activation is `SPECIFIC_TENSION · strength` (61 N/cm² in Arnold et
/// al. 2010, whose PCSAs the strength weights follow).
pub const SPECIFIC_TENSION: f64 = 60.0;
/// Passive stiffness ks as a fraction of the isometric force (N): f_P ≈ ks at 10 % strain.
pub const PASSIVE_STIFFNESS_FRACTION: f64 = 0.01;
/// Passive damping kd as a fraction of the isometric force (N per unit strain rate, s).
pub const PASSIVE_DAMPING_FRACTION: f64 = 0.01;

/// The constants of one muscle, derived from its rest length and strength weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HillParameters {
    /// Rest length l0 (m).
    pub rest_length: f64,
    /// Passive stiffness ks (N).
    pub ks: f64,
    /// Passive damping kd (N·s, per unit strain rate).
    pub kd: f64,
    /// Maximum active stiffness kmax (N/m).
    pub kmax: f64,
    /// Minimum force-producing length lm = 0.5·l0 (m).
    pub lm: f64,
    /// Maximum contraction speed vm = l0 / s (m/s).
    pub vm: f64,
}

impl HillParameters {
    /// Parameters for rest length `l0` (m) and strength weight `strength` (cm² PCSA):
    /// kmax is chosen so that F_l(l0) = SPECIFIC_TENSION·strength.
    pub fn new(l0: f64, strength: f64) -> Self {
        let f_iso = SPECIFIC_TENSION * strength;
        Self {
            rest_length: l0,
            ks: PASSIVE_STIFFNESS_FRACTION * f_iso,
            kd: PASSIVE_DAMPING_FRACTION * f_iso,
            kmax: f_iso / (0.5 * l0),
            lm: 0.5 * l0,
            vm: l0,
        }
    }

    /// Passive force f_P (N) at length `l` (m) and lengthening speed `ldot` (m/s), eq. 3.6.
    pub fn passive(&self, l: f64, ldot: f64) -> f64 {
        let e = (l - self.rest_length) / self.rest_length;
        let edot = ldot / self.rest_length;
        (self.ks * (libm::exp(KC * e) - 1.0) + self.kd * edot).max(0.0)
    }

    /// Force–length relation F_l (N): max(0, kmax(l − lm)).
    pub fn force_length(&self, l: f64) -> f64 {
        (self.kmax * (l - self.lm)).max(0.0)
    }

    /// Force–velocity relation F_v (dimensionless): max(0, 1 + min(l̇, 0)/vm).
    pub fn force_velocity(&self, ldot: f64) -> f64 {
        (1.0 + ldot.min(0.0) / self.vm).max(0.0)
    }

    /// Contractile force f_C = a·F_l·F_v (N) for activation `a` ∈ [0, 1], eq. 3.7.
    pub fn contractile(&self, a: f64, l: f64, ldot: f64) -> f64 {
        a * self.force_length(l) * self.force_velocity(ldot)
    }

    /// Total tension f = f_P + f_C (N) and its partial derivatives ∂f/∂l (N/m) and ∂f/∂l̇
    /// (N·s/m), the latter two for the implicit integrator.
    pub fn tension(&self, a: f64, l: f64, ldot: f64) -> (f64, f64, f64) {
        let l0 = self.rest_length;
        let e = (l - l0) / l0;
        let exp = libm::exp(KC * e);
        let raw_passive = self.ks * (exp - 1.0) + self.kd * ldot / l0;
        let (f_p, dfp_dl, dfp_dv) = if raw_passive > 0.0 { (raw_passive, self.ks * KC * exp / l0, self.kd / l0) } else { (0.0, 0.0, 0.0) };
        let fl = self.force_length(l);
        let fv = self.force_velocity(ldot);
        let dfl = if l > self.lm { self.kmax } else { 0.0 };
        let dfv = if ldot < 0.0 && fv > 0.0 { 1.0 / self.vm } else { 0.0 };
        (f_p + a * fl * fv, dfp_dl + a * dfl * fv, dfp_dv + a * fl * dfv)
    }
}
