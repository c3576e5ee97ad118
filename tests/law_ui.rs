//! "Your law" through egui_kittest: a law typed into the editor, applied with Ctrl+Enter, run
//! beside the others as `script`; a syntax error marked at its line and never applied.
#![cfg(feature = "app")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use eframe::egui::{self, accesskit::Role};
use egui_kittest::{Harness, kittest::Queryable};
use fuzzyarm::app::FuzzyArmApp;
use fuzzyarm::control::ControllerKind;

fn status(harness: &Harness<'static, FuzzyArmApp>) -> serde_json::Value {
    serde_json::from_str(&harness.state().status_json()).unwrap()
}

/// Replaces the editor's text by `text`, as typed.
fn type_law(harness: &mut Harness<'static, FuzzyArmApp>, text: &str) {
    harness.get_by_role(Role::MultilineTextInput).focus();
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.run_steps(1);
    harness
        .get_by_role(Role::MultilineTextInput)
        .type_text(text);
    harness.run_steps(2);
}

#[test]
fn a_law_typed_into_the_editor_runs_beside_the_others_and_a_syntax_error_is_marked() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1400.0, 900.0))
        .with_step_dt(1.0 / 60.0)
        .build_eframe(|cc| FuzzyArmApp::new(cc));
    harness.run_steps(2);
    harness.get_by_label("Your law").click();
    harness.run_steps(2);
    assert_eq!(status(&harness)["law"]["open"], true);

    // PD on the error alone, with a signal of its own: typed, then Ctrl+Enter.
    let law = "fn control(x) {\n    let tau = sub(x.G, add(scale(400.0, x.e), scale(40.0, x.de)));\n    #{ tau: tau, signals: #{ e1: x.e[0] } }\n}\n";
    type_law(&mut harness, law);
    assert!(
        status(&harness)["law"]["fault"].is_null(),
        "{}",
        status(&harness)["law"]
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Enter);
    harness.run_steps(30);
    let app = harness.state();
    let script = app.config().control.script.as_ref().expect("applied");
    assert_eq!(
        script.source, law,
        "the typed text is the configuration's law"
    );
    assert!(app.config().controllers.contains(&ControllerKind::Script));
    let run = app
        .session()
        .runs()
        .iter()
        .find(|r| r.kind == ControllerKind::Script)
        .expect("the script runs");
    assert!(run.diverged().is_none(), "{:?}", run.diverged());
    let published = status(&harness);
    assert_eq!(published["law"]["applied"], true);
    let runs = published["runs"].as_array().unwrap();
    let scripted = runs
        .iter()
        .find(|r| r["controller"] == "script")
        .expect("the status lists the script's run");
    assert!(scripted["t"].as_f64().unwrap() > 0.1, "{scripted}");
    let notice = published["notice"].as_str().unwrap_or_default().to_string();
    assert!(
        notice.contains("the script changed"),
        "the restart says why: {notice}"
    );

    // Its signal, recorded by the name it gave, drawn once the plot menu shows its plot.
    let recorder = run.simulation.recorder();
    assert_eq!(
        recorder.script_name(fuzzyarm::sim::ScalarSignal::Script1),
        Some("e1")
    );
    assert_eq!(
        recorder.last(fuzzyarm::sim::Signal::Scalar(
            fuzzyarm::sim::ScalarSignal::Script1
        )),
        recorder.last(fuzzyarm::sim::Signal::Joint(
            fuzzyarm::sim::JointSignal::Error,
            0
        )),
    );
    assert!(recorder.header().contains(&"script_e1".to_string()));
    // A syntax error: marked at its line, and neither Apply nor Ctrl+Enter applies it.
    type_law(&mut harness, "fn control(x) {\n    let tau = ;\n}\n");
    let fault = status(&harness)["law"]["fault"].clone();
    assert_eq!(fault["line"], 2, "{fault}");
    assert!(
        fault["message"].as_str().unwrap().contains("Unexpected"),
        "{fault}"
    );
    harness.get_by_label_contains("line 2, column");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Enter);
    harness.run_steps(2);
    assert_eq!(
        harness
            .state()
            .config()
            .control
            .script
            .as_ref()
            .unwrap()
            .source,
        law,
        "the applied law stays"
    );
    assert_eq!(status(&harness)["law"]["applied"], false);
    // The window closed, the script's plot shown from the plot menu.
    harness
        .get_by_role_and_label(Role::Button, "Your law")
        .click();
    harness.run_steps(2);
    harness.get_by_label("plots").click();
    harness.run_steps(2);
    harness.get_by_label("script signals").click();
    harness.run_steps(3);
    let plots = status(&harness)["plots"].clone();
    assert!(
        plots
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["title"] == "script signals"),
        "the script's plot is drawn: {plots}"
    );
}
