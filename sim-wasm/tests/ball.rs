//! The ball against physics. Invariants checked: free flight is the exact ballistic parabola
//! x(t) = x₀ + v₀t + ½gt²; a dropped ball rebounds to e²·h (restitution e) and then rests,
//! with one `contact` event per bounce, not per step; a ball thrown at the right forearm
//! produces a contact event on `right_arm`, deflects the ball and moves the arm, and the
//! generalised impulse the body receives, M·Δq̇, equals Jᵀ(−Δp_ball) for the ball's momentum
//! change Δp_ball (momentum balance of the impulse model); a 15 m/s ball never passes through a
//! forearm at dt = 1 ms; a cannon shot aimed with `aim_cannon_at` passes within 2 cm of its aim
//! point; a shot fired wide yields one `miss` event; bad cannon arguments are rejected naming
//! the value with the state kept; and a ball that never touches the body leaves the body's
//! physics bit-identical.

mod common;

use common::natural_human;
use homunculus_sim::dynamics::crba::crba;
use homunculus_sim::dynamics::jacobian::point_jacobian;
use homunculus_sim::dynamics::kinematics::forward_kinematics;
use homunculus_sim::dynamics::model::GRAVITY as G;
use homunculus_sim::dynamics::Data;
use homunculus_sim::spatial::Vec3;
use homunculus_sim::world::ball::{BALL_MASS, HARD_RESTITUTION};
use homunculus_sim::world::BallEventRecord;
use homunculus_sim::Simulation;

fn body(sim: &Simulation, name: &str) -> usize {
    sim.model().bodies.iter().position(|b| b.name == name).unwrap()
}

/// World end points of body `i`'s capsule and its radius at `sim`'s pose.
fn capsule(sim: &Simulation, i: usize) -> (Vec3, Vec3, f64) {
    let mut data = Data::new(sim.model());
    forward_kinematics(sim.model(), &mut data, sim.q());
    let c = sim.model().bodies[i].shape.unwrap();
    (data.x_world[i].inv_apply_point(&c.a), data.x_world[i].inv_apply_point(&c.b), c.radius)
}

/// Sets the ball (radius 0.1) so that, flying from `distance` m on the human's right (−X) at
/// `speed` m/s, its centre would reach `target` after `steps` steps.
fn throw_from_the_right(sim: &mut Simulation, target: Vec3, distance: f64, speed: f64) -> u64 {
    let t = distance / speed;
    let start = target + Vec3::new(-distance, 0.5 * G * t * t, 0.0);
    sim.set_ball(start.into(), [speed, 0.0, 0.0], 0.1).unwrap();
    (t / sim.dt()).round() as u64
}

/// Where the right forearm's axis is, `fraction` along it, after `steps` steps of the undisturbed body.
fn forearm_point_after(steps: u64, fraction: f64) -> Vec3 {
    let mut control = natural_human();
    control.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    control.step(steps).unwrap();
    let (a, b, _) = capsule(&control, body(&control, "right_forearm"));
    a + (b - a) * fraction
}

fn contacts<'a>(events: &'a [BallEventRecord], part: &str) -> Vec<&'a BallEventRecord> {
    events.iter().filter(|e| e.kind == "contact" && e.part == part).collect()
}

#[test]
fn free_flight_is_the_ballistic_parabola() {
    let mut sim = Simulation::new();
    let (p0, v0) = ([2.0, 1.5, 2.0], [1.0, 4.0, 0.5]);
    sim.set_ball(p0, v0, 0.1).unwrap();
    sim.step(300).unwrap();
    let t = 0.3;
    let expected = [p0[0] + v0[0] * t, p0[1] + v0[1] * t - 0.5 * G * t * t, p0[2] + v0[2] * t];
    let ball = *sim.ball();
    for k in 0..3 {
        assert!((ball.position[k] - expected[k]).abs() < 1e-9, "axis {k}: {} vs {}", ball.position[k], expected[k]);
    }
    assert!((ball.velocity.y - (v0[1] - G * t)).abs() < 1e-9);
    assert!(sim.take_ball_events().is_empty());
}

#[test]
fn dropped_ball_rebounds_to_e_squared_h_once_per_bounce_then_rests() {
    let mut sim = Simulation::new();
    let (r, h) = (0.1, 1.0);
    sim.set_ball([2.0, r + h, 2.0], [0.0; 3], r).unwrap();
    let mut apex = 0.0f64;
    let mut landed = false;
    for _ in 0..1500 {
        sim.step(1).unwrap();
        let b = *sim.ball();
        landed |= b.velocity.y > 0.0;
        if landed && b.velocity.y > 0.0 {
            apex = apex.max(b.position.y - r);
        }
        if landed && b.velocity.y < 0.0 && apex > 0.0 {
            break;
        }
    }
    let expected = HARD_RESTITUTION * HARD_RESTITUTION * h;
    println!("bounce height {apex:.4} m, e²h = {expected:.4} m");
    assert!((apex - expected).abs() < 0.02 * expected, "rebound {apex} m, expected {expected} m");
    sim.step(6000).unwrap();
    let bounces = contacts(&sim.take_ball_events(), "floor").len();
    let b = *sim.ball();
    assert!(b.velocity.norm() < 1e-9 && (b.position.y - r).abs() < 1e-4, "at rest on the floor: {b:?}");
    sim.step(1000).unwrap();
    assert!(sim.take_ball_events().is_empty(), "a resting ball makes no new events");
    println!("floor contact events until rest: {bounces}");
    assert!((3..=40).contains(&bounces), "{bounces}");
}

#[test]
fn ball_thrown_at_the_right_forearm_deflects_and_moves_the_arm_with_balanced_impulse() {
    let speed = 8.0;
    let mut sim = natural_human();
    let steps = throw_from_the_right(&mut sim, Vec3::zeros(), 1.0, speed);
    let target = forearm_point_after(steps, 0.5);
    let mut sim = natural_human();
    throw_from_the_right(&mut sim, target, 1.0, speed);
    let mut control = natural_human();
    control.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    let mut events = Vec::new();
    let mut balance = None;
    for _ in 0..400 {
        let before = sim.clone();
        sim.step(1).unwrap();
        control.step(1).unwrap();
        let new = sim.take_ball_events();
        if balance.is_none() {
            if let Some(e) = new.iter().find(|e| e.part == "right_arm") {
                balance = Some(impulse_balance(&before, &sim, e));
            }
        }
        events.extend(new);
    }
    let arm = contacts(&events, "right_arm");
    println!("right-arm contacts: {arm:?}");
    assert_eq!(arm.len(), 1, "one contact event on the right arm: {events:?}");
    let hit = arm[0];
    assert!(hit.segment == "right_forearm" && hit.shot == 1, "{hit:?}");
    assert!((hit.speed - speed).abs() < 0.5, "approach speed {}", hit.speed);
    // Deflected: the ball flies back out to the right, slower than it came.
    let v = sim.ball().velocity;
    assert!(v.x < 0.0 && v.x.abs() < speed, "ball velocity after the hit {v:?}");
    // The arm moved: Jᵀf pushed the right arm, not the other limbs.
    let moved = |name: &str| {
        let j = sim.model().joint_index(name).unwrap();
        (sim.q()[j] - control.q()[j]).abs()
    };
    println!("right shoulder abduction moved {:.4} rad, left {:.2e} rad", moved("right_shoulder_abduction"), moved("left_shoulder_abduction"));
    assert!(moved("right_shoulder_abduction") > 0.02, "the right arm was pushed");
    assert_eq!(moved("left_shoulder_abduction"), 0.0);
    let (relative, impulse) = balance.unwrap();
    println!("impulse balance: |Δp_ball| = {impulse:.4} N·s, relative error {relative:.2e}");
    assert!(relative < 1e-9, "M·Δq̇ ≠ Jᵀ(−Δp_ball): relative error {relative}");
}

/// From the step `before` → `after` that made contact `e`: the force f that the body's
/// generalised impulse M·Δq̇ corresponds to at the contact point, f = (JJᵀ)⁻¹J·MΔq̇, against
/// −Δp_ball (Δp_ball: the ball's momentum change less gravity's). Returns (relative error, |Δp_ball|).
fn impulse_balance(before: &Simulation, after: &Simulation, e: &BallEventRecord) -> (f64, f64) {
    let mut free = before.clone();
    free.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    free.step(1).unwrap();
    assert_eq!(free.q(), after.q(), "the impulse acts on velocities only");
    let model = after.model();
    let n = model.nv();
    let g = Vec3::new(0.0, -G, 0.0);
    let dp_ball = (after.ball().velocity - before.ball().velocity - g * after.dt()) * BALL_MASS;
    let mut data = Data::new(model);
    let m = crba(model, &mut data, after.q()).to_vec();
    forward_kinematics(model, &mut data, after.q());
    let mut jac = vec![Vec3::zeros(); n];
    point_jacobian(model, &data, body(after, &e.segment), &Vec3::from(e.point), &mut jac);
    let dqd: Vec<f64> = (0..n).map(|i| after.qd()[i] - free.qd()[i]).collect();
    let m_dqd: Vec<f64> = (0..n).map(|i| (0..n).map(|k| m[i * n + k] * dqd[k]).sum()).collect();
    let jjt = jac.iter().fold(homunculus_sim::spatial::Mat3::zeros(), |acc, c| acc + c * c.transpose());
    let j_mdqd: Vec3 = jac.iter().zip(&m_dqd).map(|(c, x)| c * *x).sum();
    let f = jjt.try_inverse().unwrap() * j_mdqd;
    ((f + dp_ball).norm() / dp_ball.norm(), dp_ball.norm())
}

#[test]
fn fifteen_metres_per_second_never_tunnels_through_the_forearm() {
    let speed = 15.0;
    for fraction in [0.1, 0.3, 0.5, 0.7, 0.9] {
        let mut sim = natural_human();
        let steps = throw_from_the_right(&mut sim, Vec3::zeros(), 0.9, speed);
        let target = forearm_point_after(steps, fraction);
        let mut sim = natural_human();
        throw_from_the_right(&mut sim, target, 0.9, speed);
        let forearm = body(&sim, "right_forearm");
        let mut deepest = f64::INFINITY;
        for _ in 0..200 {
            sim.step(1).unwrap();
            let (a, b, r) = capsule(&sim, forearm);
            let p = sim.ball().position;
            let s = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
            let gap = (p - (a + (b - a) * s)).norm() - r - 0.1;
            deepest = deepest.min(gap);
            assert!(p.x < (a + (b - a) * s).x, "fraction {fraction}: the ball's centre crossed the forearm's axis");
        }
        let events = sim.take_ball_events();
        assert!(contacts(&events, "right_arm").len() == 1, "fraction {fraction}: {events:?}");
        assert!(sim.ball().velocity.x < 0.0, "fraction {fraction}: not bounced back");
        println!("15 m/s at {fraction} along the forearm: closest end-of-step gap {:.2} mm", 1e3 * deepest);
        assert!(deepest > -1e-3, "overlap {deepest} m left after a step");
    }
}

#[test]
fn aimed_cannon_shot_passes_through_its_aim_point() {
    for (target, speed) in [([1.5, 0.8, 1.0], 8.0), ([-1.2, 1.6, 0.5], 10.0), ([0.0, 0.3, 2.0], 5.0)] {
        let mut sim = Simulation::new();
        let (yaw, pitch) = sim.aim_cannon_at(target, speed).unwrap();
        sim.fire_cannon(speed, yaw, pitch).unwrap();
        let aim = Vec3::from(target);
        let mut closest = f64::INFINITY;
        for _ in 0..1500 {
            sim.step(1).unwrap();
            closest = closest.min((sim.ball().position - aim).norm());
        }
        println!("aim {target:?} at {speed} m/s: yaw {yaw:.4}, pitch {pitch:.4} rad, closest {:.3} mm", 1e3 * closest);
        assert!(closest < 0.02, "aim {target:?}: closest approach {closest} m");
    }
}

#[test]
fn wide_cannon_shot_is_one_miss_behind() {
    let mut sim = Simulation::new();
    sim.fire_cannon(10.0, 0.5, 0.1).unwrap();
    sim.step(1500).unwrap();
    let events = sim.take_ball_events();
    let misses: Vec<_> = events.iter().filter(|e| e.kind == "miss").collect();
    assert_eq!(misses.len(), 1, "{events:?}");
    assert!(misses[0].reason == "behind" && misses[0].shot == 1 && misses[0].point[2] < -0.25, "{:?}", misses[0]);
    assert!(events.iter().all(|e| !["left_arm", "right_arm", "left_leg", "right_leg"].contains(&e.part)), "{events:?}");
    // A ball that hits a limb is not a miss: fired at the right forearm.
    let mut sim = natural_human();
    let steps = throw_from_the_right(&mut sim, Vec3::zeros(), 1.0, 8.0);
    let target = forearm_point_after(steps, 0.5);
    let mut sim = natural_human();
    throw_from_the_right(&mut sim, target, 1.0, 8.0);
    sim.step(3000).unwrap();
    let events = sim.take_ball_events();
    assert!(events.iter().all(|e| e.kind != "miss"), "{events:?}");
    let json = sim.take_ball_events_json();
    assert_eq!(json, "[]");
}

#[test]
fn events_serialise_as_plain_json_objects() {
    let mut sim = Simulation::new();
    sim.set_ball([2.0, 0.3, 2.0], [0.0, -1.0, 0.0], 0.1).unwrap();
    sim.step(300).unwrap();
    let json: serde_json::Value = serde_json::from_str(&sim.take_ball_events_json()).unwrap();
    let first = &json[0];
    assert_eq!(first["kind"], "contact");
    assert_eq!(first["segment"], "floor");
    assert_eq!(first["part"], "floor");
    assert_eq!(first["point"].as_array().unwrap().len(), 3);
    assert!(first["speed"].as_f64().unwrap() > 1.0 && first["time"].as_f64().unwrap() > 0.0);
}

#[test]
fn bad_cannon_arguments_are_rejected_naming_the_value() {
    let mut sim = Simulation::new();
    sim.set_ball([0.3, 1.2, 1.5], [0.0; 3], 0.1).unwrap();
    let (ball, cannon) = (*sim.ball(), *sim.cannon());
    for (speed, yaw, pitch, needle) in [
        (f64::NAN, 0.0, 0.0, "cannon speed must be a finite number of m/s in (0, 30], got NaN"),
        (-1.0, 0.0, 0.0, "-1"),
        (31.0, 0.0, 0.0, "31"),
        (5.0, 2.0, 0.0, "cannon yaw"),
        (5.0, f64::INFINITY, 0.0, "inf"),
        (5.0, 0.0, -1.5, "cannon pitch"),
    ] {
        let err = sim.fire_cannon(speed, yaw, pitch).unwrap_err().message;
        assert!(err.contains(needle), "{err:?} must contain {needle:?}");
    }
    let err = sim.aim_cannon_at([f64::NAN, 1.0, 0.0], 5.0).unwrap_err().message;
    assert!(err.contains("aim point[0]") && err.contains("NaN"), "{err}");
    let err = sim.aim_cannon_at([0.0, 1.0, -20.0], 3.0).unwrap_err().message;
    assert!(err.contains("[0.0, 1.0, -20.0]") && err.contains("3 m/s"), "{err}");
    assert!(sim.aim_cannon_at([0.0, 1.0, 0.0], 0.0).unwrap_err().message.contains("cannon speed"));
    assert_eq!((*sim.ball(), *sim.cannon()), (ball, cannon));
}

#[test]
fn a_ball_that_never_touches_the_body_leaves_its_physics_bit_identical() {
    let (mut plain, mut bouncing) = (Simulation::new(), Simulation::new());
    plain.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    bouncing.set_ball([1.5, 2.0, 2.5], [-0.5, 3.0, 0.2], 0.1).unwrap();
    plain.step(2000).unwrap();
    bouncing.step(2000).unwrap();
    assert_eq!(plain.state_digest(), bouncing.state_digest());
    assert!(bouncing.take_ball_events().iter().any(|e| e.part == "floor"));
}

#[test]
fn cannon_capsules_follow_the_aim_and_are_seen() {
    let mut sim = Simulation::new();
    let level = sim.cannon_capsules();
    assert_eq!(level.len(), 4);
    sim.fire_cannon(6.0, 0.2, 0.3).unwrap();
    let aimed = sim.cannon_capsules();
    assert_eq!(level[..3], aimed[..3]);
    let barrel = aimed[3];
    let axis = Vec3::new(barrel[3] - barrel[0], barrel[4] - barrel[1], barrel[5] - barrel[2]).normalize();
    let v = sim.ball().velocity.normalize();
    assert!((axis - v).norm() < 1e-12, "the barrel points along the shot");
    // The retina sees it: the ONV changes when the cannon is taken out of the scene.
    sim.set_ball([0.0; 3], [0.0; 3], 0.0).unwrap();
    let with = sim.onv("left").unwrap();
    sim.set_cannon_present(false);
    let without = sim.onv("left").unwrap();
    assert_ne!(with, without);
}

/// The cannon scene whose digest native and wasm must share (`tests/wasm.rs`): from the
/// natural pose, a 9 m/s shot at the right arm.
pub fn golden_ball_scene() -> Simulation {
    let mut sim = natural_human();
    let (yaw, pitch) = sim.aim_cannon_at([-0.2, 0.8, 0.0], 9.0).unwrap();
    sim.fire_cannon(9.0, yaw, pitch).unwrap();
    sim.step(1500).unwrap();
    sim
}

/// Body state digest and the ball's position bits, as one hex string.
pub fn ball_scene_digest(sim: &Simulation) -> String {
    let p = sim.ball().position;
    format!("{:016x} {:016x}{:016x}{:016x}", sim.state_digest(), p.x.to_bits(), p.y.to_bits(), p.z.to_bits())
}

#[test]
fn golden_ball_digest() {
    let mut sim = golden_ball_scene();
    let events = sim.take_ball_events();
    println!("golden ball scene: {:?}", events.iter().map(|e| (e.kind, e.segment.as_str(), e.time)).collect::<Vec<_>>());
    assert!(events.iter().any(|e| e.part.ends_with("_arm")), "the shot touches an arm: {events:?}");
    let golden = include_str!("golden_ball_digest.txt").trim();
    assert_eq!(ball_scene_digest(&sim), golden, "ball digest changed: ball–body physics is no longer bit-identical to the golden run");
}

#[test]
fn a_volley_at_the_body_stays_stable_and_every_shot_resolves() {
    let mut sim = Simulation::new();
    let targets = [[0.0, 1.0, 0.15], [0.0, 1.35, 0.1], [-0.25, 0.8, 0.1], [0.25, 0.8, 0.1], [0.1, 0.55, 0.45], [-0.1, 0.3, 0.5], [0.0, 0.6, 0.3]];
    let mut resolved = 0;
    for (k, target) in targets.iter().enumerate() {
        let speed = 6.0 + 1.5 * k as f64;
        let (yaw, pitch) = sim.aim_cannon_at(*target, speed).unwrap();
        sim.fire_cannon(speed, yaw, pitch).unwrap();
        let mut deepest = 0.0f64;
        for _ in 0..3100 {
            sim.step(1).unwrap();
            let p = sim.ball().position;
            assert!(p.iter().all(|x| x.is_finite()));
            for i in 0..sim.nv() {
                if sim.model().bodies[i].shape.is_some() {
                    let (a, b, r) = capsule(&sim, i);
                    let s = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
                    deepest = deepest.min((p - (a + (b - a) * s)).norm() - r - 0.1);
                }
            }
        }
        let events = sim.take_ball_events();
        let limb = events.iter().find(|e| e.part.ends_with("_arm") || e.part.ends_with("_leg"));
        let miss = events.iter().find(|e| e.kind == "miss");
        println!("shot {} at {target:?}, {speed} m/s: first limb contact {:?}, miss {:?}, deepest end-of-step overlap {:.2} mm",
            k + 1, limb.map(|e| &e.segment), miss.map(|e| e.reason), -1e3 * deepest);
        assert!(limb.is_some() != miss.is_some(), "shot {}: a hit or a miss, not both or neither: {events:?}", k + 1);
        assert!(deepest > -0.005, "shot {}: the ball sank {deepest} m into a segment", k + 1);
        resolved += 1;
    }
    assert_eq!(resolved, targets.len());
    assert!(sim.warnings().is_empty(), "{:?}", sim.warnings());
}
