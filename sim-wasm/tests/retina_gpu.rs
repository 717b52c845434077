//! The wgpu retina against the CPU raycaster (the reference): for several scenes, eye poses,
//! lighting with and without floor reflections, and a large retina of 102,400 photoreceptors,
//! every ONV value of the GPU path lies within 1e-3 of the CPU's. Without an adapter the
//! tests print why and pass, unless `HOMUNCULUS_REQUIRE_GPU=1` (then they fail).
#![cfg(all(feature = "gpu", not(target_arch = "wasm32")))]

use homunculus_sim::retina::gpu::{render_onv_gpu_blocking, GpuRetina};
use homunculus_sim::retina::layout::{RetinaLayout, RetinaParams};
use homunculus_sim::retina::onv::render_onv;
use homunculus_sim::retina::raycast::{Scene, Viewpoint};
use homunculus_sim::retina::shading::{Lights, Material};
use homunculus_sim::retina::RenderPath;
use homunculus_sim::spatial::{Mat3, Vec3};
use homunculus_sim::world::geometry::Shape;
use homunculus_sim::Simulation;

/// Largest allowed |GPU − CPU| per ONV value.
const TOLERANCE: f32 = 1e-3;

/// Whether a GPU adapter exists; prints why not, and panics then under HOMUNCULUS_REQUIRE_GPU=1.
fn have_gpu(sim: &Simulation) -> bool {
    match sim.gpu_adapter() {
        Ok(name) => {
            eprintln!("GPU adapter: {name}");
            true
        }
        Err(why) => {
            assert!(std::env::var("HOMUNCULUS_REQUIRE_GPU").as_deref() != Ok("1"), "HOMUNCULUS_REQUIRE_GPU=1 but {why}");
            eprintln!("skipped: {why}");
            false
        }
    }
}

/// (max |Δ|, values beyond the tolerance) between two ONVs.
fn compare(cpu: &[f32], gpu: &[f32]) -> (f32, usize) {
    assert_eq!(cpu.len(), gpu.len());
    let deltas = cpu.iter().zip(gpu).map(|(a, b)| (a - b).abs());
    deltas.fold((0.0f32, 0), |(m, n), d| (m.max(d), n + usize::from(d > TOLERANCE)))
}

/// Both eyes' ONVs on the CPU and on the GPU agree within the tolerance; returns max |Δ|.
fn check_both_eyes(sim: &mut Simulation, label: &str) -> f32 {
    let mut worst = 0.0f32;
    for eye in ["left", "right"] {
        sim.set_render_path(RenderPath::Cpu);
        let cpu = sim.onv(eye).unwrap();
        sim.set_render_path(RenderPath::Gpu);
        let gpu = sim.onv(eye).unwrap();
        let (max, beyond) = compare(&cpu, &gpu);
        // HOMUNCULUS_SHOW_DELTAS=1 lists the photoreceptors beyond the tolerance.
        if std::env::var("HOMUNCULUS_SHOW_DELTAS").is_ok() {
            for k in 0..cpu.len() / 3 {
                if (0..3).any(|c| (cpu[3 * k + c] - gpu[3 * k + c]).abs() > TOLERANCE) {
                    eprintln!("  photoreceptor {k}: cpu {:?} gpu {:?}", &cpu[3 * k..3 * k + 3], &gpu[3 * k..3 * k + 3]);
                }
            }
        }
        eprintln!("{label}, {eye} eye ({} photoreceptors): max |Δ| = {max:.2e}, {beyond} values > {TOLERANCE}", cpu.len() / 3);
        assert!(beyond == 0, "{label}, {eye}: {beyond} values differ by more than {TOLERANCE} (max {max})");
        assert!(cpu.iter().any(|&x| x != cpu[0]), "a blank ONV proves nothing");
        worst = worst.max(max);
    }
    worst
}

#[test]
fn gpu_onv_matches_cpu_for_several_scenes_and_poses() {
    let mut sim = Simulation::new();
    if !have_gpu(&sim) {
        return;
    }
    sim.set_ball([0.15, 1.05, 1.2], [0.0; 3], 0.1).unwrap();
    check_both_eyes(&mut sim, "ball ahead");
    sim.set_ball([0.15, 1.05, 1.2], [-0.2, 0.1, -0.5], 0.1).unwrap();
    sim.set_eye_angles("left", 0.05, -0.1).unwrap();
    sim.set_eye_target("right", -0.1, -0.2).unwrap();
    sim.step(300).unwrap();
    check_both_eyes(&mut sim, "after 300 steps, eyes turned");
    // The ball far off in the periphery, looking down at the body and the floor.
    sim.set_ball([1.2, 0.4, 1.0], [0.0; 3], 0.05).unwrap();
    sim.set_eye_angles("left", 0.6, -0.9).unwrap();
    sim.set_eye_angles("right", -0.7, -1.2).unwrap();
    check_both_eyes(&mut sim, "looking down, ball in the periphery");
    // Floor reflections two bounces deep, a ramp, and no ball.
    sim.set_lighting(Lights::default(), 2).unwrap();
    sim.world_mut().add_slope([0.0, 1.0, -0.4], -0.3).unwrap();
    sim.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    check_both_eyes(&mut sim, "reflections, ramp, no ball");
    // A small far ball straight up the optical axis (foveal apertures ≪ the ball).
    sim.set_lighting(Lights::default(), 0).unwrap();
    sim.set_eye_angles("left", 0.0, std::f64::consts::FRAC_PI_2).unwrap();
    let (p, g) = (Vec3::from(sim.pupil("left").unwrap()), Vec3::from(sim.gaze("left").unwrap()));
    sim.set_ball((p + g * 4.0 + Vec3::new(0.003, 0.0, 0.0)).into(), [0.0; 3], 0.1).unwrap();
    check_both_eyes(&mut sim, "ball on the fovea");
}

#[test]
fn gpu_onv_matches_cpu_on_a_large_retina() {
    let mut sim = Simulation::new();
    if !have_gpu(&sim) {
        return;
    }
    sim.set_retina(RetinaParams::with_counts(320, 320), 1).unwrap();
    sim.set_ball([0.1, 1.0, 0.9], [0.0; 3], 0.1).unwrap();
    sim.set_eye_angles("left", 0.2, -0.3).unwrap();
    check_both_eyes(&mut sim, "320 × 320 retina");
    // Auto picks the GPU at this size unless it is a software one (then the CPU, faster).
    let software = GpuRetina::new_blocking().unwrap().is_software();
    sim.set_render_path(if software { RenderPath::Cpu } else { RenderPath::Gpu });
    let want = sim.onv("right").unwrap();
    sim.set_render_path(RenderPath::Auto);
    assert_eq!(sim.onv("right").unwrap(), want);
}

#[test]
fn gpu_lit_sphere_and_shadow_known_answers() {
    let Ok(mut gpu) = GpuRetina::new_blocking() else {
        return assert!(std::env::var("HOMUNCULUS_REQUIRE_GPU").as_deref() != Ok("1"), "no adapter");
    };
    // A lit ball in front of the eye over a floor it shadows, seen by a small retina.
    let mut scene = Scene::new(Lights::default(), 0);
    scene.push(Shape::Plane { normal: Vec3::y(), offset: 0.0 }, Material::FLOOR);
    let ball = scene.push(Shape::Sphere { center: Vec3::new(0.0, 0.5, 3.0), radius: 0.4 }, Material::BALL);
    scene.push(Shape::Capsule { a: Vec3::new(-0.5, 0.2, 2.0), b: Vec3::new(0.6, 0.9, 2.5), radius: 0.08 }, Material::BODY);
    scene.push(Shape::Cylinder { cx: 0.8, cz: 3.5, y0: 0.0, y1: 0.45, radius: 0.3 }, Material::WOOD);
    let layout = RetinaLayout::generate(&RetinaParams::with_counts(60, 120), 3);
    let mut view = Viewpoint::default();
    scene.viewpoint(Vec3::new(0.0, 1.2, 0.0), &mut view);
    // Looking ahead and 20° down.
    let (s, c) = (libm::sin(20f64.to_radians()), libm::cos(20f64.to_radians()));
    let eye_to_world = Mat3::from_columns(&[Vec3::x(), Vec3::new(0.0, c, s), Vec3::new(0.0, -s, c)]);
    let mut cpu = vec![0.0f32; 3 * layout.len()];
    render_onv(&scene, &view, &eye_to_world, &layout, Some(ball), &mut cpu);
    let got = render_onv_gpu_blocking(&mut gpu, &scene, &view, &eye_to_world, &layout, Some(ball)).unwrap();
    let (max, beyond) = compare(&cpu, &got);
    eprintln!("known-answer scene: max |Δ| = {max:.2e}");
    assert_eq!(beyond, 0, "max |Δ| {max}");
    // Both saw the ball (white, lit) and the shadowed floor (ambient only).
    let shadow = Material::FLOOR.color.map(|c| (0.3 * c) as f32);
    assert!(got.chunks(3).any(|p| (p[0] - shadow[0]).abs() < 1e-6 && (p[2] - shadow[2]).abs() < 1e-6), "no shadowed floor");
    assert!(got.chunks(3).any(|p| p[0] > 0.9), "no lit ball");
}
