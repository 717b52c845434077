//! `Muscles`: the body's muscles and their state. `Muscles` is a force element of the
//! implicit integrator: it adds the joint torques P·f and linearises the muscles' stiffness
//! and damping into the step (K = Σ ∂f/∂l · P Pᵀ, D = Σ ∂f/∂l̇ · P Pᵀ), so stiff, strongly
//! activated muscles stay stable at Δt = 1 ms.

use super::hill::HillParameters;
use super::path::MusclePath;
use super::reflex;
use super::set::{self, MuscleDef};
use crate::dynamics::kinematics::forward_kinematics;
use crate::dynamics::{Data, Model};
use crate::error::SimError;

/// The muscles of the body and their state.
#[derive(Clone, Debug)]
pub struct Muscles {
    /// The definitions from the muscle file.
    pub defs: Vec<MuscleDef>,
    /// Hill constants per muscle.
    pub params: Vec<HillParameters>,
    /// Path topology per muscle.
    pub paths: Vec<MusclePath>,
    /// Voluntary activations a_f ∈ [0, 1] (set by the controller or the user).
    pub excitation: Vec<f64>,
    /// Total activations a after the reflex (eq. 3.8), from the last step.
    pub activation: Vec<f64>,
    /// Reflex feedback gain s per muscle (0 = reflex off).
    pub reflex_gain: Vec<f64>,
    /// Muscles switched off (activation forced to 0, reflex included): the deactivation
    /// experiments of thesis §5.1.1.
    pub deactivated: Vec<bool>,
    /// Reflex setpoint strain e_d per muscle.
    pub setpoint_strain: Vec<f64>,
    /// Reflex setpoint strain rate ė_d per muscle (1/s).
    pub setpoint_rate: Vec<f64>,
    /// Lengths l (m) at the last evaluation.
    pub length: Vec<f64>,
    /// Lengthening speeds l̇ (m/s) at the last evaluation.
    pub velocity: Vec<f64>,
    /// Tensions f = f_P + f_C (N) at the last evaluation.
    pub tension: Vec<f64>,
    /// Moment arms per muscle, aligned with `paths[i].joints` (m).
    pub moment_arms: Vec<Vec<f64>>,
}

impl Muscles {
    /// Loads `json` (see `set`) for `model`; rest lengths not given by the file are the path
    /// lengths at `natural_q` (`set::rest_length` refuses either when out of range).
    pub fn from_json(json: &str, model: &Model, natural_q: &[f64]) -> Result<Self, SimError> {
        let defs = set::parse(json, model)?;
        let paths = defs.iter().map(|d| MusclePath::new(model, d)).collect::<Result<Vec<_>, _>>()?;
        let mut data = Data::new(model);
        forward_kinematics(model, &mut data, natural_q);
        let params = defs
            .iter()
            .zip(&paths)
            .enumerate()
            .map(|(i, (d, p))| Ok(HillParameters::new(set::rest_length(i, d, p.length(&data))?, d.strength)))
            .collect::<Result<Vec<HillParameters>, SimError>>()?;
        let n = defs.len();
        let moment_arms = paths.iter().map(|p| vec![0.0; p.joints.len()]).collect();
        Ok(Self {
            defs,
            params,
            paths,
            excitation: vec![0.0; n],
            activation: vec![0.0; n],
            reflex_gain: vec![0.0; n],
            deactivated: vec![false; n],
            setpoint_strain: vec![0.0; n],
            setpoint_rate: vec![0.0; n],
            length: vec![0.0; n],
            velocity: vec![0.0; n],
            tension: vec![0.0; n],
            moment_arms,
        })
    }

    /// No muscles (for skeletons other than the human's).
    pub fn none() -> Self {
        Self {
            defs: Vec::new(),
            params: Vec::new(),
            paths: Vec::new(),
            excitation: Vec::new(),
            activation: Vec::new(),
            reflex_gain: Vec::new(),
            deactivated: Vec::new(),
            setpoint_strain: Vec::new(),
            setpoint_rate: Vec::new(),
            length: Vec::new(),
            velocity: Vec::new(),
            tension: Vec::new(),
            moment_arms: Vec::new(),
        }
    }

    /// Number of muscles.
    pub fn len(&self) -> usize {
        self.defs.len()
    }
    /// True if there are no muscles.
    pub fn is_empty(&self) -> bool {
        self.defs.is_empty()
    }

    /// Lengths, speeds and moment arms at state (q̇ and the placements in `data`).
    pub fn update_geometry(&mut self, model: &Model, data: &Data, qd: &[f64]) {
        for i in 0..self.len() {
            let l = self.paths[i].length_and_moment_arms(model, data, &mut self.moment_arms[i]);
            self.length[i] = l;
            self.velocity[i] = self.paths[i].speed(&self.moment_arms[i], qd);
        }
    }

    /// The force element of the implicit step: adds P·(f + ½Δt·∂f/∂l·l̇) to `tau` and
    /// (Δt·∂f/∂l̇ + ½Δt²·∂f/∂l)·P Pᵀ to the lower triangle of `data.mass_matrix`, at the
    /// placements in `data` and velocities `qd`. Updates activations (reflex) and tensions.
    pub fn accumulate(&mut self, model: &Model, data: &mut Data, qd: &[f64], dt: f64, tau: &mut [f64]) {
        self.update_geometry(model, data, qd);
        let n = model.nv();
        let half = 0.5 * dt;
        for i in 0..self.len() {
            let p = &self.params[i];
            let (l, ldot) = (self.length[i], self.velocity[i]);
            let a = if self.deactivated[i] {
                0.0
            } else if self.reflex_gain[i] != 0.0 {
                let l0 = p.rest_length;
                reflex::activation(self.excitation[i], self.reflex_gain[i], (l - l0) / l0, ldot / l0, self.setpoint_strain[i], self.setpoint_rate[i])
            } else {
                self.excitation[i]
            };
            self.activation[i] = a;
            let (f, df_dl, df_dv) = p.tension(a, l, ldot);
            self.tension[i] = f;
            if f == 0.0 && df_dl == 0.0 && df_dv == 0.0 {
                continue;
            }
            let joints = &self.paths[i].joints;
            let arms = &self.moment_arms[i];
            let along = f + half * df_dl * ldot;
            for (&j, &pj) in joints.iter().zip(arms) {
                tau[j] += pj * along;
            }
            let gain = dt * df_dv + half * dt * df_dl;
            if gain != 0.0 {
                // joints are sorted root first, so joints[b] > joints[a] for b > a: row b, column a.
                for (b, (&jb, &pb)) in joints.iter().zip(arms).enumerate() {
                    let row = jb * n;
                    for (&ja, &pa) in joints[..=b].iter().zip(&arms[..=b]) {
                        data.mass_matrix[row + ja] += gain * pb * pa;
                    }
                }
            }
        }
    }

    /// The dense moment-arm matrix (len × nv, row-major, m) from the last evaluation.
    pub fn moment_arm_matrix(&self, nv: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.len() * nv];
        for (i, (path, arms)) in self.paths.iter().zip(&self.moment_arms).enumerate() {
            for (&j, &p) in path.joints.iter().zip(arms) {
                out[i * nv + j] = p;
            }
        }
        out
    }

    /// Sets the voluntary activations, clipped to [0, 1]; NaN is rejected (index named).
    pub fn set_excitation(&mut self, a: &[f64]) -> Result<(), SimError> {
        if a.len() != self.len() {
            return Err(SimError::invalid("activations length", a.len(), &format!("the number of muscles, {}", self.len())));
        }
        if let Some((i, v)) = a.iter().enumerate().find(|(_, v)| v.is_nan()) {
            return Err(SimError::invalid(&format!("activations[{i}] ({})", self.defs[i].name), v, "a number in [0, 1]"));
        }
        for (e, v) in self.excitation.iter_mut().zip(a) {
            *e = v.clamp(0.0, 1.0);
        }
        Ok(())
    }
}
