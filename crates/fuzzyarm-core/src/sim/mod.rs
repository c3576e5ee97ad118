//! Fixed-step simulation, recording and the step-size predictor.
mod budget;
pub mod limits;
mod live;
mod record;
pub mod recorder;
pub mod restart;
pub mod simulation;
pub mod snapshot;
pub mod stability;

pub use limits::{LimitKind, LimitWarning, limit_warnings};
pub use recorder::{JointSignal, Recorder, Sample, ScalarSignal, Signal};
pub use restart::{RestartReason, needs_restart, restart_reasons};
pub use simulation::{
    BatchOutput, Breach, BuildError, Divergence, RunOutput, Simulation, SimulationOptions, State,
    Status, run, run_metrics, run_with,
};
pub use snapshot::Snapshot;
pub use stability::{ChatterNote, StabilityReport, StepWarning};
