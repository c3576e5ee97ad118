//! The paper's law (Eq. 2 + 12): computed-torque feed-forward on the nominal model plus the
//! L2-gain robust term on the sliding variable and, optionally, a fuzzy disturbance estimate:
//!
//!   tau  = M0 qd'' + C0 qd' + G0 + tau1                                   (Eq. 2)
//!   tau1 = -c M0 e' - c C0 e - (1/(2 lambda^2) + 1/2) s + d_hat           (Eq. 12)
//!
//! with `s = e' + c e` (Eq. 6 as corrected in docs/model.md) and `d_hat` from the observer (Eq. 11).

use super::gains::ControlParameters;
use super::kind::ControllerKind;
use super::law::{ControlInput, ControlOutput, Controller, computed_torque_law};
use super::observer::{
    BasisEvaluation, FuzzyObserver, ObserverError, ObserverInputs, Structure, WeightUpdate,
};
use crate::linalg::ZERO_VECTOR;
use crate::model::arm::{ArmData, ArmModel};

#[derive(Clone)]
pub struct RobustL2 {
    kind: ControllerKind,
    nominal: ArmModel,
    data: ArmData,
    c: f64,
    sliding_gain: f64,
    observer: Option<FuzzyObserver>,
}

impl RobustL2 {
    pub fn new(
        kind: ControllerKind,
        nominal: &ArmModel,
        parameters: &ControlParameters,
        basis: BasisEvaluation,
    ) -> Result<Self, ObserverError> {
        let structure = match kind {
            ControllerKind::Proposed => Some(Structure::PerJoint),
            ControllerKind::Conventional => Some(Structure::Conventional),
            _ => None,
        };
        let observer = structure
            .map(|structure| {
                FuzzyObserver::new(structure, nominal.dof(), &parameters.observer, basis)
            })
            .transpose()?;
        Ok(Self {
            kind,
            nominal: nominal.clone(),
            data: ArmData::new(nominal),
            c: parameters.c,
            sliding_gain: parameters.l2.sliding_gain(),
            observer,
        })
    }

    pub fn observer(&self) -> Option<&FuzzyObserver> {
        self.observer.as_ref()
    }
}

impl Controller for RobustL2 {
    fn clone_box(&self) -> Box<dyn Controller> {
        Box::new(self.clone())
    }

    fn kind(&self) -> ControllerKind {
        self.kind
    }

    fn compute(&mut self, input: &ControlInput<'_>, update: WeightUpdate, out: &mut ControlOutput) {
        let n = self.nominal.dof();
        let errors =
            computed_torque_law(&self.nominal, &mut self.data, input, self.c, &mut out.tau);
        out.estimate = ZERO_VECTOR;
        if let Some(observer) = &mut self.observer {
            let (first, second) = match observer.inputs() {
                ObserverInputs::ErrorAndSliding => (&errors.e, &errors.s),
                ObserverInputs::PositionAndVelocity => (input.q, input.dq),
            };
            observer.estimate(first, second, &errors.s, update, &mut out.estimate);
        }
        for j in 0..n {
            out.tau[j] += -self.sliding_gain * errors.s[j] + out.estimate[j];
        }
    }

    fn set_gains(&mut self, parameters: &ControlParameters) {
        self.c = parameters.c;
        self.sliding_gain = parameters.l2.sliding_gain();
        if let Some(observer) = &mut self.observer {
            observer.set_beta(parameters.observer.beta);
        }
    }

    fn reset(&mut self) {
        if let Some(observer) = &mut self.observer {
            observer.reset();
        }
    }

    fn weight_norm(&self) -> f64 {
        self.observer
            .as_ref()
            .map_or(0.0, FuzzyObserver::weight_norm)
    }

    fn observer(&self) -> Option<&FuzzyObserver> {
        self.observer.as_ref()
    }
}
