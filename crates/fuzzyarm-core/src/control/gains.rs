//! Every controller's gains, as plain serde structs with their checks beside the fields.

use super::kind::ControllerKind;
use super::observer::ObserverParameters;
use crate::check::{Checker, Range};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// PD gains per joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PdGains {
    /// N m / rad, one per joint.
    #[schemars(transform = PdGains::GAIN.schema())]
    pub kp: Vec<f64>,
    /// N m s / rad, one per joint.
    #[schemars(transform = PdGains::GAIN.schema())]
    pub kd: Vec<f64>,
}

impl PdGains {
    pub const GAIN: Range = Range::non_negative(1e7);

    pub fn check(&self, joints: usize, check: &mut Checker) {
        check.joint_values("kp", &self.kp, joints, Self::GAIN);
        check.joint_values("kd", &self.kd, joints, Self::GAIN);
    }
}

/// Sliding-mode switching gain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SmcGains {
    /// Switching gain K, N m.
    #[schemars(transform = SmcGains::K.schema())]
    pub k: f64,
    /// 0 for the exact sgn(s); otherwise sgn is replaced by sat(s / boundary_layer), rad/s.
    #[serde(default)]
    #[schemars(transform = SmcGains::BOUNDARY_LAYER.schema())]
    pub boundary_layer: f64,
}

impl SmcGains {
    pub const K: Range = Range::non_negative(1e6);
    pub const BOUNDARY_LAYER: Range = Range::non_negative(1e3);

    pub fn check(&self, check: &mut Checker) {
        check.range("k", self.k, Self::K);
        check.range("boundary_layer", self.boundary_layer, Self::BOUNDARY_LAYER);
    }
}

/// The L2-gain attenuation level of Eq. 12, and how the gain on `s` is spread over the joints.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct L2Gains {
    /// lambda > 0; the gain on s is 1 / (2 lambda^2) + 1/2.
    #[schemars(transform = L2Gains::LAMBDA.schema())]
    pub lambda: f64,
    #[serde(default, skip_serializing_if = "SlidingWeighting::is_paper")]
    pub weighting: SlidingWeighting,
}

/// How Eq. 12's term on `s` acts on the joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum SlidingWeighting {
    /// `-k s`, the paper's: every joint gets the same gain, so the lightest one sets the
    /// fastest rate, `k / lambda_min(M0)`.
    #[default]
    Identity,
    /// `-k M0(q) s / lambda_min(M0)`: each joint's gain in proportion to its inertia, so every
    /// joint closes at the rate the lightest does under `Identity`. Since
    /// `s' M0 s >= lambda_min(M0) |s|^2`, the L2 bound of Eq. 12 holds with the same lambda.
    /// For arms whose inertias differ a hundredfold (a UR5's wrist and shoulder).
    Inertia,
}

impl SlidingWeighting {
    fn is_paper(&self) -> bool {
        *self == SlidingWeighting::Identity
    }
}

impl L2Gains {
    pub const LAMBDA: Range = Range::closed(1e-4, 1e3);

    pub fn check(&self, check: &mut Checker) {
        check.range("lambda", self.lambda, Self::LAMBDA);
    }

    /// The gain on `s` in Eq. 12: `1 / (2 lambda^2) + 1/2` (Eqs. 15-16 with lambda^2, not beta^2).
    pub fn sliding_gain(&self) -> f64 {
        1.0 / (2.0 * self.lambda * self.lambda) + 0.5
    }
}

/// Every controller's gains; one plain struct, as it appears in the JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlParameters {
    /// Sliding-surface slope c in s = e' + c e (Eq. 6), 1/s; shared by SMC and the L2 laws.
    #[schemars(transform = ControlParameters::C.schema())]
    pub c: f64,
    pub pd: PdGains,
    pub smc: SmcGains,
    pub l2: L2Gains,
    pub observer: ObserverParameters,
    /// The scripted law's source, when `controllers` names `script` (beyond the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub script: Option<ScriptedLawParameters>,
}

/// A law written in Rhai: `fn control(x)` returns the torque (`docs/scripts.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScriptedLawParameters {
    /// The script's source, Rhai.
    pub source: String,
    /// Runs the built-in per-joint observer beside the script, whose estimate it reads as
    /// `x.dhat` (the torque is the script's alone).
    #[serde(default)]
    pub observer: bool,
}

impl ScriptedLawParameters {
    pub fn check(&self, check: &mut Checker) {
        if let Err(error) =
            crate::script::Script::compile(&self.source, crate::script::Entry::Control)
        {
            check.fail("source", error.to_string());
        }
    }
}

impl ControlParameters {
    pub const C: Range = Range::positive(1e4);

    pub fn check(&self, joints: usize, check: &mut Checker) {
        check.range("c", self.c, Self::C);
        check.field("pd", |check| self.pd.check(joints, check));
        check.field("smc", |check| self.smc.check(check));
        check.field("l2", |check| self.l2.check(check));
        check.field("observer", |check| self.observer.check(check));
        if let Some(script) = &self.script {
            check.field("script", |check| script.check(check));
        }
    }

    /// Whether `kind` runs an observer under these parameters (the script's is optional).
    pub fn observes(&self, kind: ControllerKind) -> bool {
        kind.has_observer()
            || (kind == ControllerKind::Script
                && self.script.as_ref().is_some_and(|script| script.observer))
    }
}
