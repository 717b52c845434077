//! Photoreceptor placement: the noisy log-polar layout of thesis eq. 4.2,
//!
//!   d_k = e^((ρ_i − (R − 1))/s) · [cos θ_j, sin θ_j]ᵀ + σ_i · [N(0,1), N(0,1)]ᵀ,
//!
//! with rings ρ_i = 0 … R − 1 (R = 40), angles θ_j = j · 360°/A (A = 90, 4° steps) and
//! photoreceptor k = i·A + j (ring-major: the ONV and the 40 × 90 cortical map share it).
//!
//! **Normalisation.** Retinal positions are in units of the retinal radius that maps to the
//! edge of the field of view: |d| = 1 is the outermost ring, seen at eccentricity
//! β = |d| · FOV/2 = 83.75° (the inscribed-angle theorem makes eccentricity linear in
//! arc length on the eyeball: the retina at arc angle α from the back pole sees β = α/2;
//! 1 unit = 2·β_max·r_eye = 35.1 mm of retina).
//!
//! **Exponent scale.** The thesis writes e^ρ; we use e^(ρ/s) with s = 6 for 40 rings (scaled
//! as s = 6·(R − 1)/39 for other counts), which puts the innermost ring at e^(−6.5) = 0.0015,
//! i.e. 0.13° off the optical axis (a dense fovea), and spaces rings by the factor e^(1/6) = 1.18.
//! Point samples cannot cover the periphery: 3,600 photoreceptors over the 5.6 sr field
//! leave ~2.3° between neighbours on average and 4° between spokes at the edge, wider than a
//! 0.1 m ball at 4 m (2.9°). Each photoreceptor therefore has an **aperture** (a cone of
//! half-angle a_k, growing with eccentricity) over which the ball is integrated analytically
//! (`onv.rs`), with a_k = 1.5 · ½ √(Δr² + Δt²) · β_max: 1.5 half-diagonals of its local
//! cell (Δr = u_i(1 − e^(−1/s)) radially, Δt = u_i·Δθ tangentially), so that apertures overlap
//! and tile the whole field despite the jitter. This is what makes the ball visible anywhere.
//!
//! **Jitter.** σ_i = 0.25 · min(Δr, Δt) (proportional to the local spacing, so the fovea
//! stays ordered), each draw clamped to ±2.5σ, radius clamped to ≤ 1. Normal deviates come
//! from SplitMix64 and Box–Muller with `libm`, reproducible from the recorded seed.

use crate::error::{SimError, SimResult};
use crate::spatial::Vec3;

/// Rings of the default retina (rows of the cortical map), thesis 4.2.2.
pub const RETINA_RINGS: usize = 40;
/// Angles per ring of the default retina (columns of the cortical map; 4° steps), thesis 4.2.2.
pub const RETINA_ANGLES: usize = 90;

/// Counts and shape of a retina.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RetinaParams {
    /// Rings R (rows of the cortical map).
    pub rings: usize,
    /// Angles per ring A (columns of the cortical map).
    pub angles: usize,
    /// Exponent scale s of e^(ρ/s).
    pub exponent_scale: f64,
    /// Jitter σ as a fraction of the smaller local spacing.
    pub jitter: f64,
    /// Aperture half-angle in local-cell half-diagonals.
    pub aperture_scale: f64,
    /// Full field of view (rad), 167.5° (thesis 4.2.1).
    pub field_of_view: f64,
}

impl Default for RetinaParams {
    /// `RETINA_RINGS` × `RETINA_ANGLES` = 40 × 90 = 3,600 photoreceptors (thesis 4.2.2).
    fn default() -> Self {
        Self::with_counts(RETINA_RINGS, RETINA_ANGLES)
    }
}

impl RetinaParams {
    /// `rings` × `angles` photoreceptors, the exponent scale stretched so that the innermost
    /// ring stays at 0.13° whatever the count (e.g. 320 × 320 = 102,400 for large retinas).
    pub fn with_counts(rings: usize, angles: usize) -> Self {
        Self {
            rings,
            angles,
            exponent_scale: 6.0 * (rings.max(2) - 1) as f64 / 39.0,
            jitter: 0.25,
            aperture_scale: 1.5,
            field_of_view: 167.5f64.to_radians(),
        }
    }

    /// Number of photoreceptors R·A.
    pub fn count(&self) -> usize {
        self.rings * self.angles
    }

    /// Checks the parameters: at least 2 rings and 3 angles, at most 4,000,000 photoreceptors,
    /// positive finite scale, jitter in [0, 1], field of view in (0, π).
    pub fn validate(&self) -> SimResult<()> {
        if self.rings < 2 || self.angles < 3 || self.rings.saturating_mul(self.angles) > 4_000_000 {
            return Err(SimError::invalid("retina counts", format!("{} × {}", self.rings, self.angles), "≥ 2 rings × ≥ 3 angles, ≤ 4,000,000 in all"));
        }
        if !(self.exponent_scale.is_finite() && self.exponent_scale > 0.0) {
            return Err(SimError::invalid("retina exponent scale", self.exponent_scale, "finite and > 0"));
        }
        if !(self.jitter >= 0.0 && self.jitter <= 1.0) {
            return Err(SimError::invalid("retina jitter", self.jitter, "in [0, 1]"));
        }
        if !(self.aperture_scale >= 0.0 && self.aperture_scale.is_finite()) {
            return Err(SimError::invalid("retina aperture scale", self.aperture_scale, "finite and ≥ 0"));
        }
        if !(self.field_of_view > 0.0 && self.field_of_view < std::f64::consts::PI) {
            return Err(SimError::invalid("field of view", self.field_of_view, "in (0, π) rad"));
        }
        Ok(())
    }
}

/// The photoreceptors of one retina.
#[derive(Clone, Debug, PartialEq)]
pub struct RetinaLayout {
    /// The parameters it was drawn with.
    pub params: RetinaParams,
    /// The seed of its jitter.
    pub seed: u64,
    /// Retinal positions d_k (normalised: 1 = edge of the field of view), len R·A.
    pub positions: Vec<[f64; 2]>,
    /// Unit ray directions in the eye frame (x = eye's left, y = up, z = gaze), len R·A:
    /// the pinhole inverts, so d_k = (x, y) looks toward −(x, y) at eccentricity |d_k|·β_max.
    pub directions: Vec<Vec3>,
    /// Aperture half-angles a_k (rad), len R·A.
    pub apertures: Vec<f64>,
}

/// SplitMix64 (Steele et al. 2014): a tiny, portable, well-mixed generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// A pair of independent standard normal deviates (Box–Muller).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        let r = (-2.0 * libm::log(self.uniform())).sqrt();
        let a = std::f64::consts::TAU * self.uniform();
        (r * libm::cos(a), r * libm::sin(a))
    }
}

/// The recorded seed of eye `eye` (0 = left, 1 = right) of a human made with `seed`.
pub fn eye_seed(seed: u64, eye: usize) -> u64 {
    SplitMix64(seed ^ (0x5245_5449_4e41_0000 + eye as u64)).next_u64()
}

impl RetinaLayout {
    /// Draws the layout (eq. 4.2) for `params` (validated by the caller) from `seed`.
    pub fn generate(params: &RetinaParams, seed: u64) -> Self {
        let (n_rings, n_angles) = (params.rings, params.angles);
        let s = params.exponent_scale;
        let beta_max = 0.5 * params.field_of_view;
        let d_theta = std::f64::consts::TAU / n_angles as f64;
        let ring_gap = 1.0 - libm::exp(-1.0 / s);
        let mut rng = SplitMix64(seed);
        let count = n_rings * n_angles;
        let (mut positions, mut directions, mut apertures) = (Vec::with_capacity(count), Vec::with_capacity(count), Vec::with_capacity(count));
        for i in 0..n_rings {
            let u = libm::exp((i as f64 - (n_rings - 1) as f64) / s);
            let (dr, dt) = (u * ring_gap, u * d_theta);
            let sigma = params.jitter * dr.min(dt);
            let aperture = params.aperture_scale * 0.5 * (dr * dr + dt * dt).sqrt() * beta_max;
            for j in 0..n_angles {
                let theta = j as f64 * d_theta;
                let (n1, n2) = rng.normal_pair();
                let x = u * libm::cos(theta) + sigma * n1.clamp(-2.5, 2.5);
                let y = u * libm::sin(theta) + sigma * n2.clamp(-2.5, 2.5);
                let radius = (x * x + y * y).sqrt();
                let (x, y) = if radius > 1.0 { (x / radius, y / radius) } else { (x, y) };
                positions.push([x, y]);
                directions.push(direction_in_eye(x, y, beta_max));
                apertures.push(aperture);
            }
        }
        Self { params: *params, seed, positions, directions, apertures }
    }

    /// Number of photoreceptors.
    pub fn len(&self) -> usize {
        self.positions.len()
    }
    /// Whether the retina has no photoreceptors.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }
}

/// The eye-frame unit direction seen by retinal position (x, y) (normalised), through the
/// pinhole: eccentricity β = √(x² + y²)·β_max, toward −(x, y):
/// (−sin β·x/u, −sin β·y/u, cos β).
pub fn direction_in_eye(x: f64, y: f64, beta_max: f64) -> Vec3 {
    let u = (x * x + y * y).sqrt();
    if u < 1e-15 {
        return Vec3::z();
    }
    let beta = u * beta_max;
    let k = libm::sin(beta) / u;
    Vec3::new(-k * x, -k * y, libm::cos(beta))
}
