//! What every control law shares: its input and output, the [`Controller`] trait, the
//! tracking errors of Eq. 6 and the computed-torque part of SMC and Eq. 2 + 12.

use super::gains::ControlParameters;
use super::observer::{FuzzyObserver, ObserverInputs, WeightUpdate};
use crate::linalg::{JointVector, ZERO_VECTOR, mat_vec};
use crate::model::arm::{self, ArmData, ArmModel};
use crate::trajectory::JointReference;

/// What the controller sees at one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct ControlInput<'a> {
    pub t: f64,
    pub q: &'a JointVector,
    pub dq: &'a JointVector,
    pub reference: &'a JointReference,
    /// How an adaptive law advances its weights at this evaluation (the others ignore it).
    pub update: WeightUpdate,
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
    /// Applies the gains that may change while running ([`crate::sim::restart`] decides which).
    fn set_gains(&mut self, parameters: &ControlParameters);
    /// Forgets adapted state (observer weights); a law without any has nothing to forget.
    fn reset(&mut self) {}
    /// Euclidean norm of all observer weights (0 without an observer).
    fn weight_norm(&self) -> f64 {
        self.observer().map_or(0.0, FuzzyObserver::weight_norm)
    }
    /// The law's fuzzy observer, to look into (None without one).
    fn observer(&self) -> Option<&FuzzyObserver> {
        None
    }
}

/// Tracking errors of Eq. 6: `e = q - qd`, `e'`, and the sliding variable `s = e' + c e`.
#[derive(Debug, Clone, Copy)]
pub struct TrackingErrors {
    pub e: JointVector,
    pub de: JointVector,
    pub s: JointVector,
}

impl TrackingErrors {
    #[inline(always)]
    /// At `(q, q')` against `reference`, with the sliding slope `c`.
    pub fn new(
        n: usize,
        (q, dq): (&JointVector, &JointVector),
        reference: &JointReference,
        c: f64,
    ) -> Self {
        let mut errors = Self {
            e: ZERO_VECTOR,
            de: ZERO_VECTOR,
            s: ZERO_VECTOR,
        };
        for j in 0..n {
            errors.e[j] = q[j] - reference.position[j];
            errors.de[j] = dq[j] - reference.velocity[j];
            errors.s[j] = errors.de[j] + c * errors.e[j];
        }
        errors
    }
}

/// The tracking errors and the computed-torque part of SMC and Eq. 2 + 12, into `tau`, for the
/// arm's joint count `N` (the loops unroll).
#[inline(always)]
pub fn computed_torque_law<const N: usize>(
    nominal: &ArmModel,
    data: &mut ArmData,
    input: &ControlInput<'_>,
    c: f64,
    tau: &mut JointVector,
) -> TrackingErrors {
    debug_assert_eq!(N, nominal.dof());
    let errors = TrackingErrors::new(N, (input.q, input.dq), input.reference, c);
    computed_torque::<N>(nominal, data, input, &errors, c, tau);
    errors
}

/// Computed-torque part shared by SMC and Eq. 2 + 12, for the arm's joint count `N`:
/// `M0 (qd'' - c e') + C0(q, q') (qd' - c e) + G0`, i.e. `M0 qd'' + C0 qd' + G0 - c M0 e' - c C0 e`.
#[inline(always)]
pub fn computed_torque<const N: usize>(
    nominal: &ArmModel,
    data: &mut ArmData,
    input: &ControlInput<'_>,
    errors: &TrackingErrors,
    c: f64,
    tau: &mut JointVector,
) {
    let n = N;
    arm::kinematics(nominal, data, input.q);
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
    let terms = data.terms();
    mat_vec(n, &terms.mass, &acceleration, &mut inertial);
    mat_vec(n, &terms.coriolis, &velocity, &mut coriolis);
    for j in 0..n {
        tau[j] = inertial[j] + coriolis[j] + terms.gravity[j];
    }
}

/// `observer`'s estimate at this evaluation into `estimate`, fed the inputs it was built for,
/// `(e, s)` or `(q, q')`, and adapting on `s`: the L2 laws' and the script's alike.
#[inline(always)]
pub(crate) fn observe(
    observer: &mut FuzzyObserver,
    input: &ControlInput<'_>,
    errors: &TrackingErrors,
    estimate: &mut JointVector,
) {
    let (first, second) = match observer.inputs() {
        ObserverInputs::ErrorAndSliding => (&errors.e, &errors.s),
        ObserverInputs::PositionAndVelocity => (input.q, input.dq),
    };
    observer.estimate(first, second, &errors.s, input.update, estimate);
}
