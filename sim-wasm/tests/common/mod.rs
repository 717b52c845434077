//! Small models, and the human at rest, shared by the integration tests.
#![allow(dead_code)]

use homunculus_sim::body::skeleton::Skeleton;
use homunculus_sim::dynamics::{Body, Capsule, JointSpring, ModelBuilder};
use homunculus_sim::spatial::{Mat3, RigidInertia, Transform, Vec3};
use homunculus_sim::Simulation;

/// The human at rest in its natural seated pose (arms hanging, elbows slightly bent).
pub fn natural_human() -> Simulation {
    let mut sim = Simulation::new();
    let q = sim.natural_q().to_vec();
    sim.set_q(&q).unwrap();
    sim.set_qd(&vec![0.0; sim.nv()]).unwrap();
    sim
}

/// A 3-link spatial pendulum (links 0.3 m, 1 kg, thin rods) hanging from a fixed pivot, with
/// non-parallel joint axes so that it moves in 3-D. `damping` in N·m·s/rad, `stiffness` in N·m/rad.
pub fn three_link_pendulum(damping: f64, stiffness: f64) -> Skeleton {
    let mut b = ModelBuilder::new();
    let axes = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0), Vec3::new(1.0, 0.0, 1.0).normalize()];
    let length = 0.3;
    let mut parent = None;
    for (i, axis) in axes.iter().enumerate() {
        let placement = if i == 0 { Transform::translation(Vec3::new(0.0, 2.0, 0.0)) } else { Transform::translation(Vec3::new(0.0, -length, 0.0)) };
        let m = 1.0;
        let inertia = RigidInertia {
            mass: m,
            com: Vec3::new(0.0, -length / 2.0, 0.0),
            inertia_com: Mat3::from_diagonal(&Vec3::new(m * length * length / 12.0, 1e-4, m * length * length / 12.0)),
        };
        parent = Some(b.add(Body {
            name: format!("link{i}"),
            joint_name: format!("joint{i}"),
            parent,
            placement,
            axis: *axis,
            inertia,
            spring: JointSpring { stiffness, damping, ..JointSpring::FREE },
            shape: Some(Capsule { a: Vec3::zeros(), b: Vec3::new(0.0, -length, 0.0), radius: 0.02 }),
        }));
    }
    Skeleton { model: b.build(), initial_q: vec![1.2, 0.7, -0.5], natural_q: vec![0.0; 3] }
}

/// A deterministic pseudo-random generator (xorshift64*) for reproducible test states.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
    /// A vector of `n` uniform values in [lo, hi).
    pub fn vector(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }
}
