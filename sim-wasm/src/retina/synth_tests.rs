//! Tests of the perception training data (retina/synth.rs): labels that foveate the ball or
//! point from each end effector to it, the shares the constants promise, the postures, and
//! samples reproducible by index.

use super::*;

#[test]
fn foveation_labels_foveate_the_ball() {
    let sim = Simulation::new();
    let data = sim.synth_perception(PerceptionTask::Foveation, 0, 8, 3, 1, false).unwrap();
    assert_eq!(data.onv[0].len(), 8 * data.onv_len);
    assert_eq!(data.labels.len(), 8 * 4);
    // Turning each eye to where its label says the ball lies centres the ball: re-create the
    // last sample with a ball and turn the eyes.
    let mut s = sim.clone();
    let k = (0..8).rev().find(|&k| data.labels[4 * k..4 * k + 4].iter().any(|&l| l != 0.0)).expect("a sample with a ball");
    s.reset();
    let mut rng = sample_rng(3, k as u64);
    let label = s.draw_perception_scene(PerceptionTask::Foveation, &mut rng).unwrap();
    for (i, l) in label.iter().enumerate() {
        assert!((*l as f32 - data.labels[k * 4 + i]).abs() < 1e-6);
    }
    assert!(s.ball().radius > 0.0);
    let ball = Vec3::from(s.ball().position);
    for eye in 0..2 {
        let (t, p) = s.vision.eyes[eye].target_after(label[2 * eye], label[2 * eye + 1]);
        s.vision.eyes[eye].set_angles(t, p).unwrap();
        let name = if eye == 0 { "left" } else { "right" };
        let (pupil, gaze) = (Vec3::from(s.pupil(name).unwrap()), Vec3::from(s.gaze(name).unwrap()));
        let to_ball = (ball - pupil).normalize();
        assert!(gaze.dot(&to_ball) > (1e-6f64).cos(), "eye {eye}: gaze misses the ball by {} rad", gaze.dot(&to_ball).acos());
    }
}

#[test]
fn a_tenth_of_the_foveation_scenes_have_no_ball_and_ask_for_no_movement() {
    let sim = Simulation::new();
    let n = 200;
    let data = sim.synth_perception(PerceptionTask::Foveation, 0, n, 4, 2, false).unwrap();
    let empty: Vec<usize> = (0..n).filter(|&k| data.labels[4 * k..4 * k + 4].iter().all(|&l| l == 0.0)).collect();
    assert!((8..=35).contains(&empty.len()), "{} of {n} scenes without a ball", empty.len());
    for k in empty.into_iter().take(3) {
        let mut s = sim.clone();
        s.reset();
        s.draw_perception_scene(PerceptionTask::Foveation, &mut sample_rng(4, k as u64)).unwrap();
        assert_eq!(s.ball().radius, 0.0, "sample {k}");
    }
}

#[test]
fn a_share_of_the_foveation_balls_is_within_reach() {
    // Distance from the eyes' midpoint of each scene's ball: the near share at
    // NEAR_BALL_DISTANCE, the rest at BALL_DISTANCE.
    let (n, mut near, mut balls) = (400, 0, 0);
    let mut s = Simulation::new();
    for k in 0..n {
        s.reset();
        s.draw_perception_scene(PerceptionTask::Foveation, &mut sample_rng(6, k)).unwrap();
        if s.ball().radius == 0.0 {
            continue;
        }
        let (_, centers) = s.head_frame();
        let d = (Vec3::from(s.ball().position) - (centers[0] + centers[1]) * 0.5).norm();
        assert!((NEAR_BALL_DISTANCE.0 - 1e-9..=BALL_DISTANCE.1 + 1e-9).contains(&d), "sample {k}: ball {d} m away");
        balls += 1;
        near += (d < NEAR_BALL_DISTANCE.1) as usize;
    }
    let share = near as f64 / balls as f64;
    assert!((share - NEAR_BALL_SHARE).abs() < 0.06, "{near} of {balls} balls within {} m", NEAR_BALL_DISTANCE.1);
}

#[test]
fn a_share_of_the_foveation_balls_lies_near_the_gaze() {
    // The labels' angle: the near-gaze share within FOVEATION_NEAR_GAZE_DEG, plus the
    // rest's balls that fall there (15/65 of them); none beyond the widest angle by more
    // than the vergence (the labels are per eye, the draw around the shared gaze).
    let data = Simulation::new().synth_perception(PerceptionTask::Foveation, 0, 400, 12, 2, false).unwrap();
    let angles: Vec<f64> = data.labels.chunks(2).map(|l| (l[0] as f64).hypot(l[1] as f64).to_degrees()).filter(|&a| a > 0.0).collect();
    let near = angles.iter().filter(|&&a| a < FOVEATION_NEAR_GAZE_DEG).count() as f64 / angles.len() as f64;
    let expected = FOVEATION_NEAR_GAZE_SHARE + (1.0 - FOVEATION_NEAR_GAZE_SHARE) * FOVEATION_NEAR_GAZE_DEG / FOVEATION_ECCENTRICITY_DEG;
    assert!((near - expected).abs() < 0.08, "{near} of the balls within {FOVEATION_NEAR_GAZE_DEG}°, expected about {expected}");
    let widest = angles.iter().cloned().fold(0.0, f64::max);
    assert!(widest < FOVEATION_ECCENTRICITY_DEG + 2.0 * VERGENCE_DEG + 5.0, "a ball {widest}° off");
}

#[test]
fn a_share_of_the_limb_balls_is_on_the_cannons_way_beyond_reach() {
    let inside = |b: &[(f64, f64); 3], p: &[f64; 3]| b.iter().zip(p).all(|(&(lo, hi), &v)| (lo..=hi).contains(&v));
    let (n, mut far) = (400, 0);
    let mut s = Simulation::new();
    for k in 0..n {
        s.reset();
        s.draw_perception_scene(PerceptionTask::Limbs, &mut sample_rng(8, k)).unwrap();
        let p: [f64; 3] = s.ball().position.into();
        let is_far = p[2] > LIMB_BALL_BOX[2].1;
        assert!(inside(if is_far { &LIMB_FAR_BALL_BOX } else { &LIMB_BALL_BOX }, &p), "sample {k}: ball at {p:?}");
        far += is_far as usize;
    }
    // A far draw whose ball is hidden is drawn again, so the share can fall a little short.
    let share = far as f64 / n as f64;
    assert!((LIMB_FAR_BALL_SHARE - 0.07..LIMB_FAR_BALL_SHARE + 0.05).contains(&share), "{far} of {n} balls beyond {} m", LIMB_BALL_BOX[2].1);
}

#[test]
fn any_range_of_samples_is_reproducible() {
    let sim = Simulation::new();
    let all = sim.synth_perception(PerceptionTask::Limbs, 0, 6, 9, 2, false).unwrap();
    let tail = sim.synth_perception(PerceptionTask::Limbs, 4, 2, 9, 1, false).unwrap();
    assert_eq!(&all.labels[4 * 12..], &tail.labels[..]);
    assert_eq!(&all.onv[1][4 * all.onv_len..], &tail.onv[1][..]);
    // The ball is in view: some photoreceptors see its colour.
    assert!(all.onv[0].iter().any(|&v| v > 0));
}

#[test]
fn limb_samples_carry_the_eye_angles_and_joint_angles_they_were_rendered_at() {
    let sim = Simulation::new();
    let data = sim.synth_perception(PerceptionTask::Limbs, 0, 3, 9, 1, false).unwrap();
    assert_eq!(data.posture_dim, 4 + sim.nv());
    assert_eq!(data.posture.len(), 3 * data.posture_dim);
    let foveation = sim.synth_perception(PerceptionTask::Foveation, 0, 2, 9, 1, false).unwrap();
    assert!(foveation.posture.is_empty() && foveation.posture_dim == 0);
    let mut s = sim.clone();
    for k in 0..3 {
        s.reset();
        s.draw_perception_scene(PerceptionTask::Limbs, &mut sample_rng(9, k as u64)).unwrap();
        let row = &data.posture[k * data.posture_dim..(k + 1) * data.posture_dim];
        let (tl, pl) = s.eye_angles("left").unwrap();
        let (tr, pr) = s.eye_angles("right").unwrap();
        for (i, want) in [tl, pl, tr, pr].into_iter().chain(s.q.iter().copied()).enumerate() {
            assert_eq!(row[i], want as f32, "sample {k}, posture[{i}]");
        }
        // The eyes foveate the ball, each on its own line: they are not parallel.
        assert!((tl - tr).abs() > 1e-4, "sample {k}: θ_L = θ_R = {tl}");
    }
}

#[test]
fn limb_labels_point_from_the_end_effector_to_the_ball() {
    let mut s = Simulation::new();
    let mut rng = sample_rng(1, 0);
    let label = s.draw_perception_scene(PerceptionTask::Limbs, &mut rng).unwrap();
    let (head, _) = s.head_frame();
    let ball = Vec3::from(s.ball().position);
    for (k, limb) in LIMBS.iter().enumerate() {
        let world = head * Vec3::new(label[3 * k], label[3 * k + 1], label[3 * k + 2]);
        let p = Vec3::from(s.end_effector(limb).unwrap());
        assert!((p + world - ball).norm() < 1e-12);
    }
}

#[test]
fn perception_scenes_hold_limbs_at_rest_on_the_way_and_at_random_poses_in_their_shares() {
    // Per arm, the largest joint deviation from the natural posture, over 300 scenes of
    // each task: within 3σ of the rest jitter = at rest. That share is the rest share plus
    // the few reaches barely begun (a random pose's angles lie up to 110° from rest), and
    // the other postures reach across the comfortable ranges (≥ 60° somewhere). (The legs'
    // ranges lie within 50° of rest, so their postures are not told apart this way.)
    for task in [PerceptionTask::Foveation, PerceptionTask::Limbs] {
        let (n, mut at_rest, mut far) = (300, 0, 0);
        let mut s = Simulation::new();
        for k in 0..n {
            s.reset();
            s.draw_perception_scene(task, &mut sample_rng(5, k)).unwrap();
            for limb in ["left_arm", "right_arm"] {
                let joints = s.group_joints(limb).unwrap();
                let deviation = joints.iter().map(|&j| (s.q[j] - s.natural_q[j]).abs()).fold(0.0, f64::max).to_degrees();
                at_rest += (deviation < 3.0 * REST_JITTER_DEG) as usize;
                far += (deviation > 60.0) as usize;
            }
        }
        let share = at_rest as f64 / (2 * n) as f64;
        let rest = LIMB_POSTURE_SHARES.0;
        assert!((rest - 0.03..rest + 0.1).contains(&share), "{task:?}: {share} of the arms at rest");
        assert!(far as f64 / (2 * n) as f64 > 0.3, "{task:?}: {far} limbs far from rest");
    }
}
