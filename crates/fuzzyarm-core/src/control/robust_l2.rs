//! The paper's law (Eq. 2 + 12): computed-torque feed-forward on the nominal model plus the
//! L2-gain robust term on the sliding variable and, optionally, a fuzzy disturbance estimate:
//!
//!   tau  = M0 qd'' + C0 qd' + G0 + tau1                                   (Eq. 2)
//!   tau1 = -c M0 e' - c C0 e - (1/(2 lambda^2) + 1/2) s + d_hat           (Eq. 12)
//!
//! with `s = e' + c e` (Eq. 6 as corrected in docs/model.md) and `d_hat` from the observer (Eq. 11).
//! With [`SlidingWeighting::Inertia`] the term on `s` is `-k M0(q) s / lambda_min(M0)`.

use super::gains::{ControlParameters, SlidingWeighting};
use super::kind::ControllerKind;
use super::law::{ControlInput, ControlOutput, Controller, computed_torque_law, observe};
use super::observer::{BasisEvaluation, FuzzyObserver, ObserverError, Structure};
use crate::linalg::{ZERO_VECTOR, mat_vec};
use crate::model::arm::{self, ArmData, ArmModel};

#[derive(Clone)]
pub struct RobustL2 {
    nominal: ArmModel,
    data: ArmData,
    c: f64,
    sliding_gain: f64,
    /// `1 / lambda_min(M0)` over the configurations, the nominal arm's.
    inverse_smallest_inertia: f64,
    weighting: SlidingWeighting,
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
            nominal: nominal.clone(),
            data: ArmData::new(nominal),
            c: parameters.c,
            sliding_gain: parameters.l2.sliding_gain(),
            inverse_smallest_inertia: inverse_smallest_inertia(nominal, parameters.l2.weighting),
            weighting: parameters.l2.weighting,
            observer,
        })
    }

    pub fn observer(&self) -> Option<&FuzzyObserver> {
        self.observer.as_ref()
    }
}

/// The factor on the gain: `1 / lambda_min(M0)` when weighted by inertia, else 1.
fn inverse_smallest_inertia(nominal: &ArmModel, weighting: SlidingWeighting) -> f64 {
    match weighting {
        SlidingWeighting::Identity => 1.0,
        SlidingWeighting::Inertia => 1.0 / arm::smallest_mass_eigenvalue(nominal),
    }
}

impl RobustL2 {
    /// [`Controller::compute`] for a compile-time joint count `N`, the arm's: the loops unroll.
    // Every law's `compute_n` has this signature: `Law::compute_n` calls it for the step's `N`.
    #[inline(always)]
    pub(crate) fn compute_n<const N: usize>(
        &mut self,
        input: &ControlInput,
        out: &mut ControlOutput,
    ) {
        let n = N;
        let errors =
            computed_torque_law::<N>(&self.nominal, &mut self.data, input, self.c, &mut out.tau);
        out.estimate = ZERO_VECTOR;
        if let Some(observer) = &mut self.observer {
            observe(observer, input, &errors, &mut out.estimate);
        }
        let mut weighted = errors.s;
        if self.weighting == SlidingWeighting::Inertia {
            // M0(q) is in the workspace from the computed-torque part above.
            mat_vec(n, &self.data.terms().mass, &errors.s, &mut weighted);
        }
        let gain = self.sliding_gain * self.inverse_smallest_inertia;
        for j in 0..n {
            out.tau[j] += -gain * weighted[j] + out.estimate[j];
        }
    }
}

impl Controller for RobustL2 {
    fn set_gains(&mut self, parameters: &ControlParameters) {
        self.c = parameters.c;
        self.sliding_gain = parameters.l2.sliding_gain();
        if parameters.l2.weighting != self.weighting {
            self.weighting = parameters.l2.weighting;
            self.inverse_smallest_inertia = inverse_smallest_inertia(&self.nominal, self.weighting);
        }
        if let Some(observer) = &mut self.observer {
            observer.set_adaptation(&parameters.observer);
        }
    }

    fn reset(&mut self) {
        if let Some(observer) = &mut self.observer {
            observer.reset();
        }
    }

    fn observer(&self) -> Option<&FuzzyObserver> {
        self.observer.as_ref()
    }
}
