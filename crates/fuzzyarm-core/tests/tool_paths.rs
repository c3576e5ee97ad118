//! Tool paths (`path` in the configuration): what the inverse kinematics resolves them into
//! (q_d with its exact derivatives, the point on the shape, the orientation held, a closed
//! shape's period), what it warns of, and what a configuration may say of a path.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::linalg::{JointVector, vector_from_slice};
use fuzzyarm_core::model::arm::{ArmData, ArmModel};
use fuzzyarm_core::model::frames::{self, point_jacobian};
use fuzzyarm_core::presets;
use fuzzyarm_core::trajectory::{
    JointReference, PathPlane, PathShape, PathWarningKind, Plan, ToolPath, Waypoint,
};

fn plan_of(config: &Config) -> (ArmModel, Plan) {
    let model = config.arm.model().unwrap();
    let initial = vector_from_slice(&config.initial.q);
    let plan = Plan::new(&model, &config.trajectory, config.path.as_ref(), &initial).unwrap();
    (model, plan)
}

fn reference(plan: &Plan, t: f64) -> JointReference {
    let mut out = JointReference::default();
    plan.evaluate(t, &mut Default::default(), &mut out).unwrap();
    out
}

/// The three-link arm (1, 0.8, 0.6 m) with its end point on `shape`: one joint to spare.
fn three_link_on(shape: PathShape) -> Config {
    let mut config = presets::load("three-link").unwrap();
    config.trajectory.clear();
    config.path = Some(ToolPath {
        link: "link3".into(),
        point: [0.6, 0.0, 0.0],
        orientation: false,
        posture: vec![0.3, 0.8, 0.6],
        shape,
    });
    config.validate().unwrap();
    config
}

/// The planar arms' plane about `center`, shapes starting toward +x.
fn xy_plane(center: [f64; 3]) -> PathPlane {
    PathPlane {
        center,
        normal: [0.0, 0.0, 1.0],
        start: [1.0, 0.0, 0.0],
    }
}

fn figure_eight() -> PathShape {
    PathShape::FigureEight {
        plane: xy_plane([1.2, 0.9, 0.0]),
        width: 0.6,
        height: 0.3,
        period: 3.0,
    }
}

fn waypoints() -> PathShape {
    let at = |time, x, y| Waypoint {
        time,
        position: [x, y, 0.0],
    };
    PathShape::Waypoints {
        points: vec![at(0.5, 1.5, 0.8), at(2.0, 1.0, 1.2), at(3.0, 1.3, 0.4)],
    }
}

fn world_point(model: &ArmModel, path: &ToolPath, q: &JointVector) -> [f64; 3] {
    let at = model.body_point(&path.link, path.point).unwrap();
    point_jacobian(model, &mut ArmData::new(model), q, &at).position
}

/// Times that fall between knots and on them, over more than a period, with the instants
/// where a spline's segment or a waypoint's move ends: in the first and last 10 ms (a closed
/// spline's wrap), at the first and last waypoints of [`waypoints`] and just after the middle
/// one (between knots: at a knot the spline's jerk jumps, which a central difference of q_d'
/// over 1e-6 s sees as h/4 of the jump).
fn times(span: f64) -> impl Iterator<Item = f64> {
    let edges = [0.004, 0.5, 2.003, 3.0, span - 0.004, span - 1e-4];
    (0..=97).map(move |k| k as f64 * span / 89.0).chain(edges)
}

#[test]
fn the_reference_has_exact_derivatives_and_the_point_stays_on_the_shape() {
    let ur5 = presets::load("ur5-circle").unwrap();
    for config in [
        ur5,
        three_link_on(figure_eight()),
        three_link_on(waypoints()),
    ] {
        let (model, plan) = plan_of(&config);
        let path = config.path.as_ref().unwrap();
        assert_eq!(plan.warnings(), &[], "{}", config.name);
        for t in times(4.0) {
            // Central differences over 1e-6 s: their error is q''' h^2 / 6 (below 1e-9 for
            // these slow paths) plus rounding, 1e-16 / 1e-6.
            let h = 1e-6;
            let (r, before, after) = (
                reference(&plan, t),
                reference(&plan, t - h),
                reference(&plan, t + h),
            );
            for j in 0..config.dof() {
                let velocity = (after.position[j] - before.position[j]) / (2.0 * h);
                let acceleration = (after.velocity[j] - before.velocity[j]) / (2.0 * h);
                assert!(
                    (velocity - r.velocity[j]).abs() < 1e-6,
                    "{} q_d' of joint {j} at {t}",
                    config.name
                );
                // The waypoints' move starts and ends at rest, where q_d'' jumps from held to
                // moving: skip the differences that straddle those two instants.
                if !(t - 0.5).abs().min((t - 3.0).abs()).lt(&(2.0 * h)) {
                    assert!(
                        (acceleration - r.acceleration[j]).abs() < 1e-5,
                        "{} q_d'' of joint {j} at {t}",
                        config.name
                    );
                }
            }
            // A cubic spline with knots h = 10 ms apart is off by 5/384 h^4 |q''''|: 1e-8 rad
            // at |q''''| = 100 rad/s^4 (faster than these), times a lever of at most 2.4 m.
            let at = world_point(&model, path, &r.position);
            let goal = path.position_at(t);
            let miss = (0..3)
                .map(|i| (at[i] - goal[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(miss < 1e-6, "{}: {miss} m off the path at {t}", config.name);
        }
    }
}

#[test]
fn a_closed_shape_repeats_and_the_held_orientation_holds() {
    let config = presets::load("ur5-circle").unwrap();
    let (model, plan) = plan_of(&config);
    let path = config.path.as_ref().unwrap();
    let posture = vector_from_slice(&path.posture);
    let mut data = ArmData::new(&model);
    let at = model.body_point(&path.link, path.point).unwrap();
    point_jacobian(&model, &mut data, &posture, &at);
    let (goal, _) = frames::body_rotation(&model, &data, at.body.unwrap()).unwrap();
    for t in times(4.0) {
        let (now, later) = (reference(&plan, t), reference(&plan, t + 4.0));
        for j in 0..6 {
            assert!((now.position[j] - later.position[j]).abs() < 1e-12);
            assert!((now.velocity[j] - later.velocity[j]).abs() < 1e-9);
        }
        point_jacobian(&model, &mut data, &now.position, &at);
        let (rotation, _) = frames::body_rotation(&model, &data, at.body.unwrap()).unwrap();
        // The spline's error again, now in rad.
        let turn = (rotation.transpose() * goal - nalgebra::Matrix3::identity()).norm();
        assert!(turn < 1e-6, "the tool turned by {turn} rad at {t}");
    }
    // The preset starts on its reference: at the top of the circle, moving.
    let start = reference(&plan, 0.0);
    for (j, q) in config.initial.q.iter().enumerate() {
        assert!((start.position[j] - q).abs() < 1e-9, "joint {j}");
        assert!(
            (start.velocity[j] - config.initial.dq[j]).abs() < 1e-9,
            "joint {j}"
        );
    }
    let top = world_point(&model, path, &start.position);
    assert!(
        (top[2] - 0.53).abs() < 1e-9 && (top[0] - 0.5).abs() < 1e-9,
        "{top:?}"
    );
}

#[test]
fn out_of_reach_and_singular_stretches_are_named_with_their_time() {
    // The three-link arm reaches 2.4 m: a circle out to 2.6 m leaves its workspace.
    let far = three_link_on(PathShape::Circle {
        plane: xy_plane([2.0, 0.0, 0.0]),
        radius: 0.6,
        period: 4.0,
    });
    let (_, plan) = plan_of(&far);
    let out: Vec<_> = (plan.warnings().iter())
        .filter(|w| w.kind == PathWarningKind::OutOfReach)
        .collect();
    // It is out from t = 0 (2.6 m away) until the circle comes within 2.4 m, at
    // cos(2 pi t / 4) = (2.4^2 - 2^2 - 0.6^2) / (2 * 2 * 0.6), t = 0.6035 s, and out again
    // from 4 - 0.6035 s: the knots at 0.60 s and 3.40 s are the last and first out (near full
    // stretch the damped solve is slow, which may let a span end a few knots late).
    assert_eq!(out.len(), 2, "{:?}", plan.warnings());
    let (first, second) = (out[0], out[1]);
    assert_eq!((first.kind, first.from), (PathWarningKind::OutOfReach, 0.0));
    assert!(first.to > 0.6 - 1e-9 && first.to < 0.65, "{first:?}");
    assert!(
        second.from > 3.35 && second.from < 3.4 + 1e-9 && second.to == 4.0,
        "{second:?}"
    );
    // Nothing puts the point nearer than 2.6 - 2.4 m.
    assert!(first.worst >= 0.2, "{first:?}");
    let text = first.to_string();
    assert!(
        text.starts_with("the path leaves the arm's workspace from t = 0.000 s"),
        "{text}"
    );
    // Near full stretch the Jacobian loses rank: the line ends 0.1 mm short of 2.4 m.
    let stretched = three_link_on(PathShape::Line {
        from: [1.5, 0.0, 0.0],
        to: [2.3999, 0.0, 0.0],
        period: 4.0,
    });
    let (_, plan) = plan_of(&stretched);
    let singular: Vec<_> = plan
        .warnings()
        .iter()
        .filter(|w| w.kind == PathWarningKind::NearSingularity)
        .collect();
    assert_eq!(singular.len(), 1, "{:?}", plan.warnings());
    // The far end is reached at half the period.
    assert!(
        singular[0].from < 2.0 && singular[0].to > 2.0,
        "{:?}",
        singular[0]
    );
    assert!(singular[0].worst < singular[0].threshold);
    assert!(
        singular[0]
            .to_string()
            .contains("near a singularity from t = ")
    );
}

/// A circle about the base of the paper's two-link arm: the shoulder turns a whole turn each
/// period, so the joints do not come back: named, and the reference jumps back each period
/// (it does not bend to close the gap). One waypoint holds its pose.
#[test]
fn a_shape_that_does_not_close_is_named_and_one_waypoint_holds() {
    let mut config = presets::load("paper-nominal").unwrap();
    config.trajectory.clear();
    config.path = Some(ToolPath {
        link: "link2".into(),
        point: [1.5, 0.0, 0.0],
        orientation: false,
        posture: vec![0.0, 2.0],
        shape: PathShape::Circle {
            plane: xy_plane([0.0; 3]),
            radius: 1.5,
            period: 4.0,
        },
    });
    config.validate().unwrap();
    let (model, plan) = plan_of(&config);
    let open = plan.warnings();
    assert_eq!(open.len(), 1, "{open:?}");
    assert_eq!(open[0].kind, PathWarningKind::NotClosed);
    assert!(
        (open[0].worst - std::f64::consts::TAU).abs() < 1e-6,
        "{open:?}"
    );
    let (end, start) = (reference(&plan, 4.0 - 1e-9), reference(&plan, 4.0));
    assert!((end.position[0] - start.position[0] - std::f64::consts::TAU).abs() < 1e-6);
    // Inside the period it is one smooth motion on the circle.
    let path = config.path.clone().unwrap();
    for t in times(4.0).filter(|t| *t < 4.0 - 1e-3) {
        let at = world_point(&model, &path, &reference(&plan, t).position);
        let goal = path.position_at(t);
        assert!(
            ((at[0] - goal[0]).powi(2) + (at[1] - goal[1]).powi(2)).sqrt() < 1e-6,
            "{t}"
        );
    }
    config.path.as_mut().unwrap().shape = PathShape::Waypoints {
        points: vec![Waypoint {
            time: 1.0,
            position: [1.0, 1.5, 0.0],
        }],
    };
    let (model, plan) = plan_of(&config);
    assert_eq!(plan.warnings(), &[]);
    for t in [0.0, 1.0, 7.0] {
        let held = reference(&plan, t);
        assert_eq!(held.velocity, [0.0; 7]);
        let at = world_point(&model, config.path.as_ref().unwrap(), &held.position);
        assert!(
            ((at[0] - 1.0).powi(2) + (at[1] - 1.5).powi(2)).sqrt() < 1e-9,
            "{at:?}"
        );
    }
}

#[test]
fn a_configuration_says_what_is_wrong_with_its_path() {
    let problems = |config: &Config| -> Vec<String> {
        match config.validate() {
            Ok(()) => Vec::new(),
            Err(error) => error.errors().iter().map(|e| e.to_string()).collect(),
        }
    };
    let mut both = presets::load("ur5-circle").unwrap();
    both.trajectory = presets::load("ur5").unwrap().trajectory;
    assert_eq!(
        problems(&both),
        ["trajectory: give either a trajectory per joint or a path, not both"]
    );
    let mut unknown = presets::load("ur5-circle").unwrap();
    unknown.path.as_mut().unwrap().link = "tool9".into();
    assert!(
        problems(&unknown)[0].starts_with("path.link: the arm has no link 'tool9'"),
        "{:?}",
        problems(&unknown)
    );
    let mut planar = three_link_on(figure_eight());
    let path = planar.path.as_mut().unwrap();
    path.orientation = true;
    path.point[2] = 0.1;
    path.posture.pop();
    assert_eq!(
        problems(&planar),
        [
            "path.posture: must have 3 entries (one per joint), got 2",
            "path.orientation: a planar arm's path sets the point's position alone",
            "path.point: a planar arm moves in the x-y plane: z must be 0, got 0.1",
        ]
    );
    let mut none = presets::load("three-link").unwrap();
    none.trajectory.clear();
    assert_eq!(
        problems(&none),
        ["trajectory: must have 3 entries (one per joint), got 0"]
    );
    // A path in JSON, as a user writes it; its errors name the field.
    let text = presets::text("ur5-circle")
        .unwrap()
        .replace("\"radius\": 0.1", "\"radius\": -0.1");
    let error = Config::from_json(&text).unwrap_err().to_string();
    assert!(
        error.contains("path.shape.radius: must be in (0, 100], got -0.1"),
        "{error}"
    );
}
