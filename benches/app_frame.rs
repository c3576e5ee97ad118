//! The app's CPU time per frame (GPU excluded): four controllers running at 1x on
//! `paper-friction` with the full 10 s of history plotted, driven through an egui_kittest
//! harness without a renderer. Each iteration is one frame of 1/60 s: stepping the simulations,
//! the UI pass, plot decimation, and kittest's own accessibility bookkeeping (so this is an
//! upper bound of what eframe's frame costs). After it, what the GPU is given: the last
//! frame's shapes tessellated, with the triangles inside the plots counted apart, for the five
//! controllers of the page at 1400x900 and 1920x1080. `cargo bench --bench app_frame`; figures
//! in docs/performance.md.

#![allow(
    clippy::unwrap_used,
    reason = "a benchmark whose setup fails must stop"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use egui_kittest::Harness;
use fuzzyarm::app::FuzzyArmApp;
use fuzzyarm::control::ControllerKind;
use std::time::Duration;

/// The app on `config` (a paper-friction variant), paused, at `size` points and 60 frames/s.
fn paused_harness(
    config: fuzzyarm::Config,
    size: eframe::egui::Vec2,
) -> Harness<'static, FuzzyArmApp> {
    Harness::builder()
        .with_size(size)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_| {
            let mut app = FuzzyArmApp::with_config(config, "paper-friction").unwrap();
            app.set_playing(false);
            app
        })
}

fn frame(c: &mut Criterion) {
    let mut config = fuzzyarm::presets::load("paper-friction").unwrap();
    config.controllers = vec![
        ControllerKind::Pd,
        ControllerKind::Smc,
        ControllerKind::L2,
        ControllerKind::Proposed,
    ];
    let mut harness = paused_harness(config, eframe::egui::vec2(1400.0, 900.0));
    // 10 s of history first, then play at 1x.
    harness.state_mut().step_exact(100_000);
    harness.state_mut().show_full_history();
    harness.state_mut().set_playing(true);
    harness.run_steps(120);
    let mut group = c.benchmark_group("app frame");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(6));
    group.bench_function("4 controllers, 1x, full 10 s history", |b| {
        b.iter(|| harness.step())
    });
    group.finish();
    let app = &harness.state().profile().app;
    let (median, max) = (app.median(), app.max());
    println!(
        "app's own readout (logic + ui, last 60 frames): median {median:.2} ms, max {max:.2} ms; simulated t = {:.2} s",
        harness.state().session().time()
    );
}

/// Tessellates the harness's last frame as eframe would: (vertices, triangles, triangles
/// inside the plots, ms).
fn tessellation(harness: &Harness<'_, FuzzyArmApp>) -> (usize, usize, usize, f64) {
    let output = harness.output();
    let started = std::time::Instant::now();
    let primitives = harness
        .ctx
        .tessellate(output.shapes.clone(), output.pixels_per_point);
    let milliseconds = started.elapsed().as_secs_f64() * 1000.0;
    let plots: Vec<eframe::egui::Rect> = harness
        .state()
        .rects()
        .under("plot:")
        .map(|(_, rect)| rect)
        .collect();
    let (mut vertices, mut triangles, mut in_plots) = (0, 0, 0);
    for primitive in &primitives {
        if let eframe::epaint::Primitive::Mesh(mesh) = &primitive.primitive {
            vertices += mesh.vertices.len();
            triangles += mesh.indices.len() / 3;
            if plots
                .iter()
                .any(|plot| plot.expand(1.0).contains_rect(primitive.clip_rect))
            {
                in_plots += mesh.indices.len() / 3;
            }
        }
    }
    (vertices, triangles, in_plots, milliseconds)
}

/// The page's default state: five controllers at 1x on `paper-friction`, 3 s in.
fn what_the_gpu_gets(_: &mut Criterion) {
    for (width, height) in [(1400.0, 900.0), (1920.0, 1080.0)] {
        let config = fuzzyarm::presets::load("paper-friction").unwrap();
        let mut harness = paused_harness(config, eframe::egui::vec2(width, height));
        harness.state_mut().step_exact(30_000);
        harness.run_steps(3);
        let (vertices, triangles, in_plots, milliseconds) = tessellation(&harness);
        println!(
            "{width}x{height}, five controllers at t = 3 s: {vertices} vertices, {triangles} triangles ({in_plots} in the plots), tessellated in {milliseconds:.2} ms"
        );
    }
}

criterion_group!(benches, frame, what_the_gpu_gets);
criterion_main!(benches);
