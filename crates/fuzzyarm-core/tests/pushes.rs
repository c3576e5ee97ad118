//! Pushes on the arm (`plant.pushes`): the Jacobian of a point on a link against Pinocchio and
//! against the planar arm's own kinematics, a push entering the true disturbance as `-J' F`,
//! the observer meeting it, and what a configuration may say of a push.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::{ArmParameters, Config};
use fuzzyarm_core::linalg::{JointVector, vector_from_slice};
use fuzzyarm_core::model::arm::{self, ArmData, ArmModel};
use fuzzyarm_core::model::frames::point_jacobian;
use fuzzyarm_core::model::planar;
use fuzzyarm_core::model::{PlantParameters, Push};
use fuzzyarm_core::sim::{self, JointSignal, ScalarSignal, Signal};
use fuzzyarm_core::{ControllerKind, presets};
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
#[allow(non_snake_case)]
struct PointFixture {
    q: Vec<f64>,
    link: String,
    point: [f64; 3],
    position: [f64; 3],
    J: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct PointsFixture {
    urdf: String,
    locked_joints: BTreeMap<String, f64>,
    points: Vec<PointFixture>,
}

/// The fixture `file` of tests/fixtures (scripts/pinocchio_fixtures.py writes them).
fn fixture<T: serde::de::DeserializeOwned>(file: &str) -> T {
    let path = format!("{}/tests/fixtures/{file}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The bound of the dynamics' comparison: relative to the largest entry compared.
const RELATIVE: f64 = 1e-10;

fn check_points_against_pinocchio(file: &str) {
    let fixture: PointsFixture = fixture(file);
    let model = ArmParameters::urdf(fixture.urdf.clone(), fixture.locked_joints.clone())
        .model()
        .unwrap();
    let mut data = ArmData::new(&model);
    let n = model.dof();
    assert_eq!(fixture.points.len(), 200, "100 states, two links each");
    for (k, expected) in fixture.points.iter().enumerate() {
        let what = format!("{file} point {k} on '{}'", expected.link);
        let at = model
            .body_point(&expected.link, expected.point)
            .unwrap_or_else(|| panic!("{what}: the link is one of the arm's"));
        let got = point_jacobian(&model, &mut data, &vector_from_slice(&expected.q), &at);
        let scale = expected
            .J
            .iter()
            .flatten()
            .chain(&expected.position)
            .fold(1e-300_f64, |m, v| m.max(v.abs()));
        for axis in 0..3 {
            let position = got.position[axis];
            assert!(
                (position - expected.position[axis]).abs() <= RELATIVE * scale,
                "{what}: position[{axis}] {position:e} vs Pinocchio {:e}",
                expected.position[axis]
            );
            assert_eq!(expected.J[axis].len(), n);
            for j in 0..n {
                let (g, e) = (got.rows[axis][j], expected.J[axis][j]);
                assert!(
                    (g - e).abs() <= RELATIVE * scale,
                    "{what}: J[{axis}][{j}] {g:.17e} vs Pinocchio {e:.17e}"
                );
            }
        }
    }
}

#[test]
fn a_point_s_jacobian_on_the_ur5_matches_pinocchio() {
    check_points_against_pinocchio("pinocchio_points_ur5.json");
}

#[test]
fn a_point_s_jacobian_on_the_panda_matches_pinocchio() {
    check_points_against_pinocchio("pinocchio_points_panda.json");
}

/// Every link of the UR5 is a link a push may name, the fixed tool frame too, and a point on
/// the base does not move.
#[test]
fn a_urdf_s_links_are_named_as_in_the_urdf_fixed_ones_included() {
    let model = presets::load("ur5").unwrap().arm.model().unwrap();
    let names: Vec<String> = model.link_frames().into_iter().map(|f| f.name).collect();
    for link in [
        "base_link",
        "shoulder_link",
        "wrist_3_link",
        "ee_link",
        "tool0",
    ] {
        assert!(names.iter().any(|n| n == link), "{link} in {names:?}");
    }
    let base = model.body_point("base_link", [0.1, 0.2, 0.3]).unwrap();
    assert_eq!(base.body, None);
    let mut data = ArmData::new(&model);
    let still = point_jacobian(&model, &mut data, &vector_from_slice(&[0.3; 6]), &base);
    assert_eq!(still.position, [0.1, 0.2, 0.3]);
    assert!(still.rows.iter().flatten().all(|&v| v == 0.0));
}

/// The planar arm's Jacobian is the derivative of its point's position (central differences
/// of step h err by about h^2 |p'''| / 6, under 1e-9 here), and a link's point at its length
/// is the next joint.
#[test]
fn a_planar_point_s_jacobian_is_the_derivative_of_its_position() {
    let model = presets::load("three-link").unwrap().arm.model().unwrap();
    let ArmModel::Planar(arm) = &model else {
        panic!("three-link is planar");
    };
    let q = vector_from_slice(&[0.4, -1.1, 0.7]);
    let h = 1e-5;
    for body in 0..3 {
        let point = [0.3, -0.2, 0.0];
        let (_, rows) = planar::point_jacobian(arm, &q, body, point);
        for j in 0..3 {
            let mut plus = q;
            let mut minus = q;
            plus[j] += h;
            minus[j] -= h;
            let (p, _) = planar::point_jacobian(arm, &plus, body, point);
            let (m, _) = planar::point_jacobian(arm, &minus, body, point);
            for axis in 0..2 {
                let slope = (p[axis] - m[axis]) / (2.0 * h);
                assert!(
                    (slope - rows[axis][j]).abs() < 1e-9,
                    "link {} joint {j} axis {axis}: {slope} vs {}",
                    body + 1,
                    rows[axis][j]
                );
            }
            assert_eq!(rows[2][j], 0.0);
        }
        let length = arm.links()[body].length;
        let (tip, _) = planar::point_jacobian(arm, &q, body, [length, 0.0, 0.0]);
        let joints = planar::joint_positions(arm, &q);
        for axis in 0..2 {
            assert!((tip[axis] - joints[body + 1][axis]).abs() < 1e-12);
        }
    }
}

/// The planar arm held at a pose, friction off, the plant its nominal model, `beta` the
/// observer's gain, and a constant push on link 2 from 1 s to 5 s.
fn held_arm_pushed(beta: f64) -> (Config, Push) {
    let push = Push {
        link: "link2".into(),
        point: [0.6, 0.05, 0.0],
        force: [20.0, -15.0, 0.0],
        from: 1.0,
        to: 5.0,
    };
    let mut config = presets::load("paper-nominal").unwrap();
    for (joint, offset) in config.trajectory.iter_mut().zip([0.3, 0.5]) {
        *joint = fuzzyarm_core::trajectory::JointTrajectory::Sine {
            amplitude: 0.0,
            angular_frequency: 0.0,
            phase: 0.0,
            offset,
        };
    }
    config.simulation.horizon = 6.0;
    config.control.observer.beta = beta;
    config.plant = PlantParameters {
        pushes: vec![push.clone()],
        ..PlantParameters::default()
    };
    config.validate().unwrap();
    (config, push)
}

/// `-J(q)' F` at each recorded sample's q, and the recorded true d, joint by joint.
fn minus_push_torque_and_d(
    config: &Config,
    run: &sim::RunOutput,
    push: &Push,
    t: f64,
) -> [(f64, f64); 2] {
    let model = config.arm.model().unwrap();
    let mut data = ArmData::new(&model);
    let recorder = &run.recorder;
    let times: Vec<f64> = recorder.values(Signal::Time).collect();
    let row = times.iter().position(|&s| s >= t).unwrap();
    let q: Vec<f64> = (0..2)
        .map(|j| {
            recorder
                .values(Signal::Joint(JointSignal::Position, j))
                .nth(row)
                .unwrap()
        })
        .collect();
    let at = model.body_point(&push.link, push.point).unwrap();
    let jacobian = point_jacobian(&model, &mut data, &vector_from_slice(&q), &at);
    let tau = jacobian.transpose_times(2, &push.force);
    std::array::from_fn(|j| {
        let d = recorder
            .values(Signal::Joint(JointSignal::Disturbance, j))
            .nth(row)
            .unwrap();
        (-tau[j], d)
    })
}

/// The plant is its nominal model and has no friction, so the true d is the push's alone:
/// `d = tau - M0 q'' - C0 q' - G0 = -J' F` to rounding, at every sample, moving or not.
#[test]
fn a_push_enters_the_true_disturbance_as_minus_j_transpose_f() {
    let (config, push) = held_arm_pushed(800.0);
    let run = sim::run(&config, ControllerKind::Proposed).unwrap();
    assert!(run.divergence.is_none());
    for t in [1.0, 1.5, 2.5, 4.99] {
        for (j, (expected, d)) in minus_push_torque_and_d(&config, &run, &push, t)
            .into_iter()
            .enumerate()
        {
            assert!(expected.abs() > 1.0, "the push moves joint {}", j + 1);
            assert!(
                (d - expected).abs() <= 1e-9,
                "t = {t}, joint {}: d {d} vs -J'F {expected}",
                j + 1
            );
        }
    }
    // Before and after the push, d is zero.
    for t in [0.5, 5.5] {
        for (_, d) in minus_push_torque_and_d(&config, &run, &push, t) {
            assert!(d.abs() <= 1e-9, "t = {t}: d = {d}");
        }
    }
    // The CSV's push columns are the force while it acts, zero otherwise.
    let times: Vec<f64> = run.recorder.values(Signal::Time).collect();
    let fx: Vec<f64> = run
        .recorder
        .values(Signal::Scalar(ScalarSignal::PushX))
        .collect();
    let fy: Vec<f64> = run
        .recorder
        .values(Signal::Scalar(ScalarSignal::PushY))
        .collect();
    for ((t, fx), fy) in times.iter().zip(&fx).zip(&fy) {
        let acting = (1.0..5.0).contains(t);
        assert_eq!(
            (*fx, *fy),
            if acting { (20.0, -15.0) } else { (0.0, 0.0) },
            "t = {t}"
        );
    }
    let mut csv = Vec::new();
    run.recorder.write_csv(&mut csv).unwrap();
    let header = String::from_utf8(csv).unwrap();
    assert!(
        header
            .lines()
            .next()
            .unwrap()
            .ends_with("push_fx,push_fy,push_fz")
    );
}

/// The observer meets the push. At beta = 800 a constant torque is little more than half met
/// after 4 s (58% on joint 1 here, a time constant near 4.6 s). The slow mode of the error and
/// the weights (`M s' = -k s - w~ phi`, `w~' = beta s phi`) decays at about beta |phi|^2 / k, so
/// ten times beta makes it about 0.46 s, and a 4 s push lasts almost nine of them: by its end
/// d_hat is within 10% of d on either joint (about e^-9 of the step is left).
#[test]
fn the_proposed_observer_meets_a_push_by_its_end() {
    let (config, push) = held_arm_pushed(8000.0);
    let run = sim::run(&config, ControllerKind::Proposed).unwrap();
    assert!(run.divergence.is_none());
    let times: Vec<f64> = run.recorder.values(Signal::Time).collect();
    let row = times.iter().position(|&t| t >= 4.99).unwrap();
    for (j, (expected, _)) in minus_push_torque_and_d(&config, &run, &push, 4.99)
        .into_iter()
        .enumerate()
    {
        let estimate = run
            .recorder
            .values(Signal::Joint(JointSignal::Estimate, j))
            .nth(row)
            .unwrap();
        assert!(
            (estimate - expected).abs() <= 0.1 * expected.abs(),
            "joint {}: d_hat {estimate} vs d {expected}",
            j + 1
        );
    }
}

/// A configuration with a push runs the same twice, to the bit, and reads back as written;
/// a file without pushes loads as before, and writes none.
#[test]
fn a_push_replays_bit_for_bit_and_old_files_load_unchanged() {
    let (config, _) = held_arm_pushed(800.0);
    let back = Config::from_json(&config.to_json()).unwrap();
    assert_eq!(back, config);
    let runs: Vec<Vec<u64>> = (0..2)
        .map(|_| {
            let run = sim::run(&back, ControllerKind::L2).unwrap();
            (run.recorder.values(Signal::Joint(JointSignal::Position, 1)))
                .map(f64::to_bits)
                .collect()
        })
        .collect();
    assert_eq!(runs[0], runs[1]);
    let plain = presets::load("paper-nominal").unwrap();
    assert!(plain.plant.pushes.is_empty());
    assert!(!plain.to_json().contains("pushes"));
}

fn problems(config: &Config) -> Vec<String> {
    match config.validate() {
        Ok(()) => Vec::new(),
        Err(error) => error
            .errors()
            .into_iter()
            .map(|e| format!("{}: {}", e.path, e.message))
            .collect(),
    }
}

/// A push on a link the arm lacks, out of the plane of a planar arm, or ending before it
/// starts is refused, naming the field.
#[test]
fn a_bad_push_is_refused_naming_its_field() {
    let (config, push) = held_arm_pushed(800.0);
    let with = |push: Push| {
        let mut config = config.clone();
        config.plant.pushes = vec![push];
        problems(&config)
    };
    let unknown = with(Push {
        link: "link7".into(),
        ..push.clone()
    });
    assert_eq!(unknown.len(), 1, "{unknown:?}");
    assert!(
        unknown[0].starts_with("plant.pushes[0].link: the arm has no link 'link7'"),
        "{unknown:?}"
    );
    assert!(unknown[0].contains("link1, link2"), "{unknown:?}");
    let out_of_plane = with(Push {
        force: [1.0, 0.0, 2.0],
        ..push.clone()
    });
    assert_eq!(out_of_plane.len(), 1, "{out_of_plane:?}");
    assert!(
        out_of_plane[0].starts_with("plant.pushes[0].force: a planar arm"),
        "{out_of_plane:?}"
    );
    let backwards = with(Push {
        from: 3.0,
        to: 2.0,
        ..push.clone()
    });
    assert_eq!(
        backwards,
        vec!["plant.pushes[0].to: must be at least from (3)".to_string()]
    );
    let huge = with(Push {
        force: [2e6, 0.0, 0.0],
        ..push
    });
    assert_eq!(huge.len(), 1, "{huge:?}");
    assert!(huge[0].starts_with("plant.pushes[0].force"), "{huge:?}");
    // A spatial arm takes a push along z, on its fixed tool frame.
    let mut ur5 = presets::load("ur5").unwrap();
    ur5.plant.pushes = vec![Push {
        link: "tool0".into(),
        point: [0.0, 0.0, 0.05],
        force: [0.0, 0.0, -10.0],
        from: 0.0,
        to: 1.0,
    }];
    assert_eq!(problems(&ur5), Vec::<String>::new());
    // A link fixed to the base moves nothing: a push there is refused.
    ur5.plant.pushes[0].link = "base_link".into();
    let fixed = problems(&ur5);
    assert_eq!(fixed.len(), 1, "{fixed:?}");
    assert!(
        fixed[0].contains("'base_link' is fixed to the base"),
        "{fixed:?}"
    );
}

/// A push on the fixed tool frame of the UR5 enters its d as -J' F too.
#[test]
fn a_push_on_the_ur5_s_tool_enters_its_disturbance() {
    let mut config = presets::load("ur5").unwrap();
    config.simulation.horizon = 0.3;
    config.plant = PlantParameters {
        pushes: vec![Push {
            link: "tool0".into(),
            point: [0.0, 0.02, 0.05],
            force: [5.0, -3.0, -10.0],
            from: 0.1,
            to: 0.3,
        }],
        ..PlantParameters::default()
    };
    let run = sim::run(&config, ControllerKind::L2).unwrap();
    assert!(run.divergence.is_none());
    let model = config.arm.model().unwrap();
    let n = model.dof();
    let mut data = ArmData::new(&model);
    let recorder = &run.recorder;
    let times: Vec<f64> = recorder.values(Signal::Time).collect();
    let row = times.iter().position(|&t| t >= 0.2).unwrap();
    let q: JointVector = vector_from_slice(
        &(0..n)
            .map(|j| {
                recorder
                    .values(Signal::Joint(JointSignal::Position, j))
                    .nth(row)
                    .unwrap()
            })
            .collect::<Vec<_>>(),
    );
    let push = &config.plant.pushes[0];
    let at = model.body_point(&push.link, push.point).unwrap();
    let tau = point_jacobian(&model, &mut data, &q, &at).transpose_times(n, &push.force);
    arm::kinematics(&model, &mut data, &q);
    for j in 0..n {
        let d = recorder
            .values(Signal::Joint(JointSignal::Disturbance, j))
            .nth(row)
            .unwrap();
        let scale = tau.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        assert!(
            (d + tau[j]).abs() <= 1e-9 * scale,
            "joint {}: d {d} vs -J'F {}",
            j + 1,
            -tau[j]
        );
    }
}

/// A push recorded while the runs go (after the last snapshot), then a fork before its end:
/// the fork re-simulates with the pushes as recorded, so the forked runs are the replay of the
/// final configuration, to the bit.
#[test]
fn a_fork_after_a_live_push_re_simulates_the_push_as_recorded() {
    let (mut config, push) = held_arm_pushed(800.0);
    config.plant.pushes.clear();
    config.controllers = vec![ControllerKind::L2];
    let dt = config.simulation.dt;
    let mut session = fuzzyarm_core::session::Session::new(config.clone()).unwrap();
    // The session keeps a snapshot every 0.25 s at the end of a 64-step chunk: 1.024 s is one
    // (step 10 240), the next is at 1.28 s. Past it, a push starts a quarter step ahead, as the
    // pointer's do, and the fork at 1.2 s goes back to before the push was recorded.
    session.step_for(10_300, f64::INFINITY);
    let start = session.time() + 0.25 * dt;
    let mut pushed = config.clone();
    pushed.plant.pushes = vec![Push {
        from: start,
        to: 1.6,
        ..push
    }];
    session.apply(pushed.clone()).unwrap();
    session.step_for(9_700, f64::INFINITY);
    session.fork_at(1.2, pushed.clone()).unwrap();
    session.step_for(8_000, f64::INFINITY);
    let q = |recorder: &sim::Recorder| -> Vec<u64> {
        recorder
            .values(Signal::Joint(JointSignal::Position, 1))
            .map(f64::to_bits)
            .collect()
    };
    let forked = q(session.runs()[0].simulation.recorder());
    let mut replay_config = pushed;
    replay_config.simulation.horizon = session.time();
    let replay = q(&sim::run(&replay_config, ControllerKind::L2)
        .unwrap()
        .recorder);
    let shared = forked.len().min(replay.len());
    assert!(shared > 1900, "{shared} samples");
    assert!(start < 1.2, "the push began before the fork's time");
    assert_eq!(forked[..shared], replay[..shared]);
}
