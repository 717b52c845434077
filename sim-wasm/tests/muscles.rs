//! The muscle system: the default set's counts and symmetry, moment arms against central
//! finite differences of muscle length, the Hill curves against their equations, the
//! validation of malformed muscle files (each check names the muscle and the field), the anatomical actions of key muscles, and the
//! passive head drop with all activations at zero.

mod common;

use common::Rng;
use homunculus_sim::muscle::hill::{HillParameters, KC};
use homunculus_sim::muscle::{reflex, DEFAULT_MUSCLES_JSON};
use homunculus_sim::Simulation;

fn sim_at_random_pose(seed: u64) -> Simulation {
    let mut sim = Simulation::new();
    let n = sim.nv();
    let q = Rng(seed).vector(n, -0.6, 0.6);
    sim.set_q(&q).unwrap();
    sim
}

#[test]
fn group_counts_are_exact_and_sides_mirror() {
    let sim = Simulation::new();
    let groups = sim.muscle_groups();
    let counts: Vec<(&str, usize)> = groups.iter().map(|(g, idx)| (*g, idx.len())).collect();
    assert_eq!(counts, vec![("neck", 216), ("left_arm", 29), ("right_arm", 29), ("left_leg", 39), ("right_leg", 39)]);
    let m = sim.muscles();
    assert_eq!(m.len(), 352);
    for (i, d) in m.defs.iter().enumerate().filter(|(_, d)| d.name.starts_with("left_")) {
        let twin = format!("right_{}", &d.name[5..]);
        let j = m.defs.iter().position(|e| e.name == twin).unwrap_or_else(|| panic!("{} has no mirror", d.name));
        let e = &m.defs[j];
        assert_eq!(d.strength, e.strength, "{}", d.name);
        assert_eq!(d.path.len(), e.path.len(), "{}", d.name);
        for (p, r) in d.path.iter().zip(&e.path) {
            assert_eq!((p.point.x, p.point.y, p.point.z), (-r.point.x, r.point.y, r.point.z), "{} point", d.name);
        }
        assert!((m.params[i].rest_length - m.params[j].rest_length).abs() < 1e-12, "{} rest length", d.name);
    }
}

#[test]
fn moment_arms_match_finite_differences_of_length() {
    let h = 1e-6;
    for seed in 0..5 {
        let mut sim = sim_at_random_pose(seed);
        let n = sim.nv();
        let q = sim.q().to_vec();
        let p = sim.moment_arms();
        let m = sim.muscles().len();
        let mut fd = vec![0.0; m * n];
        for j in 0..n {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[j] += h;
            qm[j] -= h;
            sim.set_q(&qp).unwrap();
            let lp = sim.muscle_lengths();
            sim.set_q(&qm).unwrap();
            let lm = sim.muscle_lengths();
            for i in 0..m {
                fd[i * n + j] = -(lp[i] - lm[i]) / (2.0 * h);
            }
        }
        for i in 0..m {
            let row = &p[i * n..(i + 1) * n];
            let scale = row.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for j in 0..n {
                let err = (row[j] - fd[i * n + j]).abs();
                assert!(err <= 1e-6 * scale.max(1e-3), "muscle {} joint {}: {} vs {}", sim.muscle_names()[i], sim.joint_names()[j], row[j], fd[i * n + j]);
            }
        }
    }
}

#[test]
fn hill_curves_match_the_equations() {
    let p = HillParameters::new(0.2, 3.0);
    assert_eq!(p.lm, 0.1);
    assert_eq!(p.vm, 0.2);
    for k in 0..50 {
        let l = 0.05 + 0.006 * k as f64;
        let e = (l - 0.2) / 0.2;
        let expected_passive = (p.ks * (libm_exp(KC * e) - 1.0)).max(0.0);
        assert!((p.passive(l, 0.0) - expected_passive).abs() < 1e-12);
        if l <= 0.2 {
            assert_eq!(p.passive(l, 0.0), 0.0, "no passive force below rest length");
        }
        assert_eq!(p.force_length(l), (p.kmax * (l - 0.1)).max(0.0));
        for v in [-0.5, -0.2, -0.1, 0.0, 0.3] {
            let fv = (1.0 + f64::min(v, 0.0) / 0.2).max(0.0);
            assert_eq!(p.force_velocity(v), fv);
            assert!((p.contractile(0.7, l, v) - 0.7 * p.force_length(l) * fv).abs() < 1e-12);
        }
    }
    // The total tension's derivatives (for the implicit step) match finite differences.
    let (l, v, a) = (0.23, -0.05, 0.4);
    let (_, dl, dv) = p.tension(a, l, v);
    let h = 1e-7;
    let fd_l = (p.tension(a, l + h, v).0 - p.tension(a, l - h, v).0) / (2.0 * h);
    let fd_v = (p.tension(a, l, v + h).0 - p.tension(a, l, v - h).0) / (2.0 * h);
    assert!((dl - fd_l).abs() < 1e-5 * dl.abs() && (dv - fd_v).abs() < 1e-5 * dv.abs());
}

fn libm_exp(x: f64) -> f64 {
    x.exp()
}

#[test]
fn activations_are_clipped_and_nan_rejected() {
    let mut sim = Simulation::new();
    let n = sim.muscles().len();
    let mut a = vec![0.5; n];
    a[0] = 1.7;
    a[1] = -0.3;
    sim.set_activations(&a).unwrap();
    assert_eq!((sim.activations()[0], sim.activations()[1], sim.activations()[2]), (1.0, 0.0, 0.5));
    a[5] = f64::NAN;
    let err = sim.set_activations(&a).unwrap_err();
    assert!(err.message.contains("activations[5]") && err.message.contains("NaN"), "{}", err.message);
    assert!(sim.set_activations(&a[..3]).unwrap_err().message.contains('3'));
    assert_eq!(sim.activations()[5], 0.5, "the previous activations are kept");
    // The reflex output is clipped too (eq. 3.8).
    assert_eq!(reflex::activation(0.9, 1.0, 0.5, 0.0, 0.0, 0.0), 1.0);
    assert_eq!(reflex::activation(0.1, 1.0, -0.5, -10.0, 0.0, 0.0), 0.0);
}

#[test]
fn malformed_muscle_files_name_the_muscle_and_field() {
    let mut sim = Simulation::new();
    let before = sim.muscle_names();
    let cases: [(&str, &str, &[&str]); 5] = [
        ("\"body\": \"left_upper_arm\"", "\"body\": \"left_humerus\"", &["left_humerus", "body"]),
        ("\"strength\": 8.0", "\"strength\": -8.0", &["strength", "-8"]),
        ("\"group\": \"neck\"", "\"group\": \"tail\"", &["group", "tail"]),
        ("\"version\": 1", "\"version\": 9", &["version", "9"]),
        ("\"name\": \"left_longus_colli_torso_c7\"", "\"name\": \"left_longus_colli_torso_c7\", \"rest_length\": \"long\"", &["left_longus_colli_torso_c7", "rest_length"]),
    ];
    for (from, to, needles) in cases {
        assert!(DEFAULT_MUSCLES_JSON.contains(from), "fixture {from}");
        let bad = DEFAULT_MUSCLES_JSON.replacen(from, to, 1);
        let err = sim.load_muscles(&bad).unwrap_err();
        for needle in needles {
            assert!(err.message.contains(needle), "{:?} should name {needle}", err.message);
        }
        assert_eq!(sim.muscle_names(), before, "a rejected file keeps the current set");
    }
    assert!(sim.load_muscles("{not json").unwrap_err().message.contains("JSON"));
}

/// The default set with `edit` applied to its parsed JSON.
fn edited_muscles(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut doc: serde_json::Value = serde_json::from_str(DEFAULT_MUSCLES_JSON).unwrap();
    edit(&mut doc);
    doc.to_string()
}

#[test]
fn muscle_files_with_a_repeated_name_a_short_path_a_wrong_format_a_bad_rest_length_no_muscles_or_coincident_points_are_refused() {
    let mut sim = Simulation::new();
    let before = sim.muscle_names();
    let first = before[0].clone();
    let cases: Vec<(String, Vec<String>)> = vec![
        (edited_muscles(|d| d["muscles"][1]["name"] = d["muscles"][0]["name"].clone()), vec![first.clone(), "earlier muscle".into()]),
        (
            edited_muscles(|d| {
                let path = d["muscles"][0]["path"].as_array_mut().unwrap();
                path.truncate(1);
            }),
            vec![first.clone(), "at least 2 points".into(), "got 1".into()],
        ),
        (edited_muscles(|d| d["format"] = "homunculus-muscles-v0".into()), vec!["format".into(), "homunculus-muscles-v0".into()]),
        (edited_muscles(|d| d["muscles"][0]["rest_length"] = 0.0.into()), vec![first.clone(), "rest_length".into(), "positive".into()]),
        (edited_muscles(|d| d["muscles"][0]["rest_length"] = (-0.1).into()), vec![first.clone(), "rest_length".into(), "-0.1".into()]),
        (edited_muscles(|d| d["muscles"] = serde_json::Value::Null), vec!["'muscles' must be a list".into()]),
        (edited_muscles(|d| d["muscles"] = serde_json::json!([])), vec!["'muscles' is empty".into()]),
        (
            edited_muscles(|d| {
                let path = d["muscles"][0]["path"].as_array_mut().unwrap();
                let origin = path[0].clone();
                path.insert(1, origin);
            }),
            vec![first.clone(), "points 0 and 1 coincide".into()],
        ),
        // A rest length too short for its path, given or derived, and a point far off its body.
        (edited_muscles(|d| d["muscles"][0]["rest_length"] = 1e-12.into()), vec![first.clone(), "rest_length".into(), "at least 0.001 m".into()]),
        (
            edited_muscles(|d| {
                d["muscles"][0]["rest_length"] = 0.001.into();
            }),
            vec![first.clone(), "rest_length".into(), "rest lengths at the natural pose".into()],
        ),
        (edited_muscles(|d| d["muscles"][0]["path"][0]["point"][1] = 4e243.into()), vec![first.clone(), "path[0].point[1]".into(), "within ±10 m".into()]),
        (
            edited_muscles(|d| {
                // From c7's parent to c7 through c7's joint centre: length 0 at every pose.
                let model = sim.model();
                let c7 = model.bodies.iter().position(|b| b.name == "c7").unwrap();
                let parent = model.bodies[c7].parent.map_or("torso".to_string(), |p| model.bodies[p].name.clone());
                let o = model.bodies[c7].placement.inv_apply_point(&homunculus_sim::spatial::Vec3::zeros());
                d["muscles"][0]["path"] = serde_json::json!([{"body": parent, "point": [o.x, o.y, o.z]}, {"body": "c7", "point": [0.0, 0.0, 0.0]}]);
            }),
            vec![first.clone(), "path".into(), "give a rest_length".into()],
        ),
    ];
    for (k, (text, needles)) in cases.into_iter().enumerate() {
        let err = sim.load_muscles(&text).err().unwrap_or_else(|| panic!("case {k} (naming {needles:?}) was accepted"));
        for needle in &needles {
            assert!(err.message.contains(needle.as_str()), "{:?} should name {needle}", err.message);
        }
        assert_eq!(sim.muscle_names(), before, "a rejected file keeps the current set");
    }
}

#[test]
fn key_muscles_act_as_anatomy_says() {
    let mut sim = Simulation::new();
    let natural = sim.natural_q().to_vec();
    sim.set_q(&natural).unwrap();
    let names = sim.muscle_names();
    let joints = sim.joint_names();
    let n = sim.nv();
    let p = sim.moment_arms();
    let arm = |m: &str, j: &str| p[names.iter().position(|x| x == m).unwrap() * n + joints.iter().position(|x| x == j).unwrap()];
    for side in ["left", "right"] {
        let s = |x: &str| format!("{side}_{x}");
        assert!(arm(&s("biceps_long_head"), &s("elbow_flexion")) > 0.01);
        assert!(arm(&s("brachialis"), &s("elbow_flexion")) > 0.01);
        assert!(arm(&s("triceps_lateral_head"), &s("elbow_flexion")) < -0.01);
        assert!(arm(&s("deltoid_middle"), &s("shoulder_abduction")) > 0.01);
        assert!(arm(&s("pronator_quadratus"), &s("forearm_pronation")) > 0.005);
        assert!(arm(&s("supinator"), &s("forearm_pronation")) < -0.005);
        assert!(arm(&s("vastus_lateralis"), &s("knee_flexion")) < -0.01);
        assert!(arm(&s("biceps_femoris_short_head"), &s("knee_flexion")) > 0.01);
        assert!(arm(&s("soleus"), &s("ankle_dorsiflexion")) < -0.02);
        assert!(arm(&s("tibialis_anterior"), &s("ankle_dorsiflexion")) > 0.02);
        assert!(arm(&s("psoas_major"), &s("hip_flexion")) > 0.02);
        assert!(arm(&s("gluteus_maximus_inferior"), &s("hip_flexion")) < -0.02);
        assert!(arm(&s("semispinalis_capitis_t1"), "skull_flexion") < -0.02, "neck extensor");
        assert!(arm(&s("sternocleidomastoid_sternal_mastoid"), "c7_flexion") > 0.02, "neck flexor");
    }
    assert!(arm("left_scalenus_medius_c4", "c7_lateral_bending") > 0.0 && arm("right_scalenus_medius_c4", "c7_lateral_bending") < 0.0);
}

#[test]
fn head_drops_with_all_activations_zero() {
    let mut sim = Simulation::new();
    let skull = sim.model().bodies.iter().position(|b| b.name == "skull").unwrap();
    let mut poses = vec![0.0; 7 * sim.nv()];
    let mut max_pitch: f64 = 0.0;
    for _ in 0..100 {
        sim.step(10).unwrap();
        sim.body_poses(&mut poses);
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(poses[7 * skull + 6], poses[7 * skull + 3], poses[7 * skull + 4], poses[7 * skull + 5]));
        let forward = q * nalgebra::Vector3::z();
        max_pitch = max_pitch.max(forward.y.abs().atan2(forward.z).to_degrees());
    }
    assert!(max_pitch > 20.0, "the head pitched only {max_pitch:.1}° in 1 s");
    assert!(sim.warnings().is_empty());
}

fn head_pitch_deg(sim: &mut Simulation) -> f64 {
    let skull = sim.model().bodies.iter().position(|b| b.name == "skull").unwrap();
    let mut poses = vec![0.0; 7 * sim.nv()];
    sim.body_poses(&mut poses);
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(poses[7 * skull + 6], poses[7 * skull + 3], poses[7 * skull + 4], poses[7 * skull + 5]));
    let f = q * nalgebra::Vector3::z();
    (-f.y).atan2(f.z).to_degrees()
}

#[test]
fn holding_pattern_keeps_the_head_up_and_deactivation_drops_it() {
    let mut sim = Simulation::new();
    let residual = sim.hold_pose("neck").unwrap();
    assert!(residual < 1e-3, "holding pattern leaves {residual} N·m unbalanced");
    let neck = sim.muscle_group("neck").unwrap();
    assert!(neck.iter().all(|&i| (0.0..=1.0).contains(&sim.activations()[i])));
    sim.step(2000).unwrap();
    assert!(head_pitch_deg(&mut sim).abs() < 2.0, "held head pitched {}", head_pitch_deg(&mut sim));
    sim.set_group_active("neck", false).unwrap();
    let mut dropped: f64 = 0.0;
    for _ in 0..50 {
        sim.step(20).unwrap();
        dropped = dropped.max(head_pitch_deg(&mut sim).abs());
    }
    assert!(dropped > 20.0, "head dropped only {dropped:.1}°");
    sim.set_group_active("neck", true).unwrap();
    sim.step(1500).unwrap();
    assert!(head_pitch_deg(&mut sim).abs() < 3.0, "reactivated head at {}°", head_pitch_deg(&mut sim));
    assert!(sim.warnings().is_empty());
    assert!(sim.set_group_active("tail", false).unwrap_err().message.contains("'tail'"));
}
