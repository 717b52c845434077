//! The retina against geometry and optics: where a ball lands on the retina (central rings,
//! pinhole inversion, nothing from behind), that a small far ball is seen anywhere in the
//! field of view, reproducible per-eye layouts, Phong shading and shadows against the
//! formula, the 900°/s saccade limit, input validation, and that vision leaves the physics
//! bit-identical. The ONV digest is shared with `tests/wasm.rs` (`golden_onv_digest.txt`).

use homunculus_sim::retina::layout::{eye_seed, RetinaParams};
use homunculus_sim::retina::raycast::{Scene, Viewpoint};
use homunculus_sim::retina::shading::{Lights, Material};
use homunculus_sim::spatial::Vec3;
use homunculus_sim::world::geometry::Shape;
use homunculus_sim::Simulation;

/// The ONV digest configuration, shared with `tests/wasm.rs`.
pub const GOLDEN_ONV_DIGEST: &str = include_str!("golden_onv_digest.txt");

fn v(a: [f64; 3]) -> Vec3 {
    Vec3::from(a)
}

/// Photoreceptors whose response differs between two ONVs.
fn changed(a: &[f32], b: &[f32]) -> Vec<usize> {
    (0..a.len() / 3).filter(|&k| (0..3).any(|c| a[3 * k + c] != b[3 * k + c])).collect()
}

/// ONV of `eye` with no ball, then with the ball at `pos` (radius `r`).
fn with_and_without_ball(sim: &mut Simulation, eye: &str, pos: Vec3, r: f64) -> (Vec<f32>, Vec<f32>) {
    sim.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    let without = sim.onv(eye).unwrap();
    sim.set_ball(pos.into(), [0.0; 3], r).unwrap();
    (without, sim.onv(eye).unwrap())
}

#[test]
fn ball_on_the_optical_axis_stimulates_the_central_rings_only() {
    let mut sim = Simulation::new();
    sim.set_ball_color([1.0; 3]).unwrap(); // the thesis's white ball (4.3.1)
    // Looking straight up, so that the ball's shadow on the floor (which the periphery would
    // rightly see) falls outside the field of view.
    sim.set_eye_angles("left", 0.0, std::f64::consts::FRAC_PI_2).unwrap();
    let (pupil, gaze) = (v(sim.pupil("left").unwrap()), v(sim.gaze("left").unwrap()));
    let (a, b) = with_and_without_ball(&mut sim, "left", pupil + gaze * 2.0, 0.1);
    let hit = changed(&a, &b);
    let rings: Vec<usize> = hit.iter().map(|k| k / 90).collect();
    for k in 0..16 * 90 {
        assert!(hit.contains(&k), "central photoreceptor {k} (ring {}) not stimulated", k / 90);
    }
    assert!(rings.iter().all(|&r| r < 26), "peripheral rings stimulated: {:?}", rings.iter().max());
    // The centre sees the white ball's underside, in the shade: ambient light only.
    assert_eq!(&b[..3], &[0.3f32; 3]);
}

#[test]
fn ball_right_of_the_gaze_lands_on_the_left_of_the_retina() {
    let mut sim = Simulation::new();
    let pupil = v(sim.pupil("left").unwrap());
    // 30° to the human's right (−X) of the straight-ahead gaze, at eye height, 2 m away.
    let dir = Vec3::new(-libm::sin(0.5236), 0.0, libm::cos(0.5236));
    let (a, b) = with_and_without_ball(&mut sim, "left", pupil + dir * 2.0, 0.1);
    let hit = changed(&a, &b);
    assert!(hit.len() > 5, "{}", hit.len());
    let layout = sim.retina_layout("left").unwrap();
    // Pinhole inversion: light from the right (−X) lands on the retina's +x (left) side.
    for &k in &hit {
        let [x, _] = layout.positions[k];
        assert!(x > 0.0, "photoreceptor {k} at x = {x} stimulated");
    }
}

#[test]
fn ball_behind_the_eye_stimulates_nothing() {
    let mut sim = Simulation::new();
    let (pupil, gaze) = (v(sim.pupil("left").unwrap()), v(sim.gaze("left").unwrap()));
    let (a, b) = with_and_without_ball(&mut sim, "left", pupil - gaze * 1.5 + Vec3::new(0.0, 0.3, 0.0), 0.1);
    assert_eq!(changed(&a, &b), Vec::<usize>::new());
}

#[test]
fn small_far_ball_is_seen_anywhere_in_the_field_of_view() {
    let mut sim = Simulation::new();
    // Look straight up, so that the whole field is open sky (no floor, no body in the way).
    sim.set_eye_angles("left", 0.0, std::f64::consts::FRAC_PI_2).unwrap();
    let pupil = v(sim.pupil("left").unwrap());
    let g = v(sim.gaze("left").unwrap());
    let (e1, e2) = (Vec3::new(1.0, 0.0, 0.0), g.cross(&Vec3::new(1.0, 0.0, 0.0)));
    sim.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    let empty = sim.onv("left").unwrap();
    let beta_max = 0.5 * 167.5f64.to_radians();
    let mut missed = Vec::new();
    for i in 0..=12 {
        let beta = beta_max * i as f64 / 12.0;
        for j in 0..48 {
            let psi = (j as f64 + 0.37 * i as f64) * std::f64::consts::TAU / 48.0;
            let dir = g * libm::cos(beta) + (e1 * libm::cos(psi) + e2 * libm::sin(psi)) * libm::sin(beta);
            sim.set_ball((pupil + dir * 4.0).into(), [0.0; 3], 0.1).unwrap();
            if changed(&empty, &sim.onv("left").unwrap()).is_empty() {
                missed.push((beta.to_degrees(), psi.to_degrees()));
            }
        }
    }
    assert!(missed.is_empty(), "ball at 4 m unseen at (β°, ψ°) = {missed:?}");
}

#[test]
fn the_two_layouts_differ_and_each_is_reproducible_from_its_seed() {
    let (a, b) = (Simulation::new(), Simulation::new());
    let (l, r) = (a.retina_layout("left").unwrap(), a.retina_layout("right").unwrap());
    assert_eq!(l.len(), 3600);
    assert_eq!((l.seed, r.seed), (eye_seed(0, 0), eye_seed(0, 1)));
    assert_ne!(l.positions, r.positions);
    assert_eq!(l, b.retina_layout("left").unwrap());
    assert_eq!(r, b.retina_layout("right").unwrap());
    // Log-polar: ring radii grow by e^(1/6) apart from the jitter; the outer ring is the FOV edge.
    let ring_radius = |ring: usize| (0..90).map(|j| l.positions[ring * 90 + j]).map(|[x, y]| (x * x + y * y).sqrt()).sum::<f64>() / 90.0;
    assert!((ring_radius(39) - 1.0).abs() < 0.01, "{}", ring_radius(39));
    assert!((ring_radius(20) / ring_radius(19) - libm::exp(1.0 / 6.0)).abs() < 0.02);
    let mut c = Simulation::new();
    c.set_retina(RetinaParams::default(), 7).unwrap();
    assert_ne!(c.retina_layout("left").unwrap().positions, l.positions);
    assert_eq!(c.retina_layout("left").unwrap().seed, eye_seed(7, 0));
}

#[test]
fn large_retinas_render() {
    let mut sim = Simulation::new();
    sim.set_retina(RetinaParams::with_counts(320, 320), 1).unwrap();
    assert_eq!(sim.retina_layout("right").unwrap().len(), 102_400);
    let t = std::time::Instant::now();
    let onv = sim.onv("right").unwrap();
    eprintln!("102,400 photoreceptors: {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    assert_eq!(onv.len(), 3 * 102_400);
    assert!(onv.iter().all(|x| (0.0..=1.0).contains(x)));
}

/// The Phong formula, written out independently of `shading.rs`.
fn phong_expected(m: &Material, l: &Lights, n: Vec3, view_dir: Vec3, lit: bool) -> [f64; 3] {
    let nl = n.dot(&l.key_direction).max(0.0);
    let r = n * (2.0 * n.dot(&l.key_direction)) - l.key_direction;
    let rv = r.dot(&(-view_dir)).max(0.0);
    let on = if lit && nl > 0.0 { 1.0 } else { 0.0 };
    [0, 1, 2].map(|c| m.ambient * l.ambient[c] * m.color[c] + on * l.key[c] * (m.diffuse * nl * m.color[c] + m.specular * rv.powf(m.shininess)))
}

#[test]
fn a_lit_sphere_matches_the_phong_formula() {
    let lights = Lights::default();
    let mut scene = Scene::new(lights, 0);
    let (center, radius) = (Vec3::new(0.0, 0.0, 5.0), 1.0);
    scene.push(Shape::Sphere { center, radius }, Material::BALL);
    let mut view = Viewpoint::default();
    scene.viewpoint(Vec3::zeros(), &mut view);
    let mut checked = 0;
    for i in -6..=6 {
        for j in -6..=6 {
            let dir = Vec3::new(i as f64 * 0.03, j as f64 * 0.03, 1.0).normalize();
            let got = scene.trace_primary(&view, &dir, None);
            // Where the ray meets the sphere, analytically.
            let b = dir.dot(&center);
            let h = b * b - (center.norm_squared() - radius * radius);
            if h < 0.0 {
                assert_eq!(got, lights.background);
                continue;
            }
            let p = dir * (b - h.sqrt());
            let want = phong_expected(&Material::BALL, &lights, (p - center) / radius, dir, true);
            for c in 0..3 {
                assert!((got[c] - want[c]).abs() < 1e-9, "{dir:?}: {got:?} vs {want:?}");
            }
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked}");
}

#[test]
fn a_shadowed_point_receives_only_ambient_light() {
    let lights = Lights::default();
    let mut scene = Scene::new(lights, 0);
    scene.push(Shape::Plane { normal: Vec3::y(), offset: 0.0 }, Material::FLOOR);
    let floor_point = Vec3::new(0.0, 0.0, 3.0);
    let eye = Vec3::new(0.0, 1.5, 0.0);
    let mut view = Viewpoint::default();
    scene.viewpoint(eye, &mut view);
    let dir = (floor_point - eye).normalize();
    let lit = scene.trace_primary(&view, &dir, None);
    let want_lit = phong_expected(&Material::FLOOR, &lights, Vec3::y(), dir, true);
    // A blocker on the way to the light.
    scene.push(Shape::Sphere { center: floor_point + lights.key_direction * 1.0, radius: 0.3 }, Material::BALL);
    scene.viewpoint(eye, &mut view);
    let shadowed = scene.trace_primary(&view, &dir, None);
    for c in 0..3 {
        assert!((lit[c] - want_lit[c]).abs() < 1e-12);
        assert_eq!(shadowed[c], Material::FLOOR.ambient * lights.ambient[c] * Material::FLOOR.color[c]);
        assert!(lit[c] > shadowed[c] + 0.1);
    }
}

#[test]
fn saccades_are_limited_to_900_degrees_per_second() {
    let mut sim = Simulation::new();
    sim.set_eye_target("right", 0.5, 0.0).unwrap();
    sim.step(1).unwrap();
    let (theta, phi) = sim.eye_angles("right").unwrap();
    assert!((theta - 900f64.to_radians() * 1e-3).abs() < 1e-12 && phi == 0.0, "{theta}");
    sim.step(30).unwrap();
    assert!(sim.eye_angles("right").unwrap().0 < 0.5);
    sim.step(1).unwrap();
    assert_eq!(sim.eye_angles("right").unwrap(), (0.5, 0.0));
    assert_eq!(sim.eye_angles("left").unwrap(), (0.0, 0.0));
    sim.set_eye_angles("left", -0.2, 0.1).unwrap();
    assert_eq!(sim.eye_angles("left").unwrap(), (-0.2, 0.1));
    sim.reset();
    assert_eq!(sim.eye_angles("right").unwrap(), (0.0, 0.0));
}

#[test]
fn bad_vision_arguments_are_rejected_and_state_kept() {
    let mut sim = Simulation::new();
    sim.set_eye_angles("left", 0.1, 0.2).unwrap();
    let ball = *sim.ball();
    let err = sim.set_eye_angles("middle", 0.0, 0.0).unwrap_err();
    assert!(err.message.contains("'middle'"), "{}", err.message);
    assert!(sim.onv("cyclops").unwrap_err().message.contains("'cyclops'"));
    assert!(sim.set_eye_angles("left", f64::NAN, 0.0).unwrap_err().message.contains("NaN"));
    assert!(sim.set_eye_target("left", 0.0, 4.0).unwrap_err().message.contains('4'));
    assert!(sim.set_ball([0.0, f64::NAN, 1.0], [0.0; 3], 0.1).unwrap_err().message.contains("position[1]"));
    assert!(sim.set_ball([0.0; 3], [f64::INFINITY, 0.0, 0.0], 0.1).unwrap_err().message.contains("inf"));
    assert!(sim.set_ball([0.0; 3], [0.0; 3], -0.5).unwrap_err().message.contains("-0.5"));
    assert!(sim.photoreceptor_directions("left", 0).is_err());
    assert!(sim.set_retina(RetinaParams::with_counts(1, 90), 0).is_err());
    assert_eq!(sim.eye_angles("left").unwrap(), (0.1, 0.2));
    assert_eq!(*sim.ball(), ball);
    assert_eq!(sim.retina_layout("left").unwrap().len(), 3600);
}

#[test]
fn vision_leaves_the_physics_bit_identical() {
    let (mut plain, mut looking) = (Simulation::new(), Simulation::new());
    plain.step(600).unwrap();
    looking.set_ball([0.1, 1.0, 1.5], [0.0, 0.0, -1.0], 0.1).unwrap();
    looking.set_eye_target("left", 0.3, -0.2).unwrap();
    for _ in 0..6 {
        looking.step(100).unwrap();
        looking.onv("left").unwrap();
        looking.onv("right").unwrap();
    }
    assert_eq!(plain.state_digest(), looking.state_digest());
}

/// The configuration whose ONV digest native and wasm must share.
pub fn golden_onv_scene() -> Simulation {
    let mut sim = Simulation::new();
    sim.set_ball([0.15, 1.05, 1.2], [-0.2, 0.1, -0.5], 0.1).unwrap();
    sim.set_eye_angles("left", 0.05, -0.1).unwrap();
    sim.set_eye_target("right", -0.1, -0.2).unwrap();
    sim.step(300).unwrap();
    sim
}

#[test]
fn ball_color_is_validated_and_seen() {
    let mut sim = Simulation::new();
    let err = sim.set_ball_color([0.5, 1.5, 0.0]).unwrap_err().to_string();
    assert!(err.contains("ball color[1]") && err.contains("1.5"), "{err}");
    assert_eq!(sim.ball().color, homunculus_sim::world::ball::DEFAULT_BALL_COLOR);
    // Straight ahead, the centre of the retina sees the red ball as red.
    let (pupil, gaze) = (v(sim.pupil("left").unwrap()), v(sim.gaze("left").unwrap()));
    let (_, b) = with_and_without_ball(&mut sim, "left", pupil + gaze * 1.5, 0.1);
    assert!(b[0] > 3.0 * b[1] && b[0] > 3.0 * b[2], "centre RGB {:?}", &b[..3]);
    sim.reset();
    assert_eq!(sim.ball().color, homunculus_sim::world::ball::DEFAULT_BALL_COLOR);
}

#[test]
fn golden_onv_digest() {
    let digest = format!("{:016x}", golden_onv_scene().onv_digest().unwrap());
    assert_eq!(digest, GOLDEN_ONV_DIGEST.trim(), "ONV digest changed: the retina's bits are no longer those of the golden run");
}
