//! The two-link closed form must run the same simulation as the general dynamics: the same
//! max|e| to 1e-9 rad for every controller, sampled and per stage. The two differ only in
//! rounding (an explicit 2x2 inverse against LDL', the Coriolis terms summed in another order),
//! about 1e-16 per evaluation; over 10^5 steps of a stable closed loop that stays many orders
//! below 1e-9.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Evaluation;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::model::DynamicsKernel;
use fuzzyarm_core::sim::{JointSignal, Signal, SimulationOptions, run_with};

fn compare(preset: &str, evaluation: Evaluation, horizon: f64) {
    let mut config = fuzzyarm_core::presets::load(preset).unwrap();
    config.simulation.evaluation = evaluation;
    config.simulation.horizon = horizon;
    assert_eq!(config.dof(), 2, "the closed form is for two links");
    for kind in ControllerKind::ALL {
        let run = |dynamics| {
            let options = SimulationOptions {
                dynamics,
                ..Default::default()
            };
            run_with(&config, kind, options).unwrap()
        };
        let (closed, general) = (run(DynamicsKernel::Fastest), run(DynamicsKernel::General));
        assert!(closed.divergence.is_none() && general.divergence.is_none());
        for j in 0..2 {
            let (a, b) = (closed.metrics.max_abs_e[j], general.metrics.max_abs_e[j]);
            assert!(
                (a - b).abs() < 1e-9,
                "{preset} {kind} {evaluation:?} joint {j}: max|e| {a} vs {b}"
            );
            let (a, b) = (
                closed.metrics.peak_abs_tau[j],
                general.metrics.peak_abs_tau[j],
            );
            assert!(
                (a - b).abs() < 1e-9 * b.max(1.0),
                "{preset} {kind}: peak |tau| {a} vs {b}"
            );
        }
        // The recorded positions agree sample by sample, not only at the extremes.
        let signal = Signal::Joint(JointSignal::Position, 1);
        let worst = closed
            .recorder
            .values(signal)
            .zip(general.recorder.values(signal))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-9, "{preset} {kind}: q2 differs by {worst:e}");
    }
}

#[test]
fn closed_form_matches_the_general_dynamics_sampled_with_friction() {
    compare("paper-friction", Evaluation::Sampled, 10.0);
}

#[test]
fn closed_form_matches_the_general_dynamics_per_stage_with_mismatch() {
    compare("paper-mismatch", Evaluation::Continuous, 5.0);
}
