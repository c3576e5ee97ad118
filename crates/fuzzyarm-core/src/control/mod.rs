//! Controllers over the nominal model (Eq. 2, 6, 11-13) and the paper's baselines.
//!
//! A [`Controller`] turns the measured state and the reference into a torque. The simulation
//! evaluates it either continuously (at every RK4 stage) or sampled with zero-order hold once per
//! control period; [`WeightUpdate`] tells an adaptive controller which, so its weights are
//! integrated with the plant (continuous) or updated once per period (sampled).

mod gains;
mod kind;
mod law;
pub mod observer;
pub mod pd;
pub mod robust_l2;
pub mod smc;

use crate::model::arm::ArmModel;

pub use gains::{ControlParameters, L2Gains, PdGains, SlidingWeighting, SmcGains};
pub use kind::ControllerKind;
pub use law::{
    ControlInput, ControlOutput, Controller, TrackingErrors, computed_torque, computed_torque_law,
};
pub use observer::{ObserverInputs, ObserverParameters, WeightUpdate};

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
