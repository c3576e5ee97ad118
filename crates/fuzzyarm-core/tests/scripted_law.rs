//! The scripted law (`controllers: ["script"]`): its templates against the compiled laws they
//! copy, its state through a fork, its faults, and random sources that never panic.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::templates::template;
use fuzzyarm_core::control::{ControllerKind, ScriptedLawParameters};
use fuzzyarm_core::session::Session;
use fuzzyarm_core::sim::{JointSignal, Signal, run};
use proptest::prelude::*;

fn with_script(mut config: Config, source: &str, observer: bool) -> Config {
    config.control.script = Some(ScriptedLawParameters {
        source: source.to_string(),
        observer,
    });
    config.controllers = vec![ControllerKind::Script];
    config
}

/// Every step's torque (recorded at the step rate) of `kind` on `config`.
fn torques(config: &Config, kind: ControllerKind) -> Vec<Vec<f64>> {
    let output = run(config, kind).unwrap();
    assert!(
        output.divergence.is_none(),
        "{kind}: {:?}",
        output.divergence
    );
    (0..config.dof())
        .map(|j| {
            output
                .recorder
                .values(Signal::Joint(JointSignal::Torque, j))
                .collect()
        })
        .collect()
}

/// The template's torque against the compiled law's at every step of 10 s on paper-nominal,
/// relative to the largest: the same arithmetic, so only the order of a sum could differ (a
/// few ulps, 1e-15 of the torque), and the runs share the plant, so they stay together.
fn assert_template_matches(name: &str, observer: bool, kind: ControllerKind) {
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.simulation.record_rate = 1.0 / config.simulation.dt;
    let scripted = with_script(config.clone(), template(name).unwrap().source, observer);
    let expected = torques(&config, kind);
    let got = torques(&scripted, ControllerKind::Script);
    let largest = expected
        .iter()
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(
        largest > 1.0,
        "{kind}: the torques are {largest} N m at most"
    );
    assert_eq!(expected[0].len(), 100_000, "every step of 10 s");
    for (j, (a, b)) in expected.iter().zip(&got).enumerate() {
        assert_eq!(a.len(), b.len());
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-12 * largest,
            "{name} against {kind}, joint {}: differs by {worst:e} N m of {largest} N m",
            j + 1
        );
    }
}

#[test]
fn the_l2_template_is_the_compiled_l2_law_at_every_step() {
    assert_template_matches("l2", false, ControllerKind::L2);
}

#[test]
fn the_l2_template_with_the_observer_is_the_proposed_law() {
    assert_template_matches("l2", true, ControllerKind::Proposed);
}

#[test]
fn the_pd_and_sliding_mode_templates_are_their_compiled_laws() {
    assert_template_matches("pd", false, ControllerKind::Pd);
    assert_template_matches("sliding_mode", false, ControllerKind::Smc);
}

#[test]
fn the_computed_torque_template_tracks_on_an_exact_model() {
    // paper-nominal's plant is its model, so the error obeys the template's triple pole at
    // -8 rad/s, whose start is gone by t = 8 s (e^-64), but for what the torque held over
    // each step leaves (the model's terms move within a step): small against the start's
    // 0.029 rad, so a thousandth of it is a generous bound that a wrong sign or a missing
    // term (errors of 1e-2 rad or a burst) does not meet.
    let config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    let scripted = with_script(config, template("computed_torque").unwrap().source, false);
    let output = run(&scripted, ControllerKind::Script).unwrap();
    assert!(output.divergence.is_none(), "{:?}", output.divergence);
    for j in 0..2 {
        let e: Vec<f64> = output
            .recorder
            .values(Signal::Joint(JointSignal::Error, j))
            .collect();
        let start = e[..100].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let late = e[8000..].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(start > 0.01, "joint {}: starts {start} rad off", j + 1);
        assert!(
            late < 1e-3 * start,
            "joint {}: |e| = {late} rad after 8 s",
            j + 1
        );
    }
}

fn script_session(source: &str) -> Session {
    let mut config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    config.control.script = Some(ScriptedLawParameters {
        source: source.to_string(),
        observer: false,
    });
    config.controllers = vec![ControllerKind::Proposed, ControllerKind::Script];
    Session::new(config).unwrap()
}

#[test]
fn the_script_s_state_is_forked_with_its_run_bit_for_bit() {
    let source = template("computed_torque").unwrap().source;
    let bits = |session: &Session| -> Vec<u64> {
        let run = &session.runs()[1];
        let recorder = run.simulation.recorder();
        recorder
            .values(Signal::Joint(JointSignal::Torque, 0))
            .chain(recorder.values(Signal::Joint(JointSignal::Error, 1)))
            .map(f64::to_bits)
            .collect()
    };
    let mut original = script_session(source);
    original.step_for(20_000, f64::INFINITY);
    let expected = bits(&original);
    let mut forked = script_session(source);
    forked.step_for(20_000, f64::INFINITY);
    let config = forked.config().clone();
    forked.fork_at(1.2345, config).unwrap();
    forked.step_for(20_000 - 12_345, f64::INFINITY);
    assert!(
        bits(&forked) == expected,
        "the integral in x.state continues as it was"
    );
    // A reset forgets it: the rerun from t = 0 is the first run again.
    let mut reset = script_session(source);
    reset.step_for(5_000, f64::INFINITY);
    reset.reset();
    reset.step_for(20_000, f64::INFINITY);
    assert!(
        bits(&reset) == expected,
        "a restart starts from an empty state"
    );
}

#[test]
fn a_failing_script_stops_its_run_with_when_and_why_and_the_others_go_on() {
    let source = "fn control(x) {\n  if x.t > 0.5 { x.q[7] } else { [0.0, 0.0] }\n}";
    let mut session = script_session(source);
    session.step_for(20_000, f64::INFINITY);
    let script = &session.runs()[1];
    let divergence = script.diverged().expect("the script's run stopped");
    assert!((divergence.time - 0.5001).abs() < 1e-9, "{divergence}");
    let reason = &divergence.reason;
    assert!(
        reason.contains("fn control(x) failed at t = 0.5001 s"),
        "{reason}"
    );
    assert!(reason.contains("line 2, column"), "{reason}");
    assert!(reason.contains("out of bounds"), "{reason}");
    let proposed = &session.runs()[0];
    assert!(proposed.diverged().is_none());
    assert!((proposed.simulation.time() - 2.0).abs() < 1e-9);

    for (source, expected) in [
        (
            "fn control(x) { [1.0] }",
            "tau must be an array of 2 numbers, not 1",
        ),
        ("fn control(x) { [1.0, 0.0 / 0.0] }", "tau[1] is NaN"),
        ("fn control(x) { #{ tau: [0, 0], torque: 1 } }", "`torque`"),
        ("fn control(x) { x.qq }", "Property not found: qq"),
        ("fn control(x) { loop {} }", "Too many operations"),
    ] {
        let mut session = script_session(source);
        session.step_for(100, f64::INFINITY);
        let reason = &session.runs()[1].diverged().expect(source).reason;
        assert!(reason.contains(expected), "{source}: {reason}");
        assert!(session.runs()[0].diverged().is_none());
    }
}

#[test]
fn the_signals_a_law_returns_are_recorded_and_written_as_script_columns() {
    // A signal named only from t = 0.5 s on is NaN before, one left out after 0.3 s is NaN
    // from then on; the others are what the script computed from x, so they are read back
    // from the run's own columns.
    let source = "fn control(x) {\n  let tau = sub(x.G, add(scale(400.0, x.e), scale(40.0, x.de)));\n  \
                  let signals = #{ e1: x.e[0], twice_t: 2.0 * x.t };\n  \
                  if x.t >= 0.5 { signals.late = 1.0; }\n  if x.t < 0.3 { signals.early = 3.0; }\n  \
                  #{ tau: tau, signals: signals }\n}";
    let mut session = script_session(source);
    session.step_for(10_000, f64::INFINITY);
    let csv = session.signals_csv();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name);
    let (e1, twice, late) = (
        column("script.script_e1").expect("e1"),
        column("script.script_twice_t").expect("twice_t"),
        column("script.script_late").expect("late"),
    );
    let early = column("script.script_early").expect("early");
    let error = column("script.e1").unwrap();
    assert!(
        !header.iter().any(|h| h.starts_with("proposed.script_")),
        "a built-in law writes no script columns: {header:?}"
    );
    assert!(
        !(1..=4).any(|k| column(&format!("script.script_{k}")).is_some()),
        "an unnamed slot is not written: {header:?}"
    );
    let mut rows = 0;
    for line in lines {
        let row: Vec<&str> = line.split(',').collect();
        let value = |k: usize| row[k].parse::<f64>().unwrap();
        let t = value(0);
        assert_eq!(value(twice), 2.0 * t, "at t = {t}");
        assert_eq!(value(e1), value(error), "at t = {t}");
        if t < 0.5 - 1e-9 {
            assert!(value(late).is_nan(), "at t = {t}");
        } else {
            assert_eq!(value(late), 1.0, "at t = {t}");
        }
        if t < 0.3 - 1e-9 {
            assert_eq!(value(early), 3.0, "at t = {t}");
        } else {
            assert!(value(early).is_nan(), "at t = {t}");
        }
        rows += 1;
    }
    assert!(rows >= 999, "{rows} rows");

    // Five signals are one too many: the run stops and says which.
    let source =
        "fn control(x) { #{ tau: [0.0, 0.0], signals: #{ a: 1, b: 2, c: 3, d: 4, e: 5 } } }";
    let mut session = script_session(source);
    session.step_for(100, f64::INFINITY);
    let reason = &session.runs()[1].diverged().expect("five signals").reason;
    assert!(
        reason.contains("signals.e: a script plots at most 4 signals (a, b, c, d)"),
        "{reason}"
    );
}

#[test]
fn a_configuration_names_what_is_wrong_with_its_script() {
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.controllers.push(ControllerKind::Script);
    let error = config.validate().unwrap_err().to_string();
    assert!(error.contains("control.script"), "{error}");
    let config = with_script(config, "fn control(x) {\n  let = 3;\n}", false);
    let error = config.validate().unwrap_err().to_string();
    assert!(error.contains("control.script.source"), "{error}");
    assert!(error.contains("line 2, column"), "{error}");
    // The source travels in the JSON and comes back unchanged.
    let config = with_script(config, template("l2").unwrap().source, true);
    let text = config.to_json();
    let back = Config::from_json(&text).unwrap();
    assert_eq!(back, config);
}

/// A source made of template pieces and arbitrary bytes, to compile and call.
fn mutated_source() -> impl Strategy<Value = String> {
    let pieces = fuzzyarm_core::control::templates::TEMPLATES.map(|t| t.source);
    (
        0..pieces.len(),
        proptest::collection::vec((any::<prop::sample::Index>(), ".{0,6}"), 0..6),
    )
        .prop_map(move |(which, edits)| {
            let mut source: Vec<char> = pieces[which].chars().collect();
            for (at, text) in edits {
                let i = at.index(source.len() + 1);
                let cut = (i + text.len() / 2).min(source.len());
                source.splice(i..cut, text.chars());
            }
            source.into_iter().collect()
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Random and mutated sources are refused with an error or run; none panics, and a run
    /// that fails says why.
    #[test]
    fn random_and_mutated_sources_never_panic(
        source in prop_oneof![mutated_source(), ".{0,200}"],
    ) {
        let mut config = fuzzyarm_core::presets::load("paper-friction").unwrap();
        config.simulation.horizon = 0.02;
        let config = with_script(config, &source, false);
        match config.validate() {
            Err(error) => prop_assert!(error.to_string().contains("control.script.source")),
            Ok(()) => {
                let output = run(&config, ControllerKind::Script).unwrap();
                if let Some(divergence) = output.divergence {
                    prop_assert!(!divergence.reason.is_empty());
                }
            }
        }
    }
}

fn with_disturbance(source: &str) -> Config {
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.plant.external = fuzzyarm_core::model::ExternalTorque::Script {
        source: source.to_string(),
    };
    config.controllers = vec![ControllerKind::L2, ControllerKind::Proposed];
    config
}

#[test]
fn a_scripted_disturbance_is_part_of_the_true_d() {
    // paper-nominal's plant is its model: the recorded d is the script's torque alone.
    let config = with_disturbance(
        "fn disturbance(x) {\n  if x.t >= 3.0 { [5.0, -2.0 * x.dq[1]] } else { [0.0, 0.0] }\n}",
    );
    let output = run(&config, ControllerKind::Proposed).unwrap();
    assert!(output.divergence.is_none(), "{:?}", output.divergence);
    let recorder = &output.recorder;
    let t: Vec<f64> = recorder.values(Signal::Time).collect();
    let d = |j| -> Vec<f64> {
        recorder
            .values(Signal::Joint(JointSignal::Disturbance, j))
            .collect()
    };
    let (d1, d2) = (d(0), d(1));
    // The model's terms cancel to rounding of torques near 800 N m: 1e-9 N m is far above it
    // and far below the 2-5 N m the script adds.
    for (k, &time) in t.iter().enumerate() {
        if time < 2.999 {
            assert!(
                d1[k].abs() < 1e-9 && d2[k].abs() < 1e-9,
                "d at {time} s: {} {}",
                d1[k],
                d2[k]
            );
        } else if time > 3.001 {
            assert!((d1[k] - 5.0).abs() < 1e-9, "d1 at {time} s: {}", d1[k]);
        }
    }
    // Joint 2's is -2 q2' at the step's start, the observer's d_hat meets it by the end.
    let dq2_ok = d2[t.len() - 1].abs() > 0.01;
    assert!(dq2_ok, "joint 2's scripted torque follows its speed");
    let dhat = recorder
        .values(Signal::Joint(JointSignal::Estimate, 0))
        .last()
        .unwrap();
    assert!(
        dhat > 0.5,
        "the observer sees the scripted step: d_hat = {dhat}"
    );

    let config =
        with_disturbance("fn disturbance(x) {\n  if x.t > 1.0 { x.nothing } else { [0, 0] }\n}");
    let output = run(&config, ControllerKind::L2).unwrap();
    let divergence = output.divergence.expect("the fault stops the run");
    assert!(
        divergence
            .reason
            .contains("fn disturbance(x) failed at t = 1.0001 s"),
        "{divergence}"
    );
    assert!(divergence.reason.contains("line 2"), "{divergence}");
    let error = with_disturbance("fn disturbance(t) {\n  [0, 0\n}")
        .validate()
        .unwrap_err();
    assert!(
        error.to_string().contains("plant.external.source"),
        "{error}"
    );
}

/// paper-nominal with its reference written as a script: `qd = sin t` on both joints.
fn with_reference(source: &str) -> Config {
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.trajectory = fuzzyarm_core::trajectory::Trajectory::Script(
        fuzzyarm_core::trajectory::ReferenceScript::Script {
            source: source.to_string(),
        },
    );
    config
}

const SINE_REFERENCE: &str = "fn reference(t) {\n  let s = t.sin();\n  let c = t.cos();\n  #{ qd: [s, s], dqd: [c, c], ddqd: [-s, -s] }\n}";

#[test]
fn a_scripted_reference_is_followed_as_the_sines_it_writes() {
    let config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    let scripted = with_reference(SINE_REFERENCE);
    scripted.validate().unwrap();
    // The same reference to rounding (the compiled sine goes through a cached phase), so the
    // same runs: every joint's RMS error to 1e-9 of its size.
    for kind in [ControllerKind::Pd, ControllerKind::Proposed] {
        let expected = run(&config, kind).unwrap();
        let got = run(&scripted, kind).unwrap();
        assert!(got.divergence.is_none(), "{kind}: {:?}", got.divergence);
        for (a, b) in expected.metrics.rms_e.iter().zip(&got.metrics.rms_e) {
            assert!(
                (a - b).abs() <= 1e-9 * a.abs(),
                "{kind}: RMS e {a} against {b}"
            );
        }
    }
    // It travels in the JSON as a trajectory of kind script, and comes back unchanged.
    let text = scripted.to_json();
    assert!(text.contains("\"kind\": \"script\""), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), scripted);
}

#[test]
fn a_failing_reference_stops_the_runs_with_when_and_why() {
    let source = "fn reference(t) {\n  let q = if t > 0.25 { [0.0] } else { [0.0, 0.0] };\n  #{ qd: q, dqd: [0.0, 0.0], ddqd: [0.0, 0.0] }\n}";
    let output = run(&with_reference(source), ControllerKind::Proposed).unwrap();
    let divergence = output.divergence.expect("the run stops");
    assert!((divergence.time - 0.2501).abs() < 1e-9, "{divergence}");
    assert!(
        (divergence.reason).contains(
            "fn reference(t) failed at t = 0.2501 s: qd must be an array of 2 numbers, not 1"
        ),
        "{divergence}"
    );
    for (source, expected) in [
        (
            "fn reference(t) { [0.0, 0.0] }",
            "the reference must be a map",
        ),
        (
            "fn reference(t) { #{ qd: [0.0, 0.0], dqd: [0.0, 0.0] } }",
            "gives no ddqd",
        ),
        (
            "fn reference(t) { #{ qd: [0, 0], dqd: [0, 0], ddqd: [0, 0], q: 1 } }",
            "a key 'q'",
        ),
    ] {
        let output = run(&with_reference(source), ControllerKind::Pd).unwrap();
        let reason = output.divergence.expect(source).reason;
        assert!(reason.contains(expected), "{source}: {reason}");
    }
    // A syntax error is the configuration's, with its line.
    let error = with_reference("fn reference(t) {\n  #{ qd: [0.0, 0.0] \n}")
        .validate()
        .unwrap_err()
        .to_string();
    assert!(error.contains("trajectory.source: line"), "{error}");
    let error = with_reference("fn control(x) { 0 }")
        .validate()
        .unwrap_err();
    assert!(
        error.to_string().contains("defines no fn reference(t)"),
        "{error}"
    );
    // A list stays one trajectory per joint, with its own errors.
    let error = Config::from_json(
        &fuzzyarm_core::presets::load("paper-nominal")
            .unwrap()
            .to_json()
            .replace("\"angular_frequency\"", "\"frequency\""),
    )
    .unwrap_err()
    .to_string();
    assert!(error.contains("unknown field `frequency`"), "{error}");
    // A map that is not a script says what a map and a list are.
    let mut json: serde_json::Value = serde_json::from_str(
        &fuzzyarm_core::presets::load("paper-nominal")
            .unwrap()
            .to_json(),
    )
    .unwrap();
    json["trajectory"] = serde_json::json!({"kind": "sine", "amplitude": 1.0});
    let error = Config::from_json(&json.to_string())
        .unwrap_err()
        .to_string();
    assert!(error.contains("trajectory"), "{error}");
    assert!(
        error.contains("one trajectory per joint is a list"),
        "{error}"
    );
}

#[test]
fn a_failing_reference_is_the_reason_even_for_a_scripted_law() {
    // The law fails in turn on the reference's NaN: the reference's fault is the one reported.
    let source = "fn reference(t) {\n  if t > 0.1 { throw \"no reference\"; }\n  #{ qd: [0.0, 0.0], dqd: [0.0, 0.0], ddqd: [0.0, 0.0] }\n}";
    let config = with_script(
        with_reference(source),
        template("pd").unwrap().source,
        false,
    );
    let output = run(&config, ControllerKind::Script).unwrap();
    let reason = output.divergence.expect("the run stops").reason;
    assert!(
        reason.contains("fn reference(t) failed at t = 0.1001 s"),
        "{reason}"
    );
    assert!(reason.contains("no reference"), "{reason}");
}
