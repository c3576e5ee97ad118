//! Baseline: PD compensation, `tau = G0(q) - Kp e - Kd e'` (PD plus gravity compensation).

use super::gains::ControlParameters;
use super::law::{ControlInput, ControlOutput, Controller};
use crate::linalg::{JointVector, vector_from_slice};
use crate::model::arm::{self, ArmData, ArmModel};

#[derive(Clone)]
pub struct PdGravity {
    nominal: ArmModel,
    data: ArmData,
    kp: JointVector,
    kd: JointVector,
}

impl PdGravity {
    pub fn new(nominal: &ArmModel, parameters: &ControlParameters) -> Self {
        let mut pd = Self {
            nominal: nominal.clone(),
            data: ArmData::new(nominal),
            kp: [0.0; crate::linalg::MAX_JOINTS],
            kd: [0.0; crate::linalg::MAX_JOINTS],
        };
        pd.set_gains(parameters);
        pd
    }

    /// [`Controller::compute`] for a compile-time joint count `N`, the arm's.
    // Every law's `compute_n` has this signature: `Law::compute_n` calls it for the step's `N`.
    #[inline(always)]
    pub(crate) fn compute_n<const N: usize>(
        &mut self,
        input: &ControlInput,
        out: &mut ControlOutput,
    ) {
        arm::kinematics(&self.nominal, &mut self.data, input.q);
        arm::gravity_torque(&self.nominal, &mut self.data);
        for j in 0..N {
            let e = input.q[j] - input.reference.position[j];
            let de = input.dq[j] - input.reference.velocity[j];
            out.tau[j] = self.data.terms().gravity[j] - self.kp[j] * e - self.kd[j] * de;
            out.estimate[j] = 0.0;
        }
    }
}

impl Controller for PdGravity {
    fn set_gains(&mut self, parameters: &ControlParameters) {
        self.kp = vector_from_slice(&parameters.pd.kp);
        self.kd = vector_from_slice(&parameters.pd.kd);
    }
}
