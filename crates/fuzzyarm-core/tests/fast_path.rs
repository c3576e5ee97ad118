//! The fast observer path (one exp per input, separable normalisation, fused passes) must give
//! the same run as the paper's plain formula (exp per membership function, normalising sum over
//! every rule, stored basis vector).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Evaluation;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::control::observer::BasisEvaluation;
use fuzzyarm_core::sim::{SimulationOptions, run_with};

fn compare(preset: &str, kind: ControllerKind, evaluation: Evaluation, horizon: f64) {
    let mut config = fuzzyarm_core::presets::load(preset).unwrap();
    config.simulation.evaluation = evaluation;
    config.simulation.horizon = horizon;
    let run = |basis| {
        run_with(
            &config,
            kind,
            SimulationOptions {
                basis,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let (fast, plain) = (run(BasisEvaluation::Fast), run(BasisEvaluation::Reference));
    assert!(fast.divergence.is_none() && plain.divergence.is_none());
    for j in 0..config.dof() {
        let (a, b) = (fast.metrics.max_abs_e[j], plain.metrics.max_abs_e[j]);
        assert!(
            (a - b).abs() < 1e-9,
            "{kind} {evaluation:?} joint {j}: max|e| {a} vs {b}"
        );
        let (a, b) = (
            fast.metrics.rms_dhat_error_after_1s.as_ref().unwrap()[j],
            plain.metrics.rms_dhat_error_after_1s.as_ref().unwrap()[j],
        );
        assert!(
            (a - b).abs() < 1e-7 * b.abs().max(1.0),
            "{kind}: rms d_hat error {a} vs {b}"
        );
    }
    // The observer did something: a run that never adapts would pass trivially.
    let weights = fast
        .recorder
        .values(fuzzyarm_core::sim::Signal::Scalar(
            fuzzyarm_core::sim::ScalarSignal::WeightNorm,
        ))
        .fold(0.0, f64::max);
    assert!(weights > 1.0, "{kind}: weight norm stayed at {weights}");
}

#[test]
fn per_joint_fast_path_matches_the_plain_formula_sampled() {
    compare(
        "paper-friction",
        ControllerKind::Proposed,
        Evaluation::Sampled,
        10.0,
    );
}

#[test]
fn per_joint_fast_path_matches_the_plain_formula_continuous() {
    compare(
        "paper-friction",
        ControllerKind::Proposed,
        Evaluation::Continuous,
        3.0,
    );
}

#[test]
fn conventional_fast_path_matches_the_plain_formula() {
    compare(
        "paper-friction",
        ControllerKind::Conventional,
        Evaluation::Sampled,
        3.0,
    );
    compare(
        "paper-friction",
        ControllerKind::Conventional,
        Evaluation::Continuous,
        1.5,
    );
}

#[test]
fn three_link_conventional_matches_the_plain_formula() {
    compare(
        "three-link",
        ControllerKind::Conventional,
        Evaluation::Sampled,
        1.5,
    );
}
