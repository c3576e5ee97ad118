//! What the arm view shows of a session, as the plain [`ArmScene`] the renderer draws: each
//! run's arm in its controller's colour, the desired pose as a ghost, the end-effector trails.

use crate::app::io::shapes::Shapes;
use crate::app::lang::{names, tr};
use crate::app::style::{GHOST_OPACITY, controller_color, legend_color};
use crate::model::arm::{ArmData, ArmModel, joint_positions};
use crate::render::scene::{ArmPose, ArmScene, ShapePose, ToolPathLine, Trail};
use crate::session::{Run, Session};
use crate::sim::{JointSignal, Signal};
use crate::trajectory::PathShape;
use crate::trajectory::follow::FollowWalker;
use eframe::egui::Color32;

/// Seconds of end-effector trail, and the spacing of its points.
const TRAIL_SECONDS: f64 = 2.0;
const TRAIL_SPACING: f64 = 0.01;

/// A run's joint angles at the scrubbed time `at` (from its recorder), or now.
fn angles_at(run: &Run, joints: usize, at: Option<f64>) -> Vec<f64> {
    let recorder = run.simulation.recorder();
    match (at, recorder.shown_at(at)) {
        (Some(_), Some(i)) => (0..joints)
            .map(|j| recorder.value(Signal::Joint(JointSignal::Position, j), i))
            .collect(),
        _ => run.simulation.state().q[..joints].to_vec(),
    }
}

/// The arm's points at joint angles `q`: the base, every joint, the tip.
fn pose_points(model: &ArmModel, data: &mut ArmData, q: &[f64]) -> Vec<[f64; 3]> {
    joint_positions(model, data, q)
}

/// Sizes of one scene, from the arm's reach.
struct Sizes {
    link_radius: f64,
    joint_radius: f64,
    reach: f64,
}

/// The scene of the live runs, with each of `designs`' runs as a ghost arm (the designs run
/// in lockstep with the live runs), at the scrubbed time `at` or now; with `hints`, the legend
/// says how to pan and zoom (not in a picture or a clip).
pub fn arm_scene(
    session: &Session,
    designs: &[(&str, &Session)],
    at: Option<f64>,
    hints: bool,
) -> ArmScene {
    let Some(first) = session.runs().first() else {
        return ArmScene::default();
    };
    let model = first.simulation.plant_arm();
    let joints = model.dof();
    let reach = model.reach();
    let mut data = ArmData::new(model);
    let sizes = Sizes {
        link_radius: 0.035 * reach,
        joint_radius: 0.05 * reach,
        reach,
    };
    // The desired pose from the recorded reference at that time.
    let recorder = first.simulation.recorder();
    let ghost = recorder.shown_at(at).map(|i| ArmPose {
        points: {
            let desired: Vec<f64> = (0..joints)
                .map(|j| recorder.value(Signal::Joint(JointSignal::Desired, j), i))
                .collect();
            pose_points(model, &mut data, &desired)
        },
        color: Color32::from_rgba_unmultiplied(230, 235, 242, 56),
        link_radius: 1.35 * sizes.link_radius,
        joint_radius: 0.0,
    });
    // Later arms thinner, so coincident arms show as rings.
    let arms = session
        .runs()
        .iter()
        .enumerate()
        .map(|(k, run)| {
            let shrink = 1.0 - 0.12 * k as f64;
            let alpha = if run.diverged().is_some() { 0.35 } else { 1.0 };
            ArmPose {
                points: pose_points(model, &mut data, &angles_at(run, joints, at)),
                color: controller_color(run.kind).gamma_multiply(alpha),
                link_radius: sizes.link_radius * shrink,
                joint_radius: sizes.joint_radius * shrink,
            }
        })
        .collect();
    // A design of another arm has no pose on this one.
    let ghost_arms = designs
        .iter()
        .filter(|(_, design)| design.config().arm == session.config().arm)
        .flat_map(|(_, design)| design.runs())
        .map(|run| ArmPose {
            points: pose_points(model, &mut data, &angles_at(run, joints, at)),
            color: controller_color(run.kind).gamma_multiply(GHOST_OPACITY),
            link_radius: 0.8 * sizes.link_radius,
            joint_radius: 0.0,
        })
        .collect();
    ArmScene {
        reach,
        spatial: model.is_spatial(),
        ghost,
        ghost_arms,
        trails: trails(session, model, &sizes, at),
        arms,
        legend: legend(session, designs, at, hints),
        push: None,
        tool_path: tool_path(session, &sizes, at),
        extent: Vec::new(),
        shape: None,
    }
}

/// The robot's own shape in the first run's pose at the scrubbed time `at` (or now), where it
/// is drawn.
pub fn shape(session: &Session, shapes: &Shapes, at: Option<f64>) -> Option<ShapePose> {
    let first = session.runs().first()?;
    let model = first.simulation.plant_arm();
    shapes.pose(session.config(), model, &angles_at(first, model.dof(), at))
}

/// The desired poses' points at [`EXTENT_POSES`] instants over the first [`EXTENT_SECONDS`]
/// (or the horizon, if shorter): what a camera fits (asked only when it fits).
pub fn extent(session: &Session) -> Vec<[f64; 3]> {
    let Some(run) = session.runs().first() else {
        return Vec::new();
    };
    let model = run.simulation.plant_arm();
    let data = &mut ArmData::new(model);
    let span = (run.simulation.config().simulation.horizon).min(EXTENT_SECONDS);
    let joints = model.dof();
    (0..EXTENT_POSES)
        .flat_map(|k| {
            let t = span * k as f64 / (EXTENT_POSES - 1) as f64;
            let q = run.simulation.desired_at(t);
            pose_points(model, data, &q[..joints])
        })
        .collect()
}

/// How much of the reference the camera fits, and in how many poses.
const EXTENT_SECONDS: f64 = 10.0;
const EXTENT_POSES: usize = 24;

/// Points along a drawn path.
const PATH_POINTS: usize = 200;

/// The configuration's tool path over a period (or its waypoints' span), and where its point
/// should be at `at` (or now), as the shape gives it.
fn tool_path(session: &Session, sizes: &Sizes, at: Option<f64>) -> Option<ToolPathLine> {
    let path = session.config().path.as_ref()?;
    let (start, length) = path.shape.span().window();
    let times = (0..=PATH_POINTS).map(|k| start + length * k as f64 / PATH_POINTS as f64);
    let points = match &path.shape {
        // A followed target walked once through its samples, not from the first at each point.
        PathShape::Follow {
            samples, bandwidth, ..
        } => {
            let mut walker = FollowWalker::new(samples, *bandwidth);
            times.map(|t| walker.at(t).position.into()).collect()
        }
        _ => times.map(|t| path.position_at(t).into()).collect(),
    };
    Some(ToolPathLine {
        points,
        target: path.position_at(at.unwrap_or(session.time())).into(),
        color: Color32::from_rgba_unmultiplied(250, 215, 120, 200),
        radius: 0.005 * sizes.reach,
        goal: None,
    })
}

/// Each run's end-effector trail over the last [`TRAIL_SECONDS`] before `at` (or now).
fn trails(session: &Session, model: &ArmModel, sizes: &Sizes, at: Option<f64>) -> Vec<Trail> {
    let record_rate = session.config().simulation.record_rate;
    let stride = ((TRAIL_SPACING * record_rate).round() as usize).max(1);
    let joints = model.dof();
    let mut data = ArmData::new(model);
    session
        .runs()
        .iter()
        .map(|run| {
            let recorder = run.simulation.recorder();
            let count = recorder.shown_at(at).map_or(0, |i| i + 1);
            let start = count.saturating_sub((TRAIL_SECONDS * record_rate) as usize);
            let mut q = vec![0.0; joints];
            let points = (start..count)
                .step_by(stride)
                .filter_map(|i| {
                    for (j, angle) in q.iter_mut().enumerate() {
                        *angle = recorder.value(Signal::Joint(JointSignal::Position, j), i);
                    }
                    pose_points(model, &mut data, &q).last().copied()
                })
                .collect();
            Trail {
                points,
                color: controller_color(run.kind).gamma_multiply(0.85),
                radius: 0.006 * sizes.reach,
            }
        })
        .collect()
}

/// How to push the arm, as the view's legend says it.
pub fn push_hint() -> String {
    tr!("views-arm-legend-push")
}

/// The time and how to use the view, each run's label in its colour, the pinned designs.
fn legend(
    session: &Session,
    designs: &[(&str, &Session)],
    at: Option<f64>,
    hints: bool,
) -> Vec<(String, Color32)> {
    let path = match session.config().path.as_ref().map(|p| &p.shape) {
        Some(PathShape::Follow { .. }) => format!("   {}", tr!("views-arm-legend-follow")),
        Some(_) => format!("   {}", tr!("views-arm-legend-path")),
        None => String::new(),
    };
    let time = format!("{:.2}", session.time());
    let mut legend = vec![(
        match at {
            Some(t) => tr!(
                "views-arm-legend-scrubbed",
                time = format!("{t:.2}"),
                now = time,
                path = path
            ),
            None if session.config().arm.urdf.is_some() || !hints => {
                tr!("views-arm-legend-time", time = time, path = path)
            }
            None => tr!("views-arm-legend-time-zoom", time = time, path = path),
        },
        Color32::from_gray(170),
    )];
    legend.extend(
        session
            .runs()
            .iter()
            .map(|run| (names::controller(run.kind), legend_color(run.kind))),
    );
    if at.is_none() && hints {
        let hint = |text: String| (text, Color32::from_gray(150));
        if session.config().arm.urdf.is_some() {
            legend.insert(1, hint(tr!("views-arm-legend-turn")));
        }
        legend.insert(1, hint(push_hint()));
    }
    if !designs.is_empty() {
        legend.push((
            tr!(
                "views-arm-legend-pinned",
                designs = designs
                    .iter()
                    .map(|(name, _)| *name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Color32::from_gray(150),
        ));
    }
    legend
}
