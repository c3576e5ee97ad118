//! The paper's scenarios, measured. Each assertion states what NOTES.md or the physics leads one
//! to expect, with a tolerance argued from that, not from the measured value.

use fuzzyarm::config::{Config, Evaluation};
use fuzzyarm::control::ControllerKind::{self, *};
use fuzzyarm::sim::{Signal, run};

fn preset(name: &str) -> Config {
    fuzzyarm::presets::load(name).unwrap()
}

fn max_over_joints(values: &[f64]) -> f64 {
    values.iter().copied().fold(0.0, f64::max)
}

#[test]
fn proposed_law_without_disturbance_tracks_to_the_papers_precision() {
    let out = run(&preset("paper-nominal"), Proposed).unwrap();
    assert!(out.divergence.is_none());
    let m = &out.metrics;
    // The start is off the reference velocity by 1 rad/s (s(0) = -1); with c = 20 the position
    // error peaks at about |s(0)| / (k / lambda_min(M) + c) .. |s(0)| / c, i.e. 3e-4 .. 5e-2 rad.
    // The paper reads "about 0.01 rad" off its plot.
    let overshoot = max_over_joints(&m.max_abs_e);
    assert!((3e-3..3e-2).contains(&overshoot), "max|e| = {overshoot}");
    // With no disturbance the nominal model is exact; steady error must be far below the
    // paper's 5e-5 rad and in any case below 1e-4 rad.
    let steady = max_over_joints(&m.max_abs_e_after_2s);
    assert!(steady < 1e-4, "max|e| after 2 s = {steady}");
}

#[test]
fn friction_is_rejected_by_the_robust_gain_not_by_the_observer() {
    let config = preset("paper-friction");
    let proposed = run(&config, Proposed).unwrap().metrics;
    let l2 = run(&config, L2).unwrap().metrics;
    let pd = run(&config, Pd).unwrap().metrics;
    // Steady state of Eq. 12 under friction F: s ~ F / k, e ~ F / (k c) = 30 / (556 * 20)
    // = 2.7e-3 rad. Both L2 laws must sit at that level (within a factor 2) ...
    for m in [&proposed, &l2] {
        let steady = max_over_joints(&m.max_abs_e_after_2s);
        assert!(
            (1.35e-3..5.4e-3).contains(&steady),
            "steady max|e| = {steady}"
        );
    }
    // ... and PD (Kp = 100 against 30 N m of friction: e ~ 0.3 rad) far above it.
    assert!(max_over_joints(&pd.max_abs_e_after_2s) > 0.1);
    // NOTES.md: inputs (e, s) cannot represent 30 sgn(q'); with beta = 800 the estimate
    // captures little of it. The residual stays above half the friction's RMS (30 N m).
    let residual = max_over_joints(proposed.rms_dhat_error_after_1s.as_ref().unwrap());
    assert!(residual > 15.0, "rms(d_hat - d) = {residual}");
}

#[test]
fn state_inputs_or_a_larger_beta_let_the_observer_learn_the_friction() {
    let base = preset("paper-friction");
    let paper = run(&base, Proposed).unwrap().metrics;
    let paper_residual = max_over_joints(paper.rms_dhat_error_after_1s.as_ref().unwrap());
    let state = base
        .with_override("control.observer.inputs=\"position_and_velocity\"")
        .unwrap();
    let state = state.with_override("control.observer.beta=20000").unwrap();
    let out = run(&state, Proposed).unwrap();
    assert!(out.divergence.is_none());
    let residual = max_over_joints(out.metrics.rms_dhat_error_after_1s.as_ref().unwrap());
    // A real improvement, not noise: the residual at least halves.
    assert!(
        residual < 0.5 * paper_residual,
        "{residual} vs paper inputs {paper_residual}"
    );
}

#[test]
fn sampled_sliding_mode_chatters_and_the_proposed_law_does_not() {
    let config = preset("paper-friction");
    let smc = run(&config, Smc).unwrap().metrics;
    let proposed = run(&config, Proposed).unwrap().metrics;
    // Sampled at 10 kHz, sgn(s) switches +-K = +-50 N m at up to 1e4 Hz: total variation up to
    // 1e6 N m/s. Chattering means at least a tenth of that on every joint ...
    for (j, &index) in smc.chattering_index.iter().enumerate() {
        assert!(index > 1e5, "SMC joint {j} chattering index {index}");
    }
    // ... while a smooth law's torque varies like the reference torque: |tau'| of order
    // 1e2 N m/s (plus the start-up transient), three orders of magnitude lower.
    assert!(max_over_joints(&proposed.chattering_index) < 1e3);
}

#[test]
fn evaluating_sgn_at_every_stage_hides_part_of_the_chattering() {
    let mut config = preset("paper-friction");
    let sampled = run(&config, Smc).unwrap().metrics;
    config.simulation.evaluation = Evaluation::Continuous;
    let continuous = run(&config, Smc).unwrap().metrics;
    // NOTES.md: RK4 stages of a sgn law cancel. On this arm that is what happens to joint 2
    // (measured about 1000x less variation); joint 1 keeps chattering even so, which the
    // simulator shows as it is.
    let ratio = sampled.chattering_index[1] / continuous.chattering_index[1];
    assert!(ratio > 100.0, "joint 2 sampled / continuous = {ratio}");
}

#[test]
fn the_stability_predictor_gives_the_notes_limits() {
    let mut config = preset("paper-friction");
    let report = fuzzyarm::sim::Simulation::new(&config, Proposed)
        .unwrap()
        .stability()
        .clone();
    // NOTES.md: lambda_min(M) = 0.150, rate 556 / 0.150 = 3.7e3 1/s, sampled limit 5.4e-4 s.
    assert!((report.smallest_inertia - 0.150).abs() < 0.0015);
    let rate = report.fastest_rate.unwrap();
    assert!((rate / 3.7e3 - 1.0).abs() < 0.01, "rate {rate}");
    assert!((report.step_limit.unwrap() / 5.4e-4 - 1.0).abs() < 0.01);
    config.simulation.evaluation = Evaluation::Continuous;
    let report = fuzzyarm::sim::Simulation::new(&config, Proposed)
        .unwrap()
        .stability()
        .clone();
    assert!((report.step_limit.unwrap() / 7.5e-4 - 1.0).abs() < 0.01);
    assert!(
        report.warning.is_none(),
        "dt = 1e-4 is well inside the limit"
    );
}

/// Runs `kind` with one override and says whether it diverged (and whether it was warned).
fn diverges(kind: ControllerKind, overrides: &[&str]) -> (bool, bool) {
    let mut config = preset("paper-friction");
    for o in overrides {
        config = config.with_override(o).unwrap();
    }
    let out = run(&config, kind).unwrap();
    let warned = out
        .stability
        .warning
        .as_deref()
        .is_some_and(|w| w.contains("exceeds"));
    (out.divergence.is_some(), warned)
}

#[test]
fn divergence_beyond_the_rk4_limit_is_predicted_and_caught() {
    // 7% beyond the predicted limits: must diverge, and the predictor must have said so.
    assert_eq!(
        diverges(
            Proposed,
            &["simulation.evaluation=\"continuous\"", "simulation.dt=8e-4"]
        ),
        (true, true)
    );
    assert_eq!(
        diverges(Proposed, &["simulation.control_period=6e-4"]),
        (true, true)
    );
    // 7% inside them: must run the 10 s.
    assert_eq!(
        diverges(
            Proposed,
            &["simulation.evaluation=\"continuous\"", "simulation.dt=7e-4"]
        ),
        (false, false)
    );
    assert_eq!(
        diverges(Proposed, &["simulation.control_period=5e-4"]),
        (false, false)
    );
}

#[test]
fn a_diverged_run_says_when_and_why_and_keeps_what_came_before() {
    let config = preset("paper-friction")
        .with_override("simulation.control_period=1e-3")
        .unwrap();
    let out = run(&config, L2).unwrap();
    let divergence = out.divergence.expect("1e-3 s is twice the sampled limit");
    assert!(
        divergence.time > 0.0 && divergence.time < 1.0,
        "{divergence}"
    );
    let text = divergence.to_string();
    assert!(
        text.starts_with("diverged at t = ") && text.contains("joint"),
        "{text}"
    );
    assert!(!out.recorder.is_empty());
    assert!((out.metrics.simulated_seconds - divergence.time).abs() < 2e-3);
}

#[test]
fn step_sizes_1e4_and_5e4_agree() {
    // NOTES.md: fixed-step RK4 at 1e-4 and 5e-4 s agree to about 2e-4 rad. Continuous
    // evaluation, so only the integration step changes. Compared on the common 1 ms samples.
    let mut config = preset("paper-friction");
    config.simulation.evaluation = Evaluation::Continuous;
    let fine = run(&config, Proposed).unwrap();
    config.simulation.dt = 5e-4;
    let coarse = run(&config, Proposed).unwrap();
    assert_eq!(fine.recorder.len(), coarse.recorder.len());
    let mut worst: f64 = 0.0;
    for joint in 0..2 {
        let a = fine.recorder.values(Signal::Joint(2, joint));
        let b = coarse.recorder.values(Signal::Joint(2, joint));
        worst = a.zip(b).map(|(x, y)| (x - y).abs()).fold(worst, f64::max);
    }
    // "About 2e-4": allow up to twice that.
    assert!(worst < 4e-4, "max |e(dt=1e-4) - e(dt=5e-4)| = {worst}");
    assert!(worst > 0.0);
}
