//! Native benchmark of the rigid-body algorithms, the full step on the seated human (with its
//! 352 muscles, with the ball resting on its lap, and the skeleton alone) and the retinas' raycast.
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
    // The same step with the ball resting on the lap: forward kinematics, M(q) factorised and
    // an impulse into q̇ every step (the worst steady case of ball–body contact).
    let mut lap = Simulation::new();
    lap.set_ball([0.0, 0.75, 0.3], [0.0; 3], 0.1).unwrap();
    lap.step(300).unwrap();
    let ball_contact_step_us = median_us(samples, || {
        lap.step(1).unwrap();
    });
    let lap_touching = lap.ball_touching();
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
    // Training-data synthesis throughput (neck, eq. 3.11) on every core.
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    let t = Instant::now();
    let synth_samples = 1000;
    sim.synth_neck(synth_samples, 7, threads, false).unwrap();
    let synth_neck_per_s = synth_samples as f64 / t.elapsed().as_secs_f64();
    // One oracle control tick for every group (IK, inverse dynamics, five muscle QPs).
    let mut oracle = Simulation::new();
    oracle.set_controller("oracle").unwrap();
    oracle.set_head_target(0.3, 0.1).unwrap();
    oracle.step(200).unwrap();
    let oracle_tick_ms = 1e-3
        * median_us(11, || {
            for group in homunculus_sim::muscle::GROUPS {
                let target = oracle.oracle_target(group).unwrap();
                black_box(oracle.oracle_activations(group, &target).unwrap());
            }
        });
    let control = format!("\"synth_neck_samples_per_s\": {synth_neck_per_s:.1}, \"synth_threads\": {threads}, \"oracle_tick_ms_native\": {oracle_tick_ms:.3}, ");
    println!(
        "{{{}{control}\"nv\": {n}, \"muscles\": {}, \"rnea_us\": {rnea_us:.3}, \"crba_us\": {crba_us:.3}, \"aba_us\": {aba_us:.3}, \"step_us_native\": {step_us:.3}, \"step_skeleton_us_native\": {skeleton_us:.3}, \"ball_contact_step_us_native\": {ball_contact_step_us:.3}, \"ball_contact_touching\": {lap_touching}, \"raycast_ms_native\": {raycast_ms:.4}, \"native_warnings\": {}}}",
        gpu_fields(),
        sim.muscles().len(),
        sim.warnings().len() + skeleton.warnings().len()
    );
}

/// With `--features gpu`: `"gpu_adapter": …, "gpu_rays_per_s": …, ` — central rays per second of
/// the wgpu retina (both eyes of a 320 × 320 retina, upload, dispatch and readback included;
/// the ball's few photoreceptors cast two rays, counted as one). Empty otherwise.
fn gpu_fields() -> String {
    #[cfg(feature = "gpu")]
    {
        use homunculus_sim::retina::{RenderPath, RetinaParams};
        let mut sim = Simulation::new();
        sim.set_retina(RetinaParams::with_counts(320, 320), 1).unwrap();
        sim.set_ball([0.15, 1.05, 1.2], [0.0; 3], 0.1).unwrap();
        sim.set_render_path(RenderPath::Gpu);
        let adapter = match sim.gpu_adapter() {
            Ok(name) => name,
            Err(why) => return format!("\"gpu_adapter\": {why:?}, "),
        };
        let mut onv = vec![0.0f32; 3 * 102_400];
        sim.render_onv("left", &mut onv).unwrap(); // pipeline and buffers
        let ms = 1e-3 * median_us(9, || {
            sim.render_onv("left", &mut onv).unwrap();
            sim.render_onv("right", &mut onv).unwrap();
        });
        format!("\"gpu_adapter\": {adapter:?}, \"gpu_raycast_ms_102400x2\": {ms:.3}, \"gpu_rays_per_s\": {:.0}, ", 2.0 * 102_400.0 / (ms * 1e-3))
    }
    #[cfg(not(feature = "gpu"))]
    String::new()
}
