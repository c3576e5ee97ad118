//! A new configuration applied to a running simulation: live, keeping the state, or by a
//! restart from t = 0.

use crate::config::Config;
use crate::control::TrackingErrors;
use crate::linalg::{MAX_JOINTS, quadratic_form};
use crate::model::arm;
use crate::sim::restart::needs_restart;
use crate::sim::simulation::{BuildError, Simulation};
use crate::sim::stability;
use crate::trajectory::{JointReference, Plan};
use crate::trig::CellSinCos;

impl Simulation {
    /// Applies a new configuration: live, keeping the state, when [`restart_reasons`](crate::sim::restart_reasons) finds
    /// none; otherwise the simulation is rebuilt from t = 0. Returns whether it restarted. On
    /// error nothing changes.
    pub fn update_config(&mut self, config: &Config) -> Result<bool, BuildError> {
        config.validate()?;
        if !needs_restart(&self.config, config) {
            // c and beta change V at this instant: the bound carries the jump.
            let (old, new) = (&self.config.control, &config.control);
            let jump = if self.setup.kind.has_l2_account()
                && (old.c != new.c || old.observer.beta != new.observer.beta)
            {
                let (old_c, old_beta) = (old.c, old.observer.beta);
                let (new_c, new_beta) = (new.c, new.observer.beta);
                let before = self.twice_lyapunov(old_c, old_beta);
                let after = self.twice_lyapunov(new_c, new_beta);
                // Frozen nonzero weights (beta = 0) make V infinite: the bound then says
                // nothing, and stays infinite even when beta comes back.
                if before.is_finite() && after.is_finite() {
                    after - before
                } else {
                    f64::INFINITY
                }
            } else {
                0.0
            };
            if let Some(l2) = &mut self.outputs.l2 {
                l2.add_jump(jump);
            }
            if self.outputs.metrics.covers(self.state.step)
                && let Some(l2) = self.outputs.metrics.l2_account()
            {
                l2.add_jump(jump);
            }
            self.controller.set_gains(&config.control);
            self.plant.set_live(&config.plant);
            // A followed target moved on: its knots before the new samples are the same.
            if config.path != self.config.path {
                self.setup.plan = Plan::new(
                    &self.setup.nominal,
                    &config.trajectory,
                    config.path.as_ref(),
                    &self.setup.initial.q,
                )?;
            }
            self.config = config.clone();
            self.stability =
                stability::predict(&self.config, &self.setup.inertia_bounds, self.setup.kind);
            return Ok(false);
        }
        *self = Self::with_options(config, self.setup.kind, self.setup.options)?;
        Ok(true)
    }

    /// 2 V = s' M0(q) s + |W|^2 / beta at the current state for slope `c` and gain `beta`
    /// (W* = 0; with beta = 0 the weights are frozen, and V is infinite unless they are zero:
    /// [`FuzzyObserver::weight_energy`](crate::control::observer::FuzzyObserver::weight_energy)).
    fn twice_lyapunov(&mut self, c: f64, beta: f64) -> f64 {
        let n = self.setup.joints;
        let t = self.time();
        let mut reference = JointReference::default();
        // A failed script's NaN makes V NaN, as the run it stopped.
        let _ =
            self.setup
                .plan
                .evaluate(t, &mut [CellSinCos::default(); MAX_JOINTS], &mut reference);
        let (q, dq) = (self.state.q, self.state.dq);
        let errors = TrackingErrors::new(n, (&q, &dq), &reference, c);
        arm::kinematics(&self.setup.nominal, &mut self.workspace.nominal_data, &q);
        arm::mass_matrix(&self.setup.nominal, &mut self.workspace.nominal_data);
        let tracking = quadratic_form(n, &self.workspace.nominal_data.terms().mass, &errors.s);
        let weights = self
            .controller
            .controller()
            .observer()
            .map_or(0.0, |observer| 2.0 * observer.weight_energy(beta));
        tracking + weights
    }
}
