//! A simulation's state at one step, to come back to (a scrub, a fork).

use crate::config::Config;
use crate::control::{ControlOutput, Controller, Law};
use crate::metrics::{L2Account, MetricsAccumulator};
use crate::sim::simulation::{Simulation, State, Status};
use crate::sim::stability::StabilityReport;

/// A simulation's full state at one step: what stepping on from there needs (q, q', the
/// controller with its adapted weights and held sample, the metrics' accumulators, the L2
/// account, the configuration in effect), so a restored simulation continues bit for bit.
/// The recorder is not in it: restoring drops its samples from the snapshot's time on, and
/// stepping records them again.
pub struct Snapshot {
    state: State,
    controller: Law,
    held: ControlOutput,
    metrics: MetricsAccumulator,
    l2: Option<L2Account>,
    status: Status,
    config: Config,
    stability: StabilityReport,
}

impl Snapshot {
    pub fn step(&self) -> u64 {
        self.state.step
    }

    /// The controller as it was, its adapted weights included.
    pub fn controller(&self) -> &dyn Controller {
        self.controller.controller()
    }
}

impl Simulation {
    /// The state to come back to (allocates: call it between steps, not inside them).
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            state: self.state,
            controller: self.controller.clone(),
            held: self.held,
            metrics: self.outputs.metrics.clone(),
            l2: self.outputs.l2,
            status: self.status.clone(),
            config: self.config.clone(),
            stability: self.stability.clone(),
        }
    }

    /// Back to `snapshot`, which must be this simulation's (taken since it was built or last
    /// restarted); the recorder keeps what came before it.
    pub fn restore(&mut self, snapshot: &Snapshot) {
        self.state = snapshot.state;
        self.controller = snapshot.controller.clone();
        self.held = snapshot.held;
        self.outputs.metrics = snapshot.metrics.clone();
        self.outputs.l2 = snapshot.l2;
        self.status = snapshot.status.clone();
        // The pushes are a record in time that only grows ahead of the runs: the current list
        // is what every past instant saw (the snapshot's may lack later samples, or hold a
        // sample's provisional end).
        let pushes = std::mem::take(&mut self.config.plant.pushes);
        self.config = snapshot.config.clone();
        self.config.plant.pushes = pushes;
        self.plant.set_live(&self.config.plant);
        self.plant.forget_script_sample();
        self.workspace.reference_fault = None;
        self.stability = snapshot.stability.clone();
        self.outputs
            .recorder
            .truncate_from(self.time() - 0.5 * self.setup.dt);
    }
}
