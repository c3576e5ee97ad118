//! Baseline: the paper's computed-torque sliding-mode control,
//! `tau = M0 (qd'' - c e') + C0 (qd' - c e) + G0 - K sgn(s)` (the gain K is ours: the paper gives
//! none), with an optional boundary layer replacing sgn(s) by sat(s / width).

use super::gains::{ControlParameters, SmcGains};
use super::law::{ControlInput, ControlOutput, Controller, computed_torque_law};
use crate::model::arm::{ArmData, ArmModel};
use crate::model::plant::sgn;

#[derive(Clone)]
pub struct SlidingMode {
    nominal: ArmModel,
    data: ArmData,
    c: f64,
    gains: SmcGains,
}

impl SlidingMode {
    pub fn new(nominal: &ArmModel, parameters: &ControlParameters) -> Self {
        Self {
            nominal: nominal.clone(),
            data: ArmData::new(nominal),
            c: parameters.c,
            gains: parameters.smc,
        }
    }

    /// [`Controller::compute`] for a compile-time joint count `N`, the arm's: the loops unroll.
    // Every law's `compute_n` has this signature: `Law::compute_n` calls it for the step's `N`.
    #[inline(always)]
    pub(crate) fn compute_n<const N: usize>(
        &mut self,
        input: &ControlInput,
        out: &mut ControlOutput,
    ) {
        let errors =
            computed_torque_law::<N>(&self.nominal, &mut self.data, input, self.c, &mut out.tau);
        for j in 0..N {
            out.tau[j] -= self.gains.k * switching(errors.s[j], self.gains.boundary_layer);
            out.estimate[j] = 0.0;
        }
    }
}

/// sgn(s), or its saturated linear version inside a boundary layer of half-width `width`.
#[inline]
pub fn switching(s: f64, width: f64) -> f64 {
    if width > 0.0 {
        (s / width).clamp(-1.0, 1.0)
    } else {
        sgn(s)
    }
}

impl Controller for SlidingMode {
    fn set_gains(&mut self, parameters: &ControlParameters) {
        self.c = parameters.c;
        self.gains = parameters.smc;
    }
}
