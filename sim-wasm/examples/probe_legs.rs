use homunculus_sim::Simulation;
fn main() {
    let mut sim = Simulation::new();
    let names = sim.joint_names();
    let show = ["left_hip_flexion","left_hip_abduction","left_hip_rotation","left_knee_flexion","left_ankle_dorsiflexion","left_ankle_inversion","right_hip_abduction","skull_flexion","c7_flexion"];
    for t in 0..=20 {
        if t % 4 == 0 || t < 3 {
            let s: Vec<String> = show.iter().map(|n| format!("{} {:6.1}", &n[..n.len().min(14)], sim.q()[names.iter().position(|x| x == n).unwrap()].to_degrees())).collect();
            let vmax = sim.qd().iter().fold(0.0f64, |m, v| m.max(v.abs()));
            println!("t {:4.1} {} vmax {:.3}", sim.time(), s.join(" "), vmax);
        }
        sim.step(1000).unwrap();
    }
}
