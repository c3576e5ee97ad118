//! A followed target resolved into joint space (`PathShape::Follow`): knots exactly
//! [`KNOT_SPACING`] apart, q_d by the path's inverse kinematics, q_d' from the point's velocity,
//! cubic Hermite segments between (docs/model.md, "A target followed"). A knot depends only on
//! the samples up to its time and the knots before it, so samples added later leave the knots
//! before them as they were: they are reused, bit for bit.

use super::follow::{FollowWalker, Followed};
use super::path::{PathShape, PathSpan, ToolPath};
use super::reference::JointReference;
use super::resolve::{
    self, KNOT_SPACING, MAX_FOLLOW_KNOTS, ResolvedPath, SINGULAR_FRACTION, Task, Warnings,
};
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::model::arm::ArmModel;

/// The knot `point` (position and velocity) of a path through `task`: solved from the last two
/// knots' extrapolation (the posture at the first), its warnings noted.
fn follow_knot(
    task: &mut Task<'_>,
    (t, spacing): (f64, f64),
    point: &Followed,
    (positions, posture): (&[JointVector], &JointVector),
    warnings: &mut Warnings,
) -> (JointVector, JointVector) {
    let guess = match positions {
        [.., before, last] => std::array::from_fn(|j| 2.0 * last[j] - before[j]),
        [last] => *last,
        [] => *posture,
    };
    let solution = task.solve(&point.position, &guess, posture);
    warnings.note_solution(&solution, (t, spacing), SINGULAR_FRACTION * task.reach);
    // q_d' is the rate of the solution itself, which on an arm with joints to spare also
    // drifts through them toward the posture (J# r' alone would miss that): a central
    // difference of the solves at r -+ eps r', each from the knot's q (the solves converge to
    // 1e-12 rad, so the difference is good to 1e-8 rad/s, its truncation eps^2 |q'''| / 6).
    let step = point.velocity * TANGENT_TIME;
    let ahead = task.solve(&(point.position + step), &solution.q, posture).q;
    let behind = task.solve(&(point.position - step), &solution.q, posture).q;
    let velocity = std::array::from_fn(|j| (ahead[j] - behind[j]) / (2.0 * TANGENT_TIME));
    (solution.q, velocity)
}

/// The time step of a knot's tangent, s.
const TANGENT_TIME: f64 = 1e-4;

/// A followed target in joint space: knots every [`KNOT_SPACING`] from the first sample to
/// the span's end, each solved from the two before it, q_d' there the solution's rate,
/// cubic Hermite segments between (so q_d' and q_d'' are exact derivatives of q_d, q_d''
/// bounded within each segment). A knot depends only on the samples up to its time and the
/// knots before it: resolved again with samples added after `prefix`'s, the knots before the
/// first new sample are `prefix`'s, taken as they are, bit for bit.
pub fn resolve_follow(
    model: &ArmModel,
    path: &ToolPath,
    posture: &JointVector,
    prefix: Option<&ResolvedPath>,
) -> ResolvedPath {
    let PathShape::Follow {
        samples, bandwidth, ..
    } = &path.shape
    else {
        return resolve::resolve(model, path, posture);
    };
    let joints = model.dof();
    let at = resolve::tool_point(model, path);
    let (start, length) = path.shape.span().window();
    let spacing = KNOT_SPACING;
    let intervals = match start.is_finite() && length.is_finite() && length > 0.0 {
        true => ((length / spacing).ceil() as usize).min(MAX_FOLLOW_KNOTS),
        false => 0,
    };
    // The prefix's knots before its first new sample's time, and its warnings before them.
    let first_new = prefix
        .map(|p| p.samples_resolved)
        .and_then(|count| samples.get(count))
        .map_or(f64::INFINITY, |s| s.time);
    let kept = prefix.filter(|p| p.start == start && p.spacing == spacing);
    // The knots strictly before it, counted as their times are computed.
    let keep = kept.map_or(0, |p| {
        let time = |k: usize| start + k as f64 * spacing;
        let limit = p.positions.len().min(intervals + 1);
        let mut keep = (((first_new - start) / spacing).max(0.0) as usize).min(limit);
        while keep > 0 && time(keep - 1) >= first_new {
            keep -= 1;
        }
        while keep < limit && time(keep) < first_new {
            keep += 1;
        }
        keep
    });
    let mut positions: Vec<JointVector> = Vec::with_capacity(intervals + 1);
    let mut velocities: Vec<JointVector> = Vec::with_capacity(intervals + 1);
    let mut warnings = Warnings::default();
    if let Some(p) = kept {
        positions.extend_from_slice(&p.positions[..keep]);
        velocities.extend_from_slice(&p.velocities[..keep]);
        let end = start + keep as f64 * spacing;
        warnings.0 = (p.warnings.iter().filter(|w| w.to < end).cloned()).collect();
    }
    let mut task = Task::new(model, path, at, posture);
    let mut walker = FollowWalker::new(samples, *bandwidth);
    for k in keep..=intervals {
        let t = start + k as f64 * spacing;
        let point = walker.at(t);
        let (q, dq) = follow_knot(
            &mut task,
            (t, spacing),
            &point,
            (&positions, posture),
            &mut warnings,
        );
        positions.push(q);
        velocities.push(dq);
    }
    ResolvedPath {
        joints,
        span: PathSpan::Between {
            start,
            end: start + intervals as f64 * spacing,
        },
        closed: false,
        start,
        spacing,
        positions,
        curvatures: Vec::new(),
        velocities,
        warnings: warnings.0,
        samples_resolved: samples.len(),
    }
}

impl ResolvedPath {
    /// A followed target's cubic Hermite segment at `local` s after the first knot (held
    /// still outside the span).
    pub(super) fn evaluate_hermite(&self, local: f64, moving: bool, out: &mut JointReference) {
        let h = self.spacing;
        let count = self.positions.len().min(self.velocities.len());
        let k = ((local / h) as usize).min(count - 2);
        let u = (local / h - k as f64).clamp(0.0, 1.0);
        let (u2, u3) = (u * u, u * u * u);
        let (q0, q1) = (&self.positions[k], &self.positions[k + 1]);
        let (v0, v1) = (&self.velocities[k], &self.velocities[k + 1]);
        let still = if moving { 1.0 } else { 0.0 };
        for j in 0..self.joints.min(MAX_JOINTS) {
            let (a, b, c, d) = (q0[j], h * v0[j], q1[j], h * v1[j]);
            out.position[j] = (2.0 * u3 - 3.0 * u2 + 1.0) * a
                + (u3 - 2.0 * u2 + u) * b
                + (-2.0 * u3 + 3.0 * u2) * c
                + (u3 - u2) * d;
            out.velocity[j] = still
                * ((6.0 * u2 - 6.0 * u) * a
                    + (3.0 * u2 - 4.0 * u + 1.0) * b
                    + (-6.0 * u2 + 6.0 * u) * c
                    + (3.0 * u2 - 2.0 * u) * d)
                / h;
            out.acceleration[j] = still
                * ((12.0 * u - 6.0) * a
                    + (6.0 * u - 4.0) * b
                    + (6.0 - 12.0 * u) * c
                    + (6.0 * u - 2.0) * d)
                / (h * h);
        }
    }
}

/// The earliest time a sample may be added to a followed target starting at `start` while the
/// runs stand at `time`: the second knot after it. The segment the runs are in ends at the
/// knot after `time`, so no knot they have used changes.
pub fn earliest_new_sample(start: f64, time: f64) -> f64 {
    start + (((time - start) / KNOT_SPACING).floor() + 2.0) * KNOT_SPACING
}

/// Whether `new` adds samples to `old`'s followed target that come earlier than
/// [`earliest_new_sample`] at `time`: they would change knots the runs have used.
pub fn adds_to_the_past(old: &Option<ToolPath>, new: &Option<ToolPath>, time: f64) -> bool {
    let (Some(old), Some(new)) = (old, new) else {
        return false;
    };
    let (
        PathShape::Follow {
            samples: before, ..
        },
        PathShape::Follow { samples: after, .. },
    ) = (&old.shape, &new.shape)
    else {
        return false;
    };
    let start = before.first().map_or(0.0, |s| s.time);
    let first_new = after.get(before.len()).filter(|_| new.extends(old));
    first_new.is_some_and(|sample| sample.time < earliest_new_sample(start, time))
}
