//! Native benchmark of the rigid-body algorithms, the full step on the seated human (with its
//! 352 muscles, and the skeleton alone) and the retinas' raycast.
//! Prints one JSON object: medians in µs (the raycast in ms). Run: `cargo run --release --example bench`
//! (`npm run bench` runs it together with the wasm and MuJoCo measurements).

use std::hint::black_box;
use std::time::Instant;

use homunculus_sim::dynamics::{aba::aba, crba::crba, rnea::rnea, Data};
use homunculus_sim::body::seated_human;
use homunculus_sim::Simulation;

/// Median over `samples` batches of the time per call (µs), batches sized to ~2 ms.
fn median_us(samples: usize, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    let mut calls = 0u64;
    while start.elapsed().as_secs_f64() < 0.002 {
        f();
        calls += 1;
    }
    let per_batch = calls.max(1);
    let mut times: Vec<f64> = (0..samples)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..per_batch {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / per_batch as f64
        })
        .collect();
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    times[samples / 2]
}

fn main() {
    let mut sim = Simulation::new();
    let model = sim.model().clone();
    let n = model.nv();
    let mut data = Data::new(&model);
    // A generic state: the starting pose after 0.3 s of swinging.
    sim.step(300).unwrap();
    let (q, qd) = (sim.q().to_vec(), sim.qd().to_vec());
    let qdd: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    let tau = rnea(&model, &mut data, &q, &qd, &qdd).to_vec();
    let samples = 41;
    let rnea_us = median_us(samples, || {
        black_box(rnea(&model, &mut data, black_box(&q), &qd, &qdd));
    });
    let crba_us = median_us(samples, || {
        black_box(crba(&model, &mut data, black_box(&q)));
    });
    let aba_us = median_us(samples, || {
        black_box(aba(&model, &mut data, black_box(&q), &qd, &tau));
    });
    let step_us = median_us(samples, || {
        sim.step(1).unwrap();
    });
    let mut skeleton = Simulation::from_skeleton(seated_human());
    skeleton.step(300).unwrap();
    let skeleton_us = median_us(samples, || {
        skeleton.step(1).unwrap();
    });
    // Both eyes' ONVs (2 × 3,600 rays with shading and shadow rays), the ball in view.
    let mut vision = Simulation::new();
    vision.set_ball([0.15, 1.05, 1.2], [0.0; 3], 0.1).unwrap();
    let mut onv = vec![0.0f32; 10_800];
    let raycast_ms = 1e-3
        * median_us(samples, || {
            vision.render_onv("left", &mut onv).unwrap();
            vision.render_onv("right", &mut onv).unwrap();
            black_box(&onv);
        });
    println!(
        "{{\"nv\": {n}, \"muscles\": {}, \"rnea_us\": {rnea_us:.3}, \"crba_us\": {crba_us:.3}, \"aba_us\": {aba_us:.3}, \"step_us_native\": {step_us:.3}, \"step_skeleton_us_native\": {skeleton_us:.3}, \"raycast_ms_native\": {raycast_ms:.4}, \"native_warnings\": {}}}",
        sim.muscles().len(),
        sim.warnings().len() + skeleton.warnings().len()
    );
}
