//! A target followed (`path.shape.kind = follow`): the filter's exact derivatives and its
//! bounded acceleration, the configuration's checks, and the property the app relies on when a
//! hand moves the target: samples added after the runs' time apply live, and the runs then
//! match a replay of the finished configuration bit for bit.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::linalg::vector_from_slice;
use fuzzyarm_core::model::arm::ArmData;
use fuzzyarm_core::model::frames::point_jacobian;
use fuzzyarm_core::presets;
use fuzzyarm_core::sim::Simulation;
use fuzzyarm_core::trajectory::follow::{self, followed_at};
use fuzzyarm_core::trajectory::follow_path::resolve_follow;
use fuzzyarm_core::trajectory::{JointReference, PathShape, ToolPath, Waypoint};

const POSTURE: [f64; 3] = [0.3, 0.8, 0.6];

/// Samples every 0.1 s from `from`, each moved by `step(k)` (m), from time `t0`.
fn samples(from: [f64; 3], t0: f64, steps: &[[f64; 3]]) -> Vec<Waypoint> {
    let mut out = vec![Waypoint {
        time: t0,
        position: from,
    }];
    for (k, step) in steps.iter().enumerate() {
        let last = out[k].position;
        out.push(Waypoint {
            time: t0 + 0.1 * (k + 1) as f64,
            position: std::array::from_fn(|i| last[i] + step[i]),
        });
    }
    out
}

/// A fixed, irregular walk: steps of up to `most` m a sample in x and y.
fn walk(count: usize, most: f64) -> Vec<[f64; 3]> {
    let mut seed = 12345u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..count)
        .map(|_| {
            let (x, y) = (next(), next());
            let scale = most / x.hypot(y).max(1.0);
            [x * scale, y * scale, 0.0]
        })
        .collect()
}

#[test]
fn the_followed_point_has_exact_derivatives_and_bounded_acceleration() {
    let (w, speed) = (6.0, 0.5);
    let path = samples([0.0; 3], 0.0, &walk(60, speed * follow::STEP_TIME));
    let bound = follow::acceleration_bound(w, speed);
    let mut largest: f64 = 0.0;
    let h = 1e-6;
    for k in 1..8000 {
        let t = k as f64 * 1e-3 + 3.3e-4;
        let (before, at, after) = (
            followed_at(&path, w, t - h),
            followed_at(&path, w, t),
            followed_at(&path, w, t + h),
        );
        // Central differences within their truncation (h^2 |r'''| / 6 at most ~1e-10) and
        // rounding (1e-16 / h); away from a sample's time (the acceleration jumps there).
        let near_sample = path.iter().any(|s| (s.time - t).abs() < 2.0 * h);
        if !near_sample {
            let velocity = (after.position - before.position) / (2.0 * h);
            let acceleration = (after.velocity - before.velocity) / (2.0 * h);
            assert!((velocity - at.velocity).norm() < 1e-8, "r' at {t}");
            assert!((acceleration - at.acceleration).norm() < 1e-6, "r'' at {t}");
        }
        largest = largest.max(at.acceleration.norm());
    }
    assert!(
        largest <= bound,
        "|r''| reached {largest} m/s^2, above the bound {bound}"
    );
    // The bound is not idle: a straight run at full speed comes within a factor 3 of it.
    let straight = samples([0.0; 3], 0.0, &[[speed * follow::STEP_TIME, 0.0, 0.0]; 30]);
    let peak = (0..4000)
        .map(|k| {
            followed_at(&straight, w, k as f64 * 1e-3)
                .acceleration
                .norm()
        })
        .fold(0.0, f64::max);
    assert!(
        peak <= bound && peak > bound / 3.0,
        "{peak} against {bound}"
    );
    // It starts at rest on its first sample, and ends at rest on its last.
    let first = followed_at(&path, w, 0.0);
    assert_eq!(first.position, nalgebra::Vector3::from(path[0].position));
    let end = followed_at(&path, w, 6.0 + follow::SETTLING / w + 10.0);
    assert!((end.position - nalgebra::Vector3::from(path[60].position)).norm() < 1e-9);
}

/// The three-link arm (1, 0.8, 0.6 m) following a target from its tip at `POSTURE`, which it
/// starts at, at rest.
fn three_link_following(steps: &[[f64; 3]]) -> Config {
    let mut config = presets::load("three-link").unwrap();
    config.trajectory.clear();
    config.initial.q = POSTURE.to_vec();
    config.initial.dq = vec![0.0; 3];
    config.controllers = vec![ControllerKind::Proposed];
    let model = config.arm.model().unwrap();
    let at = model.body_point("link3", [0.6, 0.0, 0.0]).unwrap();
    let tip = point_jacobian(
        &model,
        &mut ArmData::new(&model),
        &vector_from_slice(&POSTURE),
        &at,
    )
    .position;
    config.path = Some(ToolPath {
        link: "link3".into(),
        point: [0.6, 0.0, 0.0],
        orientation: false,
        posture: POSTURE.to_vec(),
        shape: PathShape::Follow {
            samples: samples(tip, 0.0, steps),
            bandwidth: 6.0,
            speed: 0.5,
        },
    });
    config.validate().unwrap();
    config
}

fn shape_samples(config: &Config) -> Vec<Waypoint> {
    match &config.path.as_ref().unwrap().shape {
        PathShape::Follow { samples, .. } => samples.clone(),
        _ => unreachable!(),
    }
}

#[test]
fn samples_that_move_too_fast_or_back_in_time_are_refused_by_index() {
    let mut config = three_link_following(&[[0.03, 0.0, 0.0]; 3]);
    if let Some(ToolPath {
        shape: PathShape::Follow { samples, .. },
        ..
    }) = config.path.as_mut()
    {
        samples[2].position[0] += 0.1;
        samples[3].time = samples[2].time;
    }
    let errors = config.validate().unwrap_err().to_string();
    assert!(
        errors.contains("path.shape.samples[2].position"),
        "{errors}"
    );
    assert!(
        errors.contains("more than speed (0.5 m/s) allows"),
        "{errors}"
    );
    assert!(errors.contains("path.shape.samples[3].time"), "{errors}");
}

#[test]
fn samples_added_resolve_to_the_same_knots_before_them() {
    let steps = walk(40, 0.05);
    let whole = three_link_following(&steps);
    let early = three_link_following(&steps[..15]);
    let model = whole.arm.model().unwrap();
    let posture = vector_from_slice(&POSTURE);
    let full = resolve_follow(&model, whole.path.as_ref().unwrap(), &posture, None);
    let prefix = resolve_follow(&model, early.path.as_ref().unwrap(), &posture, None);
    let extended = resolve_follow(
        &model,
        whole.path.as_ref().unwrap(),
        &posture,
        Some(&prefix),
    );
    let (mut a, mut b) = (JointReference::default(), JointReference::default());
    for k in 0..7000 {
        let t = k as f64 * 9.7e-4;
        full.evaluate(t, &mut a);
        extended.evaluate(t, &mut b);
        assert_eq!(a, b, "at {t} s");
    }
    // At each knot q_d' is the rate the knots themselves move at, joints to spare included:
    // a central difference over the knots either side agrees to h^2 |q'''| / 6 (h = 10 ms,
    // |q'''| some 20 rad/s^3 between samples here: 3e-4 rad/s), away from a sample's time,
    // where q'' jumps. (J# r' alone misses the drift toward the posture, by 5e-3 rad/s here.)
    let samples = shape_samples(&whole);
    let knot = |k: usize, out: &mut JointReference| full.evaluate(k as f64 * 0.01, out);
    let (mut before, mut after) = (JointReference::default(), JointReference::default());
    let mut checked = 0;
    for k in 1..400 {
        let t = k as f64 * 0.01;
        if samples.iter().any(|s| (s.time - t).abs() < 0.015) {
            continue;
        }
        knot(k - 1, &mut before);
        knot(k + 1, &mut after);
        knot(k, &mut a);
        for j in 0..3 {
            let rate = (after.position[j] - before.position[j]) / 0.02;
            assert!(
                (rate - a.velocity[j]).abs() < 1e-3,
                "knot {k}, joint {j}: {rate} against {}",
                a.velocity[j]
            );
        }
        checked += 1;
    }
    assert!(checked > 200, "{checked} knots checked");
    // And q_d' is q_d's derivative, q_d'' bounded.
    let h = 1e-7;
    for k in 1..500 {
        let t = k as f64 * 0.0123 + 0.0031;
        let (mut before, mut after) = (JointReference::default(), JointReference::default());
        full.evaluate(t - h, &mut before);
        full.evaluate(t + h, &mut after);
        full.evaluate(t, &mut a);
        for j in 0..3 {
            let slope = (after.position[j] - before.position[j]) / (2.0 * h);
            assert!((slope - a.velocity[j]).abs() < 1e-6, "q_d'[{j}] at {t}");
        }
    }
}

#[test]
fn a_target_moved_on_live_matches_its_replay_bit_for_bit() {
    let steps = walk(30, 0.05);
    let final_config = three_link_following(&steps);
    let all = shape_samples(&final_config);
    let with = |count: usize| {
        let mut config = final_config.clone();
        if let Some(ToolPath {
            shape: PathShape::Follow { samples, .. },
            ..
        }) = config.path.as_mut()
        {
            *samples = all[..count].to_vec();
        }
        config
    };
    // Live: each sample added while the run stands before its time.
    let mut live = Simulation::new(&with(1), ControllerKind::Proposed).unwrap();
    for count in 2..=all.len() {
        let due = all[count - 1].time;
        while live.time() + 1e-9 < due - 0.02 {
            live.step(1).unwrap();
        }
        let restarted = live.update_config(&with(count)).unwrap();
        assert!(!restarted, "sample {count} restarted the run");
    }
    while live.time() < 4.5 {
        live.step(1).unwrap();
    }
    let mut replay = Simulation::new(&final_config, ControllerKind::Proposed).unwrap();
    while replay.time() < live.time() {
        replay.step(1).unwrap();
    }
    assert_eq!(replay.time(), live.time());
    assert_eq!(
        replay.state().q,
        live.state().q,
        "q after {} s",
        live.time()
    );
    assert_eq!(replay.state().dq, live.state().dq);
}
