//! Closed-loop evaluation of the oracle's reaching, fixed seeds: for each limb, 100 random
//! reachable targets (`sample_limb_target`), success = end effector within 1 cm after 1 s.
//! Run: `cargo run --release --example oracle_eval` (prints one JSON object).

use homunculus_sim::retina::layout::SplitMix64;
use homunculus_sim::Simulation;

fn main() {
    let mut base = Simulation::new();
    let natural = base.natural_q().to_vec();
    base.set_q(&natural).unwrap();
    base.set_controller("oracle").unwrap();
    base.step(300).unwrap();
    let mut parts = Vec::new();
    for (limb, seed) in [("left_arm", 2000u64), ("right_arm", 2000), ("left_leg", 3000), ("right_leg", 3000)] {
        let ok: usize = std::thread::scope(|s| {
            let base = &base;
            let handles: Vec<_> = (0..2u64)
                .map(|t| {
                    s.spawn(move || {
                        (0..100u64)
                            .filter(|k| k % 2 == t)
                            .filter(|&k| {
                                let mut sim = base.clone();
                                sim.set_oracle_groups(&[limb]).unwrap();
                                let target = sim.sample_limb_target(limb, &mut SplitMix64(seed + k)).unwrap();
                                sim.set_limb_target(limb, Some(target)).unwrap();
                                sim.step(1000).unwrap();
                                let p = sim.end_effector(limb).unwrap();
                                ((p[0] - target[0]).powi(2) + (p[1] - target[1]).powi(2) + (p[2] - target[2]).powi(2)).sqrt() <= 0.01
                            })
                            .count()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).sum()
        });
        eprintln!("{limb}: {ok}/100 within 1 cm after 1 s");
        parts.push(format!("\"{limb}\": {}", ok as f64 / 100.0));
    }
    println!("{{{}}}", parts.join(", "));
}
