#[path = "../tests/common/mod.rs"]
mod common;
use homunculus_sim::dynamics::{aba::aba, energy::mechanical_energy, Data};
fn main() {
    let sk = common::three_link_pendulum(0.0, 0.0);
    let m = sk.model; let n = m.nv();
    let mut d = Data::new(&m);
    let mut q = sk.initial_q.clone(); let mut qd = vec![0.0; n];
    let tau = vec![0.0; n];
    let dt = 0.001;
    let e0 = mechanical_energy(&m, &mut d, &q, &qd);
    let mut f = |q: &[f64], qd: &[f64], d: &mut Data| aba(&m, d, q, qd, &tau).to_vec();
    let mut vmax: f64 = 0.0;
    for s in 0..10000 {
        let k1v = f(&q, &qd, &mut d); let k1q = qd.clone();
        let q2: Vec<f64> = (0..n).map(|i| q[i] + 0.5*dt*k1q[i]).collect(); let qd2: Vec<f64> = (0..n).map(|i| qd[i] + 0.5*dt*k1v[i]).collect();
        let k2v = f(&q2, &qd2, &mut d); let k2q = qd2.clone();
        let q3: Vec<f64> = (0..n).map(|i| q[i] + 0.5*dt*k2q[i]).collect(); let qd3: Vec<f64> = (0..n).map(|i| qd[i] + 0.5*dt*k2v[i]).collect();
        let k3v = f(&q3, &qd3, &mut d); let k3q = qd3.clone();
        let q4: Vec<f64> = (0..n).map(|i| q[i] + dt*k3q[i]).collect(); let qd4: Vec<f64> = (0..n).map(|i| qd[i] + dt*k3v[i]).collect();
        let k4v = f(&q4, &qd4, &mut d); let k4q = qd4.clone();
        for i in 0..n { q[i] += dt/6.0*(k1q[i]+2.0*k2q[i]+2.0*k3q[i]+k4q[i]); qd[i] += dt/6.0*(k1v[i]+2.0*k2v[i]+2.0*k3v[i]+k4v[i]); vmax = vmax.max(qd[i].abs()); }
        if s % 1000 == 999 { print!("{:+.6} ", mechanical_energy(&m, &mut d, &q, &qd) - e0); }
    }
    println!(" vmax {vmax}");
}
