//! Fixed-step simulation, recording and the step-size predictor.
pub mod recorder;
pub mod simulation;
pub mod stability;

pub use recorder::{Recorder, Sample, Signal};
pub use simulation::{
    BuildError, Divergence, RunOutput, Simulation, SimulationOptions, State, Status, run, run_with,
};
pub use stability::StabilityReport;
