//! The incremental Simulation API the app drives frame by frame.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::control::ControllerKind::{self, *};
use fuzzyarm_core::sim::{JointSignal, ScalarSignal, Signal, Simulation, run};

fn friction() -> fuzzyarm_core::Config {
    fuzzyarm_core::presets::load("paper-friction").unwrap()
}

#[test]
fn stepping_in_chunks_gives_the_batch_result() {
    let config = friction();
    for kind in [Proposed, Conventional, Smc] {
        let batch = run(&config, kind).unwrap();
        let mut incremental = Simulation::new(&config, kind).unwrap();
        let mut taken = 0;
        for chunk in [1u64, 7, 333, 1000, 12_345].iter().cycle() {
            if incremental.horizon_reached() {
                break;
            }
            taken += incremental.step(*chunk.min(&(100_000 - taken))).unwrap();
        }
        assert_eq!(taken, 100_000);
        let (a, b) = (&batch.metrics, incremental.metrics());
        assert_eq!(a.max_abs_e, b.max_abs_e, "{kind}");
        assert_eq!(a.rms_dhat_error_after_1s, b.rms_dhat_error_after_1s);
        assert_eq!(batch.recorder.len(), incremental.recorder().len());
        // Bit for bit (the bound's columns are NaN for SMC, and NaN != NaN).
        let last = |r: &fuzzyarm_core::sim::Recorder| -> Vec<u64> {
            r.row(r.len() - 1).iter().map(|v| v.to_bits()).collect()
        };
        assert_eq!(last(&batch.recorder), last(incremental.recorder()));
    }
}

#[test]
fn reset_returns_to_t0_and_reproduces_the_run() {
    let config = friction();
    let mut simulation = Simulation::new(&config, Proposed).unwrap();
    simulation.step(5000).unwrap();
    let first = simulation.metrics();
    simulation.step(5000).unwrap();
    simulation.reset();
    assert_eq!(simulation.time(), 0.0);
    assert!(simulation.recorder().is_empty());
    assert_eq!(simulation.controller().weight_norm(), 0.0);
    simulation.step(5000).unwrap();
    assert_eq!(simulation.metrics().max_abs_e, first.max_abs_e);
}

fn steady_error(kind: ControllerKind, c: f64) -> f64 {
    let config = friction();
    let mut simulation = Simulation::new(&config, kind).unwrap();
    simulation.step(20_000).unwrap();
    let changed = config.with_override(&format!("control.c={c}")).unwrap();
    let restarted = simulation.update_config(&changed).unwrap();
    assert!(!restarted, "a gain change applies live");
    assert_eq!(simulation.time(), 2.0, "live change keeps the state");
    simulation.step(30_000).unwrap();
    let e: Vec<f64> = simulation
        .recorder()
        .values(Signal::Joint(JointSignal::Error, 0))
        .collect();
    e[e.len() - 1000..].iter().fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn a_live_gain_change_changes_the_trajectory() {
    // Steady error under friction is about F / (k c): doubling c halves it.
    let (base, doubled) = (steady_error(L2, 20.0), steady_error(L2, 40.0));
    let ratio = base / doubled;
    assert!(
        (1.6..2.4).contains(&ratio),
        "steady error ratio {ratio} for c 20 -> 40"
    );
}

#[test]
fn structural_changes_restart_and_bad_ones_change_nothing() {
    let config = friction();
    let mut simulation = Simulation::new(&config, Proposed).unwrap();
    simulation.step(1000).unwrap();
    let more_rules = config
        .with_override("control.observer.memberships=7")
        .unwrap();
    assert!(
        simulation.update_config(&more_rules).unwrap(),
        "memberships need a restart"
    );
    assert_eq!(simulation.time(), 0.0);
    simulation.step(1000).unwrap();
    let mut bad = more_rules.clone();
    bad.control.l2.lambda = -0.5;
    let error = simulation.update_config(&bad).unwrap_err().to_string();
    assert!(error.contains("control.l2.lambda"), "{error}");
    assert_eq!(
        simulation.config(),
        &more_rules,
        "a rejected config is not half-applied"
    );
    assert_eq!(simulation.time(), 0.1);
}

#[test]
fn live_friction_change_applies_to_the_plant() {
    let config = friction();
    let mut with = Simulation::new(&config, L2).unwrap();
    let mut without = Simulation::new(&config, L2).unwrap();
    let frictionless = config.with_override("plant.friction.coulomb=0").unwrap();
    assert!(!without.update_config(&frictionless).unwrap());
    with.step(30_000).unwrap();
    without.step(30_000).unwrap();
    let steady = |s: &Simulation| {
        s.recorder()
            .values(Signal::Joint(JointSignal::Error, 0))
            .skip(2000)
            .fold(0.0, |a: f64, b| a.max(b.abs()))
    };
    assert!(steady(&without) < 0.01 * steady(&with));
}

#[test]
fn a_live_change_of_c_carries_its_jump_of_v_into_the_l2_bound() {
    // With d = 0 and no observer, V' = -k |s|^2 between changes, so k J_s(T) = V(0) + jumps
    // - V(T). Raising c from 20 to 200 during the start-up overshoot (e ~ 1e-2 rad) makes s jump
    // by 180 e: the bound's start term must carry that jump of 2V, and the balance must still
    // close to 1% (as without a change; continuous evaluation, only RK4 and the trapezoid err).
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.simulation.evaluation = fuzzyarm_core::config::Evaluation::Continuous;
    let mut simulation = Simulation::new(&config, L2).unwrap();
    simulation.step(200).unwrap(); // 20 ms
    let before = simulation.metrics().l2_bound.unwrap();
    let mut stiffer = config.clone();
    stiffer.control.c = 200.0;
    assert!(
        !simulation.update_config(&stiffer).unwrap(),
        "c applies live"
    );
    let after = simulation.metrics().l2_bound.unwrap();
    assert!(
        after.start_term > before.start_term + 1e-3,
        "the jump of 2V: {} -> {}",
        before.start_term,
        after.start_term
    );
    simulation.run().unwrap();
    let bound = simulation.metrics().l2_bound.unwrap();
    let k = config.control.l2.sliding_gain();
    let balance = bound.sliding_energy * k / (0.5 * bound.start_term);
    assert!(
        (0.99..1.01).contains(&balance),
        "k J_s / (V(0) + jumps) = {balance}"
    );
    assert!(bound.held);
    // The recorded running account agrees with the metrics' at the horizon's last sample.
    let recorded = simulation
        .recorder()
        .last(Signal::Scalar(ScalarSignal::L2Bound))
        .unwrap();
    assert!(
        (recorded - bound.bound).abs() <= 1e-9 * bound.bound,
        "{recorded} vs {}",
        bound.bound
    );
}
