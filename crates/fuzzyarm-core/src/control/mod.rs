//! Controllers over the nominal model (Eq. 2, 6, 11-13) and the paper's baselines.
//!
//! A [`Controller`] turns the measured state and the reference into a torque. The simulation
//! evaluates it either continuously (at every RK4 stage) or sampled with zero-order hold once per
//! control period; [`WeightUpdate`] tells an adaptive controller which, so its weights are
//! integrated with the plant (continuous) or updated once per period (sampled).

mod gains;
mod kind;
mod law;
pub mod modification;
pub mod observer;
pub mod pd;
pub mod robust_l2;
pub mod script;
pub mod smc;
pub mod templates;

use crate::model::arm::ArmModel;

pub use gains::{
    ControlParameters, L2Gains, PdGains, ScriptedLawParameters, SlidingWeighting, SmcGains,
};
pub use kind::ControllerKind;
pub use law::{
    ControlInput, ControlOutput, Controller, TrackingErrors, computed_torque, computed_torque_law,
};
pub use modification::Modification;
pub use observer::{ObserverInputs, ObserverParameters, WeightUpdate};
pub use script::LawError;

/// The laws as one enum, so the simulation's step calls the concrete law's `compute` (inlined
/// into the loop) rather than through a trait object.
#[derive(Clone)]
#[allow(
    clippy::large_enum_variant,
    reason = "one per simulation, inside it: a box would put a pointer between the step and the law"
)]
pub enum Law {
    Pd(pd::PdGravity),
    Smc(smc::SlidingMode),
    RobustL2(robust_l2::RobustL2),
    Script(script::ScriptedLaw),
}

/// `$body` with `$law` bound to the concrete controller of `$self`.
macro_rules! each_law {
    ($self:expr, $law:ident => $body:expr) => {
        match $self {
            Law::Pd($law) => $body,
            Law::Smc($law) => $body,
            Law::RobustL2($law) => $body,
            Law::Script($law) => $body,
        }
    };
}

impl Law {
    /// Builds the controller of `kind` on the nominal arm.
    pub fn build(
        kind: ControllerKind,
        nominal: &ArmModel,
        parameters: &ControlParameters,
        basis: observer::BasisEvaluation,
    ) -> Result<Self, LawError> {
        Ok(match kind {
            ControllerKind::Pd => Law::Pd(pd::PdGravity::new(nominal, parameters)),
            ControllerKind::Smc => Law::Smc(smc::SlidingMode::new(nominal, parameters)),
            ControllerKind::L2 | ControllerKind::Proposed | ControllerKind::Conventional => {
                Law::RobustL2(robust_l2::RobustL2::new(kind, nominal, parameters, basis)?)
            }
            ControllerKind::Script => {
                Law::Script(script::ScriptedLaw::new(nominal, parameters, basis)?)
            }
        })
    }

    /// The law as a [`Controller`], to look into.
    pub fn controller(&self) -> &dyn Controller {
        each_law!(self, law => law)
    }

    /// [`Controller::compute`] for the compile-time joint count `N` of the simulation's step,
    /// which has matched on the joint count already: the law does not match again.
    #[inline(always)]
    pub(crate) fn compute_n<const N: usize>(
        &mut self,
        input: &ControlInput,
        out: &mut ControlOutput,
    ) {
        each_law!(self, law => law.compute_n::<N>(input, out))
    }

    pub fn set_gains(&mut self, parameters: &ControlParameters) {
        each_law!(self, law => law.set_gains(parameters))
    }

    pub fn reset(&mut self) {
        each_law!(self, law => law.reset())
    }

    /// Why a scripted law stopped its run (None for the compiled laws).
    pub fn fault(&self) -> Option<&str> {
        match self {
            Law::Script(law) => law.fault(),
            _ => None,
        }
    }

    /// The scripted law, to read its signals.
    pub fn script(&self) -> Option<&script::ScriptedLaw> {
        match self {
            Law::Script(law) => Some(law),
            _ => None,
        }
    }
}
