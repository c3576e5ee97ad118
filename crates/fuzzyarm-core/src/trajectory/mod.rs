//! Reference trajectories: per joint, each with analytic qd, qd', qd''; or a tool's path in
//! task space ([`path`]), resolved into joint space by inverse kinematics ([`resolve`]).

pub mod follow;
pub mod follow_path;
pub mod path;
mod reference;
pub mod resolve;
mod scripted;

use crate::model::ArmModel;
pub use path::{PathPlane, PathShape, ToolPath, Waypoint};
pub use reference::JointReference;
pub use resolve::{PathWarning, PathWarningKind, ResolvedPath};
pub use scripted::{ReferenceScript, ScriptedReference};

use crate::check::{ANGLE, Checker, Range, TIME};
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::trig::CellSinCos;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The desired motion of one joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum JointTrajectory {
    /// `offset + amplitude * sin(angular_frequency * t + phase)` (paper: sin t).
    Sine {
        /// rad
        #[schemars(transform = JointTrajectory::AMPLITUDE.schema())]
        amplitude: f64,
        /// rad/s
        #[schemars(transform = JointTrajectory::ANGULAR_FREQUENCY.schema())]
        angular_frequency: f64,
        /// rad
        #[serde(default)]
        #[schemars(transform = ANGLE.schema())]
        phase: f64,
        /// rad
        #[serde(default)]
        #[schemars(transform = ANGLE.schema())]
        offset: f64,
    },
    /// `initial` before `time`, `target` from then on (velocity and acceleration zero).
    Step {
        /// rad
        #[serde(default)]
        #[schemars(transform = ANGLE.schema())]
        initial: f64,
        /// rad
        #[schemars(transform = ANGLE.schema())]
        target: f64,
        /// s
        #[schemars(transform = TIME.schema())]
        time: f64,
    },
    /// Minimum-jerk move from `start` to `goal` over `[start_time, start_time + duration]`.
    MinimumJerk {
        /// rad
        #[schemars(transform = ANGLE.schema())]
        start: f64,
        /// rad
        #[schemars(transform = ANGLE.schema())]
        goal: f64,
        /// s
        #[serde(default)]
        #[schemars(transform = TIME.schema())]
        start_time: f64,
        /// s
        #[schemars(transform = JointTrajectory::DURATION.schema())]
        duration: f64,
    },
}

/// One trajectory per joint, or a script for them all.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Trajectory {
    Joints(Vec<JointTrajectory>),
    Script(ReferenceScript),
}

impl Default for Trajectory {
    fn default() -> Self {
        Trajectory::Joints(Vec::new())
    }
}

impl From<Vec<JointTrajectory>> for Trajectory {
    fn from(joints: Vec<JointTrajectory>) -> Self {
        Trajectory::Joints(joints)
    }
}

/// The per-joint trajectories (none for a script), to read and edit as a slice.
impl std::ops::Deref for Trajectory {
    type Target = [JointTrajectory];
    fn deref(&self) -> &[JointTrajectory] {
        match self {
            Trajectory::Joints(joints) => joints,
            Trajectory::Script(_) => &[],
        }
    }
}

impl std::ops::DerefMut for Trajectory {
    fn deref_mut(&mut self) -> &mut [JointTrajectory] {
        match self {
            Trajectory::Joints(joints) => joints,
            Trajectory::Script(_) => &mut [],
        }
    }
}

impl<'a> IntoIterator for &'a Trajectory {
    type Item = &'a JointTrajectory;
    type IntoIter = std::slice::Iter<'a, JointTrajectory>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl Trajectory {
    /// Neither a trajectory per joint nor a script (a path gives the reference).
    pub fn is_unset(&self) -> bool {
        matches!(self, Trajectory::Joints(joints) if joints.is_empty())
    }

    /// No reference of its own: a path's, from now on.
    pub fn clear(&mut self) {
        *self = Trajectory::default();
    }

    /// The first `joints` per-joint trajectories (a script stays whole).
    pub fn truncate(&mut self, joints: usize) {
        if let Trajectory::Joints(list) = self {
            list.truncate(joints);
        }
    }

    pub fn script(&self) -> Option<&ReferenceScript> {
        match self {
            Trajectory::Script(script) => Some(script),
            Trajectory::Joints(_) => None,
        }
    }
}

/// A list reads as one trajectory per joint, a map as a script: each with its own errors
/// (an untagged enum would only say that neither matched).
impl<'de> Deserialize<'de> for Trajectory {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Trajectory;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a list of one trajectory per joint, or {\"kind\": \"script\", \"source\": ...}",
                )
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                seq: A,
            ) -> Result<Trajectory, A::Error> {
                let deserializer = serde::de::value::SeqAccessDeserializer::new(seq);
                Vec::deserialize(deserializer).map(Trajectory::Joints)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<Trajectory, A::Error> {
                let deserializer = serde::de::value::MapAccessDeserializer::new(map);
                ReferenceScript::deserialize(deserializer)
                    .map(Trajectory::Script)
                    .map_err(|error| {
                        serde::de::Error::custom(format!(
                            "a map here is a scripted reference, {{\"kind\": \"script\", \"source\": ...}}; \
                             one trajectory per joint is a list ({error})"
                        ))
                    })
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

/// Desired position, velocity and acceleration of one joint.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reference {
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl JointTrajectory {
    pub const AMPLITUDE: Range = Range::non_negative(100.0);
    pub const ANGULAR_FREQUENCY: Range = Range::non_negative(1e4);
    pub const DURATION: Range = Range::positive(1e6);

    pub fn check(&self, check: &mut Checker) {
        // One arm a variant, naming its fields as `at_with` does: alike in shape only.
        match *self {
            JointTrajectory::Sine {
                amplitude,
                angular_frequency,
                phase,
                offset,
            } => {
                check.range("amplitude", amplitude, Self::AMPLITUDE);
                check.range(
                    "angular_frequency",
                    angular_frequency,
                    Self::ANGULAR_FREQUENCY,
                );
                check.range("phase", phase, ANGLE);
                check.range("offset", offset, ANGLE);
            }
            JointTrajectory::Step {
                initial,
                target,
                time,
            } => {
                check.range("initial", initial, ANGLE);
                check.range("target", target, ANGLE);
                check.range("time", time, TIME);
            }
            JointTrajectory::MinimumJerk {
                start,
                goal,
                start_time,
                duration,
            } => {
                check.range("start", start, ANGLE);
                check.range("goal", goal, ANGLE);
                check.range("start_time", start_time, TIME);
                check.range("duration", duration, Self::DURATION);
            }
        }
    }

    /// The reference at `t`.
    pub fn at(&self, t: f64) -> Reference {
        self.at_with(t, &mut CellSinCos::default())
    }

    /// The reference at `t`, the sine's phase through `phase_cell` (a simulation keeps one
    /// per joint: the phase moves by w dt per step, far less than a cell).
    #[inline(always)]
    pub fn at_with(&self, t: f64, phase_cell: &mut CellSinCos) -> Reference {
        match *self {
            JointTrajectory::Sine {
                amplitude,
                angular_frequency: w,
                phase,
                offset,
            } => {
                let (s, c) = phase_cell.sin_cos(w * t + phase);
                Reference {
                    position: offset + amplitude * s,
                    velocity: amplitude * w * c,
                    acceleration: -amplitude * w * w * s,
                }
            }
            JointTrajectory::Step {
                initial,
                target,
                time,
            } => Reference {
                position: if t >= time { target } else { initial },
                ..Default::default()
            },
            JointTrajectory::MinimumJerk {
                start,
                goal,
                start_time,
                duration,
            } => {
                let tau = ((t - start_time) / duration).clamp(0.0, 1.0);
                let delta = goal - start;
                let (t2, t3) = (tau * tau, tau * tau * tau);
                let inside = t > start_time && t < start_time + duration;
                let scale = if inside { 1.0 } else { 0.0 };
                Reference {
                    position: start + delta * t3 * (10.0 - 15.0 * tau + 6.0 * t2),
                    velocity: scale * delta * 30.0 * t2 * (1.0 - tau).powi(2) / duration,
                    acceleration: scale * delta * 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau)
                        / (duration * duration),
                }
            }
        }
    }
}

/// The joint-space reference a simulation follows: a trajectory per joint, a script for the
/// whole arm, or a tool path resolved into joint space when the simulation was built.
#[derive(Debug, Clone, PartialEq)]
pub enum Plan {
    Joints(Vec<JointTrajectory>),
    Script(ScriptedReference),
    Path(std::sync::Arc<ResolvedPath>),
}

impl Plan {
    /// The configuration's reference on `model` (a path is resolved from its posture, or
    /// from `initial` where it gives none); a script that does not compile is an error.
    pub fn new(
        model: &crate::model::ArmModel,
        trajectory: &Trajectory,
        path: Option<&ToolPath>,
        initial: &JointVector,
    ) -> Result<Self, crate::script::ScriptError> {
        if let Some(path) = path {
            let posture = match path.posture.is_empty() {
                true => *initial,
                false => crate::linalg::vector_from_slice(&path.posture),
            };
            return Ok(Plan::Path(resolve_cached(model, path, &posture)));
        }
        Ok(match trajectory {
            Trajectory::Joints(joints) => Plan::Joints(joints.clone()),
            Trajectory::Script(script) => {
                Plan::Script(ScriptedReference::compile(script.source(), model.dof())?)
            }
        })
    }

    /// What resolving the path warned of (nothing for joint trajectories).
    pub fn warnings(&self) -> &[PathWarning] {
        match self {
            Plan::Joints(_) | Plan::Script(_) => &[],
            Plan::Path(path) => &path.warnings,
        }
    }

    /// [`evaluate_n`], the script, or the resolved path's spline at `t`; a script's fault
    /// leaves NaN in `out` and says why.
    #[inline(always)]
    pub fn evaluate_n<const N: usize>(
        &self,
        t: f64,
        phases: &mut [CellSinCos; MAX_JOINTS],
        out: &mut JointReference,
    ) -> Result<(), String> {
        match self {
            Plan::Joints(joints) => evaluate_n::<N>(joints, t, phases, out),
            Plan::Script(script) => return script.evaluate(t, out),
            Plan::Path(path) => path.evaluate(t, out),
        }
        Ok(())
    }

    /// [`evaluate`], the script, or the resolved path's spline at `t` (as [`Plan::evaluate_n`]).
    pub fn evaluate(
        &self,
        t: f64,
        phases: &mut [CellSinCos; MAX_JOINTS],
        out: &mut JointReference,
    ) -> Result<(), String> {
        match self {
            Plan::Joints(joints) => evaluate(joints, t, phases, out),
            Plan::Script(script) => return script.evaluate(t, out),
            Plan::Path(path) => path.evaluate(t, out),
        }
        Ok(())
    }
}

/// A path resolved into joint space ([`resolve::resolve`], or a followed target's
/// [`follow_path::resolve_follow`]), remembering the last few paths resolved: every run of a comparison, a sweep's
/// cells and the pinned designs resolve the same path.
pub fn resolve_cached(
    model: &ArmModel,
    path: &ToolPath,
    posture: &JointVector,
) -> std::sync::Arc<ResolvedPath> {
    type Entry = (
        ArmModel,
        ToolPath,
        [u64; MAX_JOINTS],
        std::sync::Arc<ResolvedPath>,
    );
    static CACHE: std::sync::Mutex<Vec<Entry>> = std::sync::Mutex::new(Vec::new());
    const KEPT: usize = 4;
    let bits = posture.map(f64::to_bits);
    let same = |entry: &Entry| entry.2 == bits && entry.1 == *path && entry.0 == *model;
    if let Ok(cache) = CACHE.lock()
        && let Some(entry) = cache.iter().find(|e| same(e))
    {
        return entry.3.clone();
    }
    // A followed target with samples added: the entry it extends gives its knots before them.
    let extended = CACHE.lock().ok().and_then(|cache| {
        (cache.iter().rev())
            .find(|e| e.2 == bits && e.0 == *model && path.extends(&e.1))
            .map(|e| e.3.clone())
    });
    let resolved = std::sync::Arc::new(match extended {
        Some(prefix) => follow_path::resolve_follow(model, path, posture, Some(&prefix)),
        None if matches!(path.shape, PathShape::Follow { .. }) => {
            follow_path::resolve_follow(model, path, posture, None)
        }
        None => resolve::resolve(model, path, posture),
    });
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() >= KEPT {
            cache.remove(0);
        }
        cache.push((model.clone(), path.clone(), bits, resolved.clone()));
    }
    resolved
}

/// [`evaluate`] for the simulation's compile-time joint count `N`, the step's: unrolled.
#[inline(always)]
pub fn evaluate_n<const N: usize>(
    joints: &[JointTrajectory],
    t: f64,
    phases: &mut [CellSinCos; MAX_JOINTS],
    out: &mut JointReference,
) {
    // A validated configuration has one trajectory per joint; anything else takes the general path.
    let Some(joints) = joints.get(..N) else {
        return evaluate(joints, t, phases, out);
    };
    for j in 0..N {
        let r = joints[j].at_with(t, &mut phases[j]);
        out.position[j] = r.position;
        out.velocity[j] = r.velocity;
        out.acceleration[j] = r.acceleration;
    }
}

/// Evaluates every joint's trajectory at `t` into `out`, the phases through `phases`.
pub fn evaluate(
    joints: &[JointTrajectory],
    t: f64,
    phases: &mut [CellSinCos; MAX_JOINTS],
    out: &mut JointReference,
) {
    for ((j, trajectory), phase) in joints.iter().enumerate().zip(phases.iter_mut()) {
        let r = trajectory.at_with(t, phase);
        out.position[j] = r.position;
        out.velocity[j] = r.velocity;
        out.acceleration[j] = r.acceleration;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Velocity and acceleration must be the derivatives of position (central differences).
    fn check_derivatives(trajectory: JointTrajectory, times: &[f64]) {
        let h = 1e-5;
        for &t in times {
            let r = trajectory.at(t);
            let (before, after) = (trajectory.at(t - h), trajectory.at(t + h));
            let velocity = (after.position - before.position) / (2.0 * h);
            let acceleration = (after.velocity - before.velocity) / (2.0 * h);
            assert!(
                (velocity - r.velocity).abs() < 1e-6,
                "{trajectory:?} v at {t}"
            );
            assert!(
                (acceleration - r.acceleration).abs() < 1e-5,
                "{trajectory:?} a at {t}"
            );
        }
    }

    #[test]
    fn sine_and_minimum_jerk_derivatives_are_consistent() {
        check_derivatives(
            JointTrajectory::Sine {
                amplitude: 1.3,
                angular_frequency: 2.0,
                phase: 0.4,
                offset: -0.2,
            },
            &[0.0, 0.7, 3.1],
        );
        check_derivatives(
            JointTrajectory::MinimumJerk {
                start: 0.5,
                goal: -1.0,
                start_time: 1.0,
                duration: 2.0,
            },
            &[0.5, 1.3, 2.0, 2.9, 3.5],
        );
    }

    #[test]
    fn minimum_jerk_reaches_the_goal_at_rest() {
        let move_ = JointTrajectory::MinimumJerk {
            start: 0.0,
            goal: 1.0,
            start_time: 0.0,
            duration: 1.5,
        };
        let end = move_.at(1.5);
        assert!((end.position - 1.0).abs() < 1e-15 && end.velocity == 0.0);
        assert!((move_.at(0.75).position - 0.5).abs() < 1e-15);
    }

    #[test]
    fn step_switches_at_its_time() {
        let step = JointTrajectory::Step {
            initial: 0.0,
            target: 0.5,
            time: 1.0,
        };
        assert_eq!(step.at(0.99).position, 0.0);
        assert_eq!(step.at(1.0).position, 0.5);
    }
}
