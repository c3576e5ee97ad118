//! A reference in task space: a point of a link along a line, a circle, a figure-eight or
//! through timed waypoints (world frame, m), and optionally the link's orientation held. The
//! simulation resolves it into joint space once, by inverse kinematics ([`super::resolve`]).

use super::follow;
pub use super::follow::Waypoint;
use crate::check::{Checker, Range};
use crate::model::plant::ArmLinks;
use crate::model::spatial::Vec3;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The tool's path: which point follows it, the shape, and the posture the inverse kinematics
/// starts from and stays near.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ToolPath {
    /// The link as the arm names it: a planar arm's `link1` ... `linkN`, a URDF's own (a fixed
    /// one such as `tool0` too).
    pub link: String,
    /// The point in the link's frame, m.
    #[serde(default)]
    #[schemars(transform = ToolPath::POSITION.schema())]
    pub point: [f64; 3],
    /// Also hold the link's orientation, as it is at `posture` (spatial arms only).
    #[serde(default)]
    pub orientation: bool,
    /// Joint angles the inverse kinematics starts from and, where the arm has joints to spare,
    /// stays nearest to, rad (empty: the initial state's q).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub posture: Vec<f64>,
    pub shape: PathShape,
}

/// A path's shape in the world frame (positions in m, times in s). The closed shapes repeat
/// with their period; waypoints hold the first before its time and the last after.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum PathShape {
    /// From `from` to `to` and back, once a `period`, at rest at both ends
    /// (`s = (1 - cos(2 pi t / period)) / 2`).
    Line {
        #[schemars(transform = ToolPath::POSITION.schema())]
        from: [f64; 3],
        #[schemars(transform = ToolPath::POSITION.schema())]
        to: [f64; 3],
        #[schemars(transform = ToolPath::PERIOD.schema())]
        period: f64,
    },
    /// A circle of `radius` about the plane's centre, starting on the side its `start` points
    /// to, turning right-handed about its normal, once a `period`.
    Circle {
        plane: PathPlane,
        #[schemars(transform = ToolPath::LENGTH.schema())]
        radius: f64,
        #[schemars(transform = ToolPath::PERIOD.schema())]
        period: f64,
    },
    /// Gerono's lemniscate about the plane's centre: `width` along its `start`, `height`
    /// across, starting at the crossing, once a `period`.
    FigureEight {
        plane: PathPlane,
        #[schemars(transform = ToolPath::LENGTH.schema())]
        width: f64,
        #[schemars(transform = ToolPath::LENGTH.schema())]
        height: f64,
        #[schemars(transform = ToolPath::PERIOD.schema())]
        period: f64,
    },
    /// Through `points` in order, a minimum-jerk move from each to the next (at rest at each).
    Waypoints { points: Vec<Waypoint> },
    /// A target moved by hand, followed (`follow.rs`): each sample holds from its time, and
    /// the point follows the target through a critically damped filter of `bandwidth` (rad/s).
    /// A sample moves at most `speed` (m/s) times the time since the one before (at most
    /// 0.1 s of it), which bounds the point's acceleration.
    Follow {
        samples: Vec<Waypoint>,
        #[serde(default = "default_bandwidth")]
        #[schemars(transform = FOLLOW_BANDWIDTH.schema())]
        bandwidth: f64,
        #[serde(default = "default_speed")]
        #[schemars(transform = FOLLOW_SPEED.schema())]
        speed: f64,
    },
}

/// A follow path's filter bandwidth, rad/s: settles in about a second.
pub const FOLLOW_BANDWIDTH: Range = Range::closed(0.5, 100.0);
/// A follow path's speed, m/s.
pub const FOLLOW_SPEED: Range = Range::closed(0.001, 10.0);
/// Samples a follow path may hold: 10 a second for half an hour.
pub const MAX_FOLLOW_SAMPLES: usize = 18_000;
/// A follow path's sample times, s: half an hour, so that its knots (with the filter's
/// settling at the slowest bandwidth) stay within the most a path resolves.
pub const FOLLOW_TIME: Range = Range::closed(0.0, 1800.0);

fn default_bandwidth() -> f64 {
    6.0
}

fn default_speed() -> f64 {
    0.5
}

/// Where a closed shape lies: its centre (world frame, m), the plane's normal, and the
/// direction in the plane (projected into it) that the shape starts toward.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PathPlane {
    #[schemars(transform = ToolPath::POSITION.schema())]
    pub center: [f64; 3],
    pub normal: [f64; 3],
    pub start: [f64; 3],
}

impl PathPlane {
    fn check(&self, check: &mut Checker) {
        check.all("center", &self.center, ToolPath::POSITION);
        let (n, s) = (Vec3::from(self.normal), Vec3::from(self.start));
        let finite = |v: &Vec3| v.iter().all(|x| x.is_finite() && x.abs() <= 1e6);
        if !finite(&n) || n.norm() < 1e-9 {
            check.fail("normal", "must be a finite direction, not zero");
        } else if !finite(&s) || n.normalize().cross(&s).norm() < 1e-9 * s.norm().max(1.0) {
            check.fail(
                "start",
                "must be a finite direction that is not along the normal",
            );
        }
    }

    /// `center + a u + b v`: `u` along `start` (in the plane), `v = n x u`.
    fn at(&self, a: f64, b: f64) -> Vec3 {
        let n = Vec3::from(self.normal).normalize();
        let s = Vec3::from(self.start);
        let u = (s - s.dot(&n) * n).normalize();
        Vec3::from(self.center) + a * u + b * n.cross(&u)
    }
}

/// When a path's positions repeat or end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathSpan {
    /// It repeats every `period` from t = 0.
    Periodic { period: f64 },
    /// It moves over `[start, end]` and holds still outside.
    Between { start: f64, end: f64 },
}

impl PathSpan {
    /// Where one pass of the shape starts and how long it lasts, s: a period from t = 0, or
    /// the waypoints' span.
    pub fn window(self) -> (f64, f64) {
        match self {
            PathSpan::Periodic { period } => (0.0, period),
            PathSpan::Between { start, end } => (start, end - start),
        }
    }
}

impl ToolPath {
    /// Positions within 100 m of the world's origin (of the link's frame for `point`).
    pub const POSITION: Range = follow::POSITION;
    pub const LENGTH: Range = Range::positive(100.0);
    /// One turn in at least 10 ms.
    pub const PERIOD: Range = Range::closed(0.01, 1e6);
    pub const MAX_WAYPOINTS: usize = 1000;

    pub fn check(&self, joints: usize, links: Option<&ArmLinks>, check: &mut Checker) {
        check.all("point", &self.point, Self::POSITION);
        if !self.posture.is_empty() {
            check.joint_values("posture", &self.posture, joints, crate::check::ANGLE);
        }
        check.field("shape", |check| self.shape.check(check));
        let Some(links) = links else {
            return;
        };
        links.check_link("link", &self.link, check);
        if links.planar {
            if self.orientation {
                check.fail(
                    "orientation",
                    "a planar arm's path sets the point's position alone",
                );
            }
            self.check_planar(check);
        }
    }

    /// A planar arm moves in the x-y plane: every z is 0 and a plane's normal is z.
    fn check_planar(&self, check: &mut Checker) {
        let flat = |check: &mut Checker, field: &str, value: [f64; 3]| {
            if value[2] != 0.0 {
                check.fail(
                    field,
                    format!(
                        "a planar arm moves in the x-y plane: z must be 0, got {}",
                        value[2]
                    ),
                );
            }
        };
        flat(check, "point", self.point);
        check.field("shape", |check| match &self.shape {
            PathShape::Line { from, to, .. } => {
                flat(check, "from", *from);
                flat(check, "to", *to);
            }
            PathShape::Circle { plane, .. } | PathShape::FigureEight { plane, .. } => {
                check.field("plane", |check| {
                    flat(check, "center", plane.center);
                    flat(check, "start", plane.start);
                    if plane.normal[0] != 0.0 || plane.normal[1] != 0.0 {
                        check.fail("normal", "a planar arm's plane is x-y: the normal is z");
                    }
                });
            }
            PathShape::Waypoints { points: samples } | PathShape::Follow { samples, .. } => {
                let field = if matches!(self.shape, PathShape::Follow { .. }) {
                    "samples"
                } else {
                    "points"
                };
                check.field(field, |check| {
                    for (i, point) in samples.iter().enumerate() {
                        check.index(i, |check| flat(check, "position", point.position));
                    }
                })
            }
        });
    }

    /// Whether `self` is `before` with samples added to its followed target (the same point,
    /// posture and filter): what runs take live.
    pub fn extends(&self, before: &ToolPath) -> bool {
        (self.link == before.link && self.point == before.point)
            && (self.orientation == before.orientation && self.posture == before.posture)
            && self.shape.extends(&before.shape)
    }

    /// The point's world position at `t` (where the shape says it is, before any inverse
    /// kinematics).
    pub fn position_at(&self, t: f64) -> Vec3 {
        self.shape.position_at(t)
    }
}

impl PathShape {
    fn check(&self, check: &mut Checker) {
        match self {
            PathShape::Line { from, to, period } => {
                check.all("from", from, ToolPath::POSITION);
                check.all("to", to, ToolPath::POSITION);
                check.range("period", *period, ToolPath::PERIOD);
            }
            PathShape::Circle { plane, period, .. }
            | PathShape::FigureEight { plane, period, .. } => {
                check.field("plane", |check| plane.check(check));
                for (field, length) in self.lengths() {
                    check.range(field, length, ToolPath::LENGTH);
                }
                check.range("period", *period, ToolPath::PERIOD);
            }
            PathShape::Follow {
                samples,
                bandwidth,
                speed,
            } => {
                check.range("bandwidth", *bandwidth, FOLLOW_BANDWIDTH);
                check.range("speed", *speed, FOLLOW_SPEED);
                check.field("samples", |check| {
                    check_follow_samples(samples, *speed, check)
                });
            }
            PathShape::Waypoints { points } => check.field("points", |check| {
                if points.is_empty() || points.len() > ToolPath::MAX_WAYPOINTS {
                    check.fail(
                        "",
                        format!(
                            "must have 1 to {} waypoints, got {}",
                            ToolPath::MAX_WAYPOINTS,
                            points.len()
                        ),
                    );
                }
                for (i, point) in points.iter().enumerate() {
                    check.index(i, |check| {
                        check.all("position", &point.position, ToolPath::POSITION);
                        let earlier = i.checked_sub(1).map(|before| points[before].time);
                        if check.range("time", point.time, crate::check::TIME)
                            && earlier.is_some_and(|earlier| point.time <= earlier)
                        {
                            check.fail(
                                "time",
                                format!(
                                    "must come after the waypoint before (at {} s)",
                                    earlier.unwrap_or_default()
                                ),
                            );
                        }
                    });
                }
            }),
        }
    }

    /// A closed shape's sizes, m, by field.
    fn lengths(&self) -> Vec<(&'static str, f64)> {
        match self {
            PathShape::Circle { radius, .. } => vec![("radius", *radius)],
            PathShape::FigureEight { width, height, .. } => {
                vec![("width", *width), ("height", *height)]
            }
            PathShape::Line { .. } | PathShape::Waypoints { .. } | PathShape::Follow { .. } => {
                Vec::new()
            }
        }
    }

    /// When the shape repeats or ends.
    pub fn span(&self) -> PathSpan {
        match self {
            PathShape::Line { period, .. }
            | PathShape::Circle { period, .. }
            | PathShape::FigureEight { period, .. } => PathSpan::Periodic { period: *period },
            PathShape::Waypoints { points } => PathSpan::Between {
                start: points.first().map_or(0.0, |p| p.time),
                end: points.last().map_or(0.0, |p| p.time),
            },
            PathShape::Follow {
                samples, bandwidth, ..
            } => PathSpan::Between {
                start: samples.first().map_or(0.0, |p| p.time),
                end: samples.last().map_or(0.0, |p| p.time) + follow::SETTLING / bandwidth,
            },
        }
    }

    /// The same shape moved by `offset` (world frame, m): what dragging its target does.
    pub fn translated(&self, offset: [f64; 3]) -> PathShape {
        let moved = |p: &[f64; 3]| -> [f64; 3] { std::array::from_fn(|k| p[k] + offset[k]) };
        let mut shape = self.clone();
        match &mut shape {
            PathShape::Line { from, to, .. } => {
                *from = moved(from);
                *to = moved(to);
            }
            PathShape::Circle { plane, .. } | PathShape::FigureEight { plane, .. } => {
                plane.center = moved(&plane.center);
            }
            PathShape::Waypoints { points: samples } | PathShape::Follow { samples, .. } => {
                for point in samples {
                    point.position = moved(&point.position);
                }
            }
        }
        shape
    }

    /// The position at `t`, m.
    pub fn position_at(&self, t: f64) -> Vec3 {
        match self {
            PathShape::Line { from, to, period } => {
                let s = 0.5 * (1.0 - (TAU * t / period).cos());
                Vec3::from(*from) + s * (Vec3::from(*to) - Vec3::from(*from))
            }
            PathShape::Circle {
                plane,
                radius,
                period,
            } => {
                let (sin, cos) = (TAU * t / period).sin_cos();
                plane.at(radius * cos, radius * sin)
            }
            PathShape::FigureEight {
                plane,
                width,
                height,
                period,
            } => {
                let angle = TAU * t / period;
                plane.at(
                    0.5 * width * angle.sin(),
                    0.5 * height * (2.0 * angle).sin(),
                )
            }
            PathShape::Waypoints { points } => waypoint_position(points, t),
            PathShape::Follow {
                samples, bandwidth, ..
            } => follow::followed_at(samples, *bandwidth, t).position,
        }
    }

    /// Whether `self` is `before` with samples added after its last: a follow path a hand
    /// moves on, which runs take live.
    pub fn extends(&self, before: &PathShape) -> bool {
        match (self, before) {
            (
                PathShape::Follow {
                    samples,
                    bandwidth,
                    speed,
                },
                PathShape::Follow {
                    samples: earlier,
                    bandwidth: earlier_bandwidth,
                    speed: earlier_speed,
                },
            ) => {
                (bandwidth, speed) == (earlier_bandwidth, earlier_speed)
                    && samples.len() >= earlier.len()
                    && samples[..earlier.len()] == earlier[..]
            }
            _ => false,
        }
    }
}

/// A follow path's samples: 1 to [`MAX_FOLLOW_SAMPLES`], in time, each within `speed` times
/// the time since the one before (at most [`follow::STEP_TIME`] of it), with a margin of 1e-9
/// for rounding.
fn check_follow_samples(samples: &[Waypoint], speed: f64, check: &mut Checker) {
    if samples.is_empty() || samples.len() > MAX_FOLLOW_SAMPLES {
        check.fail(
            "",
            format!(
                "must have 1 to {MAX_FOLLOW_SAMPLES} samples, got {}",
                samples.len()
            ),
        );
    }
    for (i, sample) in samples.iter().enumerate() {
        check.index(i, |check| {
            check.all("position", &sample.position, ToolPath::POSITION);
            if !check.range("time", sample.time, FOLLOW_TIME) {
                return;
            }
            let Some(before) = i.checked_sub(1).map(|k| samples[k]) else {
                return;
            };
            let gap = sample.time - before.time;
            if gap <= 0.0 {
                check.fail(
                    "time",
                    format!("must come after the sample before (at {} s)", before.time),
                );
                return;
            }
            let step = (Vec3::from(sample.position) - Vec3::from(before.position)).norm();
            let most = speed * gap.min(follow::STEP_TIME);
            if step > most * (1.0 + 1e-9) + 1e-9 {
                check.fail(
                    "position",
                    format!(
                        "moves {step:.4} m from the sample before in {gap:.4} s: more than \
                         speed ({speed} m/s) allows ({most:.4} m)"
                    ),
                );
            }
        });
    }
}

/// Minimum jerk from each waypoint to the next, the first held before, the last after.
fn waypoint_position(points: &[Waypoint], t: f64) -> Vec3 {
    let Some(first) = points.first() else {
        return Vec3::zeros();
    };
    let next = points.partition_point(|p| p.time <= t);
    if next == 0 {
        return Vec3::from(first.position);
    }
    let Some(to) = points.get(next) else {
        return Vec3::from(points[next - 1].position);
    };
    let from = &points[next - 1];
    let tau = (t - from.time) / (to.time - from.time);
    let blend = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    Vec3::from(from.position) + blend * (Vec3::from(to.position) - Vec3::from(from.position))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle() -> PathShape {
        PathShape::Circle {
            plane: PathPlane {
                center: [0.4, 0.1, 0.3],
                normal: [1.0, 0.0, 0.0],
                start: [0.0, 0.0, 1.0],
            },
            radius: 0.1,
            period: 4.0,
        }
    }

    #[test]
    fn a_circle_keeps_its_radius_and_plane_and_starts_where_start_points() {
        let shape = circle();
        assert!((shape.position_at(0.0) - Vec3::new(0.4, 0.1, 0.4)).norm() < 1e-15);
        // Right-handed about +x from +z: a quarter turn later it is at -y.
        assert!((shape.position_at(1.0) - Vec3::new(0.4, 0.0, 0.3)).norm() < 1e-15);
        for k in 0..40 {
            let p = shape.position_at(0.1 * k as f64) - Vec3::new(0.4, 0.1, 0.3);
            assert!((p.norm() - 0.1).abs() < 1e-15 && p.x.abs() < 1e-15);
        }
    }

    #[test]
    fn a_moved_shape_is_the_shape_moved() {
        let offset = [0.05, -0.02, 0.1];
        for shape in [
            circle(),
            PathShape::Line {
                from: [0.1; 3],
                to: [0.3, 0.0, 0.2],
                period: 2.0,
            },
        ] {
            let moved = shape.translated(offset);
            for k in 0..10 {
                let t = 0.37 * k as f64;
                let shift = moved.position_at(t) - shape.position_at(t);
                assert!(
                    (shift - Vec3::from(offset)).norm() < 1e-15,
                    "{shape:?} at {t}"
                );
            }
        }
    }

    #[test]
    fn waypoints_rest_at_each_and_hold_outside() {
        let points = vec![
            Waypoint {
                time: 1.0,
                position: [0.0, 0.0, 0.0],
            },
            Waypoint {
                time: 3.0,
                position: [1.0, 0.0, 0.0],
            },
        ];
        let shape = PathShape::Waypoints { points };
        assert_eq!(shape.position_at(0.0), Vec3::zeros());
        assert!((shape.position_at(2.0).x - 0.5).abs() < 1e-15);
        assert_eq!(shape.position_at(9.0), Vec3::new(1.0, 0.0, 0.0));
        assert_eq!(
            shape.span(),
            PathSpan::Between {
                start: 1.0,
                end: 3.0
            }
        );
    }

    #[test]
    fn bad_shapes_name_their_field() {
        let mut check = Checker::at("path.shape");
        PathShape::Circle {
            plane: PathPlane {
                center: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
                start: [0.0, 0.0, 2.0],
            },
            radius: -1.0,
            period: 0.0,
        }
        .check(&mut check);
        let paths: Vec<String> = check
            .finish()
            .unwrap_err()
            .into_iter()
            .map(|e| e.path)
            .collect();
        assert_eq!(
            paths,
            [
                "path.shape.plane.start",
                "path.shape.radius",
                "path.shape.period"
            ]
        );
        let mut check = Checker::at("path.shape");
        let at = |time| Waypoint {
            time,
            position: [0.0; 3],
        };
        PathShape::Waypoints {
            points: vec![at(1.0), at(1.0)],
        }
        .check(&mut check);
        let errors = check.finish().unwrap_err();
        assert_eq!(errors[0].path, "path.shape.points[1].time");
    }
}
