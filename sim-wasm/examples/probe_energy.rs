#[path = "../tests/common/mod.rs"]
mod common;
use homunculus_sim::Simulation;
fn main() {
    for dt in [0.001, 0.0005, 0.00025] {
        let mut sim = Simulation::from_skeleton(common::three_link_pendulum(0.0, 0.0));
        sim.set_dt(dt).unwrap();
        let e0 = sim.energy();
        let mut line = String::new();
        let steps = (1.0 / dt) as u64;
        for _s in 0..10 { sim.step(steps).unwrap(); line += &format!("{:+.4} ", sim.energy() - e0); }
        let vmax = sim.qd().iter().fold(0.0f64, |m, v| m.max(v.abs()));
        println!("dt {dt}: {line} vmax {vmax:.2}");
    }
}
