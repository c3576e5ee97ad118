//! Scrub and fork: a session forked at an earlier time continues bit for bit like the original
//! when nothing changed, keeps its history before the fork, and differs after it when a gain
//! changed.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::session::{ForkError, Session};
use fuzzyarm_core::sim::{JointSignal, ScalarSignal, Signal};

/// Every recorded column of every run, as bits, and each run's state and metrics.
fn fingerprint(session: &Session) -> Vec<(Vec<u64>, Vec<u64>, String)> {
    let joints = session.config().dof();
    session
        .runs()
        .iter()
        .map(|run| {
            let recorder = run.simulation.recorder();
            let mut columns = vec![Signal::Time];
            for signal in JointSignal::ALL {
                columns.extend((0..joints).map(|j| Signal::Joint(signal, j)));
            }
            columns.extend(ScalarSignal::ALL.map(Signal::Scalar));
            let recorded: Vec<u64> = columns
                .iter()
                .flat_map(|&c| recorder.values(c).map(f64::to_bits).collect::<Vec<_>>())
                .collect();
            let state = run.simulation.state();
            let state_bits: Vec<u64> = state.q[..joints]
                .iter()
                .chain(&state.dq[..joints])
                .map(|v| v.to_bits())
                .collect();
            let mut metrics = run.simulation.metrics();
            metrics.sim_seconds_per_wall_second = 0.0;
            (recorded, state_bits, format!("{metrics:?}"))
        })
        .collect()
}

fn friction_session() -> Session {
    // The sampled evaluation holds the controller's output between samples; the snapshot must
    // keep it. With a control period of 3 steps the snapshots (taken between chunks of 64
    // steps) fall inside a control period, where the held sample matters.
    let mut config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    config.simulation.control_period = Some(3e-4);
    Session::new(config).unwrap()
}

#[test]
fn a_fork_with_unchanged_gains_continues_bit_for_bit() {
    let mut original = friction_session();
    original.step_for(30_000, f64::INFINITY);
    let expected = fingerprint(&original);

    let mut forked = friction_session();
    forked.step_for(30_000, f64::INFINITY);
    // Back to 1.23456 s: between two snapshots and between two control samples (an odd step).
    let config = forked.config().clone();
    forked.fork_at(1.2345, config).unwrap();
    assert!(
        (forked.time() - 1.2345).abs() < 1e-9,
        "at {}",
        forked.time()
    );
    forked.step_for(30_000 - 12_345, f64::INFINITY);
    assert!((forked.time() - 3.0).abs() < 1e-9);
    let got = fingerprint(&forked);
    for (k, (a, b)) in expected.iter().zip(&got).enumerate() {
        let kind = original.runs()[k].kind;
        assert_eq!(a.1, b.1, "{kind}: final state differs");
        assert_eq!(a.2, b.2, "{kind}: metrics differ");
        assert_eq!(a.0.len(), b.0.len(), "{kind}: recorded lengths differ");
        assert!(a.0 == b.0, "{kind}: recorded signals differ");
    }
}

#[test]
fn a_fork_keeps_the_past_and_applies_the_new_gains_from_the_fork_on() {
    let mut session = friction_session();
    session.step_for(20_000, f64::INFINITY);
    let proposed = |s: &Session| {
        s.runs()
            .iter()
            .find(|r| r.kind == fuzzyarm_core::control::ControllerKind::Proposed)
            .unwrap()
            .simulation
            .recorder()
            .values(Signal::Joint(JointSignal::Torque, 0))
            .collect::<Vec<f64>>()
    };
    let before = proposed(&session);
    let stiffer = session.config().with_override("control.c=60").unwrap();
    session.fork_at(1.0, stiffer).unwrap();
    assert_eq!(session.config().control.c, 60.0);
    session.step_for(10_000, f64::INFINITY);
    let after = proposed(&session);
    // 1 kHz records: samples 0..=1000 cover [0, 1] s, the part before the fork.
    assert_eq!(after.len(), before.len());
    assert_eq!(
        after[..1000],
        before[..1000],
        "the history before the fork is kept"
    );
    let changed = after[1001..]
        .iter()
        .zip(&before[1001..])
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        changed > 900,
        "c = 60 changes the torque after the fork ({changed} samples)"
    );

    // A structural change is refused, and nothing changes.
    let fewer = session
        .config()
        .with_override("control.observer.memberships=3")
        .unwrap();
    let kept = fingerprint(&session);
    let error = session.fork_at(0.5, fewer).unwrap_err();
    assert!(matches!(error, ForkError::NeedsRestart(_)), "{error}");
    assert!(error.to_string().contains("membership"), "{error}");
    assert_eq!(fingerprint(&session), kept);
    let error = session.fork_at(7.0, session.config().clone()).unwrap_err();
    assert!(matches!(error, ForkError::OutsideHistory { .. }), "{error}");
}
