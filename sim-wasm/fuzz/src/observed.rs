//! What a caller can see of a simulation, as exact bits: the state a refused input must leave
//! unchanged, and the numbers that must stay finite after an accepted one.

use homunculus_sim::Simulation;

/// The observable state of a simulation, floats as bits (so NaN compares equal to itself).
#[derive(Clone, Debug, PartialEq)]
pub struct Observed {
    /// `state_digest`: time, q, q̇.
    pub digest: u64,
    /// Physics step.
    pub dt: u64,
    /// Number of warnings.
    pub warnings: usize,
    /// Muscle names, in order.
    pub muscle_names: Vec<String>,
    /// Hill constants (rest length, ks, kd, kmax, lm, vm) per muscle.
    pub hill: Vec<[u64; 6]>,
    /// Voluntary activations, reflex gains, setpoint strains and rates, per muscle.
    pub muscle_settings: Vec<[u64; 4]>,
    /// Deactivated muscles.
    pub deactivated: Vec<bool>,
    /// The ball (position, velocity, radius, colour).
    pub ball: Vec<u64>,
    /// Both eyes' (θ, φ).
    pub eyes: Vec<u64>,
    /// The active controller.
    pub controller: &'static str,
    /// The cannon (yaw, pitch, present).
    pub cannon: (u64, u64, bool),
    /// Photoreceptors per eye.
    pub retina: Vec<usize>,
}

fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

impl Observed {
    /// The observable state of `sim`.
    pub fn of(sim: &Simulation) -> Self {
        let m = sim.muscles();
        let b = sim.ball();
        let c = sim.cannon();
        let ball = [b.position.as_slice(), b.velocity.as_slice(), &[b.radius], &b.color].concat();
        let eyes: Vec<f64> = ["left", "right"].iter().flat_map(|e| sim.eye_angles(e).map(|(t, p)| [t, p]).unwrap_or([f64::NAN; 2])).collect();
        Self {
            digest: sim.state_digest(),
            dt: sim.dt().to_bits(),
            warnings: sim.warnings().len(),
            muscle_names: m.defs.iter().map(|d| d.name.clone()).collect(),
            hill: m.params.iter().map(|p| [p.rest_length, p.ks, p.kd, p.kmax, p.lm, p.vm].map(f64::to_bits)).collect(),
            muscle_settings: (0..m.len()).map(|i| [m.excitation[i], m.reflex_gain[i], m.setpoint_strain[i], m.setpoint_rate[i]].map(f64::to_bits)).collect(),
            deactivated: m.deactivated.clone(),
            ball: bits(&ball),
            eyes: bits(&eyes),
            controller: sim.controller_name(),
            cannon: (c.yaw.to_bits(), c.pitch.to_bits(), c.present),
            retina: ["left", "right"].iter().map(|e| sim.retina_layout(e).map_or(0, |l| l.positions.len())).collect(),
        }
    }

    /// The name of the first field that differs from `other`, if any.
    pub fn first_difference(&self, other: &Self) -> Option<&'static str> {
        let fields: [(&'static str, bool); 12] = [
            ("state digest (time, q, q̇)", self.digest == other.digest),
            ("dt", self.dt == other.dt),
            ("warnings", self.warnings == other.warnings),
            ("muscle names", self.muscle_names == other.muscle_names),
            ("Hill constants", self.hill == other.hill),
            ("muscle activations and reflex settings", self.muscle_settings == other.muscle_settings),
            ("deactivated muscles", self.deactivated == other.deactivated),
            ("ball", self.ball == other.ball),
            ("eye angles", self.eyes == other.eyes),
            ("controller", self.controller == other.controller),
            ("cannon", self.cannon == other.cannon),
            ("retina", self.retina == other.retina),
        ];
        fields.iter().find(|(_, same)| !same).map(|(name, _)| *name)
    }
}

/// The first non-finite number a caller can read from `sim` (q, q̇, time, the ball, the eyes,
/// muscle lengths, speeds and tensions) or an activation outside [0, 1], named; None if all
/// are as they should be.
pub fn first_bad_number(sim: &Simulation) -> Option<String> {
    let m = sim.muscles();
    let b = sim.ball();
    let ball = [b.position.as_slice(), b.velocity.as_slice(), &[b.radius]].concat();
    let eyes: Vec<f64> = ["left", "right"].iter().flat_map(|e| sim.eye_angles(e).map(|(t, p)| [t, p]).unwrap_or([0.0; 2])).collect();
    let time = [sim.time()];
    let groups: [(&str, &[f64]); 8] = [
        ("time", &time),
        ("q", sim.q()),
        ("qd", sim.qd()),
        ("ball", &ball),
        ("eye angles", &eyes),
        ("muscle lengths", &m.length),
        ("muscle speeds", &m.velocity),
        ("muscle tensions", &m.tension),
    ];
    for (name, xs) in groups {
        if let Some((i, x)) = xs.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            let who = if name.starts_with("muscle") { format!(" ({})", m.defs[i].name) } else { String::new() };
            return Some(format!("{name}[{i}]{who} = {x}"));
        }
    }
    if let Some((i, a)) = m.excitation.iter().chain(&m.activation).enumerate().find(|(_, a)| !(0.0..=1.0).contains(*a)) {
        return Some(format!("activation {i} = {a}"));
    }
    None
}
