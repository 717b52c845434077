use homunculus_sim::Simulation;
fn main() {
    let mut sim = Simulation::new();
    println!("nv {} mass {:.2}", sim.nv(), sim.model().mass());
    let names = sim.joint_names();
    let mut poses = vec![0.0; 7 * sim.nv()];
    let body = |n: &str, sim: &Simulation| sim.model().bodies.iter().position(|b| b.name == n).unwrap();
    let (lh, rh, skull, lt, lf) = (body("left_hand", &sim), body("right_hand", &sim), body("skull", &sim), body("left_thigh", &sim), body("left_foot", &sim));
    for t in 0..=10 {
        sim.body_poses(&mut poses);
        let y = |i: usize| poses[7 * i + 1];
        let vmax = sim.qd().iter().enumerate().fold((0.0f64, 0), |m, (i, v)| if v.abs() > m.0 { (v.abs(), i) } else { m });
        let flex: f64 = names.iter().zip(sim.q()).filter(|(n, _)| n.ends_with("_flexion") && (n.starts_with('c') || n.starts_with("skull"))).map(|(_, q)| q).sum();
        println!("t {:4.1}  lhand y {:.3} rhand y {:.3} skull y {:.3} z {:.3} neck flex {:5.1}°  thigh y {:.3} foot y {:.3}  vmax {:.3} ({})  E {:.2} warn {}",
            sim.time(), y(lh), y(rh), y(skull), poses[7*skull+2], flex.to_degrees(), y(lt), y(lf), vmax.0, names[vmax.1], sim.energy(), sim.warnings().len());
        sim.step(1000).unwrap();
    }
}
