//! The paper's scenarios, measured. Each assertion states what the model or the physics leads one
//! to expect, with a tolerance argued from that, not from the measured value.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::{Config, Evaluation};
use fuzzyarm_core::control::ControllerKind::{self, *};
use fuzzyarm_core::metrics::Metrics;
use fuzzyarm_core::sim::{JointSignal, Signal, run};

fn preset(name: &str) -> Config {
    fuzzyarm_core::presets::load(name).unwrap()
}

/// The metrics of each law's run on `config`.
fn metrics_of<const N: usize>(config: &Config, laws: [ControllerKind; N]) -> [Metrics; N] {
    laws.map(|law| run(config, law).unwrap().metrics)
}

fn max_over_joints(values: &[f64]) -> f64 {
    values.iter().copied().fold(0.0, f64::max)
}

/// Largest eigenvalue of a symmetric 2x2 matrix and its unit eigenvector.
fn slow_mode(m: [[f64; 2]; 2]) -> (f64, [f64; 2]) {
    let (a, b, d) = (m[0][0], m[0][1], m[1][1]);
    let lambda = 0.5 * (a + d) + (0.25 * (a - d) * (a - d) + b * b).sqrt();
    let (x, y) = (b, lambda - a);
    let norm = (x * x + y * y).sqrt();
    (lambda, [x / norm, y / norm])
}

#[test]
fn proposed_law_without_disturbance_tracks_to_the_papers_precision() {
    let config = preset("paper-nominal");
    let out = run(&config, Proposed).unwrap();
    assert!(out.divergence.is_none());
    let m = &out.metrics;
    // The start-up overshoot, from the model. Eq. 12 gives M0 s' = -(k + C0) s + (d_hat - d), so
    // with no disturbance, C0 ~ 0 near rest and d_hat ~ 0 early, s decays along the eigenvectors
    // of M0(q(0)) at rates k / lambda_i. The slow mode (lambda_max = 8.35) carries the overshoot:
    // its component a = v . s(0) decays at r = k / lambda_max, and e' = s - c e from e(0) = 0
    // peaks at a (e^{-c t*} - e^{-r t*}) / (r - c), t* = ln(r / c) / (r - c). The fast mode
    // (rate k / lambda_min = 3.7e3 1/s) adds at most |s(0)| / 3.7e3 = 4e-4 rad (4%); q moves by
    // under 0.05 rad over t*, so M0 and C0 change by a few percent: 15% covers both.
    let arm =
        fuzzyarm_core::model::ArmModel::planar(&config.arm.links, config.arm.gravity).unwrap();
    let mut data = fuzzyarm_core::model::ArmData::new(&arm);
    let zero = [0.0; fuzzyarm_core::linalg::MAX_JOINTS];
    fuzzyarm_core::model::arm::inverse_dynamics(&arm, &mut data, &zero, &zero, &zero);
    let mass = [
        [data.terms().mass[0][0], data.terms().mass[0][1]],
        [data.terms().mass[1][0], data.terms().mass[1][1]],
    ];
    let (lambda_max, v) = slow_mode(mass);
    let k = config.control.l2.sliding_gain();
    let c = config.control.c;
    let s0 = [-1.0, -1.0]; // e'(0) = q'(0) - qd'(0) = -1, e(0) = 0.
    let a = v[0] * s0[0] + v[1] * s0[1];
    let r = k / lambda_max;
    let t_peak = (r / c).ln() / (r - c);
    let peak = a.abs() * ((-c * t_peak).exp() - (-r * t_peak).exp()) / (r - c);
    let predicted = peak * v[0].abs().max(v[1].abs());
    let overshoot = max_over_joints(&m.max_abs_e);
    assert!(
        (overshoot / predicted - 1.0).abs() < 0.15,
        "max|e| = {overshoot}, slow-mode prediction {predicted}"
    );
    // With no disturbance the nominal model is exact, so a steady error comes only from the
    // observer's estimate: d_hat / (k c) per N m. The paper's 5e-5 rad is met if the spurious
    // estimate stays below 5e-5 * k c = 0.56 N m; the L2 law without observer has none and
    // settles to round-off and the exponential tail (below 1e-6 rad after 2 s: the slow mode's
    // rate c = 20 1/s leaves e^{-40} of the overshoot).
    let steady = max_over_joints(&m.max_abs_e_after_2s);
    assert!(steady < 5e-5, "max|e| after 2 s = {steady}");
    let l2 = run(&config, L2).unwrap().metrics;
    assert!(max_over_joints(&l2.max_abs_e_after_2s) < 1e-6);
}

#[test]
fn the_l2_bound_without_disturbance_is_the_energy_balance() {
    // With d = 0 and no observer, V = 1/2 s'M0 s has V' = -k |s|^2 exactly (M0' - 2 C0 is
    // skew), so J_s(T) = (V(0) - V(T)) / k: just below V(0) / k once s has decayed, while the
    // bound is B = 2 V(0). Continuous evaluation, so only RK4 and the trapezoid err: on the fast
    // mode (h k / lambda_min = 0.37) the trapezoid overestimates by 5%, and that mode carries
    // 0.5% of V(0), so the balance holds to 1%.
    let mut config = preset("paper-nominal");
    config.simulation.evaluation = Evaluation::Continuous;
    let out = run(&config, L2).unwrap();
    let bound = out.metrics.l2_bound.expect("the L2 law has a bound");
    let k = config.control.l2.sliding_gain();
    let v0 = 0.5 * bound.start_term;
    assert!(
        (bound.start_term - 13.5).abs() < 1e-9,
        "s(0)'M0 s(0) = 13.5 for s(0) = (-1, -1)"
    );
    assert!(
        bound.disturbance_term < 1e-20,
        "round-off only: {}",
        bound.disturbance_term
    );
    let balance = bound.sliding_energy * k / v0;
    assert!((0.99..1.01).contains(&balance), "J_s k / V(0) = {balance}");
    assert!(bound.held && bound.margin > 1.0);
    // PD and SMC are not the law of Eq. 12: no bound.
    assert!(run(&config, Pd).unwrap().metrics.l2_bound.is_none());
}

#[test]
fn the_l2_bound_holds_under_friction_with_the_frictions_energy() {
    // d = 30 sgn(q') per joint: |d|^2 = 2 * 30^2 except while a joint is at rest (the start and
    // the reversals of q' = cos t, instants of measure zero), so the disturbance term is
    // lambda^2 * 1800 * T = 16.2 to within a percent, the same for every law of Eq. 12.
    let config = preset("paper-friction");
    let lambda = config.control.l2.lambda;
    let expected = lambda * lambda * 2.0 * 30.0 * 30.0 * config.simulation.horizon;
    for kind in [L2, Proposed, Conventional] {
        let bound = run(&config, kind).unwrap().metrics.l2_bound.unwrap();
        assert!(
            (bound.disturbance_term / expected - 1.0).abs() < 0.01,
            "{kind}: {} vs {expected}",
            bound.disturbance_term
        );
        assert!(
            bound.held,
            "{kind}: J_s = {} > B = {}",
            bound.sliding_energy, bound.bound
        );
    }
}

#[test]
fn the_adaptive_law_learns_a_constant_torque() {
    // A constant external torque on the nominal arm: d = (5, -3) N m from t = 0. The arm starts
    // on the reference (q'(0) = qd'(0) = 1), so s(0) = 0 and only d drives the weights. The
    // normalised basis sums to 1, so the ideal weights w_i* = d_i (every rule) represent d
    // exactly. Near the surface s ~ (d_hat - d) / k, so w' = -beta s phi gives
    // (d_hat - d)' ~ -(beta / k) |phi|^2 (d_hat - d): with width = spacing, at most about 3 x 3
    // rules are significant (a membership 1.5 spacings away is below e^{-2.25} = 0.1), so
    // |phi|^2 >= 1/9 and the rate is at least beta / (9 k) = 20 1/s at beta = 1e5, slow next to
    // the tracking loop (k / lambda_max = 66 1/s) so s stays on its quasi-steady value. Along
    // the orbit of sin t the inputs (q, q') cross one membership spacing (0.75) in about 0.75 s,
    // and a rule entering the basis starts from a stale weight: the estimate lags d by at most
    // about 1 / (20 1/s * 0.75 s) = 7%. Hence 10% of |d| over [8, 10] s, after one full period
    // of the orbit. A wrong sign of the law makes the estimate run away from d and fails it.
    let config = preset("paper-nominal")
        .with_override(r#"plant.external={"kind":"step","start_time":0,"torque":[5,-3]}"#)
        .unwrap()
        .with_override(r#"control.observer.inputs="position_and_velocity""#)
        .unwrap()
        .with_override("control.observer.beta=1e5")
        .unwrap()
        .with_override("initial.dq=[1,1]")
        .unwrap();
    let out = run(&config, Proposed).unwrap();
    assert!(out.divergence.is_none(), "{:?}", out.divergence);
    let recorder = &out.recorder;
    let from = recorder.first_at_or_after(8.0);
    for (joint, torque) in [(0, 5.0_f64), (1, -3.0_f64)] {
        let d: Vec<f64> = recorder
            .values_from(Signal::Joint(JointSignal::Disturbance, joint), from)
            .collect();
        let d_hat: Vec<f64> = recorder
            .values_from(Signal::Joint(JointSignal::Estimate, joint), from)
            .collect();
        // The true disturbance is the torque itself (no friction, no mismatch).
        assert!(
            d.iter().all(|v| (v - torque).abs() < 1e-6),
            "joint {joint}: d != {torque}"
        );
        let rms = (d
            .iter()
            .zip(&d_hat)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            / d.len() as f64)
            .sqrt();
        assert!(
            rms < 0.1 * torque.abs(),
            "joint {joint}: RMS(d_hat - d) over [8, 10] s = {rms} N m against d = {torque}"
        );
    }
}

#[test]
fn friction_is_rejected_by_the_robust_gain_not_by_the_observer() {
    let config = preset("paper-friction");
    let [proposed, l2, pd] = metrics_of(&config, [Proposed, L2, Pd]);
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
    // The model: inputs (e, s) cannot represent 30 sgn(q'); with beta = 800 the estimate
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
    let [smc, proposed] = metrics_of(&config, [Smc, Proposed]);
    // Sampled at 10 kHz, sgn(s) switches +-K = +-50 N m at up to 1e4 Hz: total variation up to
    // 1e6 N m/s. Chattering means at least a tenth of that on every joint ...
    for (j, &index) in smc.chattering_index.iter().enumerate() {
        assert!(index > 1e5, "SMC joint {j} chattering index {index}");
    }
    // ... while a smooth law's torque varies like the reference torque: |tau'| of order
    // 1e2 N m/s (plus the start-up transient), three orders of magnitude lower.
    assert!(max_over_joints(&proposed.chattering_index) < 1e3);
    // One switch of sgn(s) from one sampled step to the next moves tau by 2K on top of the
    // computed torque, which moves by |d tau_ff / dt| dt, of order 1e3 N m/s x 1e-4 s = 0.1 N m,
    // 0.1% of 2K = 100 N m: the torque's largest rate is 2K / dt to within 1% on every joint.
    let switching = 2.0 * config.control.smc.k / config.simulation.dt;
    for (j, &rate) in smc.max_abs_tau_rate.iter().enumerate() {
        assert!(
            (rate / switching - 1.0).abs() < 0.01,
            "SMC joint {j}: max |tau'| {rate:e} against 2K / dt = {switching:e}"
        );
    }
}

#[test]
fn evaluating_sgn_at_every_stage_hides_part_of_the_chattering() {
    let mut config = preset("paper-friction");
    let sampled = run(&config, Smc).unwrap().metrics;
    config.simulation.evaluation = Evaluation::Continuous;
    let continuous = run(&config, Smc).unwrap().metrics;
    // The model: RK4 stages of a sgn law cancel. On this arm that is what happens to joint 2
    // (measured about 1000x less variation); joint 1 keeps chattering even so, which the
    // simulator shows as it is.
    let ratio = sampled.chattering_index[1] / continuous.chattering_index[1];
    assert!(ratio > 100.0, "joint 2 sampled / continuous = {ratio}");
}

#[test]
fn the_stability_predictor_gives_the_notes_limits() {
    let mut config = preset("paper-friction");
    let report = fuzzyarm_core::sim::Simulation::new(&config, Proposed)
        .unwrap()
        .stability()
        .clone();
    // The model: lambda_min(M) = 0.150, rate 556 / 0.150 = 3.7e3 1/s, sampled limit 5.4e-4 s.
    assert!((report.smallest_inertia - 0.150).abs() < 0.0015);
    let rate = report.fastest_rate.unwrap();
    assert!((rate / 3.7e3 - 1.0).abs() < 0.01, "rate {rate}");
    assert!((report.step_limit.unwrap() / 5.4e-4 - 1.0).abs() < 0.01);
    config.simulation.evaluation = Evaluation::Continuous;
    let report = fuzzyarm_core::sim::Simulation::new(&config, Proposed)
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
        .is_some_and(|w| w.beyond && w.to_string().contains("exceeds"));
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
    // The model: fixed-step RK4 at 1e-4 and 5e-4 s agree to about 2e-4 rad. Continuous
    // evaluation, so only the integration step changes. Compared on the common 1 ms samples.
    let mut config = preset("paper-friction");
    config.simulation.evaluation = Evaluation::Continuous;
    let fine = run(&config, Proposed).unwrap();
    config.simulation.dt = 5e-4;
    let coarse = run(&config, Proposed).unwrap();
    assert_eq!(fine.recorder.len(), coarse.recorder.len());
    let mut worst: f64 = 0.0;
    for joint in 0..2 {
        let a = fine
            .recorder
            .values(Signal::Joint(JointSignal::Error, joint));
        let b = coarse
            .recorder
            .values(Signal::Joint(JointSignal::Error, joint));
        worst = a.zip(b).map(|(x, y)| (x - y).abs()).fold(worst, f64::max);
    }
    // "About 2e-4": allow up to twice that.
    assert!(worst < 4e-4, "max |e(dt=1e-4) - e(dt=5e-4)| = {worst}");
    assert!(worst > 0.0);
}
