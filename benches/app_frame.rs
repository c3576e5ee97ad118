//! The app's CPU time per frame (GPU excluded): four controllers running at 1x on
//! `paper-friction` with the full 10 s of history plotted, driven through an egui_kittest
//! harness without a renderer. Each iteration is one frame of 1/60 s: stepping the simulations,
//! the UI pass, plot decimation, and kittest's own accessibility bookkeeping (so this is an
//! upper bound of what eframe's frame costs). `cargo bench --bench app_frame`; figures in README.

#![allow(
    clippy::unwrap_used,
    reason = "a benchmark whose setup fails must stop"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use egui_kittest::Harness;
use fuzzyarm::app::FuzzyArmApp;
use fuzzyarm::control::ControllerKind;
use std::time::Duration;

fn frame(c: &mut Criterion) {
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    config.controllers = vec![
        ControllerKind::Pd,
        ControllerKind::Smc,
        ControllerKind::L2,
        ControllerKind::Proposed,
    ];
    let mut harness = Harness::builder()
        .with_size(eframe::egui::vec2(1400.0, 900.0))
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_| {
            let mut app = FuzzyArmApp::with_config(config, "paper-friction").unwrap();
            app.playing = false;
            app
        });
    // 10 s of history first, then play at 1x.
    harness.state_mut().step_exact(100_000);
    harness.state_mut().show_full_history();
    harness.state_mut().playing = true;
    harness.run_steps(120);
    let mut group = c.benchmark_group("app frame");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(6));
    group.bench_function("4 controllers, 1x, full 10 s history", |b| {
        b.iter(|| harness.step())
    });
    group.finish();
    let (median, max) = harness.state().clock.frame_ms();
    println!(
        "app's own readout (logic + ui, last 120 frames): median {median:.2} ms, max {max:.2} ms; simulated t = {:.2} s",
        harness.state().session().time()
    );
}

criterion_group!(benches, frame);
criterion_main!(benches);
