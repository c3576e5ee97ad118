//! The step-start sample a simulation records: every per-joint and scalar signal, a scripted
//! law's named signals among them.

use crate::control::{TrackingErrors, observer::weight_energy};
use crate::linalg::{JointVector, quadratic_form};
use crate::sim::recorder::{JointSignal, Sample, ScalarSignal};
use crate::sim::simulation::Simulation;

impl Simulation {
    /// Records the step-start sample (after [`Self::sample_metrics`], whose `d` it takes).
    pub(super) fn record(
        &mut self,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
        tau: &JointVector,
        d: &JointVector,
        errors: &TrackingErrors,
    ) {
        let n = self.setup.joints;
        let d = *d;
        let estimate = self.held.estimate;
        let lambda = self.config.control.l2.lambda;
        let (sliding_energy, bound) = match &mut self.outputs.l2 {
            Some(l2) => {
                l2.add_disturbance(n, lambda, &d);
                (l2.sliding_energy(), l2.bound())
            }
            None => (f64::NAN, f64::NAN),
        };
        // plant_data still holds M(q) of stage 0, nominal_data M0(q) from the inverse dynamics.
        let v_tracking =
            0.5 * quadratic_form(n, &self.workspace.plant_data.terms().mass, &errors.s);
        let v_tracking_nominal =
            0.5 * quadratic_form(n, &self.workspace.nominal_data.terms().mass, &errors.s);
        let weight_norm = self.controller.controller().weight_norm();
        let weight_term = self
            .controller
            .controller()
            .observer()
            .map_or(0.0, |observer| weight_energy(weight_norm, observer.beta()));
        let push = self.plant.push_force(t);
        // Exhaustive matches: a new signal does not compile until it is recorded here.
        let mut sample = Sample::at(t);
        for signal in JointSignal::ALL {
            sample[signal] = match signal {
                JointSignal::Position => *q,
                JointSignal::Velocity => *dq,
                JointSignal::Desired => self.workspace.reference.position,
                JointSignal::Error => errors.e,
                JointSignal::VelocityError => errors.de,
                JointSignal::Sliding => errors.s,
                JointSignal::Torque => *tau,
                JointSignal::Disturbance => d,
                JointSignal::Estimate => estimate,
            };
        }
        for signal in ScalarSignal::ALL {
            sample[signal] = match signal {
                ScalarSignal::WeightNorm => weight_norm,
                ScalarSignal::TrackingEnergy => v_tracking,
                ScalarSignal::Lyapunov => v_tracking + weight_term,
                ScalarSignal::SlidingEnergy => sliding_energy,
                ScalarSignal::L2Bound => bound,
                ScalarSignal::NominalTrackingEnergy => v_tracking_nominal,
                ScalarSignal::PushX => push[0],
                ScalarSignal::PushY => push[1],
                ScalarSignal::PushZ => push[2],
                // Filled below from the script's named signals; NaN before a slot is named.
                ScalarSignal::Script1
                | ScalarSignal::Script2
                | ScalarSignal::Script3
                | ScalarSignal::Script4 => f64::NAN,
            };
        }
        if let Some(law) = self.controller.script() {
            let recorder = &mut self.outputs.recorder;
            recorder.name_script_signals(law.signals().map(|(name, _)| name));
            for (signal, (_, value)) in ScalarSignal::SCRIPT.into_iter().zip(law.signals()) {
                sample[signal] = value;
            }
        }
        self.outputs.recorder.push(&sample);
    }
}
