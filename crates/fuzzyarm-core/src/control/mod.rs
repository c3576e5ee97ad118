//! Controllers over the nominal model (Eq. 2, 6, 11-13) and the paper's baselines.
//!
//! A [`Controller`] turns the measured state and the reference into a torque. The simulation
//! evaluates it either continuously (at every RK4 stage) or sampled with zero-order hold once per
//! control period; [`WeightUpdate`] tells an adaptive controller which, so its weights are
//! integrated with the plant (continuous) or updated once per period (sampled).

pub mod observer;
pub mod pd;
pub mod robust_l2;
pub mod smc;

use crate::check::{Checker, Range};
use crate::linalg::{JointVector, ZERO_VECTOR, mat_vec};
use crate::model::arm::{self, ArmData, ArmModel};
use crate::trajectory::JointReference;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub use observer::{ObserverInputs, ObserverParameters};

/// The controllers fuzzyarm compares; the JSON and CLI names are the lower-case ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// PD plus gravity compensation.
    Pd,
    /// Computed-torque sliding-mode control, `-K sgn(s)`.
    Smc,
    /// The L2-gain robust law of Eq. 12 without an observer (ablation).
    L2,
    /// Eq. 12 with the per-joint adaptive fuzzy observer (m x m rules per joint).
    Proposed,
    /// Eq. 12 with the conventional fuzzy observer over all 2n inputs (m^(2n) rules).
    Conventional,
}

impl ControllerKind {
    pub const ALL: [ControllerKind; 5] = [
        ControllerKind::Pd,
        ControllerKind::Smc,
        ControllerKind::L2,
        ControllerKind::Proposed,
        ControllerKind::Conventional,
    ];

    /// The name used in JSON and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Pd => "pd",
            ControllerKind::Smc => "smc",
            ControllerKind::L2 => "l2",
            ControllerKind::Proposed => "proposed",
            ControllerKind::Conventional => "conventional",
        }
    }

    /// A longer label for tables and legends.
    pub fn label(self) -> &'static str {
        match self {
            ControllerKind::Pd => "PD + gravity",
            ControllerKind::Smc => "sliding mode",
            ControllerKind::L2 => "L2 robust, no observer",
            ControllerKind::Proposed => "L2 + adaptive fuzzy (per joint)",
            ControllerKind::Conventional => "L2 + conventional fuzzy",
        }
    }

    /// The law's colour in every view and figure, sRGB (the app and the figures share it).
    pub fn rgb(self) -> [u8; 3] {
        match self {
            ControllerKind::Pd => [120, 144, 156],
            ControllerKind::Smc => [239, 140, 40],
            ControllerKind::L2 => [156, 110, 220],
            ControllerKind::Proposed => [60, 180, 90],
            ControllerKind::Conventional => [225, 70, 80],
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Whether the law estimates the disturbance.
    pub fn has_observer(self) -> bool {
        matches!(
            self,
            ControllerKind::Proposed | ControllerKind::Conventional
        )
    }

    /// Whether the law is Eq. 12's robust L2 law (with or without observer).
    pub fn is_l2_family(self) -> bool {
        matches!(
            self,
            ControllerKind::L2 | ControllerKind::Proposed | ControllerKind::Conventional
        )
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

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

/// The L2-gain attenuation level of Eq. 12.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct L2Gains {
    /// lambda > 0; the gain on s is 1 / (2 lambda^2) + 1/2.
    #[schemars(transform = L2Gains::LAMBDA.schema())]
    pub lambda: f64,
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
}

impl ControlParameters {
    pub const C: Range = Range::positive(1e4);

    pub fn check(&self, joints: usize, check: &mut Checker) {
        check.range("c", self.c, Self::C);
        check.field("pd", |check| self.pd.check(joints, check));
        check.field("smc", |check| self.smc.check(check));
        check.field("l2", |check| self.l2.check(check));
        check.field("observer", |check| self.observer.check(check));
    }
}

/// What the controller sees at one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct ControlInput<'a> {
    pub t: f64,
    pub q: &'a JointVector,
    pub dq: &'a JointVector,
    pub reference: &'a JointReference,
}

/// How an adaptive controller advances its weights at this evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WeightUpdate {
    /// Sampled control: one explicit update over `period` after computing the estimate.
    Sampled { period: f64 },
    /// Continuous control: RK4 stage `stage` (0..4) of a step of length `dt`; the weights are
    /// part of the integrated state and are committed at stage 3.
    Rk4Stage { stage: usize, dt: f64 },
}

/// What a controller produces.
#[derive(Debug, Clone, Copy)]
pub struct ControlOutput {
    pub tau: JointVector,
    /// Disturbance estimate d_hat (zero for laws without an observer).
    pub estimate: JointVector,
}

impl Default for ControlOutput {
    fn default() -> Self {
        Self {
            tau: ZERO_VECTOR,
            estimate: ZERO_VECTOR,
        }
    }
}

/// A control law over the nominal model.
pub trait Controller: Send {
    fn kind(&self) -> ControllerKind;
    /// A copy with the same adapted state (a simulation's snapshot keeps one).
    fn clone_box(&self) -> Box<dyn Controller>;
    /// Computes the torque; must not allocate.
    fn compute(&mut self, input: &ControlInput<'_>, update: WeightUpdate, out: &mut ControlOutput);
    /// Applies the gains that may change while running ([`crate::sim::restart`] decides which).
    fn set_gains(&mut self, parameters: &ControlParameters);
    /// Forgets adapted state (observer weights).
    fn reset(&mut self);
    /// Euclidean norm of all observer weights (0 without an observer).
    fn weight_norm(&self) -> f64 {
        0.0
    }
    /// Adaptation gain beta, if the law adapts.
    fn adaptation_gain(&self) -> Option<f64> {
        None
    }
    /// The law's fuzzy observer, to look into (None without one).
    fn observer(&self) -> Option<&observer::FuzzyObserver> {
        None
    }
}

/// Builds the controller of `kind` on the nominal arm.
pub fn build(
    kind: ControllerKind,
    nominal: &ArmModel,
    parameters: &ControlParameters,
    basis: observer::BasisEvaluation,
) -> Result<Box<dyn Controller>, observer::ObserverError> {
    Ok(match kind {
        ControllerKind::Pd => Box::new(pd::PdGravity::new(nominal, parameters)),
        ControllerKind::Smc => Box::new(smc::SlidingMode::new(nominal, parameters)),
        ControllerKind::L2 | ControllerKind::Proposed | ControllerKind::Conventional => {
            Box::new(robust_l2::RobustL2::new(kind, nominal, parameters, basis)?)
        }
    })
}

/// Tracking errors of Eq. 6: `e = q - qd`, `e'`, and the sliding variable `s = e' + c e`.
#[derive(Debug, Clone, Copy)]
pub struct TrackingErrors {
    pub e: JointVector,
    pub de: JointVector,
    pub s: JointVector,
}

impl TrackingErrors {
    #[inline]
    pub fn new(n: usize, input: &ControlInput<'_>, c: f64) -> Self {
        let mut errors = Self {
            e: ZERO_VECTOR,
            de: ZERO_VECTOR,
            s: ZERO_VECTOR,
        };
        for j in 0..n {
            errors.e[j] = input.q[j] - input.reference.position[j];
            errors.de[j] = input.dq[j] - input.reference.velocity[j];
            errors.s[j] = errors.de[j] + c * errors.e[j];
        }
        errors
    }
}

/// The tracking errors and the computed-torque part of SMC and Eq. 2 + 12, into `tau`.
#[inline]
pub fn computed_torque_law(
    nominal: &ArmModel,
    data: &mut ArmData,
    input: &ControlInput<'_>,
    c: f64,
    tau: &mut JointVector,
) -> TrackingErrors {
    let errors = TrackingErrors::new(nominal.dof(), input, c);
    computed_torque(nominal, data, input, &errors, c, tau);
    errors
}

/// Computed-torque part shared by SMC and Eq. 2 + 12:
/// `M0 (qd'' - c e') + C0(q, q') (qd' - c e) + G0`, i.e. `M0 qd'' + C0 qd' + G0 - c M0 e' - c C0 e`.
#[inline]
pub fn computed_torque(
    nominal: &ArmModel,
    data: &mut ArmData,
    input: &ControlInput<'_>,
    errors: &TrackingErrors,
    c: f64,
    tau: &mut JointVector,
) {
    let n = nominal.dof();
    arm::compute_angles(nominal, data, input.q);
    arm::mass_matrix(nominal, data);
    arm::coriolis_matrix(nominal, data, input.dq);
    arm::gravity_torque(nominal, data);
    let mut acceleration = ZERO_VECTOR;
    let mut velocity = ZERO_VECTOR;
    for j in 0..n {
        acceleration[j] = input.reference.acceleration[j] - c * errors.de[j];
        velocity[j] = input.reference.velocity[j] - c * errors.e[j];
    }
    let mut inertial = ZERO_VECTOR;
    let mut coriolis = ZERO_VECTOR;
    mat_vec(n, &data.mass, &acceleration, &mut inertial);
    mat_vec(n, &data.coriolis, &velocity, &mut coriolis);
    for j in 0..n {
        tau[j] = inertial[j] + coriolis[j] + data.gravity[j];
    }
}
