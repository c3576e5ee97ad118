//! The app through egui_kittest: sliders and keys as a user drives them, the simulation they
//! control, JSON out and in. The snapshot test renders the whole app, the wgpu arm view included,
//! where a wgpu adapter exists (lavapipe here); elsewhere it says so and is skipped, except under
//! `CI`, where a missing adapter fails it.
#![cfg(feature = "app")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

mod common;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::{
    Harness,
    kittest::{NodeT, Queryable},
};
use fuzzyarm::app::error::AppError;
use fuzzyarm::app::job::State;
use fuzzyarm::app::job::Task;
use fuzzyarm::app::{FuzzyArmApp, Notice, Window};
use fuzzyarm::control::ControllerKind;
use fuzzyarm::trajectory::PathShape;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const SIZE: egui::Vec2 = egui::vec2(1400.0, 900.0);

/// Frames of 1/60 s of real time each.
const FRAME: f32 = 1.0 / 60.0;

fn harness() -> Harness<'static, FuzzyArmApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(FRAME)
        .build_eframe(|cc| FuzzyArmApp::new(cc))
}

/// The app on `config`, playing.
fn harness_on(config: fuzzyarm::config::Config) -> Harness<'static, FuzzyArmApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(FRAME)
        .build_eframe(move |_| FuzzyArmApp::with_config(config, "").unwrap())
}

fn slider<'h>(
    harness: &'h Harness<'static, FuzzyArmApp>,
    label: &'h str,
) -> egui_kittest::Node<'h> {
    harness.get_by_role_and_label(Role::Slider, label)
}

/// The live run of `kind`.
fn run_of(app: &FuzzyArmApp, kind: ControllerKind) -> &fuzzyarm::session::Run {
    app.session()
        .runs()
        .iter()
        .find(|r| r.kind == kind)
        .unwrap()
}

fn proposed_last_e(app: &FuzzyArmApp) -> f64 {
    run_of(app, ControllerKind::Proposed)
        .simulation
        .recorder()
        .values(fuzzyarm::sim::Signal::Joint(
            fuzzyarm::sim::JointSignal::Error,
            0,
        ))
        .last()
        .unwrap()
}

#[test]
fn opens_playing_the_friction_preset_and_simulated_time_advances() {
    let mut harness = harness();
    let app = harness.state();
    assert_eq!(app.preset(), "paper-friction");
    assert!(app.playing());
    assert_eq!(app.session().runs().len(), 5);
    // The simulation follows the harness clock (frames of 1/60 s) at the set speed, to within
    // one integration step per frame. At 0.5x the per-frame budget does not bind even in an
    // unoptimised test build.
    harness.state_mut().set_speed(0.5);
    let clock = |h: &Harness<'static, FuzzyArmApp>| h.ctx.input(|i| i.time);
    let (t0, c0) = (harness.state().session().time(), clock(&harness));
    harness.run_steps(60);
    let (t1, c1) = (harness.state().session().time(), clock(&harness));
    assert!(c1 - c0 > 0.9, "the harness clock moved {}", c1 - c0);
    let expected = 0.5 * (c1 - c0);
    assert!(
        ((t1 - t0) - expected).abs() < 60.0 * 1e-4,
        "simulated {} s, expected {expected}",
        t1 - t0
    );
    // The plots have data: 1 kHz of samples per run over the simulated half second.
    for run in harness.state().session().runs() {
        assert!(run.simulation.recorder().len() > 400, "{}", run.kind);
    }
    harness.get_by_label("position error e (rad)");
}

#[test]
fn sliders_change_gains_live_and_structural_ones_restart() {
    let mut harness = harness();
    harness.run_steps(30);
    slider(&harness, "c (sliding slope)").set_value_accesskit(40.0);
    harness.run_steps(2);
    let (c, t) = (
        harness.state().config().control.c,
        harness.state().session().time(),
    );
    assert_eq!(c, 40.0);
    assert!(t > 0.4, "a gain applies live: t = {t}");
    slider(&harness, "lambda (L2 level)").set_value_accesskit(0.05);
    slider(&harness, "beta (adaptation)").set_value_accesskit(5000.0);
    slider(&harness, "Coulomb friction").set_value_accesskit(10.0);
    harness.run_steps(2);
    let config = harness.state().config().clone();
    assert_eq!(
        (
            config.control.l2.lambda,
            config.control.observer.beta,
            config.plant.friction.coulomb
        ),
        (0.05, 5000.0, 10.0)
    );
    assert!(harness.state().session().time() > 0.4);
    // The membership count changes the observers' structure: a restart that says why.
    slider(&harness, "membership functions per input").set_value_accesskit(7.0);
    harness.run_steps(1);
    let app = harness.state();
    assert_eq!(app.config().control.observer.memberships, 7);
    assert!(app.session().time() < 0.05);
    let notice = format!("{:?}", app.notice());
    assert!(notice.contains("membership count"), "{notice}");
    harness.get_by_label_contains("49 per joint (proposed), 2401 (conventional");
}

#[test]
fn a_changed_gain_changes_the_trajectory() {
    let mut base = harness();
    let mut stiffer = harness();
    base.run_steps(60);
    stiffer.run_steps(60);
    slider(&stiffer, "c (sliding slope)").set_value_accesskit(80.0);
    base.run_steps(120);
    stiffer.run_steps(120);
    let (a, b) = (
        proposed_last_e(base.state()),
        proposed_last_e(stiffer.state()),
    );
    // Steady error under friction is about F / (k c): four times c, a quarter of the error.
    assert!(
        b.abs() < 0.5 * a.abs(),
        "|e| with c = 20: {a}, with c = 80: {b}"
    );
}

#[test]
fn keys_pause_step_and_reset() {
    let mut harness = harness();
    harness.run_steps(10);
    harness.key_press(egui::Key::Space);
    harness.run_steps(1);
    assert!(!harness.state().playing());
    let paused = harness.state().session().time();
    harness.run_steps(10);
    assert_eq!(harness.state().session().time(), paused);
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(1);
    let period = harness.state().config().simulation.control_period();
    assert!((harness.state().session().time() - paused - period).abs() < 1e-12);
    harness.get_by_label("Play").click();
    harness.run_steps(5);
    assert!(harness.state().playing() && harness.state().session().time() > paused + period);
    harness.key_press(egui::Key::Backspace);
    harness.run_steps(1);
    let t = harness.state().session().time();
    assert!(
        t < 0.05,
        "Backspace resets: t = {t}, dt = {:?}",
        harness.input().predicted_dt
    );
    // ] doubles the speed up to 10x, [ halves it down to 0.1x.
    for expected in [2.0, 4.0, 8.0, 10.0, 10.0] {
        harness.key_press(egui::Key::CloseBracket);
        harness.run_steps(1);
        assert_eq!(harness.state().speed(), expected);
    }
    for _ in 0..8 {
        harness.key_press(egui::Key::OpenBracket);
        harness.run_steps(1);
    }
    assert_eq!(harness.state().speed(), 0.1);
}

#[test]
fn copy_json_exports_exactly_the_configuration() {
    let mut harness = harness();
    slider(&harness, "c (sliding slope)").set_value_accesskit(33.0);
    harness.run_steps(2);
    harness.get_by_label("Configuration (JSON, CSV)").click();
    harness.run_steps(2);
    let copied = copied_json(&mut harness);
    assert_eq!(copied, harness.state().config().to_json());
    let parsed = fuzzyarm::Config::from_json(&copied).unwrap();
    assert_eq!(&parsed, harness.state().config());
    assert_eq!(parsed.control.c, 33.0);
}

/// A file dropped on the window.
#[derive(Debug)]
struct Dropped {
    path: PathBuf,
    bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

fn drop_file(harness: &mut Harness<'static, FuzzyArmApp>, name: &str, text: String) {
    drop_bytes(harness, name, text.into_bytes());
}

fn drop_bytes(harness: &mut Harness<'static, FuzzyArmApp>, name: &str, bytes: Vec<u8>) {
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: PathBuf::from(name),
        bytes,
    }));
    harness.run_steps(2);
}

#[test]
fn importing_a_bad_file_changes_nothing_and_shows_every_error() {
    let mut harness = harness();
    harness.run_steps(20);
    let before = harness.state().config().clone();
    let t = harness.state().session().time();
    let bad = fuzzyarm::presets::text("paper-nominal")
        .unwrap()
        .replace("\"lambda\": 0.03", "\"lambda\": -0.5")
        .replace("\"memberships\": 5", "\"memberships\": 12");
    drop_file(&mut harness, "bad.json", bad);
    let app = harness.state();
    assert_eq!(
        app.config(),
        &before,
        "a rejected import leaves the configuration untouched"
    );
    assert!(app.session().time() > t, "and the simulation goes on");
    match app.notice() {
        Some(Notice::Error(error @ AppError::Rejected { origin, errors })) => {
            assert_eq!(origin, "bad.json");
            assert_eq!(errors.len(), 2, "{errors:?}");
            assert!(
                error
                    .to_string()
                    .starts_with("bad.json was not imported (2 problems)"),
                "{error}"
            );
        }
        other => panic!("expected the rejected import in the top bar, got {other:?}"),
    }
    harness.get_by_label("Configuration (JSON, CSV)").click();
    harness.run_steps(2);
    harness.get_by_label_contains("control.l2.lambda: must be in");
    harness.get_by_label_contains("control.observer.memberships: must be in 2..=9, got 12");

    // A good file replaces the configuration and restarts.
    drop_file(
        &mut harness,
        "nominal.json",
        fuzzyarm::presets::text("paper-nominal")
            .unwrap()
            .to_string(),
    );
    assert_eq!(harness.state().preset(), "paper-nominal");
    assert_eq!(harness.state().config().plant.friction.coulomb, 0.0);
}

#[test]
fn pasted_json_is_applied_or_rejected_whole() {
    let mut harness = harness();
    harness.get_by_label("Configuration (JSON, CSV)").click();
    harness.run_steps(2);
    let before = harness.state().config().clone();
    harness.get_by_role(Role::MultilineTextInput).focus();
    harness
        .get_by_role(Role::MultilineTextInput)
        .type_text("{\"schema_version\": 1}");
    harness.run_steps(1);
    harness.get_by_label("Apply text").click();
    harness.run_steps(2);
    assert_eq!(harness.state().config(), &before);
    assert!(
        matches!(
            harness.state().notice(),
            Some(Notice::Error(AppError::Rejected { origin, .. })) if origin == "the pasted text"
        ),
        "{:?}",
        harness.state().notice()
    );
}

/// paper-friction with a control period of 1 ms: the L2 law diverges, PD goes on.
fn diverging_l2() -> fuzzyarm::config::Config {
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    config.simulation.control_period = Some(1e-3);
    config
}

#[test]
fn a_diverging_run_is_reported_and_the_app_goes_on() {
    let mut harness = harness_on(diverging_l2());
    harness.run_steps(60);
    let app = harness.state();
    let l2 = run_of(app, ControllerKind::L2);
    assert!(l2.diverged().is_some());
    let pd = run_of(app, ControllerKind::Pd);
    assert!(
        pd.diverged().is_none() && pd.simulation.time() > 0.9,
        "PD goes on"
    );
    harness.get_by_label_contains("l2: diverged at t = ");
}

/// In Spanish, the core's findings are said in Spanish: why a run stopped, the stability
/// predictor's warning, and the paper's claims beside the runs.
#[test]
fn a_divergence_its_warning_and_the_claims_are_said_in_the_reader_s_language() {
    let mut harness = harness_on(diverging_l2());
    let ctx = harness.ctx.clone();
    let spanish = fuzzyarm::app::lang::Lang::Es;
    (harness.state_mut()).apply(&ctx, fuzzyarm::app::Action::SetLang(spanish));
    harness.run_steps(60);
    assert!(
        run_of(harness.state(), ControllerKind::L2)
            .diverged()
            .is_some()
    );
    harness.get_by_label_contains("l2: divergió en t = ");
    harness.get_by_label_contains("l2: periodo de control = 1.000e-3 s supera el límite");
    assert!(harness.query_by_label_contains("control period").is_none());
    harness
        .get_by_label_contains("error de posición máximo de SMC en la articulación 1: 0.125 rad");
}

/// Whether wgpu can give this machine an adapter (lavapipe, llvmpipe or a GPU).
fn wgpu_adapter_available() -> bool {
    std::panic::catch_unwind(|| {
        egui_kittest::wgpu::create_render_state(
            egui_kittest::wgpu::default_wgpu_setup(),
            Default::default(),
        )
    })
    .is_ok()
}

/// The app rendered by wgpu, paused from the first frame, so a picture does not depend on how
/// fast this machine steps; None, saying why, without a wgpu adapter (a failure under `CI`).
fn paused_wgpu_harness() -> Option<Harness<'static, FuzzyArmApp>> {
    paused_wgpu_harness_of(SIZE)
}

/// [`paused_wgpu_harness`] drawing smoothly, as pictures are taken.
fn smooth_wgpu_harness() -> Option<Harness<'static, FuzzyArmApp>> {
    let mut harness = paused_wgpu_harness()?;
    harness.state_mut().set_smooth(true);
    Some(harness)
}

fn paused_wgpu_harness_of(size: egui::Vec2) -> Option<Harness<'static, FuzzyArmApp>> {
    if !wgpu_adapter_available() {
        // CI installs lavapipe (scripts/ensure-tools.sh): there a missing adapter is a failure.
        assert!(
            std::env::var_os("CI").is_none(),
            "no wgpu adapter under CI: the snapshot cannot be checked (install mesa-vulkan-drivers)"
        );
        eprintln!(
            "skipped: no wgpu adapter on this machine (install mesa-vulkan-drivers for lavapipe)"
        );
        return None;
    }
    Some(
        Harness::builder()
            .with_size(size)
            .with_step_dt(FRAME)
            .wgpu()
            .build_eframe(|cc| {
                let mut app = FuzzyArmApp::new(cc);
                app.set_playing(false);
                app
            }),
    )
}

/// Compares the harness's picture with `tests/snapshots/NAME.png`, the top bar's measured
/// readout and the runs' measured costs masked (the frame time, the real-time factor and the
/// costs differ from run to run; the boxes are wider than those labels can grow).
fn snapshot_without_readout(harness: &mut Harness<'static, FuzzyArmApp>, name: &str) {
    // The readout in any language: `t = ... s ... ms ...` (a label's text is its value).
    let readout = harness
        .query_all_by_label_contains(" ms")
        .find(|node| {
            let node = node.accesskit_node();
            let text = node.label().or_else(|| node.value()).unwrap_or_default();
            text.starts_with("t = ")
        })
        .expect("the readout")
        .rect();
    let mut masks = vec![egui::Rect::from_min_size(
        readout.min,
        egui::vec2(560.0, readout.height()),
    )];
    // Each run's measured cost, likewise (wider than "999.9 ms/s", and its line's descent).
    masks.extend(
        harness
            .query_all_by_label_contains(" ms/s")
            .map(|cost| egui::Rect::from_min_size(cost.rect().min, egui::vec2(100.0, 32.0))),
    );
    for mask in masks {
        harness.mask(mask);
    }
    harness.snapshot(name);
}

#[test]
fn snapshot_of_the_main_view() {
    // Exactly 1.6 s of simulation, stepped while paused.
    let Some(mut harness) = paused_wgpu_harness() else {
        return;
    };
    // lavapipe is a renderer without a GPU: the app starts without smooth drawing there. The
    // picture is taken with it, since kittest clears to transparent where the app's unfilled
    // panels rely on eframe clearing to the panel colour.
    assert!(
        !harness.state().smooth(),
        "a CPU adapter starts without smooth drawing"
    );
    harness.state_mut().set_smooth(true);
    harness.state_mut().step_exact(16_000);
    harness.run_steps(2);
    snapshot_without_readout(&mut harness, "main_view");
}

/// The page in Chinese on the `chattering` lesson's second step: the lesson's own translation,
/// the panel, the bar and the plots in the catalogue's words, drawn with the Chinese font.
#[test]
fn snapshot_of_a_lesson_in_chinese() {
    use fuzzyarm::app::Action;
    use fuzzyarm::app::lang::{self, Lang};
    let Some(mut harness) = paused_wgpu_harness() else {
        return;
    };
    harness
        .ctx
        .set_missing_glyph_policy(egui::MissingGlyphPolicy::Panic);
    harness.state_mut().set_smooth(true);
    let ctx = harness.ctx.clone();
    harness.state_mut().apply(&ctx, Action::SetLang(Lang::ZhCn));
    harness.state_mut().apply(
        &ctx,
        Action::OpenLesson {
            name: "chattering".into(),
            step: 0,
        },
    );
    harness.state_mut().step_exact(8_000);
    harness.run_steps(3);
    let lesson = fuzzyarm::lesson::load("chattering").unwrap();
    harness.get_by_label(lesson.title_in("zh-CN"));
    harness.get_by_label(&lang::text("controls-section-gains"));
    snapshot_without_readout(&mut harness, "lesson_in_chinese");
    lang::set(Lang::En);
}

/// A valid configuration with every slider-bound value outside its slider's range.
fn beyond_every_slider() -> fuzzyarm::Config {
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    for assignment in [
        "control.c=250",
        "control.l2.lambda=2.5",
        "control.observer.beta=2e6",
        "control.pd.kp=[2e5,2e5]",
        "control.pd.kd=[0.05,0.05]",
        "control.smc.k=1500",
        "control.smc.boundary_layer=2.5",
        "plant.friction.coulomb=150",
        "plant.mass_scale=0.4",
        "simulation.dt=2e-6",
        "simulation.control_period=5e-5",
        "simulation.horizon=90",
        "simulation.record_rate=500",
    ] {
        config = config.with_override(assignment).unwrap();
    }
    config
}

fn copied_json(harness: &mut Harness<'static, FuzzyArmApp>) -> String {
    // The left panel scrolls: the button may lie below its fold.
    harness.get_by_label("Copy JSON").scroll_to_me();
    // Until egui's scroll animation has brought it there.
    harness.run_steps(10);
    harness.get_by_label("Copy JSON").click();
    harness.run_steps(1);
    harness
        .output()
        .platform_output
        .commands
        .iter()
        .find_map(|c| match c {
            egui::OutputCommand::CopyText(text) => Some(text.clone()),
            _ => None,
        })
        .expect("Copy JSON puts the configuration on the clipboard")
}

#[test]
fn values_beyond_the_sliders_ranges_are_kept_exactly() {
    let wanted = beyond_every_slider();
    // As a restored session or URL gives it (the app built on it) ...
    let restored = wanted.clone();
    let mut harness = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(FRAME)
        .build_eframe(move |_| FuzzyArmApp::with_config(restored, "").unwrap());
    open_sections(&mut harness);
    harness.run_steps(10);
    assert_eq!(
        harness.state().config(),
        &wanted,
        "restored configuration rewritten"
    );
    assert_eq!(copied_json(&mut harness), wanted.to_json());
    // The sliders show the exact values, not their range's ends.
    use egui_kittest::kittest::NodeT as _;
    for (label, value) in [
        ("c (sliding slope)", 250.0),
        ("beta (adaptation)", 2e6),
        ("K (SMC)", 1500.0),
    ] {
        let shown = slider(&harness, label).accesskit_node().numeric_value();
        assert_eq!(shown, Some(value), "{label}");
    }

    // ... and as a dropped file gives it, over the default preset.
    let mut harness = harness_with_sections();
    drop_file(&mut harness, "beyond.json", wanted.to_json());
    harness.run_steps(10);
    assert_eq!(
        harness.state().config(),
        &wanted,
        "imported configuration rewritten"
    );
    assert_eq!(copied_json(&mut harness), wanted.to_json());

    // A drag is the user's own edit: then the value is clamped into the range.
    slider(&harness, "c (sliding slope)").set_value_accesskit(40.0);
    harness.run_steps(2);
    let mut edited = wanted.clone();
    edited.control.c = 40.0;
    assert_eq!(harness.state().config(), &edited, "only c changed");
}

/// Opens the Simulation and Configuration sections, one click per frame (a click lands where
/// its widget was when it was queued).
fn open_sections(harness: &mut Harness<'static, FuzzyArmApp>) {
    harness.get_by_label("Simulation").click();
    harness.run_steps(2);
    harness.get_by_label("Configuration (JSON, CSV)").click();
    harness.run_steps(2);
}

/// The default app with the Simulation and Configuration sections open.
fn harness_with_sections() -> Harness<'static, FuzzyArmApp> {
    let mut harness = harness();
    open_sections(&mut harness);
    harness
}

#[test]
fn the_l2_bound_is_shown_for_the_laws_of_eq_12() {
    let mut harness = harness();
    harness.state_mut().step_exact(5_000);
    harness.run_steps(2);
    harness.get_by_label("L2 bound J_s <= B");
    harness.get_by_label_contains("L2 bound of Eq. 12: J_s(t)");
    let app = harness.state();
    for run in app.session().runs() {
        let bound = run.simulation.metrics().l2_bound;
        assert_eq!(bound.is_some(), run.kind.is_l2_family(), "{}", run.kind);
        if let Some(bound) = bound {
            assert!(bound.held, "{}: {bound:?}", run.kind);
        }
    }
    assert!(harness.query_all_by_label_contains("held, B/J_s ").count() >= 3);
}

#[test]
fn pinned_designs_run_beside_the_live_ones_and_compare_in_the_metrics() {
    let mut harness = harness();
    harness.run_steps(30);
    harness.state_mut().set_playing(false);
    harness.get_by_label("Pin").click();
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.designs().list.len(), 1);
    assert_eq!(app.designs().list[0].name, "design 1");
    assert_eq!(app.designs().compare, Some(0));
    assert_eq!(app.designs().list[0].session.config(), app.config());
    // The design is its configuration simulated from t = 0: it catches up with the live time
    // within its budget per frame, then stays in lockstep.
    let caught_up = |h: &Harness<'static, FuzzyArmApp>| {
        let app = h.state();
        app.session().time() - app.designs().list[0].session.time()
    };
    for _ in 0..600 {
        if caught_up(&harness).abs() < 0.5e-4 {
            break;
        }
        harness.run_steps(1);
    }
    assert!(
        caught_up(&harness).abs() < 0.5e-4,
        "behind by {}",
        caught_up(&harness)
    );
    harness.state_mut().set_playing(true);

    // A live change: the design keeps its gains, and every live row gets a comparison row.
    slider(&harness, "c (sliding slope)").set_value_accesskit(40.0);
    harness.run_steps(30);
    let app = harness.state();
    assert_eq!(app.config().control.c, 40.0);
    assert_eq!(app.designs().list[0].session.config().control.c, 20.0);
    assert_eq!(harness.query_all_by_label("  vs design 1").count(), 5);
    // The comparison cells give the design's figure and the live change in percent (the
    // cells scrolled out of the panel are not in the accessibility tree; the first ones are).
    let percent = harness.query_all_by_label_contains("%").count();
    assert!(percent >= 5, "{percent} cells with a change");

    // Renamed, hidden, then removed.
    harness.state_mut().designs_mut().list[0].name = "the paper's c".into();
    harness.run_steps(2);
    assert_eq!(harness.query_all_by_label("  vs the paper's c").count(), 5);
    harness.get_by_label("show").click();
    harness.run_steps(2);
    assert!(!harness.state().designs().list[0].visible);
    harness.get_by_label("remove").click();
    harness.run_steps(2);
    assert!(harness.state().designs().list.is_empty());
    assert_eq!(harness.query_all_by_label_contains("  vs ").count(), 0);
}

#[test]
fn snapshot_of_a_comparison_with_a_pinned_design() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    // The paper's gains pinned at t = 0, then a stiffer sliding surface and a faster observer
    // live, 2 s of both.
    harness.run_steps(1);
    harness.get_by_label("Pin").click();
    harness.run_steps(1);
    let mut stiffer = harness.state().config().clone();
    stiffer.control.c = 60.0;
    stiffer.control.observer.beta = 5000.0;
    harness.state_mut().apply_config(stiffer);
    harness.state_mut().step_exact(20_000);
    for _ in 0..2000 {
        let app = harness.state();
        if (app.session().time() - app.designs().list[0].session.time()).abs() < 0.5e-4 {
            break;
        }
        harness.run_steps(1);
    }
    harness.run_steps(2);
    snapshot_without_readout(&mut harness, "comparison");
}

#[test]
fn scrubbing_shows_an_earlier_time_and_fork_here_goes_on_from_it() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.state_mut().step_exact(20_000);
    harness.run_steps(2);
    let error = |h: &Harness<'static, FuzzyArmApp>| {
        h.state().session().runs()[3]
            .simulation
            .recorder()
            .values(fuzzyarm::sim::Signal::Joint(
                fuzzyarm::sim::JointSignal::Error,
                0,
            ))
            .collect::<Vec<f64>>()
    };
    let before = error(&harness);
    slider(&harness, "time").set_value_accesskit(1.0);
    harness.run_steps(2);
    assert_eq!(harness.state().scrub(), Some(1.0));
    assert!(!harness.state().playing(), "scrubbing pauses");
    // The values at the cursor, per run (the arm view, painted, shows that instant too).
    harness.get_by_label_contains("t = 1.000 s:   pd e ");
    // New gains, then a fork: the runs go back to 1 s and on with c = 60 from there.
    slider(&harness, "c (sliding slope)").set_value_accesskit(60.0);
    harness.run_steps(2);
    harness.get_by_label("Fork here").click();
    harness.run_steps(2);
    let app = harness.state();
    assert!(
        (app.session().time() - 1.0).abs() < 1e-9,
        "forked at {}",
        app.session().time()
    );
    assert_eq!(app.scrub(), None);
    assert_eq!(app.config().control.c, 60.0);
    assert!(format!("{:?}", app.notice()).contains("forked at t = 1.000 s"));
    harness.state_mut().step_exact(10_000);
    harness.run_steps(1);
    let after = error(&harness);
    assert_eq!(
        after[..1000],
        before[..1000],
        "the history before the fork is kept"
    );
    assert_ne!(after[1500], before[1500], "c = 60 from the fork on");
}

/// Runs frames until `done` holds, at most `seconds` of wall time (the work is on threads).
fn run_until(
    harness: &mut Harness<'static, FuzzyArmApp>,
    seconds: f64,
    done: impl Fn(&FuzzyArmApp) -> bool,
) {
    let started = std::time::Instant::now();
    while !done(harness.state()) {
        assert!(
            started.elapsed().as_secs_f64() < seconds,
            "not done after {seconds} s"
        );
        harness.run_steps(1);
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    harness.run_steps(1);
}

/// The live configuration with a horizon of `horizon` s (the debug build's runs are slow),
/// applied; returns it.
fn shorten(harness: &mut Harness<'static, FuzzyArmApp>, horizon: f64) -> fuzzyarm::Config {
    let short = harness
        .state()
        .config()
        .with_override(&format!("simulation.horizon={horizon}"))
        .unwrap();
    harness.state_mut().apply_config(short.clone());
    short
}

/// Opens the sweep window on a short horizon with `cells` (columns, rows) of max|e|.
fn open_sweep(harness: &mut Harness<'static, FuzzyArmApp>, horizon: f64, cells: (usize, usize)) {
    shorten(harness, horizon);
    harness.get_by_label("Sweep map").click();
    harness.run_steps(2);
    let form = &mut harness.state_mut().workbench_mut().sweep.form;
    (form.x_cells, form.y_cells) = cells;
    form.metric = fuzzyarm::metrics::metric("max_abs_e").unwrap();
    harness.run_steps(1);
}

/// The primary button pressed (or released) at a point of the window, with `modifiers`.
fn press(
    harness: &mut Harness<'static, FuzzyArmApp>,
    pos: egui::Pos2,
    pressed: bool,
    modifiers: egui::Modifiers,
) {
    harness.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers,
    });
}

/// A primary-button drag from `at` by `step` ten times, a frame each, then let go.
fn drag_by(harness: &mut Harness<'static, FuzzyArmApp>, at: egui::Pos2, step: egui::Vec2) {
    press(harness, at, true, egui::Modifiers::NONE);
    harness.run_steps(1);
    for k in 1..=10 {
        harness.hover_at(at + step * k as f32);
        harness.run_steps(1);
    }
    press(harness, at + step * 10.0, false, egui::Modifiers::NONE);
    harness.run_steps(1);
}

/// Whether the workbench window's job started and no longer runs.
fn ended(app: &FuzzyArmApp, window: Window) -> bool {
    app.workbench().entry(window).ended()
}

/// A click at a point of the window.
fn click_at(harness: &mut Harness<'static, FuzzyArmApp>, at: egui::Pos2) {
    harness.hover_at(at);
    harness.run_steps(1);
    for pressed in [true, false] {
        press(harness, at, pressed, egui::Modifiers::NONE);
    }
    harness.run_steps(2);
}

#[test]
fn a_sweep_map_is_computed_in_the_background_cancelled_and_a_click_loads_a_cell() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    open_sweep(&mut harness, 0.3, (3, 2));
    harness.get_by_label("6 runs of 0.3 s");
    harness.get_by_label("Compute map").click();
    run_until(&mut harness, 120.0, |app| ended(app, Window::Sweep));
    let task = harness.state().workbench().sweep.task.as_ref().unwrap();
    assert!(task.map.complete() && task.state() == State::Finished);
    // Every cell is the run `simulate` makes of its setting.
    let spec = task.map.spec.clone();
    for (index, cell) in task.map.cells.iter().enumerate() {
        let config = spec.config(&task.base, index).unwrap();
        let run = fuzzyarm::sim::run(&config, spec.controller).unwrap();
        let expected = run.metrics.max_abs_e.iter().copied().fold(0.0, f64::max);
        assert_eq!(
            cell.as_ref().unwrap().value(),
            Some(expected),
            "cell {index}"
        );
    }
    harness.get_by_label_contains("done: 6 / 6 runs");

    // A click on the top right cell loads the ranges' ends into the live runs.
    let grid = harness.state().rects().get("sweep.map").unwrap();
    click_at(
        &mut harness,
        grid.right_top() + egui::vec2(-grid.width() / 6.0, grid.height() / 4.0),
    );
    let app = harness.state();
    assert_eq!(app.config().control.c, 200.0);
    assert_eq!(app.config().control.observer.beta, 1e5);
    assert_eq!(app.workbench().sweep.loaded, Some(5));
    assert!(
        matches!(app.notice(), Some(Notice::Info(text)) if text.starts_with("loaded the map's cell")),
        "{:?}",
        app.notice()
    );

    // Cancel stops a large map; the cells done stay.
    {
        let form = &mut harness.state_mut().workbench_mut().sweep.form;
        (form.x_cells, form.y_cells) = (30, 30);
    }
    harness.run_steps(1);
    harness.get_by_label("Compute map").click();
    harness.run_steps(3);
    harness.get_by_label("Cancel").click();
    harness.run_steps(2);
    let task = harness.state().workbench().sweep.task.as_ref().unwrap();
    assert!(task.state() == State::Cancelled && !task.running());
    let done = task.map.done();
    assert!(done < 900, "{done} cells");
    std::thread::sleep(std::time::Duration::from_millis(500));
    harness.run_steps(2);
    assert_eq!(
        harness
            .state()
            .workbench()
            .sweep
            .task
            .as_ref()
            .unwrap()
            .map
            .done(),
        done
    );
    harness.get_by_label_contains("cancelled:");
}

#[test]
fn auto_tune_lowers_the_cost_within_the_limit_and_pins_the_result_against_the_start() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    let short = shorten(&mut harness, 0.3);
    harness.get_by_label("Auto-tune").click();
    harness.run_steps(2);
    {
        let form = &mut harness.state_mut().workbench_mut().tune.form;
        form.cost = fuzzyarm::metrics::metric("max_abs_e").unwrap();
        form.evaluations = 24;
    }
    harness.get_by_label("Tune").click();
    run_until(&mut harness, 300.0, |app| ended(app, Window::Tune));
    let task = harness.state().workbench().tune.task.as_ref().unwrap();
    assert!(task.error.is_none(), "{:?}", task.error);
    let (start, best) = (task.start.clone().unwrap(), task.best.clone().unwrap());
    assert!(
        best.cost < start.cost,
        "{} against {}",
        best.cost,
        start.cost
    );
    assert!(best.metrics.peak_abs_tau.iter().all(|&tau| tau <= 850.0));
    assert!(task.progress.unwrap().evaluations >= 24);
    harness.get_by_label_contains("x lower)");

    harness.get_by_label("Apply and pin").click();
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.config(), &best.config);
    let names: Vec<&str> = app.designs().list.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names, ["before tune 1", "tuned 1"]);
    assert_eq!(app.designs().list[0].session.config(), &short);
    assert_eq!(app.designs().compare, Some(0));
}

#[test]
fn auto_tune_over_uncertain_plants_reads_the_worst_plant_and_holds_the_limit_on_each() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    shorten(&mut harness, 0.3);
    harness.get_by_label("Auto-tune").click();
    harness.run_steps(2);
    harness.get_by_label("over uncertain plants").click();
    harness.run_steps(1);
    {
        let form = &mut harness.state_mut().workbench_mut().tune.form;
        form.cost = fuzzyarm::metrics::metric("max_abs_e").unwrap();
        form.evaluations = 8;
        form.plants = 5;
        for (tuned, parameter) in &mut form.parameters {
            *tuned = parameter.path == "control.c";
        }
    }
    harness.run_steps(1);
    harness.get_by_label("Tune").click();
    run_until(&mut harness, 300.0, |app| ended(app, Window::Tune));
    let task = harness.state().workbench().tune.task.as_ref().unwrap();
    assert!(task.error.is_none(), "{:?}", task.error);
    let best = task.best.as_ref().unwrap();
    let robust = best.robust.as_ref().unwrap();
    // The corners of mass and friction (four) and one random plant.
    assert_eq!((robust.samples, robust.infeasible_samples), (5, 0));
    // The cost is the worst plant's: the largest of the spread.
    assert_eq!(best.cost, robust.cost_spread.unwrap().max);
    assert!(best.metrics.peak_abs_tau.iter().all(|&tau| tau <= 850.0));
    harness.get_by_label_contains("(max over 5 plants)");

    // Then the start and the best are checked on plants neither was tuned on: four times as
    // many random ones of the next seed, as the command line checks them.
    let Some(Ok(check)) = &task.fresh else {
        panic!(
            "no fresh check: {:?}",
            task.fresh.as_ref().map(Result::is_ok)
        )
    };
    let fresh = task.spec.fresh().unwrap();
    let uncertainty = &fresh.robust.as_ref().unwrap().uncertainty;
    assert_eq!((uncertainty.samples, uncertainty.seed), (20, 2));
    for (checked, point) in [(&check.start, &task.start), (&check.best, &task.best)] {
        let own =
            fuzzyarm_tune::evaluate(&task.base, &fresh, &point.as_ref().unwrap().values).unwrap();
        assert_eq!(checked.robust, own.robust);
        assert_eq!(checked.cost.to_bits(), own.cost.to_bits());
    }
    harness.get_by_label_contains("on 20 fresh plants (seed 2): worst max_abs_e start");
}

#[test]
fn auto_tune_says_when_the_best_lies_at_the_edge_of_its_range() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    shorten(&mut harness, 0.3);
    harness.get_by_label("Auto-tune").click();
    harness.run_steps(2);
    {
        let form = &mut harness.state_mut().workbench_mut().tune.form;
        form.cost = fuzzyarm::metrics::metric("max_abs_e").unwrap();
        form.evaluations = 12;
        // beta alone from the paper's 800, searched up to 1e4: a faster observer lowers the
        // error (the paper's argument for adaptation) up to beyond 1e5 on this task, so the
        // best runs into the top of this range.
        for (tuned, parameter) in &mut form.parameters {
            *tuned = parameter.path == "control.observer.beta";
            if *tuned {
                parameter.high = 1e4;
            }
        }
    }
    harness.get_by_label("Tune").click();
    run_until(&mut harness, 300.0, |app| ended(app, Window::Tune));
    harness.get_by_label_contains("at the edge of its range: control.observer.beta");
}

#[test]
fn snapshot_of_a_sweep_map() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    open_sweep(&mut harness, 0.4, (8, 8));
    harness.get_by_label("Compute map").click();
    run_until(&mut harness, 300.0, |app| ended(app, Window::Sweep));
    // Hover a cell for the readout; the progress bar's wall time is masked.
    let grid = harness.state().rects().get("sweep.map").unwrap();
    harness.hover_at(grid.center() + egui::vec2(grid.width() / 5.0, -grid.height() / 5.0));
    // egui shows a tooltip once the pointer has rested.
    for _ in 0..60 {
        harness.run_steps(1);
    }
    let progress = harness.get_by_label_contains("done: 64 / 64 runs").rect();
    harness.mask(progress);
    snapshot_without_readout(&mut harness, "sweep_map");
}

/// Opens the robustness window on a short horizon, `samples` plants of mass and friction, the
/// L2 law and the proposed one, and runs them to the end.
fn run_robustness(harness: &mut Harness<'static, FuzzyArmApp>, horizon: f64, samples: usize) {
    shorten(harness, horizon);
    harness.get_by_label("Robustness").click();
    harness.run_steps(2);
    {
        let form = &mut harness.state_mut().workbench_mut().robustness.form;
        form.samples = samples;
        for (kind, ticked) in &mut form.controllers {
            *ticked = matches!(kind, ControllerKind::L2 | ControllerKind::Proposed);
        }
    }
    harness.run_steps(1);
    harness.get_by_label("Run the plants").click();
    run_until(harness, 300.0, |app| ended(app, Window::Robustness));
    harness.run_steps(2);
}

#[test]
fn the_robustness_window_spreads_each_controller_over_the_plants_and_loads_the_worst() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    run_robustness(&mut harness, 2.5, 6);
    let task = harness
        .state()
        .workbench()
        .robustness
        .task
        .as_ref()
        .unwrap();
    assert_eq!(task.done(), (14, 14), "{:?}", task.error);
    assert!(task.error.is_none(), "{:?}", task.error);
    // The L2 law without an observer leaves a steady error that grows with the friction it
    // does not model (0 to 60 N m over the plants): its spread is wide; every plant ran.
    let l2 = &task.reports[0];
    let spread = l2.metrics["max_abs_e_after_2s"];
    assert!(spread.min <= spread.p50 && spread.p50 <= spread.p95 && spread.p95 <= spread.max);
    assert!(spread.max > 2.0 * spread.min, "{spread:?}");
    assert!(l2.diverged.is_empty());
    // The envelopes and the nominal runs are drawn, and the table names each controller.
    harness.get_by_label_contains("position error of joint 1 over 6 plants");
    harness.get_by_label_contains("torque of joint 1 over 6 plants");
    for run in &task.nominal {
        assert!(run.as_ref().is_some_and(|r| r.divergence.is_none()));
    }
    let worst = l2
        .worst
        .iter()
        .find(|w| w.metric == "max_abs_e_after_2s")
        .unwrap()
        .clone();
    let load = harness.state().rects().get("robust.load.l2").unwrap();
    click_at(&mut harness, load.center());
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.config(), &worst.config);
    assert!(
        matches!(app.notice(), Some(Notice::Info(text)) if text.starts_with("loaded the worst plant of l2")),
        "{:?}",
        app.notice()
    );
}

#[test]
fn a_bad_uncertainty_names_the_field_and_starts_nothing() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.get_by_label("Robustness").click();
    harness.run_steps(2);
    harness
        .state_mut()
        .workbench_mut()
        .robustness
        .form
        .parameters = "plant.mass_scale=0.05..1".into();
    harness.run_steps(2);
    harness.get_by_label_contains(
        "uncertainty.parameters[0].distribution.low: must be in [0.1, 10], got 0.05",
    );
    assert!(harness.state().workbench().robustness.task.is_none());
}

#[test]
fn snapshot_of_the_robustness_window() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    run_robustness(&mut harness, 3.0, 12);
    let progress = harness.get_by_label_contains("done: 26 / 26 runs").rect();
    harness.mask(progress);
    snapshot_without_readout(&mut harness, "robustness");
}

#[test]
fn an_embedded_page_shows_only_its_views_under_a_minimal_bar() {
    use fuzzyarm::app::embed::Embed;
    let mut harness = harness();
    harness
        .state_mut()
        .set_embed(Some(Embed::parse("arm,error").unwrap()));
    harness.run_steps(3);
    let titles = |h: &Harness<'static, FuzzyArmApp>| -> Vec<String> {
        h.state()
            .rects()
            .under("plot:")
            .map(|(name, _)| name.to_string())
            .collect()
    };
    assert_eq!(titles(&harness), ["error"]);
    // The error plot takes the height the five shared.
    let plot = harness.state().rects().get("plot:error").unwrap();
    assert!(plot.height() > 600.0, "{plot:?}");
    for absent in ["Pin", "Sweep map", "Auto-tune", "Fork here", "full history"] {
        assert!(
            harness.query_by_label(absent).is_none(),
            "{absent} is shown in the embedded page"
        );
    }
    harness.get_by_label("Pause").click();
    harness.run_steps(2);
    assert!(!harness.state().playing());
    harness.get_by_label("Reset").click();
    harness.run_steps(2);
    assert_eq!(harness.state().session().time(), 0.0);

    harness
        .state_mut()
        .set_embed(Some(Embed::parse("metrics").unwrap()));
    harness.run_steps(2);
    assert!(titles(&harness).is_empty());
    harness.get_by_label("L2 + adaptive fuzzy (per joint)");

    // The observer view: a panel beside the arm, or the whole page alone.
    for views in ["arm,observer", "observer"] {
        harness
            .state_mut()
            .set_embed(Some(Embed::parse(views).unwrap()));
        harness.run_steps(2);
        assert_eq!(
            harness
                .query_all_by_label_contains("d_hat = sum w_k phi_k")
                .count(),
            2,
            "{views}"
        );
        assert!(titles(&harness).is_empty(), "{views}");
    }

    harness.state_mut().set_embed(None);
    harness.run_steps(2);
    let whole_app = fuzzyarm::plots::PLOTS.iter().filter(|p| p.shown).count();
    assert_eq!(titles(&harness).len(), whole_app);
    harness.get_by_label("Pin");
}

#[test]
fn the_arm_view_pans_by_a_drag_and_zooms_by_a_pinch() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let view = harness.state().rects().get("arm_view").unwrap();
    let at = view.center();
    harness.hover_at(at);
    harness.run_steps(1);
    // A pinch, as egui reports a two-finger gesture (and ctrl + wheel).
    harness.event(egui::Event::Zoom(2.0));
    harness.run_steps(1);
    assert!((harness.state().views().arm.zoom - 2.0).abs() < 1e-9);
    // One finger (or the mouse) drags the view.
    drag_by(&mut harness, at, egui::vec2(6.0, 0.0));
    let centre = harness.state().views().arm.centre;
    assert!(centre[0] < -1e-3 && centre[1].abs() < 1e-9, "{centre:?}");
}

#[test]
fn the_observer_window_shows_memberships_weights_and_d_hat_s_rules_live_and_scrubbed() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.state_mut().step_exact(10_001);
    harness.get_by_label("Inside the observer").click();
    harness.run_steps(2);
    let live = format!(
        "live, t = {:.3} s; 25 rules per joint",
        harness.state().session().time()
    );
    harness.get_by_label_contains(&live);
    let splits = harness
        .query_all_by_label_contains("d_hat = sum w_k phi_k =")
        .count();
    assert_eq!(splits, 2, "one split per joint");
    // The split's sum is the observer's own: the weights against the activations.
    let app = harness.state();
    let run = run_of(app, ControllerKind::Proposed);
    let observer = run.simulation.controller().observer().unwrap();
    let phi = observer.joint_activations(0).unwrap();
    let sum: f64 = observer
        .joint_weights(0)
        .iter()
        .zip(&phi)
        .map(|(w, p)| w * p)
        .sum();
    harness.get_by_label(&format!("d_hat = sum w_k phi_k = {sum:.3} N m"));
    assert_eq!(harness.query_all_by_label_contains("rule (").count(), 6);

    // Scrubbed: the snapshot's weights, and it says which.
    harness.state_mut().set_scrub(Some(0.6));
    harness.run_steps(2);
    let app = harness.state();
    let (at, _) = app.session().runs()[3].controller_at(0.6).unwrap();
    assert!(
        at <= 0.6 && at > 0.6 - fuzzyarm::session::SNAPSHOT_SECONDS - 0.03,
        "{at}"
    );
    harness.get_by_label_contains(&format!(
        "at t = {at:.2} s, the snapshot at or before the scrubbed 0.600 s"
    ));

    // The conventional observer: a distribution, not a grid.
    harness
        .get_by_role_and_label(Role::Button, "L2 + conventional fuzzy")
        .click();
    harness.run_steps(2);
    assert_eq!(
        harness
            .query_all_by_label_contains("625 weights (m^(2n), over every joint's inputs)")
            .count(),
        2
    );
}

#[test]
fn snapshot_of_the_observer_window() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    harness.state_mut().step_exact(20_001);
    harness.get_by_label("Inside the observer").click();
    harness.run_steps(3);
    snapshot_without_readout(&mut harness, "observer");
}

#[test]
fn snapshot_of_the_law_window() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    harness.get_by_label("Your law").click();
    harness.run_steps(2);
    harness.get_by_label("Apply (Ctrl+Enter)").click();
    harness.run_steps(2);
    harness.state_mut().step_exact(20_001);
    harness.run_steps(3);
    snapshot_without_readout(&mut harness, "law");
}

/// The open lesson's goal verdict on the live runs (None: no goal in this step).
fn lesson_verdict(app: &FuzzyArmApp) -> Option<fuzzyarm::lesson::Verdict> {
    let open = app.lesson()?;
    open.goal_state(app.session()).map(|state| state.verdict)
}

/// Clicks the lesson panel's "Run to end" and waits for the goal to be judged.
fn run_lesson_to_end(harness: &mut Harness<'static, FuzzyArmApp>) -> fuzzyarm::lesson::Verdict {
    use fuzzyarm::lesson::Verdict;
    harness.get_by_label("Run to end").click();
    run_until(harness, 240.0, |app| {
        lesson_verdict(app) != Some(Verdict::Waiting)
    });
    lesson_verdict(harness.state()).unwrap()
}

/// Every shipped lesson walked as a class would: opened from the Lessons menu, each step on
/// its own configuration with its views, its goal not met as the step opens, met once "Show me"
/// has applied the solution and the runs reach the judging time; Next to the last step.
#[test]
fn every_lesson_walks_through_its_steps_and_each_goal_is_met() {
    use fuzzyarm::lesson::{self, Verdict};
    for name in lesson::names() {
        let shipped = lesson::load(name).unwrap();
        let mut harness = harness();
        harness.run_steps(2);
        harness.get_by_label("Lessons").click();
        harness.run_steps(2);
        harness.get_by_label(&shipped.title).click();
        harness.run_steps(2);
        let count = shipped.steps.len();
        for (k, step) in shipped.steps.iter().enumerate() {
            let context = format!("{name}, step {}", k + 1);
            harness.get_by_label(&format!("Step {} of {count}: {}", k + 1, step.title));
            let entry = shipped.config_at(k).unwrap();
            assert_eq!(harness.state().config(), &entry, "{context}");
            assert!(
                harness.state().session().time() < 0.1,
                "{context}: not restarted"
            );
            let app = harness.state();
            let open = app.lesson().unwrap();
            assert_eq!((open.name.as_str(), open.step), (name, k));
            let drawn: Vec<&str> = app.rects().under("plot:").map(|(name, _)| name).collect();
            let layout = app.layout();
            for view in fuzzyarm::view::View::all() {
                if let Some(plot) = view.plot() {
                    assert_eq!(
                        layout.highlighted_plots().contains(&plot.name),
                        step.highlight.contains(&view),
                        "{context}: {view:?} highlighted"
                    );
                    if !step.show.is_empty() {
                        assert_eq!(
                            drawn.contains(&plot.name),
                            step.show.contains(&view),
                            "{context}: {view:?} shown"
                        );
                    }
                }
            }
            if step.law.is_some() {
                // The step's law in its editor, opened beside the plots.
                let status: serde_json::Value =
                    serde_json::from_str(&harness.state().status_json()).unwrap();
                assert_eq!(status["law"]["open"], true, "{context}: {}", status["law"]);
                assert_eq!(
                    status["law"]["applied"], true,
                    "{context}: {}",
                    status["law"]
                );
            }
            if step.predict.is_some() {
                // The runs wait for the prediction: the first choice starts them.
                assert!(
                    harness.state().lesson().unwrap().awaiting_prediction(),
                    "{context}"
                );
                let (_, first) = harness
                    .state()
                    .rects()
                    .under("predict.choice.")
                    .next()
                    .unwrap();
                click_at(&mut harness, first.center());
                assert!(
                    !harness.state().lesson().unwrap().awaiting_prediction(),
                    "{context}"
                );
            }
            if let Some(goal) = &step.goal {
                assert_eq!(
                    run_lesson_to_end(&mut harness),
                    Verdict::NotMet,
                    "{context}: met before anything was changed"
                );
                harness.get_by_label_contains("Not met (judged at t = ");
                harness.get_by_label("Show me").click();
                harness.run_steps(2);
                let solved = lesson::apply(&entry, &goal.solution).unwrap();
                assert_eq!(harness.state().config(), &solved, "{context}");
                if solved.control.script != entry.control.script {
                    // A solution's law shows in the editor, which follows an unedited draft.
                    harness.run_steps(2);
                    let status: serde_json::Value =
                        serde_json::from_str(&harness.state().status_json()).unwrap();
                    assert_eq!(
                        status["law"]["applied"], true,
                        "{context}: {}",
                        status["law"]
                    );
                }
                assert_eq!(
                    run_lesson_to_end(&mut harness),
                    Verdict::Met,
                    "{context}: the solution does not meet the goal"
                );
                harness.get_by_label("Goal met");
            }
            if k + 1 < count {
                harness.get_by_label("Next").click();
                harness.run_steps(2);
            }
        }
        assert!(
            harness.get_by_label("Next").accesskit_node().is_disabled(),
            "{name}: Next after the last step"
        );
    }
}

#[test]
fn a_lesson_step_resets_goes_back_and_is_published_in_the_status() {
    let mut harness = harness();
    harness.run_steps(2);
    harness.state_mut().open_lesson("l2-bound", 1).unwrap();
    harness.run_steps(2);
    let entry = fuzzyarm::lesson::load("l2-bound")
        .unwrap()
        .config_at(1)
        .unwrap();
    // A change within the step is the user's; Reset step takes the step's settings back.
    let mut changed = entry.clone();
    changed.control.l2.lambda = 0.2;
    harness.state_mut().apply_config(changed);
    harness.run_steps(2);
    let status: serde_json::Value = serde_json::from_str(&harness.state().status_json()).unwrap();
    assert_eq!(status["lesson"]["name"], "l2-bound");
    assert_eq!(status["lesson"]["step"], 2);
    assert_eq!(status["lesson"]["steps"], 3);
    assert_eq!(status["lesson"]["goal"], "waiting");
    assert!(status["rects"]["lesson.next"].is_array());
    assert_eq!(harness.state().view_fields(), "lesson=l2-bound&step=2&");
    harness.get_by_label("Reset step").click();
    harness.run_steps(2);
    assert_eq!(harness.state().config(), &entry);
    harness.get_by_label("Previous").click();
    harness.run_steps(2);
    harness.get_by_label("Step 1 of 3: A bound on the sliding energy");
    assert_eq!(harness.state().lesson().unwrap().step, 0);
    // A step that does not exist is refused, and the lesson stays where it was.
    let refused = harness.state_mut().open_lesson("l2-bound", 3).unwrap_err();
    assert_eq!(
        refused.to_string(),
        "lesson 'l2-bound' has steps 1 to 3; there is no step 4"
    );
    assert!(
        harness
            .state_mut()
            .open_lesson("nonesuch", 0)
            .unwrap_err()
            .to_string()
            .contains("the lessons are: three-laws, chattering")
    );
    assert_eq!(harness.state().lesson().unwrap().step, 0);
    harness.get_by_label("Close").click();
    harness.run_steps(2);
    assert!(harness.state().lesson().is_none());
    let drawn = harness.state().rects().under("plot:").count();
    let whole_app = fuzzyarm::plots::PLOTS.iter().filter(|p| p.shown).count();
    assert_eq!(drawn, whole_app);
}

#[test]
fn an_embedded_lesson_shows_its_panel_beside_the_named_views() {
    use fuzzyarm::app::embed::Embed;
    let mut harness = harness();
    harness.state_mut().open_lesson("chattering", 0).unwrap();
    harness
        .state_mut()
        .set_embed(Some(Embed::parse("lesson,torque").unwrap()));
    harness.run_steps(3);
    harness.get_by_label("Step 1 of 3: A switching law");
    let titles: Vec<&str> = harness
        .state()
        .rects()
        .under("plot:")
        .map(|(name, _)| name)
        .collect();
    assert_eq!(titles, ["torque"]);
    // An embedded page cannot leave the lesson: no Close.
    assert!(harness.query_by_label("Close").is_none());
    harness.get_by_label("Next").click();
    harness.run_steps(2);
    harness.get_by_label("Step 2 of 3: Sampled, or at every stage");
}

/// The chattering lesson's first step 2 s in, paused, rendered at `size`.
fn paused_lesson_harness(size: egui::Vec2) -> Option<Harness<'static, FuzzyArmApp>> {
    let mut harness = paused_wgpu_harness_of(size)?;
    harness.state_mut().set_smooth(true);
    harness.state_mut().open_lesson("chattering", 0).unwrap();
    harness.state_mut().set_playing(false);
    harness.state_mut().step_exact(20_000);
    harness.run_steps(3);
    Some(harness)
}

#[test]
fn snapshot_of_a_lesson() {
    let Some(mut harness) = paused_lesson_harness(SIZE) else {
        return;
    };
    snapshot_without_readout(&mut harness, "lesson");
}

/// Saves a picture through the "Save PNG" menu's `entry`; returns it, decoded.
fn export_picture(
    harness: &mut Harness<'static, FuzzyArmApp>,
    entry: &str,
) -> (fuzzyarm::app::export::Exported, image::RgbaImage) {
    harness.get_by_label("Save PNG").click();
    harness.run_steps(2);
    harness.get_by_role_and_label(Role::Button, entry).click();
    // Asked, drawn labelled for three frames, taken, delivered.
    harness.run_steps(7);
    let exported = harness.state().export().last.clone().expect("no picture");
    let decoded = image::load_from_memory(&exported.png).unwrap().to_rgba8();
    (exported, decoded)
}

/// Distinct colours of a picture, sampled on a grid: a blank picture has one or two.
fn colours(picture: &image::RgbaImage) -> usize {
    let mut seen = std::collections::HashSet::new();
    for y in (0..picture.height()).step_by(3) {
        for x in (0..picture.width()).step_by(3) {
            seen.insert(picture.get_pixel(x, y).0);
        }
    }
    seen.len()
}

#[test]
fn the_window_the_arm_view_and_a_plot_save_as_png_pictures() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    harness.state_mut().export_mut().save = false;
    harness.state_mut().step_exact(20_000);
    harness.run_steps(3);
    let plot = harness.state().rects().get("picture:error").unwrap();
    let (exported, picture) = export_picture(&mut harness, "position error e");
    assert_eq!(exported.file_name, "paper-friction-position_error_e.png");
    // The plot with its title, at the harness's one pixel per point.
    assert_eq!(
        (picture.width(), picture.height()),
        (exported.size[0] as u32, exported.size[1] as u32)
    );
    assert!(
        (picture.width() as f32 - plot.width() - 8.0).abs() <= 1.0,
        "{plot:?}"
    );
    assert!(colours(&picture) > 30, "a blank plot");
    // Labelled only for the picture: the next frames draw the plots as before.
    assert!(!harness.state().export().labelling());
    harness.get_by_label_contains("saved paper-friction-position_error_e.png");
    std::fs::create_dir_all("target/exported").unwrap();
    std::fs::write("target/exported/position_error_e.png", &exported.png).unwrap();

    let arm = harness.state().rects().get("arm_view").unwrap();
    let (_, picture) = export_picture(&mut harness, "arm view");
    assert_eq!(
        (picture.width(), picture.height()),
        (arm.width() as u32, arm.height() as u32)
    );
    assert!(colours(&picture) > 30, "a blank arm view");

    let (_, picture) = export_picture(&mut harness, "whole window");
    assert_eq!((picture.width(), picture.height()), (1400, 900));
    assert!(colours(&picture) > 100);
}

/// The GIF's global palette, RGB entries, the transparent one (the last) left out.
fn gif_palette(bytes: &[u8]) -> Vec<[u8; 3]> {
    let decoder = gif::DecodeOptions::new()
        .read_info(std::io::Cursor::new(bytes))
        .unwrap();
    let table = decoder.global_palette().unwrap();
    let mut entries: Vec<[u8; 3]> = table.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    entries.pop();
    entries
}

/// The pixels of `frame` that are not `picture`'s colour through `palette`: farther from the
/// picture's colour than its nearest entry (squared RGB distance, as the clip maps).
fn off_palette_pixels(
    picture: &image::RgbaImage,
    frame: &image::RgbaImage,
    palette: &[[u8; 3]],
) -> usize {
    let distance = |a: [u8; 3], b: [u8; 3]| {
        (0..3)
            .map(|c| u32::from(a[c].abs_diff(b[c])).pow(2))
            .sum::<u32>()
    };
    let mut nearest = std::collections::HashMap::new();
    picture
        .pixels()
        .zip(frame.pixels())
        .filter(|(p, f)| {
            let p = [p[0], p[1], p[2]];
            let best = *nearest
                .entry(p)
                .or_insert_with(|| palette.iter().map(|&e| distance(p, e)).min().unwrap());
            distance(p, [f[0], f[1], f[2]]) > best
        })
        .count()
}

#[test]
fn record_saves_a_frame_exact_gif_whose_frame_is_the_save_png_picture_at_its_time() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    harness.state_mut().export_mut().save = false;
    harness.state_mut().video_mut().save = false;
    harness.state_mut().step_exact(10_000);
    harness.run_steps(3);
    let t0 = harness.state().session().time();
    harness.state_mut().video_mut().clip = fuzzyarm::app::video::Clip {
        seconds: 0.4,
        fps: 10,
    };
    harness.get_by_label("Record").click();
    harness.run_steps(2);
    harness.get_by_label("Start recording").click();
    harness.run_steps(1);
    assert_eq!(harness.state().video().progress(), Some((0, 4)));
    // While recording the runs are held: Play is not taken.
    harness.get_by_label("Play").click();
    harness.run_steps(1);
    assert!(!harness.state().playing());
    let mut frames = 0;
    while harness.state().video().recording() && frames < 100 {
        harness.step();
        frames += 1;
    }
    let recorded = harness.state().video().last.clone().expect("no clip");
    // At most two frames a clip's frame (drawn at its time, drawn again and taken; the harness
    // hands the picture over at once), and one more for the first, which waits for the labels;
    // fewer where egui lays a frame out in two passes.
    assert!(frames <= 2 * 4 + 1, "{frames} frames for 4");
    assert_eq!(recorded.file_name, "paper-friction-clip.gif");
    assert_eq!(recorded.frames, 4);
    // Frame k at t0 + k / fps: 0.1 s is 1000 steps of 1e-4 s exactly.
    assert_eq!(recorded.times[0], t0);
    assert!(
        (recorded.times[1] - (t0 + 0.3)).abs() < 1e-9,
        "{:?}",
        recorded.times
    );
    assert!((harness.state().session().time() - recorded.times[1]).abs() < 1e-12);
    let decoded = common::gif_frames(&recorded.gif);
    assert_eq!(decoded.len(), 4);
    assert!(decoded.iter().all(|(_, delay)| *delay == 100));
    for pair in decoded.windows(2) {
        assert_ne!(pair[0].0, pair[1].0, "two frames are the same");
    }
    std::fs::create_dir_all("target/exported").unwrap();
    std::fs::write("target/exported/clip.gif", &recorded.gif).unwrap();

    // The message goes (it moves the views down), then Save PNG takes the same time's picture.
    harness
        .get_by_label_contains("saved paper-friction-clip.gif: 4 frames")
        .hover();
    harness.get_by_label("dismiss").click();
    harness.run_steps(2);
    harness.get_by_label("Save PNG").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Button, "arm and plots")
        .click();
    // The pointer (which the harness draws) leaves the views before the picture is taken.
    harness.get_by_label("Play").hover();
    harness.run_steps(7);
    let exported = harness.state().export().last.clone().expect("no picture");
    let picture = image::load_from_memory(&exported.png).unwrap().to_rgba8();
    let last = &decoded[3].0;
    assert_eq!(picture.dimensions(), last.dimensions());
    assert_eq!(
        [picture.width() as usize, picture.height() as usize],
        recorded.size
    );
    // The frame is the picture through the clip's palette: each pixel the entry nearest the
    // picture's colour.
    let palette = gif_palette(&recorded.gif);
    assert_eq!(off_palette_pixels(&picture, last, &palette), 0);
    // Another time's frame is not that picture.
    let off = off_palette_pixels(&picture, &decoded[0].0, &palette);
    assert!(off > 1000, "{off} pixels of another time's frame differ");
}

#[test]
fn a_picture_of_a_view_that_is_not_shown_says_so_and_saves_nothing() {
    let mut harness = harness();
    harness.state_mut().export_mut().save = false;
    harness.run_steps(2);
    harness
        .state_mut()
        .export_mut()
        .request(fuzzyarm::app::export::Target::Plot("no such plot"));
    harness.run_steps(6);
    assert!(harness.state().export().last.is_none());
    assert!(!harness.state().export().busy());
    harness.get_by_label_contains("no picture of the no such plot: it is not shown");
}

#[test]
fn a_lesson_step_offers_the_observer_window_without_covering_the_plots() {
    let mut harness = harness();
    harness.state_mut().workbench_mut().observer.open = true;
    harness.state_mut().open_lesson("three-laws", 0).unwrap();
    harness.run_steps(2);
    // A step without the observer closes its window.
    assert!(!harness.state().workbench().observer.open);
    harness
        .state_mut()
        .open_lesson("observer-learns", 0)
        .unwrap();
    harness.run_steps(2);
    assert!(!harness.state().workbench().observer.open);
    harness.get_by_label("Open Inside the observer").click();
    harness.run_steps(2);
    assert!(harness.state().workbench().observer.open);
    assert!(harness.query_by_label("Open Inside the observer").is_none());
}

#[test]
fn the_metrics_table_has_a_column_for_every_metric_of_the_core_s_table() {
    let mut harness = harness();
    harness.state_mut().step_exact(2_000);
    harness.run_steps(2);
    for metric in fuzzyarm::metrics::METRICS {
        harness.get_by_label(metric.column);
    }
}

#[test]
fn every_plot_of_the_table_is_drawn_in_the_whole_app_chosen_or_embedded_alone() {
    use fuzzyarm::app::embed::Embed;
    use fuzzyarm::plots::PLOTS;
    let mut harness = harness();
    harness.run_steps(2);
    let drawn = |h: &Harness<'static, FuzzyArmApp>| -> Vec<String> {
        h.state()
            .rects()
            .under("plot:")
            .map(|(name, _)| name.to_string())
            .collect()
    };
    let mut shown: Vec<String> = PLOTS
        .iter()
        .filter(|p| p.shown)
        .map(|p| p.name.to_string())
        .collect();
    shown.sort();
    assert_eq!(drawn(&harness), shown);
    // The "plots" menu chooses what the column draws.
    harness.state_mut().views_mut().plots.chosen = PLOTS.iter().map(|p| p.name).collect();
    harness.run_steps(2);
    assert_eq!(drawn(&harness).len(), PLOTS.len());
    harness.get_by_label("plots").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::CheckBox, PLOTS[0].label)
        .click();
    harness.run_steps(2);
    assert!(!drawn(&harness).contains(&PLOTS[0].name.to_string()));
    for plot in PLOTS {
        harness
            .state_mut()
            .set_embed(Some(Embed::parse(plot.name).unwrap()));
        harness.run_steps(2);
        assert_eq!(drawn(&harness), [plot.name], "#embed={}", plot.name);
        harness.get_by_label_contains(&plot.caption());
    }
}

#[test]
fn a_dropped_urdf_opens_as_a_new_configuration_and_a_bad_one_changes_nothing() {
    let mut harness = harness();
    harness.run_steps(5);
    let before = harness.state().config().clone();
    // A robot with a floating joint is refused by name; the configuration stays.
    let floating = "<robot name=\"bad\"><link name=\"a\"/><link name=\"b\"/>\
        <joint name=\"free\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>";
    drop_file(&mut harness, "bad.urdf", floating.to_string());
    assert_eq!(harness.state().config(), &before);
    match harness.state().notice() {
        Some(Notice::Error(AppError::Rejected { origin, errors })) => {
            assert_eq!(origin, "bad.urdf");
            assert_eq!(errors[0].path, "arm.urdf");
            assert!(
                errors[0].message.contains("joint 'free' is floating"),
                "{errors:?}"
            );
        }
        other => panic!("expected the refused robot in the top bar, got {other:?}"),
    }
    // The Panda opens with its fingers held, in 3-D, and runs.
    let panda = fuzzyarm::robots::text("panda.urdf").unwrap();
    drop_file(&mut harness, "/robots/panda.urdf", panda);
    let app = harness.state();
    assert_eq!(app.config().name, "panda");
    assert_eq!(app.config().dof(), 7);
    assert!(
        app.config()
            .arm
            .urdf
            .as_deref()
            .is_some_and(fuzzyarm::robots::is_inline)
    );
    assert_eq!(
        app.config().arm.locked_joints.keys().collect::<Vec<_>>(),
        ["panda_finger_joint1", "panda_finger_joint2"]
    );
    match app.notice() {
        Some(Notice::Info(text)) => assert!(
            text.contains("holding panda_finger_joint1, panda_finger_joint2 still"),
            "{text}"
        ),
        other => panic!("expected what was locked, got {other:?}"),
    }
    let t = app.session().time();
    harness.run_steps(30);
    assert!(harness.state().session().time() > t);
    assert!(
        harness
            .state()
            .session()
            .runs()
            .iter()
            .all(|run| run.diverged().is_none())
    );
}

#[test]
fn the_spatial_view_turns_by_a_drag_pans_by_shift_drag_and_resets_by_a_double_click() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("ur5").unwrap());
    harness.state_mut().set_playing(false);
    harness.run_steps(3);
    let view = harness.state().rects().get("arm_view").unwrap();
    let at = view.center();
    let start = harness.state().views().arm.orbit.clone();
    let drag = |harness: &mut Harness<'static, FuzzyArmApp>, modifiers: egui::Modifiers| {
        harness.hover_at(at);
        harness.run_steps(1);
        press(harness, at, true, modifiers);
        harness.run_steps(1);
        harness.event(egui::Event::ModifiersChanged(modifiers));
        for k in 1..=10 {
            harness.hover_at(at + egui::vec2(5.0 * k as f32, 3.0 * k as f32));
            harness.run_steps(1);
        }
        press(harness, at + egui::vec2(50.0, 30.0), false, modifiers);
        harness.run_steps(1);
        harness.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    };
    drag(&mut harness, egui::Modifiers::NONE);
    let turned = harness.state().views().arm.orbit.clone();
    assert!(
        turned.yaw < start.yaw && turned.pitch > start.pitch,
        "{turned:?}"
    );
    assert_eq!(
        turned.target, start.target,
        "a plain drag turns, it does not pan"
    );
    drag(&mut harness, egui::Modifiers::SHIFT);
    let panned = harness.state().views().arm.orbit.clone();
    assert_eq!((panned.yaw, panned.pitch), (turned.yaw, turned.pitch));
    assert_ne!(panned.target, turned.target, "a shift-drag pans");
    harness.hover_at(at);
    // A double click: pressed and released twice.
    for pressed in [true, false, true, false] {
        press(&mut harness, at, pressed, egui::Modifiers::NONE);
    }
    harness.run_steps(2);
    assert_eq!(
        harness.state().views().arm.orbit,
        start,
        "a double click resets"
    );
}

/// The splitter between the arm view and the plots: a drag widens the arm view, the arrow
/// keys move it once it has focus, egui's persisted memory keeps it (a reload reads it back),
/// a double click goes back; a robot in 3-D starts with half the width and fills its view.
#[test]
fn the_splitter_gives_the_arm_view_room_and_keeps_it() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(3);
    let width = |harness: &Harness<'static, FuzzyArmApp>| {
        harness.state().rects().get("arm_view").unwrap().width()
    };
    let label = "arm view width (drag, or arrow keys)";
    let planar = width(&harness);
    let at = harness
        .get_by_role_and_label(Role::Slider, label)
        .rect()
        .center();
    harness.hover_at(at);
    harness.run_steps(1);
    drag_by(&mut harness, at, egui::vec2(10.0, 0.0));
    harness.run_steps(1);
    let dragged = width(&harness);
    // The view follows the handle, to the rounding of its share to whole points.
    assert!(
        (dragged - planar - 100.0).abs() <= 1.0,
        "{planar} -> {dragged}"
    );
    harness.get_by_role_and_label(Role::Slider, label).focus();
    // egui keeps the arrows for a widget from its second frame with the focus.
    harness.run_steps(2);
    // Each press moves it by 2% of the width: the focus stays on the handle.
    let mut keyed = dragged;
    for _ in 0..2 {
        harness.key_press(egui::Key::ArrowLeft);
        harness.run_steps(2);
        let now = width(&harness);
        assert!(now < keyed - 10.0, "{keyed} -> {now}");
        keyed = now;
    }
    // What a reload reads back: egui's memory, which eframe persists.
    let share = harness
        .ctx
        .data_mut(|d| d.get_persisted::<f32>(egui::Id::unique("arm view share")));
    let total = share.map(|s| keyed / s).unwrap();
    assert!(total > 900.0, "the share {share:?} of the central width");
    // A double click goes back to the planar arm's default.
    let at = harness
        .get_by_role_and_label(Role::Slider, label)
        .rect()
        .center();
    harness.hover_at(at);
    for pressed in [true, false, true, false] {
        press(&mut harness, at, pressed, egui::Modifiers::NONE);
    }
    harness.run_steps(2);
    assert_eq!(width(&harness), planar);
    // A robot gets half the width, and its camera fits it: zoomed in past the reach's fit.
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("ur5").unwrap());
    harness.run_steps(3);
    let robot = width(&harness);
    assert!(robot > planar + 50.0, "{planar} -> {robot}");
    assert!(harness.state().views().arm.orbit.zoom > 1.3);
}

/// A plain drag from the tool path's target moves the path: drawn where it goes while the
/// button is down, and on release the runs restart on the path moved by the drag's offset in
/// the plane facing the viewer.
#[test]
fn dragging_the_target_moves_the_tool_s_path() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("ur5-circle").unwrap());
    harness.state_mut().set_playing(false);
    harness.state_mut().step_exact(500);
    harness.run_steps(3);
    let config = harness.state().config().clone();
    let path = config.path.clone().unwrap();
    let map = harness.state().views().arm.map.unwrap();
    let t = harness.state().session().time();
    let target: [f64; 3] = path.position_at(t).into();
    let at = map.to_screen(target);
    harness.hover_at(at);
    harness.run_steps(1);
    let orbit = harness.state().views().arm.orbit.clone();
    drag_by(&mut harness, at, egui::vec2(6.0, 0.0));
    harness.run_steps(1);
    assert_eq!(
        harness.state().views().arm.orbit,
        orbit,
        "the drag turned the view"
    );
    let moved = harness.state().config().path.clone().unwrap();
    let expected = path.shape.translated(std::array::from_fn(|k| {
        60.0 / map.points_per_metre * map.axes[0][k]
    }));
    let (PathShape::Circle { plane: got, .. }, PathShape::Circle { plane: wanted, .. }) =
        (&moved.shape, &expected)
    else {
        panic!("ur5-circle is a circle");
    };
    let (got, wanted) = (got.center, wanted.center);
    for k in 0..3 {
        assert!(
            (got[k] - wanted[k]).abs() < 1e-9,
            "{got:?} against {wanted:?}"
        );
    }
    assert_eq!(
        harness.state().session().time(),
        0.0,
        "the runs restart on the new path"
    );
    harness.get_by_label_contains("the tool's path moved by");
}

#[test]
fn snapshot_of_a_urdf_arm_in_3d() {
    let Some(mut harness) = paused_wgpu_harness() else {
        return;
    };
    let ctx = harness.ctx.clone();
    harness
        .state_mut()
        .apply(&ctx, fuzzyarm::app::Action::LoadPreset("panda"));
    harness.state_mut().set_smooth(true);
    harness.state_mut().step_exact(1_600);
    // Drawn with its meshes, once they are read.
    let shape = shape_of(&mut harness);
    assert!(shape.triangles.is_some(), "{shape:?}");
    harness.run_steps(2);
    snapshot_without_readout(&mut harness, "panda");
}

#[test]
fn per_joint_gains_that_differ_are_scaled_together_by_their_slider() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("ur5").unwrap());
    harness.run_steps(2);
    let before = harness.state().config().control.pd.kp.clone();
    assert!(
        before.iter().any(|kp| *kp != before[0]),
        "ur5's Kp differ per joint"
    );
    slider(&harness, "Kp (PD), joint 1 (joints differ; scales all)")
        .set_value_accesskit(before[0] / 2.0);
    harness.run_steps(2);
    let after = &harness.state().config().control.pd.kp;
    assert_eq!(after[0], before[0] / 2.0);
    for (a, b) in after.iter().zip(&before) {
        assert!(
            (a / b - 0.5).abs() < 1e-12,
            "the ratios stay: {after:?} from {before:?}"
        );
    }
}

#[test]
fn the_metrics_table_shows_the_joints_the_plots_show() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("panda").unwrap());
    harness.run_steps(5);
    harness.get_by_label_contains("per joint, joint 1 on top");
    harness.get_by_label("only joint 1").click();
    harness.run_steps(2);
    harness.get_by_label_contains("per joint: joints 1 (as the plots show)");
    assert_eq!(
        harness.state().views().plots.joints[..7],
        [true, false, false, false, false, false, false]
    );
    // A per-joint cell now holds one number, not seven (paused: the figures stay put).
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let pd = run_of(harness.state(), ControllerKind::Pd);
    let first = pd.simulation.metrics().max_abs_e[0];
    harness.get_by_label(&format!("{first:.2e}"));
    harness.get_by_label("all joints").click();
    harness.run_steps(2);
    harness.get_by_label_contains("per joint, joint 1 on top");
}

/// A teacher's lesson, not compiled in: a shipped one (without a prediction, so it plays at
/// once) under another name and title.
fn teachers_lesson() -> serde_json::Value {
    let (_, text) = fuzzyarm::lesson::SHIPPED
        .iter()
        .find(|(name, _)| *name == "l2-bound")
        .unwrap();
    let mut lesson: serde_json::Value = serde_json::from_str(text).unwrap();
    lesson["title"] = "A teacher's own lesson".into();
    lesson
}

#[test]
fn a_dropped_lesson_opens_and_a_broken_one_lists_its_problems_and_changes_nothing() {
    use fuzzyarm::app::error::LessonOpenError;
    use fuzzyarm::app::library::LessonSource;
    let mut harness = harness();
    harness.run_steps(2);
    drop_file(
        &mut harness,
        "my-lesson.json",
        teachers_lesson().to_string(),
    );
    harness.run_steps(2);
    let open = harness.state().lesson().expect("the dropped lesson opens");
    assert_eq!(open.name, "my-lesson");
    assert_eq!(open.source, LessonSource::File("my-lesson.json".into()));
    assert_eq!(open.step, 0);
    harness.get_by_label("A teacher's own lesson");
    let status: serde_json::Value = serde_json::from_str(&harness.state().status_json()).unwrap();
    assert_eq!(status["lesson"]["source"], "file");
    // A file cannot be fetched again: the link keeps the configuration only.
    assert_eq!(harness.state().view_fields(), "");

    // Broken twice over: a step's change out of range and a goal on a metric that is none.
    harness.run_steps(10);
    let before = harness.state().config().clone();
    let t = harness.state().session().time();
    let mut broken = teachers_lesson();
    broken["steps"][2]["set"] = serde_json::json!({ "control.l2.lambda": -1 });
    broken["steps"][1]["goal"]["all"][0] = "pd.nonesuch < 1".into();
    drop_file(&mut harness, "broken.json", broken.to_string());
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.config(), &before, "a rejected lesson changes nothing");
    assert!(app.session().time() > t, "and the runs go on");
    assert_eq!(app.lesson().unwrap().name, "my-lesson");
    let Some(LessonOpenError::Rejected { origin, errors }) = app.rejected_lesson() else {
        panic!(
            "expected the rejected lesson, got {:?}",
            app.rejected_lesson()
        );
    };
    assert_eq!(origin, "broken.json");
    let paths: Vec<&str> = errors.iter().map(|e| e.path.as_str()).collect();
    assert!(
        paths == ["steps[1].goal.all[0]", "steps[2].set"],
        "{errors:?}"
    );
    assert!(matches!(app.notice(), Some(Notice::Error(_))));
    // The top bar says it, and the panel lists each problem by its path.
    let said =
        harness.query_all_by_label_contains("the lesson broken.json was not opened (2 problems)");
    assert_eq!(said.count(), 2);
    harness.get_by_label("steps[1].goal.all[0]");
    let status: serde_json::Value = serde_json::from_str(&harness.state().status_json()).unwrap();
    assert!(
        status["lesson_problems"]["errors"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["path"] == "steps[2].set")
    );
    harness.get_by_label("Dismiss").click();
    harness.run_steps(2);
    assert!(harness.state().rejected_lesson().is_none());

    // Broken while no lesson is open: the panel opens to say why.
    harness.get_by_label("Close").click();
    harness.run_steps(2);
    drop_file(&mut harness, "broken.json", broken.to_string());
    harness.run_steps(2);
    assert!(harness.state().lesson().is_none());
    harness.get_by_label("steps[2].set");
    assert!(harness.state().rects().get("lesson.dismiss").is_some());
}

#[test]
fn a_narrow_screen_stacks_the_views_and_opens_the_controls_and_the_lesson_in_sheets() {
    use fuzzyarm::app::layout::Sheet;
    let phone = egui::vec2(390.0, 844.0);
    let mut harness = Harness::builder()
        .with_size(phone)
        .with_step_dt(FRAME)
        .build_eframe(|cc| FuzzyArmApp::new(cc));
    harness.run_steps(3);
    let app = harness.state();
    assert!(app.layout().narrow);
    // The views at the full width, one under the other; nothing past the right edge.
    let arm = app.rects().get("arm_view").unwrap();
    assert!(arm.width() > 360.0 && arm.max.x <= phone.x, "{arm:?}");
    let mut plots: Vec<egui::Rect> = app.rects().under("plot:").map(|(_, r)| r).collect();
    assert_eq!(plots.len(), app.layout().plots.len());
    plots.sort_by(|a, b| a.min.y.total_cmp(&b.min.y));
    assert!(plots[0].min.y >= arm.max.y);
    for pair in plots.windows(2) {
        assert!(pair[1].min.y >= pair[0].max.y, "plots overlap: {pair:?}");
    }
    for plot in &plots {
        assert!(
            plot.min.x >= 0.0 && plot.max.x <= phone.x && plot.width() > 300.0,
            "{plot:?}"
        );
    }
    // Targets for a finger.
    for name in [
        "play_button",
        "reset_button",
        "menu",
        "sheet.Controls",
        "sheet.Lesson",
    ] {
        let rect = app.rects().get(name).unwrap();
        assert!(
            rect.height() >= 40.0 && rect.max.x <= phone.x,
            "{name}: {rect:?}"
        );
    }
    // The controls wait in their sheet.
    assert!(app.rects().get("c_slider").is_none());
    harness.get_by_label("Controls").click();
    harness.run_steps(2);
    assert_eq!(harness.state().sheet(), Some(Sheet::Controls));
    let slider = harness.state().rects().get("c_slider").unwrap();
    assert!(
        slider.height() >= 40.0 && slider.max.x <= phone.x,
        "{slider:?}"
    );
    harness.get_by_label("Hide").click();
    harness.run_steps(2);
    assert_eq!(harness.state().sheet(), None);
    // The rest of the bar is in the Menu's sheet; a window from it closes the sheet.
    harness.get_by_label("Menu").click();
    harness.run_steps(2);
    assert_eq!(harness.state().sheet(), Some(Sheet::Menu));
    // Below the sheet's fold: scrolled to, as a finger would.
    harness.get_by_label("Sweep map").scroll_to_me();
    harness.run_steps(3);
    harness.get_by_label("Sweep map").click();
    harness.run_steps(2);
    assert_eq!(harness.state().sheet(), None);
    assert!(harness.state().workbench().sweep.open);
    let window = harness.query_by_label("Compute map").map(|n| n.rect());
    assert!(window.is_some_and(|r| r.max.x <= phone.x), "{window:?}");
    harness.state_mut().workbench_mut().sweep.open = false;
    // A lesson opens its sheet, with its buttons.
    harness.state_mut().open_lesson("chattering", 0).unwrap();
    harness.run_steps(2);
    assert_eq!(harness.state().sheet(), Some(Sheet::Lesson));
    let next = harness.state().rects().get("lesson.next").unwrap();
    assert!(next.height() >= 40.0, "{next:?}");
    // Wide again, the wide layout: the controls at the left, no sheets, egui's own spacing.
    harness.set_size(SIZE);
    harness.run_steps(3);
    let app = harness.state();
    assert!(!app.layout().narrow);
    assert!(app.rects().get("sheet.Controls").is_none());
    let slider = app.rects().get("c_slider").unwrap();
    assert!(slider.max.x < 400.0 && slider.height() < 30.0, "{slider:?}");
}

#[test]
fn snapshot_of_a_lesson_on_a_phone() {
    let Some(mut harness) = paused_lesson_harness(egui::vec2(390.0, 844.0)) else {
        return;
    };
    assert!(harness.state().layout().narrow);
    // The readout is in the menu; the views, the lesson's sheet and the bottom bar are shown.
    harness.snapshot("phone_lesson");
}

/// The open lesson's prediction, as the page publishes it.
fn prediction_status(app: &FuzzyArmApp) -> serde_json::Value {
    let status: serde_json::Value = serde_json::from_str(&app.status_json()).unwrap();
    status["lesson"]["predict"].clone()
}

#[test]
fn a_prediction_step_waits_for_the_choice_then_reveals_the_measured_answer() {
    let mut harness = harness();
    harness.run_steps(2);
    harness.state_mut().open_lesson("three-laws", 0).unwrap();
    harness.run_steps(20);
    assert_eq!(
        harness.state().session().time(),
        0.0,
        "no run before the choice"
    );
    assert!(!harness.state().playing());
    harness.get_by_label_contains("which law will still be furthest off the reference");
    let asked = prediction_status(harness.state());
    assert_eq!(asked["choices"], serde_json::json!(["pd", "smc", "l2"]));
    assert_eq!(asked["waiting"], true);
    // Play and Space are refused while the question waits, and say why.
    harness.get_by_label("Play").click();
    harness.key_press(egui::Key::Space);
    harness.run_steps(5);
    assert_eq!(harness.state().session().time(), 0.0);
    assert!(matches!(
        harness.state().notice(),
        Some(Notice::Error(AppError::AwaitingPrediction))
    ));
    // A wrong answer: sliding mode. The runs start.
    let smc = harness.state().rects().get("predict.choice.smc").unwrap();
    click_at(&mut harness, smc.center());
    assert!(harness.state().playing());
    harness.run_steps(5);
    assert!(harness.state().session().time() > 0.0);
    assert_eq!(prediction_status(harness.state())["chosen"], "smc");
    assert!(
        prediction_status(harness.state())["measured"].is_null(),
        "revealed before the runs reached 10 s"
    );
    harness.get_by_label_contains("You predicted: sliding mode.");
    // The student takes PD out before the reveal: the answer is still measured on the step's
    // own settings, which run PD.
    let without_pd = harness
        .state()
        .config()
        .with_override("controllers=[\"smc\",\"l2\"]")
        .unwrap();
    harness.state_mut().apply_config(without_pd);
    harness.run_steps(2);
    // Run to the answer: the reveal, measured on the step's runs.
    harness.get_by_label("Run to the answer").click();
    run_until(&mut harness, 240.0, |app| {
        !prediction_status(app)["measured"].is_null()
    });
    let revealed = prediction_status(harness.state());
    assert_eq!(revealed["measured"]["answer"], "pd", "{revealed}");
    assert_eq!(revealed["right"], false);
    harness.get_by_label("Measured: PD + gravity.");
    harness.get_by_label_contains("PD lags by about 0.1 rad after 2 s");
    assert!(
        revealed["measured"]["values"]
            .as_str()
            .unwrap()
            .starts_with("pd "),
        "{revealed}"
    );
    // Reset step keeps the answer and its reveal; the runs start at once.
    harness.get_by_label("Reset step").click();
    harness.run_steps(3);
    assert!(harness.state().playing() && harness.state().session().time() > 0.0);
    assert_eq!(prediction_status(harness.state())["chosen"], "smc");
    assert_eq!(
        prediction_status(harness.state())["measured"],
        revealed["measured"]
    );
    // The next step asks nothing: it plays at once.
    harness.get_by_label("Next").click();
    harness.run_steps(3);
    assert!(harness.state().playing());
    assert!(prediction_status(harness.state()).is_null());
}

#[test]
fn a_lesson_recorded_in_the_app_exports_checks_and_opens_again() {
    use fuzzyarm::app::record::GoalDraft;
    use fuzzyarm::metrics::Comparison;
    let mut harness = harness();
    harness.run_steps(2);
    harness.get_by_label("Lessons").click();
    harness.run_steps(2);
    harness.get_by_label("Record a lesson…").click();
    harness.run_steps(2);
    harness.get_by_label("Start recording here").click();
    harness.run_steps(2);
    let start = harness.state().config().clone();
    fn recording<'h>(
        harness: &'h mut Harness<'static, FuzzyArmApp>,
    ) -> &'h mut fuzzyarm::app::record::Recording {
        let record = &mut harness.state_mut().workbench_mut().record;
        record.recording.as_mut().unwrap()
    }
    let typed = |harness: &mut Harness<'static, FuzzyArmApp>, title: &str, text: &str| {
        let draft = &mut recording(harness).draft;
        draft.title = title.into();
        draft.text = text.into();
    };
    recording(&mut harness).title = "Recorded here".into();
    recording(&mut harness).summary = "Two steps on c, written in the app.".into();
    // Step 1: c raised.
    harness
        .state_mut()
        .apply_config(start.with_override("control.c=30").unwrap());
    typed(
        &mut harness,
        "A stiffer surface",
        "c is 30 now: watch the error.",
    );
    harness.run_steps(2);
    harness.get_by_label_contains("keeps: control.c = 30");
    harness.get_by_label("Record step").click();
    harness.run_steps(2);
    // Step 2: the observer off, and a goal on the proposed law's error.
    let second = harness
        .state()
        .config()
        .with_override("control.observer.beta=100")
        .unwrap();
    harness.state_mut().apply_config(second.clone());
    typed(&mut harness, "Your turn", "Bring the error down.");
    recording(&mut harness).draft.goal = Some(GoalDraft {
        controller: ControllerKind::Proposed,
        metric: "max_abs_e_after_2s",
        comparison: Comparison::Below,
        threshold: 2e-3,
        text: String::new(),
    });
    harness.run_steps(2);
    harness.get_by_label("Record step").click();
    harness.run_steps(2);
    assert!(
        harness
            .state()
            .workbench()
            .record
            .recording
            .as_ref()
            .unwrap()
            .awaiting_solution()
    );
    // The solution: the settings that meet it, as changes from the step's start.
    harness
        .state_mut()
        .apply_config(second.with_override("control.c=80").unwrap());
    harness.run_steps(2);
    harness.get_by_label("Record the solution").click();
    harness.run_steps(2);
    let recording = harness
        .state()
        .workbench()
        .record
        .recording
        .clone()
        .unwrap();
    assert!(!recording.awaiting_solution());
    // What "Export lesson (JSON)" saves.
    let text = recording.to_json().unwrap();
    let lesson = fuzzyarm::lesson::Lesson::from_json(&text).unwrap();
    assert_eq!(
        lesson.base,
        fuzzyarm::lesson::Base::Preset("paper-friction".into())
    );
    assert_eq!(lesson.steps.len(), 2);
    assert_eq!(
        lesson.steps[0].set,
        [("control.c".to_string(), serde_json::json!(30.0))].into()
    );
    assert_eq!(
        lesson.steps[1].set,
        [(
            "control.observer.beta".to_string(),
            serde_json::json!(100.0)
        )]
        .into()
    );
    let goal = lesson.steps[1].goal.as_ref().unwrap();
    assert_eq!(goal.all, ["proposed.max_abs_e_after_2s < 0.002"]);
    assert_eq!(
        goal.solution,
        [("control.c".to_string(), serde_json::json!(80.0))].into()
    );
    assert!(lesson.steps[0].show.contains(&fuzzyarm::view::View::Arm));
    assert_eq!(lesson.config_at(1).unwrap(), second);
    // It passes `fuzzyarm lesson check`, and opens again from its file as #lesson-url= does.
    let path = std::env::temp_dir().join(format!("recorded-{}.json", std::process::id()));
    std::fs::write(&path, &text).unwrap();
    let checked = std::process::Command::new(env!("CARGO_BIN_EXE_fuzzyarm"))
        .args(["lesson", "check"])
        .arg(&path)
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&checked.stdout);
    assert!(
        checked.status.success() && said.contains("valid, \"Recorded here\", 2 steps"),
        "{said}"
    );
    let url = path.display().to_string();
    harness.state_mut().open_lesson_url(&url, 1).unwrap();
    harness.run_steps(3);
    let open = harness.state().lesson().expect("the recorded lesson opens");
    assert_eq!(
        (open.lesson.title.as_str(), open.step),
        ("Recorded here", 1)
    );
    assert_eq!(harness.state().config(), &second);
    harness.get_by_label("Show me").click();
    harness.run_steps(2);
    assert_eq!(harness.state().config().control.c, 80.0);
    std::fs::remove_file(&path).unwrap();
}

/// The messages the course page got since the last look, each of the protocol's version.
fn course_messages(harness: &mut Harness<'static, FuzzyArmApp>) -> Vec<serde_json::Value> {
    let course = harness.state_mut().course_mut().as_mut().unwrap();
    let messages = std::mem::take(&mut course.posted);
    assert!(messages.iter().all(|m| m["version"] == 1), "{messages:?}");
    messages
}

fn of_type<'a>(messages: &'a [serde_json::Value], kind: &str) -> Vec<&'a serde_json::Value> {
    messages.iter().filter(|m| m["type"] == kind).collect()
}

/// The course page's protocol, played natively: ready once, a step as it is entered, a goal
/// judged not met and then met after Show me and Run to end, each with its xAPI statement;
/// commands carried out and answered once, a bad configuration refused with its errors and
/// the configuration unchanged.
#[test]
fn a_course_page_hears_the_steps_and_goals_and_its_commands_are_answered() {
    use fuzzyarm::app::course::Course;
    use serde_json::json;
    let mut harness = harness();
    let course = Course::new(
        "https://lms.example.edu",
        "https://fuzzyarm.example/".into(),
        &harness.ctx,
    )
    .unwrap();
    *harness.state_mut().course_mut() = Some(course);
    harness.run_steps(2);
    let messages = course_messages(&mut harness);
    assert_eq!(
        of_type(&messages, "fuzzyarm:ready").len(),
        1,
        "{messages:?}"
    );
    assert!(messages.iter().all(|m| m["version"] == 1));

    let send = |harness: &mut Harness<'static, FuzzyArmApp>, data: serde_json::Value| {
        let course = harness.state_mut().course_mut().as_mut().unwrap();
        course.receive(data);
        harness.run_steps(2);
        course_messages(harness)
    };
    let opened = send(
        &mut harness,
        json!({ "type": "fuzzyarm:open-lesson", "lesson": "l2-bound", "step": 2, "id": 7 }),
    );
    let done = of_type(&opened, "fuzzyarm:done");
    assert_eq!(done.len(), 1, "{opened:?}");
    assert_eq!(
        (&done[0]["command"], &done[0]["id"]),
        (&json!("open-lesson"), &json!(7))
    );
    let step = of_type(&opened, "fuzzyarm:step");
    assert_eq!(step.len(), 1, "{opened:?}");
    assert_eq!(
        (&step[0]["lesson"], &step[0]["step"]),
        (&json!("l2-bound"), &json!(2))
    );
    let object = &step[0]["statement"]["object"]["id"];
    assert_eq!(object, "https://fuzzyarm.example/#lesson=l2-bound&step=2");
    assert_eq!(
        step[0]["statement"]["verb"]["display"]["en-US"],
        "experienced"
    );

    // Not met as the step opens; met with the solution, once judged.
    run_lesson_to_end(&mut harness);
    harness.run_steps(1);
    let first = course_messages(&mut harness);
    let goals = of_type(&first, "fuzzyarm:goal");
    assert_eq!(goals.len(), 1, "{first:?}");
    assert_eq!(goals[0]["met"], false);
    assert_eq!(goals[0]["statement"]["verb"]["display"]["en-US"], "failed");
    harness.get_by_label("Show me").click();
    harness.run_steps(2);
    run_lesson_to_end(&mut harness);
    harness.run_steps(1);
    let solved = course_messages(&mut harness);
    let goals = of_type(&solved, "fuzzyarm:goal");
    assert_eq!(goals.len(), 1, "{solved:?}");
    let goal = goals[0];
    assert_eq!(
        (&goal["met"], &goal["lesson"], &goal["step"]),
        (&json!(true), &json!("l2-bound"), &json!(2))
    );
    let conditions = goal["conditions"].as_array().unwrap();
    assert!(
        !conditions.is_empty() && conditions.iter().all(|c| c["holds"] == true),
        "{goal}"
    );
    let result = &goal["statement"]["result"];
    assert_eq!(
        (&result["success"], &result["score"]["scaled"]),
        (&json!(true), &json!(1.0))
    );
    assert!(
        goal["statement"].get("actor").is_none(),
        "no actor: the course page knows who"
    );
    // Judged once: the next frames say nothing more.
    harness.run_steps(3);
    assert!(of_type(&course_messages(&mut harness), "fuzzyarm:goal").is_empty());

    // A bad configuration: its errors, by path, and nothing changed.
    let before = harness.state().config().clone();
    let mut bad = serde_json::to_value(&before).unwrap();
    bad["control"]["c"] = json!(-3);
    let refused = send(
        &mut harness,
        json!({ "type": "fuzzyarm:load-config", "config": bad }),
    );
    let errors = of_type(&refused, "fuzzyarm:error");
    assert_eq!(errors.len(), 1, "{refused:?}");
    assert_eq!(errors[0]["command"], "load-config");
    assert!(
        errors[0]["errors"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["path"] == "control.c"),
        "{refused:?}"
    );
    assert_eq!(harness.state().config(), &before);

    // A good one loads; pause, play and the state read back.
    let mut good = serde_json::to_value(&before).unwrap();
    good["control"]["c"] = json!(42.0);
    let loaded = send(
        &mut harness,
        json!({ "type": "fuzzyarm:load-config", "config": good.to_string() }),
    );
    assert_eq!(of_type(&loaded, "fuzzyarm:done").len(), 1, "{loaded:?}");
    assert_eq!(harness.state().config().control.c, 42.0);
    send(&mut harness, json!({ "type": "fuzzyarm:pause" }));
    assert!(!harness.state().playing());
    let state = send(
        &mut harness,
        json!({ "type": "fuzzyarm:get-state", "id": "s" }),
    );
    let state = of_type(&state, "fuzzyarm:state");
    assert_eq!(state.len(), 1);
    assert_eq!(
        (&state[0]["id"], &state[0]["state"]["playing"]),
        (&json!("s"), &json!(false))
    );
    assert_eq!(state[0]["state"]["config"]["control"]["c"], 42.0);
    assert_eq!(state[0]["state"]["lesson"]["name"], "l2-bound");
    send(&mut harness, json!({ "type": "fuzzyarm:play" }));
    assert!(harness.state().playing());
    // Reset: back to t = 0, answered.
    harness.run_steps(5);
    assert!(harness.state().session().time() > 0.0);
    let reset = send(&mut harness, json!({ "type": "fuzzyarm:reset" }));
    assert_eq!(of_type(&reset, "fuzzyarm:done").len(), 1, "{reset:?}");
    assert!(harness.state().session().time() < 0.1);
    // Not ours, or the app's own messages heard back: no answer at all. Ours but unknown, or
    // of another version: an error naming it.
    for echo in [
        json!({ "type": "scorm:commit" }),
        json!({ "type": "fuzzyarm:ready", "version": 1 }),
    ] {
        assert!(send(&mut harness, echo.clone()).is_empty(), "{echo}");
    }
    for (wrong, problem) in [
        (json!({ "type": "fuzzyarm:fly" }), "no command 'fly'"),
        (
            json!({ "type": "fuzzyarm:pause", "version": 2 }),
            "speaks version 1",
        ),
    ] {
        let answer = send(&mut harness, wrong);
        let errors = of_type(&answer, "fuzzyarm:error");
        assert_eq!(errors.len(), 1, "{answer:?}");
        let message = errors[0]["errors"][0]["message"].as_str().unwrap();
        assert!(message.contains(problem), "{message}");
    }
    assert!(harness.state().playing(), "the refused pause paused");
}

/// A prediction step tells the course page the student's choice and whether it was right once
/// the runs reveal the answer, as an xAPI "answered" statement.
#[test]
fn a_course_page_hears_a_prediction_and_whether_it_was_right() {
    use fuzzyarm::app::course::Course;
    let mut harness = harness();
    let course = Course::new("https://lms.example.edu", String::new(), &harness.ctx).unwrap();
    *harness.state_mut().course_mut() = Some(course);
    harness.state_mut().open_lesson("three-laws", 0).unwrap();
    harness.run_steps(2);
    course_messages(&mut harness);
    // The runs wait for the prediction: the first choice starts them.
    let (name, first) = harness
        .state()
        .rects()
        .under("predict.choice.")
        .next()
        .map(|(name, rect)| (name.to_string(), rect))
        .unwrap();
    click_at(&mut harness, first.center());
    // Past the answer's time at once, then the frames measure it.
    let app = harness.state();
    let at = app.lesson().unwrap().prediction.as_ref().unwrap().at;
    let steps = (at / app.config().simulation.dt).ceil() as u64 + 1;
    harness.state_mut().step_exact(steps);
    harness.run_steps(2);
    let right = harness
        .state()
        .lesson()
        .and_then(|open| open.prediction.as_ref())
        .and_then(|p| p.right())
        .unwrap();
    let messages = course_messages(&mut harness);
    let predicted = of_type(&messages, "fuzzyarm:predict");
    assert_eq!(predicted.len(), 1, "{messages:?}");
    let message = predicted[0];
    assert_eq!(message["right"], right);
    assert_eq!(message["choice"], name);
    let statement = &message["statement"];
    assert_eq!(statement["verb"]["display"]["en-US"], "answered");
    assert_eq!(statement["result"]["success"], right);
    assert_eq!(
        statement["object"]["id"],
        "fuzzyarm:#lesson=three-laws&step=1"
    );
    assert!(message["answer"].is_string(), "{message}");
}

/// While a clip records, nothing but Cancel moves the runs: Space and Reset are not taken, the
/// course page's commands are answered with why, `get-state` still answers, the runs are only
/// ever at a frame's time, and Escape cancels with nothing saved.
#[test]
fn while_a_clip_records_only_cancel_is_taken_and_a_course_page_hears_why() {
    use fuzzyarm::app::course::Course;
    use serde_json::json;
    let Some(mut harness) = paused_wgpu_harness() else {
        return;
    };
    let course = Course::new("https://lms.example.edu", String::new(), &harness.ctx).unwrap();
    *harness.state_mut().course_mut() = Some(course);
    harness.state_mut().step_exact(5_000);
    harness.run_steps(3);
    course_messages(&mut harness);
    harness.state_mut().video_mut().save = false;
    let t0 = harness.state().session().time();
    harness
        .state_mut()
        .record(fuzzyarm::app::video::Clip {
            seconds: 2.0,
            fps: 25,
        })
        .unwrap();
    // At a frame's time: t0 + k / 25, k frames taken or being taken.
    let at_a_frame = |harness: &Harness<'static, FuzzyArmApp>| {
        let k = (harness.state().session().time() - t0) * 25.0;
        k >= 0.0 && (k - k.round()).abs() < 1e-6
    };
    harness.run_steps(2);
    harness.key_press(egui::Key::Space);
    harness.run_steps(1);
    harness.get_by_label("Reset").click();
    harness.run_steps(1);
    assert!(!harness.state().playing());
    assert!(at_a_frame(&harness), "{}", harness.state().session().time());
    let send = |harness: &mut Harness<'static, FuzzyArmApp>, data: serde_json::Value| {
        let course = harness.state_mut().course_mut().as_mut().unwrap();
        course.receive(data);
        harness.run_steps(2);
        course_messages(harness)
    };
    let refused = send(&mut harness, json!({ "type": "fuzzyarm:reset", "id": 3 }));
    let errors = of_type(&refused, "fuzzyarm:error");
    assert_eq!(errors.len(), 1, "{refused:?}");
    let message = errors[0]["errors"][0]["message"].as_str().unwrap();
    assert!(message.contains("a clip is being recorded"), "{message}");
    let state = send(&mut harness, json!({ "type": "fuzzyarm:get-state" }));
    assert_eq!(of_type(&state, "fuzzyarm:state").len(), 1, "{state:?}");
    assert!(at_a_frame(&harness), "{}", harness.state().session().time());
    let (frame, frames) = harness.state().video().progress().unwrap();
    assert!(frame > 0 && frames == 50, "{frame} of {frames}");
    harness.key_press(egui::Key::Escape);
    harness.run_steps(1);
    assert!(!harness.state().video().recording());
    assert!(harness.state().video().last.is_none());
    harness.get_by_label_contains("recording cancelled: nothing was saved");
}

/// Starts a clip of one second at 25 frames/s from the live time, kept rather than saved.
fn record_a_second(harness: &mut Harness<'static, FuzzyArmApp>) {
    harness.state_mut().video_mut().save = false;
    let clip = fuzzyarm::app::video::Clip {
        seconds: 1.0,
        fps: 25,
    };
    harness.state_mut().record(clip).unwrap();
    harness.run_steps(2);
}

/// [`paused_wgpu_harness`] with the sweep map's window open.
fn paused_harness_with_the_sweep_open() -> Option<Harness<'static, FuzzyArmApp>> {
    let mut harness = paused_wgpu_harness()?;
    harness.state_mut().workbench_mut().sweep.open = true;
    harness.run_steps(2);
    Some(harness)
}

/// One guard holds what a clip would not survive: pressed while a clip records, the
/// transport's button and the open sweep window's Compute map are both actions, and both wait
/// (the runs stay at the clip's frame, no map starts); once the clip is cancelled, the same
/// two clicks play and compute.
#[test]
fn during_a_clip_the_transport_and_a_sweep_are_held_by_the_one_guard() {
    use fuzzyarm::app::job::State;
    let Some(mut harness) = paused_harness_with_the_sweep_open() else {
        return;
    };
    record_a_second(&mut harness);
    harness.get_by_label("Play").click();
    harness.get_by_label("Compute map").click();
    harness.run_steps(2);
    assert!(harness.state().video().recording());
    assert!(!harness.state().playing());
    assert!(harness.state().workbench().sweep.task.is_none());
    harness.key_press(egui::Key::Escape);
    harness.run_steps(1);
    assert!(!harness.state().video().recording());
    harness.get_by_label("Play").click();
    harness.get_by_label("Compute map").click();
    harness.run_steps(1);
    assert!(harness.state().playing());
    let task = harness.state().workbench().sweep.task.as_ref();
    assert!(task.is_some_and(|t| t.state() == State::Running));
    harness.run_steps(1);
    harness.get_by_label("Cancel").click();
    harness.run_steps(1);
    let task = harness.state().workbench().sweep.task.as_ref();
    assert!(task.is_some_and(|t| t.state() != State::Running));
}

/// Whether a window titled `title` is in the accessibility tree (shown).
fn window_shown(harness: &Harness<'static, FuzzyArmApp>, title: &str) -> bool {
    harness
        .query_by_role_and_label(Role::Window, title)
        .is_some()
}

/// The workbench is one list: every window with a toggle in the top bar opens from it and
/// closes again through the same list (`WINDOWS`), and a phone's sheet closes them all.
#[test]
fn every_workbench_window_opens_and_closes_through_the_one_list() {
    use fuzzyarm::app::workbench::WINDOWS;
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let toggled: Vec<_> = WINDOWS.iter().filter(|row| row.toggle.is_some()).collect();
    assert_eq!(toggled.len(), 5, "sweep, tune, robustness, observer, law");
    for row in &toggled {
        let (label, _, _) = row.toggle.unwrap();
        assert!(!harness.state().workbench().entry(row.window).is_open());
        assert!(!window_shown(&harness, row.title), "{label}");
        harness.get_by_role_and_label(Role::Button, label).click();
        harness.run_steps(2);
        assert!(
            harness.state().workbench().entry(row.window).is_open(),
            "{label} did not open"
        );
        assert!(
            window_shown(&harness, row.title),
            "{label}: no window titled so"
        );
        harness.get_by_role_and_label(Role::Button, label).click();
        harness.run_steps(2);
        assert!(
            !harness.state().workbench().entry(row.window).is_open(),
            "{label} did not close"
        );
    }
}

/// `?` opens the sheet of keys, which lists every key of the one map; Escape closes the window
/// opened last, and in a text field only leaves it.
#[test]
fn question_mark_opens_the_keys_and_escape_closes_the_last_window() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Button, "Sweep map")
        .click();
    harness.run_steps(2);
    // From a focused button, as a keyboard user is after Tab.
    harness.get_by_role_and_label(Role::Button, "Play").focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::Questionmark);
    harness.run_steps(2);
    assert!(window_shown(&harness, "Keys"), "? did not open the keys");
    // Two keys may do one thing (`+` and `=` zoom in): each is listed on its own row.
    for binding in &fuzzyarm::app::keys::KEYS {
        let rows = harness.query_all_by_label(binding.does).count();
        let keys = (fuzzyarm::app::keys::KEYS.iter())
            .filter(|b| b.does == binding.does)
            .count();
        assert!(
            rows >= keys,
            "the sheet does not list {:?}: {}",
            binding.key,
            binding.does
        );
    }
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    let workbench = harness.state().workbench();
    assert!(
        !workbench.entry(Window::Keys).is_open(),
        "Escape left the keys open"
    );
    assert!(
        workbench.entry(Window::Sweep).is_open(),
        "Escape closed more than the last"
    );
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    assert!(!harness.state().workbench().entry(Window::Sweep).is_open());
}

/// A focused control keeps the keys it takes: Right on the c slider moves c and does not
/// step the runs. Escape in the law editor leaves the editor and keeps its window open.
#[test]
fn a_focused_control_or_field_keeps_its_keys() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let paused = harness.state().session().time();
    let c = harness.state().config().control.c;
    slider(&harness, "c (sliding slope)").focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(2);
    assert_eq!(
        harness.state().session().time(),
        paused,
        "Right on a slider stepped the runs"
    );
    assert!(
        harness.state().config().control.c > c,
        "Right did not move the focused slider"
    );
    harness.key_press(egui::Key::End);
    harness.run_steps(2);
    let high = fuzzyarm::tunable::tunable_at("control.c").unwrap().high;
    assert_eq!(
        harness.state().config().control.c,
        high,
        "End did not take c to its rail's end"
    );

    harness.get_by_label("Your law").click();
    harness.run_steps(2);
    harness.get_by_role(Role::MultilineTextInput).focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    assert!(
        harness.state().workbench().entry(Window::Law).is_open(),
        "Escape in the editor closed its window"
    );
    // Out of the editor now, Escape closes the window opened last.
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    assert!(!harness.state().workbench().entry(Window::Law).is_open());
}

/// Natively, through AccessKit, the arm view is an image described by each run's angles and
/// error, and the description follows the runs.
#[test]
fn the_arm_view_is_described_through_accesskit() {
    let mut harness = harness();
    harness.run_steps(30);
    let describe = |harness: &Harness<'static, FuzzyArmApp>| {
        let arm = harness.get_by_role_and_label(Role::Image, "arm view");
        arm.accesskit_node()
            .description()
            .unwrap_or_default()
            .to_owned()
    };
    let said = describe(&harness);
    assert!(
        said.starts_with("At t = ") && said.contains("rad from the reference at joint"),
        "{said}"
    );
    harness.run_steps(30);
    assert_ne!(
        describe(&harness),
        said,
        "the description did not follow the runs"
    );
}

/// A value from a file (or a URDF's defaults) shows in its slider's box to four significant
/// digits, and stays exact underneath: clicking into the box and out again changes nothing.
#[test]
fn a_slider_box_shows_four_digits_and_keeps_the_exact_value() {
    use egui_kittest::kittest::{By, Queryable};
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    config.control.observer.beta = 707.106781176;
    let exact = config.control.observer.beta;
    let mut harness = harness_on(config);
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let value = By::new().value("707.1");
    harness.get(value.clone()).click();
    harness.run_steps(2);
    harness.key_press(egui::Key::Tab);
    harness.run_steps(2);
    assert_eq!(harness.state().config().control.observer.beta, exact);
    assert!(harness.query(value).is_some(), "the box shows 707.1 again");
    assert!(harness.query(By::new().value("707.106781176")).is_none());
}

/// Every slider of a tunable field reads its range from the one table (`fuzzyarm parameters`'s,
/// the sweep's and the tuner's): c runs 1 to 200, as the table says.
#[test]
fn the_sliders_ranges_are_the_tables() {
    use egui_kittest::kittest::NodeT as _;
    let mut harness = harness_with_sections();
    harness.run_steps(2);
    let mut seen = 0;
    for field in fuzzyarm::tunable::TUNABLE {
        let Some(node) = harness.query_by_role_and_label(Role::Slider, field.name) else {
            continue;
        };
        let node = node.accesskit_node();
        let range = (node.min_numeric_value(), node.max_numeric_value());
        // The control period starts at one step of dt (a whole number of steps, at least one).
        let low = match field.values {
            fuzzyarm::tunable::Values::StepsOfDt => harness.state().config().simulation.dt,
            _ => field.low,
        };
        let high = field.high;
        if field.is_count() {
            assert_eq!(
                range,
                (Some(low.round()), Some(high.round())),
                "{}",
                field.path
            );
        } else {
            assert_eq!(range, (Some(low), Some(high)), "{}", field.path);
        }
        seen += 1;
    }
    // c, lambda, beta, Kp, Kd, K, the boundary layer, memberships, Coulomb, the mass scale,
    // dt, the control period and the horizon: every slider of the panel but none forgotten.
    assert_eq!(seen, 13);
    let c = slider(&harness, "c (sliding slope)").accesskit_node();
    assert_eq!(
        (c.min_numeric_value(), c.max_numeric_value()),
        (Some(1.0), Some(200.0))
    );
    // At a finer dt the control period still reaches one step.
    let mut finer = harness.state().config().clone();
    finer.simulation.dt = 2e-5;
    harness.state_mut().apply_config(finer);
    harness.run_steps(2);
    let period = slider(&harness, "control period").accesskit_node();
    assert_eq!(period.min_numeric_value(), Some(2e-5));
}

/// A clip holds the runs, not the workbench's jobs: a sweep under way when the clip starts can
/// still be cancelled, and its window closed, while the clip records.
#[test]
fn during_a_clip_a_running_sweep_can_be_cancelled_and_its_window_closed() {
    use fuzzyarm::app::job::State;
    let Some(mut harness) = paused_harness_with_the_sweep_open() else {
        return;
    };
    harness.get_by_label("Compute map").click();
    harness.run_steps(2);
    let task = harness.state().workbench().sweep.task.as_ref();
    assert!(task.is_some_and(|t| t.state() == State::Running));
    record_a_second(&mut harness);
    // The sweep window's Cancel (the bar has the recording's own).
    let window = harness
        .get_by_role_and_label(Role::Window, "Sweep map")
        .rect();
    let cancels = harness.get_all_by_label("Cancel");
    let mut in_window: Vec<_> = cancels.filter(|n| window.contains_rect(n.rect())).collect();
    assert_eq!(in_window.len(), 1);
    in_window.remove(0).click();
    harness.run_steps(2);
    assert!(harness.state().video().recording());
    let task = harness.state().workbench().sweep.task.as_ref();
    assert!(task.is_some_and(|t| t.state() != State::Running));
    let ctx = harness.ctx.clone();
    let close = fuzzyarm::app::Action::SetWindow(Window::Sweep, false);
    harness.state_mut().apply(&ctx, close);
    assert!(!harness.state().workbench().sweep.open);
    assert!(harness.state().video().recording());
}

/// The page status is one serde struct whose fields are what the browser test and a course
/// page read: every field it had when it was assembled by hand is still there, at the top.
#[test]
fn the_status_keeps_every_field_the_page_publishes() {
    let mut harness = harness();
    harness.run_steps(3);
    let status: serde_json::Value = serde_json::from_str(&harness.state().status_json()).unwrap();
    for key in [
        "t",
        "playing",
        "speed",
        "preset",
        "c",
        "beta",
        "coulomb",
        "smc_k",
        "runs",
        "frame_ms",
        "profile",
        "real_time_factor",
        "rects",
        "plots",
        "shown_plots",
        "scrub",
        "notice",
        "narrow",
        "sheet",
        "embed",
        "lesson",
        "lessons",
        "lesson_problems",
        "export",
        "video",
        "arm_view",
        "dof",
        "sweep",
        "robustness",
        "tune",
        "designs",
    ] {
        assert!(status.get(key).is_some(), "the status lost {key}: {status}");
    }
    let run = &status["runs"][0];
    for key in [
        "controller",
        "t",
        "max_abs_e",
        "last_e",
        "diverged",
        "l2_bound",
    ] {
        assert!(run.get(key).is_some(), "a run's status lost {key}: {run}");
    }
    assert_eq!(status["t"], harness.state().session().time());
    assert!(
        status["rects"]["c_slider"].is_array(),
        "{}",
        status["rects"]
    );
}

/// The planar arm held at a pose, friction off, the plant its nominal model, the proposed
/// observer fast (beta = 8000: a constant torque is met in about 0.4 s, as
/// crates/fuzzyarm-core/tests/pushes.rs argues).
fn held_planar_arm() -> fuzzyarm::config::Config {
    let mut config = fuzzyarm::presets::load("paper-nominal").unwrap();
    for (joint, offset) in config.trajectory.iter_mut().zip([0.3, 0.5]) {
        *joint = fuzzyarm::trajectory::JointTrajectory::Sine {
            amplitude: 0.0,
            angular_frequency: 0.0,
            phase: 0.0,
            offset,
        };
    }
    config.controllers = vec![ControllerKind::Proposed, ControllerKind::L2];
    config.control.observer.beta = 8000.0;
    config.plant = fuzzyarm::model::PlantParameters::default();
    config
}

/// The held planar arm, paused, settled; where the middle of its second link is drawn.
fn the_second_link(harness: &mut Harness<'static, FuzzyArmApp>) -> egui::Pos2 {
    harness.state_mut().set_playing(false);
    harness.state_mut().apply_config(held_planar_arm());
    // A second for the arm to settle at the held pose.
    harness.state_mut().step_exact(10_000);
    harness.run_steps(2);
    let view = harness.state().rects().get("arm_view").unwrap();
    let run = &harness.state().session().runs()[0].simulation;
    let arm = run.plant_arm().clone();
    let map = harness.state().views().arm.planar_map(view, arm.reach());
    // The middle of link 2 where the arm stands.
    let q = run.state().q;
    let points = fuzzyarm::model::arm::joint_positions(
        &arm,
        &mut fuzzyarm::model::arm::ArmData::new(&arm),
        &q[..2],
    );
    let middle: [f64; 3] = std::array::from_fn(|k| 0.5 * (points[1][k] + points[2][k]));
    map.to_screen(middle)
}

/// The held planar arm, paused, its second link grabbed by a Ctrl-drag and pulled; where the
/// pointer holds it.
fn grab_the_second_link(harness: &mut Harness<'static, FuzzyArmApp>) -> egui::Pos2 {
    let at = the_second_link(harness);
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::COMMAND));
    press(harness, at, true, egui::Modifiers::COMMAND);
    harness.run_steps(1);
    for k in 1..=8 {
        harness.hover_at(at + egui::vec2(5.0 * k as f32, 4.0 * k as f32));
        harness.run_steps(1);
    }
    at + egui::vec2(40.0, 32.0)
}

/// `frames` frames of the push held at `at`, 0.1 s of the runs each.
/// The pointer holds the world point under `at` (so the push does not hang on the layout, which
/// the top bar's measured readout can shift from one frame to the next).
fn hold_the_push(harness: &mut Harness<'static, FuzzyArmApp>, at: egui::Pos2, frames: usize) {
    let map = |harness: &Harness<'static, FuzzyArmApp>| harness.state().views().arm.map.unwrap();
    let target = map(harness).from_screen(at, 0.0);
    for _ in 0..frames {
        harness.state_mut().step_exact(1000);
        let pos = map(harness).to_screen(target);
        harness.hover_at(pos);
        harness.run_steps(1);
    }
}

#[test]
fn snapshot_of_a_push_on_the_planar_arm() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    let at = grab_the_second_link(&mut harness);
    hold_the_push(&mut harness, at, 25);
    snapshot_without_readout(&mut harness, "push");
}

/// A Ctrl-drag that starts on the planar arm's second link grabs it: the spring's force acts on
/// every run, shows as an arrow with its size, is recorded into the configuration, and the
/// proposed observer's d_hat rises to meet the push's d. Let go, the recorded configuration
/// replays the run to the bit.
#[test]
fn a_ctrl_drag_on_the_second_link_pushes_the_arm_and_d_hat_meets_it() {
    let mut harness = harness();
    let at = grab_the_second_link(&mut harness);
    let status = |harness: &Harness<'static, FuzzyArmApp>| {
        let status = harness.state().status();
        serde_json::to_value(&status.arm_view.push).unwrap()
    };
    let grabbed = status(&harness);
    assert_eq!(grabbed["link"], "link2", "{grabbed}");
    hold_the_push(&mut harness, at, 30);
    let pushing = status(&harness);
    let newtons = pushing["newtons"].as_f64().unwrap();
    assert!(newtons > 5.0, "the spring pulls: {pushing}");
    assert!(newtons <= pushing["cap"].as_f64().unwrap() + 1e-9);
    assert!(pushing["samples"].as_u64().unwrap() >= 2, "{pushing}");
    // The grabbed run is the proposed law's: its d_hat has met the push's d.
    for j in 0..2 {
        let d = pushing["d"][j].as_f64().unwrap();
        let dhat = pushing["dhat"][j].as_f64().unwrap();
        assert!(d.abs() > 1.0, "the push acts on joint {}: {pushing}", j + 1);
        assert!(
            (dhat - d).abs() <= 0.2 * d.abs(),
            "joint {}: {pushing}",
            j + 1
        );
    }
    press(
        &mut harness,
        at + egui::vec2(40.0, 32.0),
        false,
        egui::Modifiers::COMMAND,
    );
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    harness.run_steps(1);
    assert!(status(&harness).is_null(), "let go");
    let config = harness.state().config().clone();
    assert!(config.plant.pushes.len() >= 2);
    assert!(
        config
            .plant
            .pushes
            .iter()
            .all(|p| p.link == "link2" && p.to > p.from)
    );
    // Replayed from t = 0, the recorded configuration is the live run, to the bit.
    let live = harness.state().session().runs()[0].simulation.recorder();
    let q_live: Vec<u64> = live
        .values(fuzzyarm::sim::Signal::Joint(
            fuzzyarm::sim::JointSignal::Position,
            1,
        ))
        .map(f64::to_bits)
        .collect();
    let mut replay_config = config.clone();
    replay_config.simulation.horizon = harness.state().session().time();
    let replay = fuzzyarm::sim::run(&replay_config, ControllerKind::Proposed).unwrap();
    let q_replay: Vec<u64> = replay
        .recorder
        .values(fuzzyarm::sim::Signal::Joint(
            fuzzyarm::sim::JointSignal::Position,
            1,
        ))
        .map(f64::to_bits)
        .collect();
    let shared = q_live.len().min(q_replay.len());
    assert!(shared > 2000, "{shared} samples");
    assert_eq!(q_live[..shared], q_replay[..shared]);
}

/// On a touch screen a long press on a link grabs it, and the finger pulls it: the push acts,
/// and lifting the finger lets go.
#[test]
fn a_long_press_on_the_second_link_pushes_the_arm_on_a_touch_screen() {
    let mut harness = harness();
    let at = the_second_link(&mut harness);
    let touch = |phase, pos| egui::Event::Touch {
        device_id: egui::TouchDeviceId(0),
        id: egui::TouchId(0),
        phase,
        pos,
        force: None,
    };
    harness.event(touch(egui::TouchPhase::Start, at));
    press(&mut harness, at, true, egui::Modifiers::NONE);
    // Held still past a long press (egui's: longer than a click, 0.8 s; a frame is 1/60 s).
    harness.run_steps(60);
    let status = |harness: &Harness<'static, FuzzyArmApp>| {
        serde_json::to_value(&harness.state().status().arm_view.push).unwrap()
    };
    assert_eq!(
        status(&harness)["link"],
        "link2",
        "a long press grabs link 2"
    );
    let pulled = at + egui::vec2(40.0, 32.0);
    for k in 1..=8 {
        let pos = at + (pulled - at) * (k as f32 / 8.0);
        harness.event(touch(egui::TouchPhase::Move, pos));
        harness.hover_at(pos);
        harness.run_steps(1);
    }
    hold_the_push(&mut harness, pulled, 10);
    let pushing = status(&harness);
    assert!(pushing["newtons"].as_f64().unwrap() > 5.0, "{pushing}");
    harness.event(touch(egui::TouchPhase::End, pulled));
    press(&mut harness, pulled, false, egui::Modifiers::NONE);
    harness.run_steps(1);
    assert!(status(&harness).is_null(), "lifting the finger lets go");
    assert!(!harness.state().config().plant.pushes.is_empty());
}

/// The robot's shape once its meshes are in (read on threads of their own), waiting up to 30 s.
fn shape_of(harness: &mut Harness<'static, FuzzyArmApp>) -> fuzzyarm::app::io::shapes::ShapeStatus {
    for _ in 0..3000 {
        harness.run_steps(1);
        let shape = harness.state().status().arm_view.shape;
        if let Some(shape) = shape.filter(|s| s.arrived == s.files && s.files > 0) {
            return shape;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!(
        "the robot's meshes never arrived: {:?}",
        harness.state().status().arm_view.shape
    );
}

/// ur5's meshes (shipped) make its shape, simplified for a software renderer, and the view's
/// checkbox turns it off and on; a robot whose meshes are nowhere stays capsules, with a notice
/// naming them.
#[test]
fn a_robot_s_meshes_make_its_shape_and_a_missing_one_is_named() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_config(fuzzyarm::presets::load("ur5").unwrap());
    let shape = shape_of(&mut harness);
    assert_eq!((shape.visuals, shape.files), (7, 7));
    assert!(shape.failed.is_empty(), "{:?}", shape.failed);
    let drawn = shape.triangles.unwrap();
    assert!(drawn <= 12_000 && drawn < shape.read_triangles, "{shape:?}");
    assert!(shape.shown);
    harness
        .get_by_role_and_label(Role::CheckBox, "robot's shape")
        .click();
    harness.run_steps(2);
    assert!(!harness.state().status().arm_view.shape.unwrap().shown);
    // The Panda named from a package that is not here.
    let text = fuzzyarm::robots::text("panda.urdf").unwrap().replace(
        "package://example-robot-data/robots/panda_description/meshes/visual/",
        "package://my_panda/visual/",
    );
    harness.state_mut().import_file("my_panda.urdf", &text);
    let shape = shape_of(&mut harness);
    assert_eq!(shape.failed.len(), 10, "{shape:?}");
    assert_eq!(shape.triangles, None, "drawn as capsules");
    harness.run_steps(1);
    let notice = harness.state().status().notice.unwrap_or_default();
    assert!(
        notice.contains("capsules")
            && notice.contains("link0.dae")
            && notice.contains("of its 10 meshes, 10 missing"),
        "{notice}"
    );
    // A zip of a robot and its meshes, dropped: the robot opens with its shape.
    use std::io::Write as _;
    let mut writer = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default();
    let urdf = text.replace("package://my_panda/visual/", "package://zip_panda/visual/");
    writer
        .start_file("zip_panda/zip_panda.urdf", options)
        .unwrap();
    writer.write_all(urdf.as_bytes()).unwrap();
    let meshes =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/robots/panda_description/meshes/visual");
    for entry in std::fs::read_dir(&meshes).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        writer
            .start_file(format!("zip_panda/visual/{name}"), options)
            .unwrap();
        writer.write_all(&std::fs::read(&path).unwrap()).unwrap();
    }
    let bytes = writer.finish().unwrap().into_inner();
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: PathBuf::from("robot.zip"),
        bytes,
    }));
    harness.run_steps(2);
    assert_eq!(harness.state().config().name, "zip_panda");
    let shape = shape_of(&mut harness);
    assert!(shape.failed.is_empty(), "{:?}", shape.failed);
    assert!(shape.triangles.is_some_and(|t| t <= 12_000), "{shape:?}");
    // A folder dropped natively: its robot opens, its meshes found below it.
    let folder = std::env::temp_dir().join(format!("fuzzyarm-folder-{}", std::process::id()));
    let visual = folder.join("meshes/visual");
    std::fs::create_dir_all(&visual).unwrap();
    let urdf = text.replace(
        "package://my_panda/visual/",
        "package://folder_panda/meshes/visual/",
    );
    std::fs::write(folder.join("folder_panda.urdf"), urdf).unwrap();
    for entry in std::fs::read_dir(&meshes).unwrap() {
        let path = entry.unwrap().path();
        std::fs::copy(&path, visual.join(path.file_name().unwrap())).unwrap();
    }
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: folder.clone(),
        bytes: Vec::new(),
    }));
    harness.run_steps(2);
    assert_eq!(harness.state().config().name, "folder_panda");
    let shape = shape_of(&mut harness);
    std::fs::remove_dir_all(&folder).unwrap();
    assert!(shape.failed.is_empty(), "{:?}", shape.failed);
    assert!(shape.triangles.is_some(), "{shape:?}");
}

/// The followed target's samples in the configuration.
fn follow_samples(app: &FuzzyArmApp) -> Vec<fuzzyarm::trajectory::Waypoint> {
    match app.config().path.as_ref().map(|p| &p.shape) {
        Some(PathShape::Follow { samples, .. }) => samples.clone(),
        other => panic!("not following: {other:?}"),
    }
}

/// Follow mode: its checkbox makes the reference a target that starts where the tool is; with
/// the view in focus, A held leads the target left at the path's speed (0.5 m/s), sampled
/// into the configuration live (the runs go on), and the tool's point follows; a drag of its
/// disc moves the goal; off, the sine reference comes back.
#[test]
fn follow_mode_leads_the_tool_by_keys_and_by_the_disc() {
    let mut harness = harness();
    harness.run_steps(30);
    let trajectory = harness.state().config().trajectory.clone();
    harness
        .get_by_role_and_label(Role::CheckBox, "follow")
        .click();
    harness.run_steps(1);
    assert!(harness.state().config().trajectory.is_empty());
    let restarted = harness.state().session().time();
    assert!(
        restarted < 0.05,
        "the runs restart on the target: t = {restarted}"
    );
    harness.run_steps(1);
    let start = harness.state().status().arm_view.follow_goal.unwrap();
    assert_eq!(follow_samples(harness.state())[0].position, start);
    // A click on the view (off the disc) gives it the focus; then A, held for a second.
    let view = harness.state().rects().get("arm_view").unwrap();
    let corner = view.left_top() + egui::vec2(30.0, view.height() * 0.6);
    press(&mut harness, corner, true, egui::Modifiers::NONE);
    press(&mut harness, corner, false, egui::Modifiers::NONE);
    harness.run_steps(2);
    assert_eq!(
        harness.ctx.memory(|m| m.focused()),
        Some(fuzzyarm::render::arm_view::ArmView::id()),
        "a click gives the view the focus"
    );
    let t0 = harness.state().session().time();
    harness.key_down(egui::Key::A);
    harness.run_steps(60);
    harness.key_up(egui::Key::A);
    harness.run_steps(2);
    let goal = harness.state().status().arm_view.follow_goal.unwrap();
    // 60 frames of 1/60 s at 0.5 m/s: 0.5 m left, to the frames' rounding.
    assert!(
        (goal[0] - start[0] + 0.5).abs() < 0.02,
        "{start:?} -> {goal:?}"
    );
    assert_eq!(goal[1], start[1]);
    assert!(
        harness.state().session().time() > t0 + 0.5,
        "the runs went on, live"
    );
    // The samples trail the goal at the speed cap, 0.1 s apart.
    for _ in 0..120 {
        harness.run_steps(1);
    }
    let samples = follow_samples(harness.state());
    assert!(samples.len() > 8, "{} samples", samples.len());
    for pair in samples.windows(2) {
        assert!(pair[1].time - pair[0].time >= 0.1 - 1e-9);
    }
    let path = harness.state().config().path.clone().unwrap();
    let now = harness.state().session().time();
    assert!(
        path.position_at(now)[0] < start[0] - 0.2,
        "the followed point moved left"
    );
    // Held on, a key takes the goal no farther than a little past the reach (3 m).
    harness.key_down(egui::Key::W);
    harness.run_steps(300);
    harness.key_up(egui::Key::W);
    let far = harness.state().status().arm_view.follow_goal.unwrap();
    let distance = far.iter().map(|g| g * g).sum::<f64>().sqrt();
    assert!((distance - 3.3).abs() < 1e-9, "{far:?}");
    let path = harness.state().config().path.clone().unwrap();
    let now = harness.state().session().time();
    // A drag of the disc moves the goal by the drag: 60 points left.
    let map = harness.state().views().arm.map.unwrap();
    let at = map.to_screen(path.position_at(now).into());
    harness.state_mut().set_playing(false);
    harness.run_steps(1);
    let before = harness.state().status().arm_view.follow_goal.unwrap();
    drag_by(&mut harness, at, egui::vec2(-6.0, 0.0));
    let after = harness.state().status().arm_view.follow_goal.unwrap();
    let moved = (after[0] - before[0]) * map.points_per_metre;
    assert!((moved + 60.0).abs() < 1.0, "{before:?} -> {after:?}");
    // Off: the reference before, from t = 0.
    harness
        .get_by_role_and_label(Role::CheckBox, "follow")
        .click();
    harness.run_steps(2);
    assert_eq!(harness.state().config().trajectory, trajectory);
    assert!(harness.state().config().path.is_none());
}

/// Every language draws the bar, the whole left panel (every section open) and every workbench
/// window with each glyph in a font (a missing glyph panics here: no box drawn in its place),
/// in the catalogue's words; the Display menu switches the language as a user does.
#[test]
fn every_language_draws_its_words_with_no_missing_glyph() {
    use fuzzyarm::app::Action;
    use fuzzyarm::app::lang::{self, Lang};
    use fuzzyarm::app::workbench::WINDOWS;
    for language in Lang::ALL {
        let mut harness = harness();
        harness.state_mut().set_playing(false);
        harness
            .ctx
            .set_missing_glyph_policy(egui::MissingGlyphPolicy::Panic);
        let ctx = harness.ctx.clone();
        harness.state_mut().apply(&ctx, Action::SetLang(language));
        harness.run_steps(2);
        assert_eq!(lang::current(), language);
        for key in [
            "controls-section-simulation",
            "controls-section-configuration",
            "controls-section-display",
            "controls-section-faithfulness",
        ] {
            harness.get_by_label(&lang::text(key)).click();
            harness.run_steps(2);
        }
        harness.get_by_label(&lang::text("controls-section-gains"));
        for row in WINDOWS {
            harness
                .state_mut()
                .apply(&ctx, Action::SetWindow(row.window, true));
            harness.run_steps(2);
        }
        harness.key_press(egui::Key::Questionmark);
        harness.run_steps(2);
    }
    // The menu, as a user chooses: Spanish by its own name, then English again.
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    harness.get_by_label("Display").click();
    harness.run_steps(2);
    for (from, to) in [("English", "Español"), ("Español", "English")] {
        harness
            .get_by_label_contains(&lang::text("controls-language"))
            .click();
        harness.run_steps(2);
        harness.get_by_label(to).click();
        harness.run_steps(2);
        assert_eq!(lang::current().endonym(), to, "from {from}");
    }
    harness.get_by_label("Display");
}

/// The arm view's keys, with the view in focus: `=` zooms in a step and `-` back out, L turns
/// (a planar arm's view pans right), and H held pushes the first run's tool to the right:
/// the push acts while held, is recorded into the configuration, and ends when let go.
#[test]
fn the_arm_view_zooms_turns_and_pushes_by_keys() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Image, "arm view")
        .focus();
    harness.run_steps(2);
    let view = |harness: &Harness<'static, FuzzyArmApp>| harness.state().status().arm_view;
    let before = view(&harness);
    harness.key_press(egui::Key::Equals);
    harness.run_steps(2);
    let zoomed = view(&harness).zoom;
    assert!((zoomed / before.zoom - 1.25).abs() < 1e-9, "{zoomed}");
    harness.key_press(egui::Key::Minus);
    harness.run_steps(2);
    assert!((view(&harness).zoom - before.zoom).abs() < 1e-9);
    harness.key_down(egui::Key::L);
    harness.run_steps(3);
    harness.key_up(egui::Key::L);
    harness.run_steps(2);
    assert!(view(&harness).centre[0] > before.centre[0], "L pans right");
    assert_eq!(view(&harness).centre[1], before.centre[1]);

    let push = |harness: &Harness<'static, FuzzyArmApp>| {
        serde_json::to_value(&harness.state().status().arm_view.push).unwrap()
    };
    harness.key_down(egui::Key::H);
    for _ in 0..20 {
        harness.state_mut().step_exact(1000);
        harness.run_steps(1);
    }
    let pushing = push(&harness);
    assert!(pushing["newtons"].as_f64().unwrap() > 1.0, "{pushing}");
    assert_eq!(pushing["link"], "link2", "the tool's link: {pushing}");
    harness.key_up(egui::Key::H);
    harness.run_steps(2);
    assert!(push(&harness).is_null(), "let go");
    let pushes = &harness.state().config().plant.pushes;
    assert!(!pushes.is_empty() && pushes.iter().all(|p| p.link == "link2"));
    // The pull was to the right on the screen: along +x for the planar arm.
    assert!(pushes.iter().any(|p| p.force[0] > 0.0), "{pushes:?}");
}

/// A focused plot scrubs by keys: Left a hundredth of the window back from the live time,
/// Right on again, Home to the window's start, End back to the live time.
#[test]
fn a_focused_plot_scrubs_by_keys() {
    let mut harness = harness();
    harness.state_mut().step_exact(20_000);
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let caption = fuzzyarm::plots::plot("error").unwrap().caption();
    harness.get_by_role_and_label(Role::Image, &caption).focus();
    harness.run_steps(2);
    let scrub = |harness: &Harness<'static, FuzzyArmApp>| harness.state().scrub();
    assert_eq!(scrub(&harness), None);
    let now = harness.state().session().time();
    harness.key_press(egui::Key::ArrowLeft);
    harness.run_steps(2);
    let first = scrub(&harness).expect("Left scrubs");
    // The scrolling window is 5 s wide (0 to 5 s until the runs pass 5 s): a step of 0.05 s
    // back from the time now.
    assert!((first - (now - 0.05)).abs() < 1e-9, "{first} from {now}");
    harness.key_press(egui::Key::ArrowLeft);
    harness.run_steps(2);
    let twice = scrub(&harness).unwrap();
    assert!((first - twice - 0.05).abs() < 1e-9, "{first} then {twice}");
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(2);
    assert!((scrub(&harness).unwrap() - first).abs() < 1e-9);
    harness.key_press(egui::Key::Home);
    harness.run_steps(2);
    assert_eq!(scrub(&harness), Some(0.0));
    harness.key_press(egui::Key::End);
    harness.run_steps(2);
    assert_eq!(scrub(&harness), None, "End: back to the live time");
}

/// The metrics table is a table to a screen reader: a header row (the controller, each metric,
/// the cost), then a row per run whose first cell, its row's header, names the controller.
#[test]
fn the_metrics_table_is_a_table_of_rows_and_cells() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let table = harness.get_by_role_and_label(Role::Table, "the metrics of each run");
    let node = table.accesskit_node();
    let rows: Vec<_> = node.children().filter(|n| n.role() == Role::Row).collect();
    let runs = harness.state().session().runs().len();
    assert_eq!(rows.len(), 1 + runs, "a header row and a row per run");
    let columns = fuzzyarm::metrics::METRICS.len() + 2;
    let text = |cell: &egui_kittest::kittest::AccessKitNode<'_>| {
        let mut said = String::new();
        for child in cell.children() {
            said.push_str(&child.label().or_else(|| child.value()).unwrap_or_default());
        }
        said
    };
    let header: Vec<_> = rows[0].children().collect();
    assert_eq!(header.len(), columns);
    assert!(header.iter().all(|c| c.role() == Role::ColumnHeader));
    assert_eq!(text(&header[0]), "controller");
    for (row, run) in rows[1..].iter().zip(harness.state().session().runs()) {
        let cells: Vec<_> = row.children().collect();
        assert_eq!(cells.len(), columns, "{}", run.kind);
        assert_eq!(cells[0].role(), Role::RowHeader);
        assert_eq!(text(&cells[0]), run.kind.label());
        assert!(cells[1..].iter().all(|c| c.role() == Role::Cell));
    }
}

/// The paper's claims are a table too: a header row of four, then one row per claim with the
/// claim as its row header and what is expected, measured and judged as its cells.
#[test]
fn the_claims_are_a_table_of_rows_and_cells() {
    let mut harness = harness();
    harness.state_mut().set_playing(false);
    harness.run_steps(2);
    let name = harness.state().config().name.clone();
    let claims = fuzzyarm::claims::claims_for(&name);
    assert!(
        !claims.is_empty(),
        "the app opens on a paper preset: {name}"
    );
    let table = harness.get_by_role_and_label(
        Role::Table,
        "the paper's claims beside the measured figures",
    );
    let node = table.accesskit_node();
    let rows: Vec<_> = node.children().filter(|n| n.role() == Role::Row).collect();
    assert_eq!(
        rows.len(),
        1 + claims.len(),
        "a header row and a row per claim"
    );
    let header: Vec<_> = rows[0].children().collect();
    assert_eq!(header.len(), 4);
    assert!(header.iter().all(|c| c.role() == Role::ColumnHeader));
    for (row, claim) in rows[1..].iter().zip(claims) {
        let cells: Vec<_> = row.children().collect();
        assert_eq!(cells.len(), 4, "{}", claim.id);
        assert_eq!(cells[0].role(), Role::RowHeader);
        let said = cells[0]
            .children()
            .next()
            .and_then(|c| c.label().or_else(|| c.value()))
            .unwrap_or_default();
        assert_eq!(said, claim.text);
        assert!(cells[1..].iter().all(|c| c.role() == Role::Cell));
    }
    // In Spanish, every claim is the catalogue's, not the core's English.
    let ctx = harness.ctx.clone();
    let spanish = fuzzyarm::app::lang::Lang::Es;
    (harness.state_mut()).apply(&ctx, fuzzyarm::app::Action::SetLang(spanish));
    harness.run_steps(2);
    let name = fuzzyarm::app::lang::text("views-claims-table");
    let table = harness.get_by_role_and_label(Role::Table, &name);
    let node = table.accesskit_node();
    let rows: Vec<_> = node.children().filter(|n| n.role() == Role::Row).collect();
    for (row, claim) in rows[1..].iter().zip(claims) {
        let header = row.children().next().and_then(|c| c.children().next());
        let said = header
            .and_then(|c| c.label().or_else(|| c.value()))
            .unwrap_or_default();
        let spanish = fuzzyarm::app::lang::text(&format!("claim-{}", claim.id));
        assert!(
            said == spanish && said != claim.text,
            "{}: {said}",
            claim.id
        );
    }
}

/// A text a user brings with a Chinese character the app's own cut lacks (鑫, in GB 2312 but in
/// no word of the app's) adds the common cut, and the character is drawn; an app whose texts
/// have none never adds it.
#[test]
fn a_chinese_character_the_app_s_words_lack_brings_the_common_font() {
    let font = egui::FontId::proportional(14.0);
    let has = |harness: &Harness<'_, FuzzyArmApp>, c: char| {
        harness.ctx.fonts_mut(|fonts| fonts.has_glyph(&font, c))
    };
    let common = |harness: &Harness<'_, FuzzyArmApp>| {
        let status: serde_json::Value =
            serde_json::from_str(&harness.state().status_json()).unwrap();
        status["font_common"].clone()
    };
    let mut plain = harness();
    plain.run_steps(60);
    assert_eq!(common(&plain), serde_json::json!("absent"));
    assert!(!has(&plain, '鑫'));
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    config.name = "鑫的演示".into();
    let mut harness = harness_on(config);
    harness.run_steps(60);
    assert!(common(&harness)["installed"]["bytes"].as_u64() > Some(2_000_000));
    assert!(has(&harness, '鑫') && has(&harness, '演'));
}

/// The native app's sound: switched on in Display, it sounds on the machine's output device,
/// or says why it cannot (a machine with no sound card, as CI's), and the app goes on; off
/// again, it is silent and forgets the reason.
#[test]
fn the_sound_switched_on_plays_or_says_why_not() {
    let mut harness = harness();
    harness.run_steps(2);
    harness.get_by_label("Display").click();
    harness.run_steps(2);
    let sound = |harness: &Harness<'_, FuzzyArmApp>| {
        let status: serde_json::Value =
            serde_json::from_str(&harness.state().status_json()).unwrap();
        status["sound"].clone()
    };
    assert_eq!(
        sound(&harness),
        serde_json::json!({"on": false, "playing": false, "refused": null})
    );
    // Silent on a developer's speakers: the note plays at volume 0.
    let ctx = harness.ctx.clone();
    let quiet = fuzzyarm::app::io::sound::SoundSettings {
        volume: 0.0,
        ..Default::default()
    };
    (harness.state_mut()).apply(&ctx, fuzzyarm::app::Action::SetSound(quiet));
    harness.get_by_label("hear the tracking error").click();
    harness.run_steps(10);
    let on = sound(&harness);
    assert_eq!(on["on"], true);
    match on["refused"].as_str() {
        Some(reason) => {
            assert_eq!(on["playing"], false);
            harness.get_by_label(&format!("no sound: {reason}"));
        }
        None => assert_eq!(on["playing"], true, "{on}"),
    }
    assert!(harness.state().session().runs()[0].simulation.time() > 0.1);
    harness.get_by_label("hear the tracking error").click();
    harness.run_steps(2);
    assert_eq!(
        sound(&harness),
        serde_json::json!({"on": false, "playing": false, "refused": null})
    );
}

/// The sliders beyond the gains take Page Up/Down and Home/End too: the speed (a log rail of
/// ten Page Up presses from end to end) and the plots' window.
#[test]
fn the_speed_and_the_window_take_page_and_end_keys() {
    let mut harness = harness();
    harness.run_steps(2);
    slider(&harness, "speed").focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::End);
    harness.run_steps(2);
    assert_eq!(harness.state().speed(), 10.0);
    harness.key_press(egui::Key::Home);
    harness.run_steps(2);
    assert_eq!(harness.state().speed(), 0.1);
    // From 0.1x, one tenth of the log rail up: 0.1 x 100^(1/10) = 0.158x.
    harness.key_press(egui::Key::PageUp);
    harness.run_steps(2);
    let speed = harness.state().speed();
    assert!((speed - 0.1 * 100f64.powf(0.1)).abs() < 1e-3, "{speed}");
    slider(&harness, "window").focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::End);
    harness.run_steps(2);
    assert_eq!(
        slider(&harness, "window").accesskit_node().numeric_value(),
        Some(20.0)
    );
}

/// A log of `preset` recorded under the proposed law with a 2 kg payload and viscous friction
/// the preset lacks, with a real arm's sensor noise, as a CSV.
fn recorded_log(preset: &str, horizon: f64) -> String {
    let mut truth = fuzzyarm::presets::load(preset).unwrap();
    truth.simulation.horizon = horizon;
    truth.plant.payload_mass = 2.0;
    truth.plant.friction.viscous = 2.0;
    let run = fuzzyarm::sim::run(&truth, ControllerKind::Proposed).unwrap();
    let names = truth.arm.model().unwrap().joint_names();
    let noise = fuzzyarm::log::SensorNoise::TYPICAL;
    let log = fuzzyarm::log::JointLog::recorded(&run.recorder, &names, noise, 3);
    let mut text = Vec::new();
    log.write_csv(&mut text).unwrap();
    String::from_utf8(text).unwrap()
}

/// A dropped log opens its window with the fitted friction as a table; "Use as plant" makes the
/// plant the log's, and a log that does not read is refused in the window, changing nothing.
#[test]
fn a_dropped_log_is_fitted_and_used_as_the_plant() {
    let mut harness = harness_on(fuzzyarm::presets::load("ur5").unwrap());
    harness.run_steps(2);
    drop_file(&mut harness, "ur5-log.csv", recorded_log("ur5", 4.0));
    harness.run_steps(2);
    assert!(harness.state().workbench().log.open);
    let fit = harness.state().workbench().log.fitted().cloned().unwrap();
    assert_eq!(fit.joints.len(), 6);
    let payload = fit.payload.unwrap();
    // Four standard errors of 4 s in some 25 blocks (log::fit_friction): Student's t with 24
    // degrees misses 1 in 2,000.
    assert!(
        (payload.mass - 2.0).abs() < 4.0 * payload.mass_se,
        "{payload:?}"
    );
    harness.get_by_label("friction fitted to the log");
    harness.get_by_label_contains("ur5-log.csv: CSV log, 6 joints");
    harness.get_by_label("shoulder_pan_joint");
    let before = harness.state().config().clone();
    harness.get_by_label("Use as plant").click();
    harness.run_steps(2);
    let plant = &harness.state().config().plant;
    assert_eq!(plant.payload_mass, payload.mass.max(0.0));
    assert_eq!(plant.friction.joints.len(), 6);
    assert_eq!((plant.friction.coulomb, plant.friction.viscous), (0.0, 0.0));
    assert_eq!(harness.state().config().control, before.control);
    harness.get_by_label_contains("plus each joint's own friction (a log's fit): Coulomb 7.");
    // A log too short to fit is refused in the window; the plant stays the log's.
    let plant = plant.clone();
    let bad: String = "t,q1,tau1\n0,1.2,1\n".into();
    drop_file(&mut harness, "short.csv", bad);
    harness.run_steps(2);
    harness.get_by_label_contains("short.csv is not read: 1 samples; a log needs at least 10");
    assert_eq!(harness.state().config().plant, plant);
    assert!(harness.state().workbench().log.fitted().is_none());
    // A run as MCAP (sensor_msgs/JointState), dropped, reads and fits by the arm's names.
    let mut ur5 = fuzzyarm::presets::load("ur5").unwrap();
    ur5.simulation.horizon = 4.0;
    let run = fuzzyarm::sim::run(&ur5, ControllerKind::Proposed).unwrap();
    let names = ur5.arm.model().unwrap().joint_names();
    let mut file = std::io::Cursor::new(Vec::new());
    let runs = [fuzzyarm::log::McapRun {
        topic: "proposed",
        recorder: &run.recorder,
    }];
    fuzzyarm::log::write_mcap(&mut file, &runs, &names, &ur5.to_json()).unwrap();
    drop_bytes(&mut harness, "ur5.mcap", file.into_inner());
    harness.run_steps(2);
    harness.get_by_label_contains("ur5.mcap: MCAP log, 6 joints, 4000 samples");
    harness.get_by_label_contains("joints paired by name");
    assert!(harness.state().workbench().log.fitted().is_some());
}

/// The recorded-log window over the lab: a `paper-friction` log's fitted friction, and its
/// residual against the proposed law's observer replayed on it.
#[test]
fn snapshot_of_a_recorded_log() {
    let Some(mut harness) = smooth_wgpu_harness() else {
        return;
    };
    drop_file(
        &mut harness,
        "paper-log.csv",
        recorded_log("paper-friction", 6.0),
    );
    harness.run_steps(4);
    assert!(harness.state().workbench().log.fitted().is_some());
    snapshot_without_readout(&mut harness, "recorded_log");
}
