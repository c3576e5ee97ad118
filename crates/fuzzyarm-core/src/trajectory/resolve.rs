//! A tool path resolved into joint space, once, when the simulation is built:
//! - damped least-squares inverse kinematics at knots 10 ms apart (at least 64 a period), each
//!   from the last two knots' extrapolation, towards the posture where joints are to spare;
//! - a cubic spline through the knots, per joint (periodic for a closed shape, at rest at the
//!   ends for waypoints), so q_d' and q_d'' are the exact derivatives of q_d.
//!
//! A step then reads one spline segment: no inverse kinematics, no allocation.

use super::path::{PathSpan, ToolPath};
use super::reference::JointReference;
use crate::linalg::{JointVector, MAX_JOINTS, ZERO_VECTOR};
use crate::model::arm::{ArmData, ArmModel};
use crate::model::frames::{self, BodyPoint};
use crate::model::spatial::{Mat3, Vec3};
use nalgebra::{DMatrix, DVector, Rotation3, UnitQuaternion};
use serde::Serialize;

/// Knots at most this far apart, s: a cubic spline's error is at most `5/384 h^4 |q''''|`,
/// 1e-9 rad for a joint swinging 1 rad at 1.6 rad/s (a 4 s circle).
pub const KNOT_SPACING: f64 = 0.01;
/// Knots a path may have: a path of hours spaces them wider.
pub const MAX_KNOTS: usize = 20_000;
/// A knot whose point stays farther than this from the path is out of reach, m (or rad for
/// the orientation).
pub const REACH_TOLERANCE: f64 = 1e-4;
/// A closed shape whose joints come back within this after a period closes, rad (the solves
/// converge to 1e-12; a gap closed by the spline's last segment bends it by `6 gap / h^2`,
/// 6e-4 rad/s^2 at this gap).
pub const CLOSURE_TOLERANCE: f64 = 1e-8;
/// Near a singularity: the task Jacobian's smallest singular value below this fraction of
/// the arm's reach per radian (orientation rows are scaled by the reach, so they are in m/rad
/// too). The inverse kinematics damps there (Maciejewski's damping, up to this value).
pub const SINGULAR_FRACTION: f64 = 0.01;

const MAX_ITERATIONS: usize = 100;
/// Largest joint step of one iteration, rad: keeps the first solve from the posture sane.
const MAX_STEP: f64 = 0.5;

/// What resolving a path found wrong with it: warnings as data, each over the span of knots
/// where it held, with the worst value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathWarning {
    pub kind: PathWarningKind,
    /// The first and last knot where it held, s.
    pub from: f64,
    pub to: f64,
    /// The worst distance (m), singular value (m/rad) or gap (rad).
    pub worst: f64,
    /// The singular-value threshold, m/rad (for a singularity).
    pub threshold: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PathWarningKind {
    /// The inverse kinematics did not bring the point onto the path.
    OutOfReach,
    /// It did not give the link the orientation held.
    OrientationOutOfReach,
    /// The task Jacobian's smallest singular value fell below the threshold.
    NearSingularity,
    /// After one period the joints did not come back to where they started.
    NotClosed,
}

impl std::fmt::Display for PathWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let when = if self.to > self.from {
            format!("from t = {:.3} s to {:.3} s", self.from, self.to)
        } else {
            format!("at t = {:.3} s", self.from)
        };
        match self.kind {
            PathWarningKind::OutOfReach => write!(
                f,
                "the path leaves the arm's workspace {when}: the point stays up to {:.1} mm from it",
                self.worst * 1e3
            ),
            PathWarningKind::OrientationOutOfReach => write!(
                f,
                "the arm cannot hold the link's orientation {when}: it turns up to {:.4} rad from it",
                self.worst
            ),
            PathWarningKind::NearSingularity => write!(
                f,
                "the path comes near a singularity {when}: the Jacobian's smallest singular value \
                 falls to {:.4} m/rad, below {:.4} (1% of the reach per radian), and the inverse \
                 kinematics damps there",
                self.worst, self.threshold
            ),
            PathWarningKind::NotClosed => write!(
                f,
                "the path does not close in joint space: after one period the joints are {:.3} rad \
                 from where they started, and the reference jumps back there every period",
                self.worst
            ),
        }
    }
}

/// The resolved reference: q at evenly spaced knots and the spline's second derivatives there.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedPath {
    pub(super) joints: usize,
    pub(super) span: PathSpan,
    /// A closed shape whose joints came back: its spline wraps round. (One that did not runs
    /// from the first knot to the last, and jumps back each period.)
    pub(super) closed: bool,
    /// Time of the first knot and the spacing, s.
    pub(super) start: f64,
    pub(super) spacing: f64,
    pub(super) positions: Vec<JointVector>,
    pub(super) curvatures: Vec<JointVector>,
    /// A followed target's q_d' at the knots, for the cubic Hermite segments between them
    /// (empty: the spline's curvatures give the segments).
    pub(super) velocities: Vec<JointVector>,
    pub warnings: Vec<PathWarning>,
    /// A followed target's samples it was resolved with.
    pub(super) samples_resolved: usize,
}

/// Knots a follow path may have: half an hour at [`KNOT_SPACING`].
pub const MAX_FOLLOW_KNOTS: usize = 200_000;

/// The point (and orientation) the inverse kinematics places, and its workspace.
pub(super) struct Task<'a> {
    model: &'a ArmModel,
    data: ArmData,
    at: BodyPoint,
    joints: usize,
    /// The orientation to hold, world frame.
    rotation: Option<Mat3>,
    /// The task's rows: x, y (a planar arm), z, and three of orientation times `reach`.
    rows: usize,
    pub(super) reach: f64,
}

/// One solve's result.
pub(super) struct Solution {
    pub(super) q: JointVector,
    /// How far the point stays from the target, m, and the link from its orientation, rad.
    position_miss: f64,
    turn_miss: f64,
    smallest_singular_value: f64,
}

impl<'a> Task<'a> {
    pub(super) fn new(
        model: &'a ArmModel,
        path: &ToolPath,
        at: BodyPoint,
        posture: &JointVector,
    ) -> Self {
        let joints = model.dof();
        let mut task = Self {
            model,
            data: ArmData::new(model),
            at,
            joints,
            rotation: None,
            rows: if matches!(model, ArmModel::Planar(_)) {
                2
            } else {
                3
            },
            reach: model.reach().max(1e-3),
        };
        if path.orientation
            && let Some(body) = at.body
        {
            frames::point_jacobian(model, &mut task.data, posture, &at);
            task.rotation = frames::body_rotation(model, &task.data, body).map(|(r, _)| r);
            task.rows = if task.rotation.is_some() { 6 } else { 3 };
        }
        task
    }

    /// The task error (target minus where the point is; the orientation's as an axis times
    /// its angle, times the reach) and the task Jacobian at `q`.
    fn error_and_jacobian(
        &mut self,
        q: &JointVector,
        target: &Vec3,
    ) -> (DVector<f64>, DMatrix<f64>) {
        let point = frames::point_jacobian(self.model, &mut self.data, q, &self.at);
        let mut error = DVector::zeros(self.rows);
        let mut jacobian = DMatrix::zeros(self.rows, self.joints);
        for r in 0..self.rows.min(3) {
            error[r] = target[r] - point.position[r];
            for j in 0..self.joints {
                jacobian[(r, j)] = point.rows[r][j];
            }
        }
        if let (Some(goal), Some(body)) = (self.rotation, self.at.body)
            && let Some((rotation, angular)) = frames::body_rotation(self.model, &self.data, body)
        {
            let turn = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                goal * rotation.transpose(),
            ))
            .scaled_axis();
            for r in 0..3 {
                error[3 + r] = self.reach * turn[r];
                for j in 0..self.joints {
                    jacobian[(3 + r, j)] = self.reach * angular[r][j];
                }
            }
        }
        (error, jacobian)
    }

    /// Damped least squares from `start` towards `target`, the joints to spare pulled to
    /// `posture`: `dq = J# e + (1 - V V')(posture - q)`, with `J = U S V'`,
    /// `J# = V S/(S^2 + l^2) U'` and `l^2 = eps^2 (1 - (s_min/eps)^2)` below `s_min = eps`,
    /// none above (Maciejewski). At convergence the point is on the path and, of the joint
    /// vectors that put it there, q is the nearest to the posture (to first order).
    pub(super) fn solve(
        &mut self,
        target: &Vec3,
        start: &JointVector,
        posture: &JointVector,
    ) -> Solution {
        let n = self.joints;
        let threshold = SINGULAR_FRACTION * self.reach;
        let mut q = *start;
        let mut smallest = f64::INFINITY;
        // The error and Jacobian at q: each accepted step's trial gives the next ones.
        let (mut error, mut jacobian) = self.error_and_jacobian(&q, target);
        for _ in 0..MAX_ITERATIONS {
            // nalgebra's SVD would iterate forever on a NaN.
            if !error.iter().chain(jacobian.iter()).all(|x| x.is_finite()) {
                break;
            }
            let Some(svd) = jacobian.clone().try_svd(true, true, f64::EPSILON, 1000) else {
                break;
            };
            let (Some(u), Some(v_t)) = (&svd.u, &svd.v_t) else {
                break;
            };
            let sigma = &svd.singular_values;
            smallest = sigma.min();
            let damping = if smallest < threshold {
                threshold * threshold * (1.0 - (smallest / threshold).powi(2))
            } else {
                0.0
            };
            let to_posture = DVector::from_iterator(n, (0..n).map(|j| posture[j] - q[j]));
            let task_part = u.transpose() * &error;
            let posture_part = v_t * &to_posture;
            let mut combined = DVector::zeros(sigma.len());
            // The posture acts in the task's null space alone (every right singular vector's
            // part taken out), so near a singularity it does not fight the damped task.
            for k in 0..sigma.len() {
                let s = sigma[k];
                let denominator = s * s + damping;
                let task = if denominator > 0.0 {
                    s * task_part[k] / denominator
                } else {
                    0.0
                };
                combined[k] = task - posture_part[k];
            }
            let mut step = v_t.transpose() * combined + to_posture;
            let size = step.norm();
            if size > MAX_STEP {
                step *= MAX_STEP / size;
            }
            // Halve a step that takes the point farther from a target out of reach (or one
            // the linearisation misjudged); within 1 nm of it, steps toward the posture go.
            let before = error.norm().max(1e-9);
            let mut trial = None;
            for _ in 0..20 {
                let at = std::array::from_fn(|j| if j < n { q[j] + step[j] } else { 0.0 });
                let (trial_error, trial_jacobian) = self.error_and_jacobian(&at, target);
                let norm = trial_error.norm();
                trial = Some((at, trial_error, trial_jacobian));
                if norm.is_finite() && norm <= before {
                    break;
                }
                step *= 0.5;
            }
            if let Some(accepted) = trial {
                (q, error, jacobian) = accepted;
            }
            if step.amax() < 1e-12 {
                break;
            }
        }
        let position = error.rows(0, self.rows.min(3)).norm();
        let turn = match self.rows {
            6 => error.rows(3, 3).norm() / self.reach,
            _ => 0.0,
        };
        let singular = jacobian
            .try_svd(false, false, f64::EPSILON, 1000)
            .map_or(0.0, |svd| svd.singular_values.min());
        let finite = |miss: f64| {
            if miss.is_finite() {
                miss
            } else {
                f64::INFINITY
            }
        };
        Solution {
            q,
            position_miss: finite(position),
            turn_miss: finite(turn),
            smallest_singular_value: smallest.min(singular),
        }
    }
}

/// Spans of knots where a warning holds, gathered as the knots are solved.
#[derive(Default)]
pub(super) struct Warnings(pub(super) Vec<PathWarning>);

impl Warnings {
    /// What the solve of the knot at `time` shows: a point or orientation out of reach, a
    /// Jacobian near a singularity (below `threshold`).
    pub(super) fn note_solution(&mut self, solution: &Solution, at: (f64, f64), threshold: f64) {
        for (kind, miss) in [
            (PathWarningKind::OutOfReach, solution.position_miss),
            (PathWarningKind::OrientationOutOfReach, solution.turn_miss),
        ] {
            if miss > REACH_TOLERANCE {
                self.note(kind, at, (miss, 0.0), f64::max);
            }
        }
        if solution.smallest_singular_value < threshold {
            let value = solution.smallest_singular_value;
            self.note(
                PathWarningKind::NearSingularity,
                at,
                (value, threshold),
                f64::min,
            );
        }
    }

    /// Most spans of one kind: past them the last one grows.
    const MAX_SPANS: usize = 8;

    /// That the knot at `time` (`spacing` after the last) shows `kind` with `value`.
    fn note(
        &mut self,
        kind: PathWarningKind,
        (time, spacing): (f64, f64),
        (value, threshold): (f64, f64),
        worse: fn(f64, f64) -> f64,
    ) {
        let spans = self.0.iter().filter(|w| w.kind == kind).count();
        if let Some(last) = self.0.iter_mut().rev().find(|w| w.kind == kind)
            && (time - last.to <= 1.5 * spacing || spans >= Self::MAX_SPANS)
        {
            last.to = time;
            last.worst = worse(last.worst, value);
            return;
        }
        self.0.push(PathWarning {
            kind,
            from: time,
            to: time,
            worst: value,
            threshold,
        });
    }
}

/// Resolves `path` on `model` into joint space, starting from `posture` (rad); a followed
/// target goes through [`super::follow_path::resolve_follow`] instead ([`resolve_cached`]
/// picks). The link must
/// exist (the configuration's check has made sure); a shape of no length (not validated)
/// holds the posture's solution.
pub fn resolve(model: &ArmModel, path: &ToolPath, posture: &JointVector) -> ResolvedPath {
    let joints = model.dof();
    let at = tool_point(model, path);
    let span = path.shape.span();
    let periodic = matches!(span, PathSpan::Periodic { .. });
    let (start, length) = span.window();
    let (start, length) = match start.is_finite() && length.is_finite() && length > 0.0 {
        true => (start, length),
        false => (0.0, 0.0),
    };
    let intervals = match length > 0.0 {
        true => ((length / KNOT_SPACING).ceil() as usize).clamp(64, MAX_KNOTS),
        false => 0,
    };
    let spacing = if intervals > 0 {
        length / intervals as f64
    } else {
        0.0
    };
    let mut task = Task::new(model, path, at, posture);
    let threshold = SINGULAR_FRACTION * task.reach;
    let mut warnings = Warnings::default();
    let mut positions: Vec<JointVector> = Vec::with_capacity(intervals + 1);
    for k in 0..=intervals {
        let t = start + k as f64 * spacing;
        let guess = match positions.as_slice() {
            [.., before, last] => std::array::from_fn(|j| 2.0 * last[j] - before[j]),
            [last] => *last,
            [] => *posture,
        };
        let solution = task.solve(&path.position_at(t), &guess, posture);
        warnings.note_solution(&solution, (t, spacing), threshold);
        positions.push(solution.q);
    }
    // A closed shape's last knot is its first again, a period on, where the joints come back.
    let mut closed = false;
    if periodic && intervals > 0 {
        let (first, last) = (positions[0], positions[intervals]);
        let gap = (0..joints)
            .map(|j| (last[j] - first[j]).abs())
            .fold(0.0, f64::max);
        closed = gap <= CLOSURE_TOLERANCE;
        if closed {
            positions.pop();
        } else {
            warnings.note(
                PathWarningKind::NotClosed,
                (length, spacing),
                (gap, 0.0),
                f64::max,
            );
        }
    }
    let ends = match (closed, periodic) {
        (true, _) => Ends::Wrapping,
        (false, true) => Ends::Free,
        (false, false) => Ends::AtRest,
    };
    let curvatures = spline_curvatures(&positions, spacing, ends, joints);
    let span = match (periodic, length > 0.0) {
        (true, true) => PathSpan::Periodic { period: length },
        _ => PathSpan::Between {
            start,
            end: start + length,
        },
    };
    ResolvedPath {
        joints,
        span,
        closed,
        start,
        spacing,
        positions,
        curvatures,
        velocities: Vec::new(),
        warnings: warnings.0,
        samples_resolved: 0,
    }
}

/// The point a path moves, on the body it rides (its link must exist: the configuration's
/// check has made sure; else it is taken on the base).
pub(super) fn tool_point(model: &ArmModel, path: &ToolPath) -> BodyPoint {
    model
        .body_point(&path.link, path.point)
        .unwrap_or(BodyPoint {
            body: None,
            point: path.point,
        })
}

/// How a spline ends.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Ends {
    /// Round from the last knot to the first (a closed shape).
    Wrapping,
    /// At rest at both ends (waypoints).
    AtRest,
    /// No bending at either end (a closed shape that did not close: it jumps back there).
    Free,
}

/// The cubic spline's second derivatives `M_k` at the knots: `M_(k-1) + 4 M_k + M_(k+1) =
/// 6 (q_(k+1) - 2 q_k + q_(k-1)) / h^2` inside; wrapping round, at rest at both ends
/// (`2 M_0 + M_1 = 6 (q_1 - q_0) / h^2`, and its mirror), or free there (`M = 0`).
/// Gauss-Seidel: the rows are diagonally dominant, each sweep shrinks the error at least
/// twofold.
fn spline_curvatures(q: &[JointVector], h: f64, ends: Ends, joints: usize) -> Vec<JointVector> {
    let count = q.len();
    let mut m = vec![ZERO_VECTOR; count];
    if count < 2 || h <= 0.0 {
        return m;
    }
    let scale = 6.0 / (h * h);
    for _ in 0..200 {
        let mut change: f64 = 0.0;
        let mut largest: f64 = 0.0;
        for k in 0..count {
            let last = k == count - 1;
            for j in 0..joints {
                let value = match (ends, k) {
                    (Ends::Free, _) if k == 0 || last => 0.0,
                    (Ends::AtRest, 0) => (scale * (q[1][j] - q[0][j]) - m[1][j]) / 2.0,
                    (Ends::AtRest, _) if last => {
                        (scale * (q[k - 1][j] - q[k][j]) - m[k - 1][j]) / 2.0
                    }
                    _ => {
                        let before = (k + count - 1) % count;
                        let after = (k + 1) % count;
                        let rhs = scale * (q[after][j] - 2.0 * q[k][j] + q[before][j]);
                        (rhs - m[before][j] - m[after][j]) / 4.0
                    }
                };
                change = change.max((value - m[k][j]).abs());
                largest = largest.max(value.abs());
                m[k][j] = value;
            }
        }
        if change <= 1e-14 * largest.max(1e-300) {
            break;
        }
    }
    m
}

impl ResolvedPath {
    pub fn joints(&self) -> usize {
        self.joints
    }

    /// How many knots the inverse kinematics solved (the cost of the build).
    pub fn knots(&self) -> usize {
        self.positions.len()
    }

    /// q_d, q_d', q_d'' at `t`, from the spline's segment there: exact derivatives of one
    /// another (held still before and after waypoints).
    #[inline]
    pub fn evaluate(&self, t: f64, out: &mut JointReference) {
        let (local, moving) = match self.span {
            PathSpan::Periodic { period } => (t.rem_euclid(period), true),
            PathSpan::Between { start, end } => {
                (t.max(start).min(end) - start, t > start && t < end)
            }
        };
        let count = self.positions.len();
        let h = self.spacing;
        if count < 2 || h <= 0.0 {
            out.position[..self.joints].copy_from_slice(&self.positions[0][..self.joints]);
            out.velocity = ZERO_VECTOR;
            out.acceleration = ZERO_VECTOR;
            return;
        }
        if !self.velocities.is_empty() {
            return self.evaluate_hermite(local, moving, out);
        }
        // A closed path's last segment runs from the last knot back to the first.
        let segments = if self.closed { count } else { count - 1 };
        let k = ((local / h) as usize).min(segments - 1);
        let u = (local / h - k as f64).clamp(0.0, 1.0);
        let w = 1.0 - u;
        let next = (k + 1) % count;
        let (q0, q1) = (&self.positions[k], &self.positions[next]);
        let (m0, m1) = (&self.curvatures[k], &self.curvatures[next]);
        let still = if moving { 1.0 } else { 0.0 };
        for j in 0..self.joints.min(MAX_JOINTS) {
            out.position[j] = w * q0[j]
                + u * q1[j]
                + h * h / 6.0 * ((w * w * w - w) * m0[j] + (u * u * u - u) * m1[j]);
            out.velocity[j] = still
                * ((q1[j] - q0[j]) / h
                    + h / 6.0 * (-(3.0 * w * w - 1.0) * m0[j] + (3.0 * u * u - 1.0) * m1[j]));
            out.acceleration[j] = still * (w * m0[j] + u * m1[j]);
        }
    }
}
