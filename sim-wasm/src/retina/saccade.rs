//! How the eyes move to their saccade targets: the thesis's constant speed, or a saccade
//! generator that follows the human main sequence.
//!
//! **`EyeMotion::Thesis`** (the default; thesis 4.3.1): each physics step moves (θ, φ) toward
//! the target by at most 900°/s · Δt along the straight line in the (θ, φ) plane, so every
//! saccade has the same speed and a 20° one lasts 22 ms (`Eye::advance`).
//!
//! **`EyeMotion::MainSequence`**: a kinematic saccade generator. A saccade of amplitude A
//! (deg, the straight-line distance in the (θ, φ) plane) lasts D(A) = D₀ + k·A, with
//! D₀ = 21 ms and k = 2.2 ms/° (the human duration–amplitude relation: Carpenter 1988,
//! *Movements of the Eyes*; Baloh et al. 1975), and follows the minimum-jerk profile over that
//! time (Flash & Hogan 1985), s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ with τ = t / D: a bell-shaped velocity
//! whose peak 1.875·A / D(A) rises with amplitude and saturates (290°/s at 5°, 580°/s at 20°,
//! 690°/s at 40°; at most 1.875 / k ≈ 850°/s, under the thesis's 900°/s), the main sequence.
//! Saccades are ballistic: a target set while one is in flight waits until it has landed,
//! and the next step starts a new saccade from there (a corrective saccade), as a human's
//! does. A moving ball is therefore followed by a staircase of small saccades; there is no
//! separate smooth-pursuit system (the thesis has none either).

use super::eye::Eye;
use crate::error::{SimError, SimResult};

/// Duration of a saccade of amplitude 0 (s): the intercept of the human main sequence.
pub const MAIN_SEQUENCE_INTERCEPT_S: f64 = 0.021;
/// Extra duration per degree of amplitude (s/°): the slope of the human main sequence.
pub const MAIN_SEQUENCE_SLOPE_S_PER_DEG: f64 = 0.0022;
/// Target changes smaller than this (rad) start no saccade: rounding, not a new target.
pub const MIN_SACCADE_RAD: f64 = 1e-9;

/// How the eyes move toward their saccade targets (module header).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EyeMotion {
    /// Constant 900°/s toward the target, re-aimed every step (thesis 4.3.1).
    #[default]
    Thesis,
    /// Ballistic minimum-jerk saccades of main-sequence duration.
    MainSequence,
}

impl EyeMotion {
    /// Every motion, in the order its names are listed.
    pub const ALL: [EyeMotion; 2] = [EyeMotion::Thesis, EyeMotion::MainSequence];

    /// The motion's name: "thesis" or "main_sequence".
    pub fn name(self) -> &'static str {
        match self {
            EyeMotion::Thesis => "thesis",
            EyeMotion::MainSequence => "main_sequence",
        }
    }

    /// The motion called `name`, or an error naming it and the choices.
    pub fn parse(name: &str) -> SimResult<EyeMotion> {
        EyeMotion::ALL.into_iter().find(|m| m.name() == name).ok_or_else(|| {
            let names: Vec<&str> = EyeMotion::ALL.iter().map(|m| m.name()).collect();
            SimError::invalid("eye motion", format!("'{name}'"), &format!("one of {}", names.join(", ")))
        })
    }
}

/// The main-sequence duration D(A) (s) of a saccade of amplitude `amplitude` (rad).
pub fn main_sequence_duration(amplitude: f64) -> f64 {
    MAIN_SEQUENCE_INTERCEPT_S + MAIN_SEQUENCE_SLOPE_S_PER_DEG * amplitude.to_degrees()
}

/// The minimum-jerk position profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ clamped to [0, 1].
pub fn minimum_jerk(tau: f64) -> f64 {
    let t = tau.clamp(0.0, 1.0);
    t * t * t * (10.0 + t * (-15.0 + 6.0 * t))
}

/// The minimum-jerk velocity profile ds/dτ = 30τ²(1 − τ)², 0 outside [0, 1]; its peak is 1.875.
pub fn minimum_jerk_rate(tau: f64) -> f64 {
    if !(0.0..=1.0).contains(&tau) {
        return 0.0;
    }
    30.0 * tau * tau * (1.0 - tau) * (1.0 - tau)
}

/// One saccade in flight: from where it started to where it lands, over its duration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saccade {
    /// (θ, φ) at the start (rad).
    pub from: (f64, f64),
    /// (θ, φ) where it lands (rad).
    pub to: (f64, f64),
    /// Its duration D(A) (s).
    pub duration: f64,
    /// Time since it started (s).
    pub elapsed: f64,
}

impl Saccade {
    /// A saccade from `from` to `to` (rad), starting now.
    pub fn plan(from: (f64, f64), to: (f64, f64)) -> Saccade {
        let amplitude = (to.0 - from.0).hypot(to.1 - from.1);
        Saccade { from, to, duration: main_sequence_duration(amplitude), elapsed: 0.0 }
    }

    /// Its amplitude (rad).
    pub fn amplitude(&self) -> f64 {
        (self.to.0 - self.from.0).hypot(self.to.1 - self.from.1)
    }

    /// (θ, φ) at time `t` (s) after its start (rad): the analytic profile.
    pub fn angles_at(&self, t: f64) -> (f64, f64) {
        let s = minimum_jerk(t / self.duration);
        (self.from.0 + s * (self.to.0 - self.from.0), self.from.1 + s * (self.to.1 - self.from.1))
    }

    /// Angular speed (rad/s) at time `t` (s) after its start: the analytic profile.
    pub fn speed_at(&self, t: f64) -> f64 {
        self.amplitude() * minimum_jerk_rate(t / self.duration) / self.duration
    }
}

/// One physics step of `dt` s of `eye` under the main-sequence generator, `flight` the saccade
/// in flight (None between saccades): a saccade in flight goes on (and lands exactly on its end
/// point); between saccades, a target away from the eye starts one, whose first step is this one.
pub fn main_sequence_step(eye: &mut Eye, flight: &mut Option<Saccade>, dt: f64) {
    if flight.is_none() {
        let to = (eye.target_theta, eye.target_phi);
        if (to.0 - eye.theta).hypot(to.1 - eye.phi) <= MIN_SACCADE_RAD {
            return;
        }
        *flight = Some(Saccade::plan((eye.theta, eye.phi), to));
    }
    let Some(saccade) = flight.as_mut() else { return };
    saccade.elapsed += dt;
    let (theta, phi) = if saccade.elapsed >= saccade.duration { saccade.to } else { saccade.angles_at(saccade.elapsed) };
    eye.theta = theta;
    eye.phi = phi;
    if saccade.elapsed >= saccade.duration {
        *flight = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.001;

    /// Steps an eye from (0, 0) to a target `amplitude_deg` away along `direction` (unit, in
    /// the (θ, φ) plane) and returns the angle travelled after every step (rad).
    fn run(amplitude_deg: f64, direction: (f64, f64), steps: usize) -> (Vec<f64>, Saccade) {
        let a = amplitude_deg.to_radians();
        let mut eye = Eye::default();
        eye.set_target(a * direction.0, a * direction.1).unwrap();
        let mut flight = None;
        let mut travelled = Vec::new();
        let mut planned = None;
        for _ in 0..steps {
            main_sequence_step(&mut eye, &mut flight, DT);
            if planned.is_none() {
                planned = flight;
            }
            travelled.push(eye.theta.hypot(eye.phi));
        }
        (travelled, planned.expect("a saccade started"))
    }

    #[test]
    fn the_profile_is_the_analytic_minimum_jerk_one_over_the_main_sequence_duration() {
        for (amplitude, direction) in [(5.0, (1.0, 0.0)), (20.0, (0.6, 0.8)), (40.0, (-1.0, 0.0)), (12.0, (0.0, -1.0))] {
            let (travelled, saccade) = run(amplitude, direction, 200);
            let duration = MAIN_SEQUENCE_INTERCEPT_S + MAIN_SEQUENCE_SLOPE_S_PER_DEG * amplitude;
            assert!((saccade.duration - duration).abs() < 1e-12, "{amplitude}°: {} s", saccade.duration);
            let a = f64::to_radians(amplitude);
            for (k, got) in travelled.iter().enumerate() {
                let t = (k + 1) as f64 * DT;
                let want = a * minimum_jerk(t / duration);
                assert!((got - want).abs() < 1e-12, "{amplitude}° at {t} s: {got} against {want}");
            }
            // The step-to-step speed against the analytic velocity at the step's middle.
            for k in 1..travelled.len() {
                let t_mid = (k as f64 + 0.5) * DT;
                if t_mid + DT > duration {
                    break;
                }
                let speed = (travelled[k] - travelled[k - 1]) / DT;
                let want = saccade.speed_at(t_mid);
                assert!((speed - want).abs() <= 1e-3 * saccade.speed_at(duration / 2.0) + 1e-9, "{amplitude}° at {t_mid} s: {speed} against {want} rad/s");
            }
            assert!((travelled.last().unwrap() - a).abs() < 1e-12, "{amplitude}°: lands on the target");
        }
    }

    #[test]
    fn peak_velocity_and_duration_follow_the_human_main_sequence() {
        // Human ranges (deg, °/s, ms): Bahill, Clark & Stark 1975; Baloh et al. 1975; Carpenter 1988.
        for (amplitude, peak_range, duration_range) in [(5.0, (200.0, 400.0), (25.0, 45.0)), (10.0, (300.0, 500.0), (35.0, 55.0)), (20.0, (450.0, 650.0), (55.0, 80.0)), (40.0, (500.0, 750.0), (90.0, 130.0))] {
            let (travelled, saccade) = run(amplitude, (1.0, 0.0), 400);
            let peak = travelled.windows(2).map(|w| (w[1] - w[0]) / DT).fold(0.0, f64::max).to_degrees();
            let duration_ms = saccade.duration * 1e3;
            assert!(peak >= peak_range.0 && peak <= peak_range.1, "{amplitude}°: peak {peak:.0}°/s outside {peak_range:?}");
            assert!(duration_ms >= duration_range.0 && duration_ms <= duration_range.1, "{amplitude}°: {duration_ms:.1} ms outside {duration_range:?}");
            // Never faster than the thesis's eye.
            assert!(peak < super::super::eye::MAX_SACCADE_SPEED.to_degrees());
        }
    }

    #[test]
    fn a_saccade_in_flight_is_ballistic_and_a_corrective_one_follows() {
        let mut eye = Eye::default();
        eye.set_target(0.2, 0.0).unwrap();
        let mut flight = None;
        main_sequence_step(&mut eye, &mut flight, DT);
        let first = flight.unwrap();
        eye.set_target(0.3, 0.1).unwrap(); // mid-flight: the saccade keeps its end point
        for _ in 0..5 {
            main_sequence_step(&mut eye, &mut flight, DT);
        }
        assert_eq!(flight.unwrap().to, first.to);
        while flight.is_some() {
            main_sequence_step(&mut eye, &mut flight, DT);
        }
        assert_eq!((eye.theta, eye.phi), (0.2, 0.0));
        main_sequence_step(&mut eye, &mut flight, DT);
        let corrective = flight.expect("a corrective saccade");
        assert_eq!((corrective.from, corrective.to), ((0.2, 0.0), (0.3, 0.1)));
        // At the target, nothing more starts.
        while flight.is_some() {
            main_sequence_step(&mut eye, &mut flight, DT);
        }
        main_sequence_step(&mut eye, &mut flight, DT);
        assert!(flight.is_none());
        assert_eq!((eye.theta, eye.phi), (0.3, 0.1));
    }

    #[test]
    fn motions_parse_by_name_and_a_bad_name_is_named() {
        for m in EyeMotion::ALL {
            assert_eq!(EyeMotion::parse(m.name()).unwrap(), m);
        }
        let err = EyeMotion::parse("fast").unwrap_err().to_string();
        assert!(err.contains("'fast'") && err.contains("main_sequence"), "{err}");
    }
}
