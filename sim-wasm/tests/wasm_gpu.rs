//! The WebGPU retina in a real browser against the CPU raycaster (the reference), through the
//! JavaScript-facing class as the app calls it: `onv_gpu` (a Promise, both eyes in flight at
//! once) and `onv`, for the default retina of 3,600 photoreceptors and one of 102,400. Every
//! ONV value agrees within 1e-3, and the GPU sees the ball (it changes ≥ 0.5% of the
//! photoreceptors by > 0.01), so two blank images cannot pass. Run by `wasm-pack test --headless --chrome --features gpu
//! --test wasm_gpu` with Chrome's WebGPU on SwiftShader (`webdriver.json`). Without an adapter
//! the tests print why and pass, unless built with `HOMUNCULUS_REQUIRE_GPU=1` (then they fail).
#![cfg(all(target_arch = "wasm32", feature = "gpu"))]

use homunculus_sim::wasm::Simulation;
use js_sys::{Array, Date, Float32Array, Promise};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Largest allowed |GPU − CPU| per ONV value.
const TOLERANCE: f32 = 1e-3;
/// The ball must change at least this fraction of each eye's photoreceptors on the GPU...
const MIN_BALL_FRACTION: f64 = 0.005;
/// ...each by more than this in some channel (ten times the tolerance).
const BALL_CONTRAST: f32 = 1e-2;

/// Read when the test is compiled: the browser has no environment.
fn require_gpu() -> bool {
    option_env!("HOMUNCULUS_REQUIRE_GPU") == Some("1")
}

fn message(e: JsValue) -> String {
    e.dyn_into::<js_sys::Error>().map(|e| String::from(e.message())).unwrap_or_else(|e| format!("{e:?}"))
}

/// Whether WebGPU gives an adapter; logs why not, and panics then under HOMUNCULUS_REQUIRE_GPU=1.
async fn have_gpu(sim: &Simulation) -> bool {
    match JsFuture::from(sim.gpu_adapter()).await {
        Ok(name) => {
            console_log!("GPU adapter: {}", name.as_string().unwrap_or_default());
            true
        }
        Err(e) => {
            let why = message(e);
            assert!(!require_gpu(), "HOMUNCULUS_REQUIRE_GPU=1 but {why}");
            console_log!("skipped: {why}");
            false
        }
    }
}

/// Both eyes' ONVs from `onv_gpu`, requested together (two pending promises, one device).
async fn gpu_onvs(sim: &mut Simulation) -> Vec<Vec<f32>> {
    let pending = Array::of2(&sim.onv_gpu("left"), &sim.onv_gpu("right"));
    let done = JsFuture::from(Promise::all(&pending)).await.map_err(message).expect("onv_gpu");
    Array::from(&done).iter().map(|onv| onv.dyn_into::<Float32Array>().expect("a Float32Array").to_vec()).collect()
}

fn cpu_onv(sim: &mut Simulation, eye: &str) -> Vec<f32> {
    sim.onv(eye).map_err(|e| message(e.into())).expect("onv")
}

/// Both eyes on the GPU and the CPU agree within the tolerance, and the ball (at `ball`, r
/// 0.1 m) visibly changes ≥ 0.5% of each eye's photoreceptors in the GPU's ONV (against the
/// CPU's without the ball); returns max |Δ|.
async fn check_both_eyes(sim: &mut Simulation, label: &str, ball: [f64; 3]) -> f32 {
    sim.set_ball(&[0.0; 3], &[0.0; 3], 0.0).unwrap();
    let without_ball = [cpu_onv(sim, "left"), cpu_onv(sim, "right")];
    sim.set_ball(&ball, &[0.0; 3], 0.1).unwrap();
    let start = Date::now();
    let gpu = gpu_onvs(sim).await;
    let gpu_ms = Date::now() - start;
    let start = Date::now();
    let cpu = [cpu_onv(sim, "left"), cpu_onv(sim, "right")];
    let cpu_ms = Date::now() - start;
    let mut worst = 0.0f32;
    for (e, eye) in ["left", "right"].into_iter().enumerate() {
        let (cpu, gpu, blank) = (&cpu[e], &gpu[e], &without_ball[e]);
        assert_eq!(cpu.len(), gpu.len(), "{label}, {eye}: ONV lengths");
        let n = cpu.len() / 3;
        let max = cpu.iter().zip(gpu).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
        let beyond = cpu.iter().zip(gpu).filter(|(a, b)| (*a - *b).abs() > TOLERANCE).count();
        let seeing_ball = (0..n).filter(|&k| (0..3).any(|c| (gpu[3 * k + c] - blank[3 * k + c]).abs() > BALL_CONTRAST)).count();
        // Built with HOMUNCULUS_SHOW_DELTAS=1: lists the photoreceptors beyond the tolerance.
        if option_env!("HOMUNCULUS_SHOW_DELTAS").is_some() {
            for k in (0..n).filter(|&k| (0..3).any(|c| (cpu[3 * k + c] - gpu[3 * k + c]).abs() > TOLERANCE)) {
                console_log!("  photoreceptor {k}: cpu {:?} gpu {:?} without ball {:?}", &cpu[3 * k..3 * k + 3], &gpu[3 * k..3 * k + 3], &blank[3 * k..3 * k + 3]);
            }
        }
        console_log!("{label}, {eye} eye ({n} photoreceptors): max |Δ| = {max:.2e}, {beyond} values > {TOLERANCE}, ball on {seeing_ball}");
        assert_eq!(beyond, 0, "{label}, {eye}: {beyond} values differ by more than {TOLERANCE} (max {max})");
        assert!(seeing_ball as f64 >= MIN_BALL_FRACTION * n as f64, "{label}, {eye}: the ball reaches only {seeing_ball} of {n} photoreceptors");
        worst = worst.max(max);
    }
    console_log!("{label}: both eyes in {gpu_ms:.0} ms on the GPU, {cpu_ms:.0} ms on the CPU");
    worst
}

#[wasm_bindgen_test]
async fn gpu_onv_matches_cpu_on_the_default_retina() {
    let mut sim = Simulation::new();
    if !have_gpu(&sim).await {
        return;
    }
    check_both_eyes(&mut sim, "3,600 photoreceptors, ball ahead", [0.15, 1.05, 1.2]).await;
    sim.set_eye_angles("left", 0.05, -0.1).unwrap();
    sim.set_eye_target("right", -0.1, -0.2).unwrap();
    sim.step(300.0).unwrap();
    check_both_eyes(&mut sim, "3,600 photoreceptors, after 300 steps, eyes turned", [0.1, 1.0, 0.9]).await;
}

#[wasm_bindgen_test]
async fn gpu_onv_matches_cpu_on_a_large_retina() {
    let mut sim = Simulation::new();
    if !have_gpu(&sim).await {
        return;
    }
    sim.set_retina(320, 320).unwrap();
    sim.set_eye_angles("left", 0.2, -0.3).unwrap();
    check_both_eyes(&mut sim, "320 × 320 = 102,400 photoreceptors", [0.1, 1.0, 0.9]).await;
}

#[wasm_bindgen_test]
async fn onv_gpu_rejects_a_bad_eye() {
    let mut sim = Simulation::new();
    let why = message(JsFuture::from(sim.onv_gpu("middle")).await.expect_err("no eye 'middle'"));
    assert!(why.contains("'middle'"), "{why}");
}
