//! The joint limits a URDF gives (position, velocity, effort), held against what a run did:
//! warnings as data, one per joint and quantity, with the worst value and when it first
//! went beyond. The simulation does not enforce them: a real drive would saturate or stop.

use crate::model::arm::ArmModel;
use crate::model::spatial::JointKind;
use crate::sim::recorder::{JointSignal, Recorder, Signal};
use serde::Serialize;

/// Which limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitKind {
    Position,
    Velocity,
    Effort,
}

impl LimitKind {
    fn name(self) -> &'static str {
        match self {
            LimitKind::Position => "position",
            LimitKind::Velocity => "speed",
            LimitKind::Effort => "torque",
        }
    }

    fn unit(self, kind: JointKind) -> &'static str {
        match (self, kind) {
            (LimitKind::Position, JointKind::Revolute) => "rad",
            (LimitKind::Velocity, JointKind::Revolute) => "rad/s",
            (LimitKind::Effort, JointKind::Revolute) => "N m",
            (LimitKind::Position, JointKind::Prismatic) => "m",
            (LimitKind::Velocity, JointKind::Prismatic) => "m/s",
            (LimitKind::Effort, JointKind::Prismatic) => "N",
        }
    }
}

/// A limit a run went beyond.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitWarning {
    /// 0-based joint index, and the joint's URDF name.
    pub joint: usize,
    pub name: String,
    pub kind: LimitKind,
    /// The worst value (signed for a position, a magnitude otherwise), and the limit it broke.
    pub value: f64,
    pub limit: f64,
    /// When it first went beyond, s.
    pub first_time: f64,
    /// The unit of `value` and `limit` (rad, rad/s, N m; m, m/s, N for a prismatic joint).
    pub unit: &'static str,
}

impl std::fmt::Display for LimitWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let unit = self.unit;
        write!(
            f,
            "joint {} ({}): {} {:.4} {unit} beyond its limit {:.4} {unit} from t = {:.3} s",
            self.joint + 1,
            self.name,
            self.kind.name(),
            self.value,
            self.limit,
            self.first_time
        )
    }
}

/// The limits `model` has that `recorder`'s run broke (none for a planar arm, which has none).
/// Velocities are central differences of the recorded positions.
pub fn limit_warnings(model: &ArmModel, recorder: &Recorder) -> Vec<LimitWarning> {
    let ArmModel::Spatial(chain) = model else {
        return Vec::new();
    };
    let samples = recorder.len();
    let time = |i: usize| recorder.value(Signal::Time, i);
    let mut warnings = Vec::new();
    for (j, joint) in chain.joints().iter().enumerate() {
        let position = |i: usize| recorder.value(Signal::Joint(JointSignal::Position, j), i);
        let limits = &joint.limits;
        let mut report =
            |kind: LimitKind, limit: f64, values: &mut dyn Iterator<Item = (f64, f64)>| {
                let mut worst: Option<(f64, f64)> = None;
                let mut first = None;
                for (t, value) in values {
                    let beyond = match kind {
                        LimitKind::Position => value < limits.lower || value > limits.upper,
                        _ => value.abs() > limit,
                    };
                    if beyond {
                        first.get_or_insert(t);
                        let distance = |v: f64| match kind {
                            LimitKind::Position => (limits.lower - v).max(v - limits.upper),
                            _ => v.abs(),
                        };
                        if worst.is_none_or(|(_, w)| distance(value) > distance(w)) {
                            worst = Some((t, value));
                        }
                    }
                }
                if let (Some((_, value)), Some(first_time)) = (worst, first) {
                    let limit = match kind {
                        LimitKind::Position if value < limits.lower => limits.lower,
                        LimitKind::Position => limits.upper,
                        _ => limit,
                    };
                    let value = if kind == LimitKind::Position {
                        value
                    } else {
                        value.abs()
                    };
                    warnings.push(LimitWarning {
                        joint: j,
                        name: joint.name.clone(),
                        kind,
                        value,
                        limit,
                        first_time,
                        unit: kind.unit(joint.kind),
                    });
                }
            };
        if limits.lower.is_finite() || limits.upper.is_finite() {
            report(
                LimitKind::Position,
                0.0,
                &mut (0..samples).map(|i| (time(i), position(i))),
            );
        }
        if limits.velocity.is_finite() && samples >= 3 {
            report(
                LimitKind::Velocity,
                limits.velocity,
                &mut (1..samples - 1).map(|i| {
                    let rate = (position(i + 1) - position(i - 1)) / (time(i + 1) - time(i - 1));
                    (time(i), rate)
                }),
            );
        }
        if limits.effort.is_finite() {
            let torque = |i: usize| recorder.value(Signal::Joint(JointSignal::Torque, j), i);
            report(
                LimitKind::Effort,
                limits.effort,
                &mut (0..samples).map(|i| (time(i), torque(i))),
            );
        }
    }
    warnings
}
