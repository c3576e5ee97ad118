//! The robust modifications of the adaptive law (beyond the paper): the fast path and the plain
//! formula integrate the same modified law; on `ur5` the paper's law lets the weights drift
//! until the wrist bursts past its effort limit, and each leak or the projection holds them.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::{Config, Evaluation};
use fuzzyarm_core::control::observer::BasisEvaluation;
use fuzzyarm_core::control::{ControllerKind, Modification};
use fuzzyarm_core::sim::{RunOutput, ScalarSignal, Signal, SimulationOptions, run_with};

const MODIFICATIONS: [Modification; 4] = [
    Modification::Sigma { sigma: 0.05 },
    Modification::EModification { nu: 5.0 },
    Modification::Projection { radius: 3.0 },
    Modification::DeadZone { width: 0.1 },
];

fn run(config: &Config, kind: ControllerKind, basis: BasisEvaluation) -> RunOutput {
    let options = SimulationOptions {
        basis,
        ..Default::default()
    };
    run_with(config, kind, options).unwrap()
}

fn weight_norms(run: &RunOutput) -> Vec<f64> {
    run.recorder
        .values(Signal::Scalar(ScalarSignal::WeightNorm))
        .collect()
}

#[test]
fn the_fast_path_and_the_plain_formula_integrate_the_same_modified_law() {
    for (kind, evaluation, horizon) in [
        (ControllerKind::Proposed, Evaluation::Sampled, 5.0),
        (ControllerKind::Proposed, Evaluation::Continuous, 2.0),
        (ControllerKind::Conventional, Evaluation::Sampled, 1.0),
    ] {
        for modification in MODIFICATIONS {
            let mut config = fuzzyarm_core::presets::load("paper-friction").unwrap();
            config.simulation.evaluation = evaluation;
            config.simulation.horizon = horizon;
            config.control.observer.modification = modification;
            let fast = run(&config, kind, BasisEvaluation::Fast);
            let plain = run(&config, kind, BasisEvaluation::Reference);
            let (a, b) = (weight_norms(&fast), weight_norms(&plain));
            let worst = a
                .iter()
                .zip(&b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            let largest = a.iter().fold(0.0_f64, |m, v| m.max(*v));
            // Two summation orders of the same law: rounding, far below the weights.
            assert!(
                worst <= 1e-9 * largest.max(1.0),
                "{kind} {evaluation:?} {modification:?}: |W| differs by {worst:e} of {largest}"
            );
            assert!(
                largest > 0.1,
                "{kind} {modification:?}: the weights never moved"
            );
            // The modification acts: the same run without it ends elsewhere.
            config.control.observer.modification = Modification::None;
            let paper = weight_norms(&run(&config, kind, BasisEvaluation::Fast));
            assert_ne!(
                paper.last(),
                a.last(),
                "{kind} {modification:?} changed nothing"
            );
            if let Modification::Projection { radius } = modification {
                // Each joint's weights on the ball: the whole vector within sqrt(n) radius.
                let bound = radius * (config.dof() as f64).sqrt() * (1.0 + 1e-12);
                assert!(largest <= bound, "{kind}: |W| = {largest} beyond {bound}");
            }
        }
    }
}

/// The ur5 preset's proposed law over 600 s, its weights sampled at 10 Hz.
fn ur5_proposed(modification: Modification) -> RunOutput {
    let mut config = fuzzyarm_core::presets::load("ur5").unwrap();
    config.simulation.horizon = 600.0;
    config.simulation.record_rate = 10.0;
    config.control.observer.modification = modification;
    run(&config, ControllerKind::Proposed, BasisEvaluation::Fast)
}

#[test]
fn on_ur5_the_paper_s_law_bursts_and_a_leak_or_the_projection_holds_for_600_s() {
    // The paper's law: the weights drift without bound (nothing in Eq. 13 pulls them back
    // from what (e, s) cannot explain) until the wrist's torque passes its 28 N m limit.
    let paper = ur5_proposed(Modification::None);
    let norms = weight_norms(&paper);
    let early = norms[100]; // t = 10 s
    let most = norms.iter().fold(0.0_f64, |m, v| m.max(*v));
    assert!(
        most > 100.0 * early,
        "the paper's weights did not drift: {early} at 10 s, {most} at most"
    );
    assert!(
        !paper.limit_warnings.is_empty() || paper.divergence.is_some(),
        "the paper's law held on ur5 for 600 s"
    );
    for modification in [
        Modification::Sigma { sigma: 0.01 },
        Modification::EModification { nu: 1.0 },
        Modification::Projection { radius: 20.0 },
    ] {
        let held = ur5_proposed(modification);
        assert!(
            held.divergence.is_none(),
            "{modification:?}: {:?}",
            held.divergence
        );
        assert!(
            held.limit_warnings.is_empty(),
            "{modification:?}: {:?}",
            held.limit_warnings
        );
        let norms = weight_norms(&held);
        assert!((norms.len() as f64 - 6000.0).abs() <= 1.0, "600 s at 10 Hz");
        // Bounded, and flat over the last five minutes: no drift left.
        let last = norms[3000..].iter().fold(0.0_f64, |m, v| m.max(*v));
        let middle = norms[..3000].iter().fold(0.0_f64, |m, v| m.max(*v));
        assert!(
            last <= 1.5 * middle,
            "{modification:?}: |W| still grows, {middle} before 300 s, {last} after"
        );
    }
}
