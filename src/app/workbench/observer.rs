//! The observer window: what a run's fuzzy observer is doing, live or at the scrubbed time.
//! Per joint: the membership functions of its two inputs with the inputs' values and the
//! activations; the learned weights as an m x m map over the rule grid; d_hat split into its
//! strongest rules. The conventional observer's m^(2n) weights per joint are too many for a
//! grid: their distribution instead. Below, V(t) and 1/2 s' M s.

use crate::app::lang::{names, tr};
use crate::control::ControllerKind;
use crate::control::observer::{FuzzyObserver, ObserverInputs, Structure};
use crate::format::short_number;
use crate::session::{Run, SNAPSHOT_SECONDS, Session};
use crate::sim::{ScalarSignal, Signal};
use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// Rules listed in d_hat's split.
const STRONGEST: usize = 3;
/// Bins of the conventional observer's weight histogram.
const HISTOGRAM_BINS: usize = 24;
const MEMBERSHIP_SIZE: egui::Vec2 = egui::vec2(170.0, 64.0);
const WEIGHT_CELL: f32 = 14.0;

/// The window (or an embedded page's panel): which law's observer it shows.
pub struct ObserverView {
    pub open: bool,
    pub kind: ControllerKind,
}

impl Default for ObserverView {
    fn default() -> Self {
        Self {
            open: false,
            kind: ControllerKind::Proposed,
        }
    }
}

impl ObserverView {
    /// The contents: the chosen law's observer, live or at the scrubbed time `scrub`.
    pub fn show(&mut self, ui: &mut egui::Ui, session: &Session, scrub: Option<f64>) {
        let runs: Vec<&Run> = session
            .runs()
            .iter()
            .filter(|r| r.simulation.controller().observer().is_some())
            .collect();
        if runs.is_empty() {
            ui.label(tr!("workbench-observer-none"));
            return;
        }
        if !runs.iter().any(|r| r.kind == self.kind) {
            self.kind = runs[0].kind;
        }
        ui.horizontal(|ui| {
            for run in &runs {
                ui.selectable_value(&mut self.kind, run.kind, names::controller(run.kind));
            }
        });
        let Some(run) = runs.iter().find(|r| r.kind == self.kind) else {
            return;
        };
        observer_ui(ui, run, scrub);
    }
}

/// Input names of the grids, first and second.
fn input_names(inputs: ObserverInputs) -> [&'static str; 2] {
    match inputs {
        ObserverInputs::ErrorAndSliding => ["e, rad", "s, rad/s"],
        ObserverInputs::PositionAndVelocity => ["q, rad", "q', rad/s"],
    }
}

/// One run's observer, live or at the snapshot at or before `scrub`.
fn observer_ui(ui: &mut egui::Ui, run: &Run, scrub: Option<f64>) {
    // Live, or the snapshot at the scrubbed time (its weights and its last inputs agree).
    let (observer, when) = match scrub {
        Some(t) => match run.controller_at(t) {
            Some((at, controller)) => (
                controller.observer(),
                tr!(
                    "workbench-observer-at-snapshot",
                    at = format!("{at:.2}"),
                    scrubbed = format!("{t:.3}"),
                    every = format!("{SNAPSHOT_SECONDS}")
                ),
            ),
            None => (None, String::new()),
        },
        None => (
            run.simulation.controller().observer(),
            tr!(
                "workbench-observer-live",
                time = format!("{:.3}", run.simulation.time())
            ),
        ),
    };
    let Some(observer) = observer else {
        ui.weak(tr!("workbench-observer-no-state"));
        return;
    };
    ui.weak(tr!(
        "workbench-observer-summary",
        when = when,
        rules = observer.rules(),
        beta = short_number(observer.beta()),
        norm = format!("{:.3}", observer.weight_norm())
    ));
    for joint in 0..observer.joints() {
        ui.separator();
        ui.label(egui::RichText::new(tr!("workbench-observer-joint", joint = joint + 1)).strong());
        match observer.structure() {
            Structure::PerJoint => per_joint_ui(ui, observer, joint),
            Structure::Conventional => conventional_ui(ui, observer, joint),
        }
    }
    ui.separator();
    energy_plot_ui(ui, run, scrub);
}

fn per_joint_ui(ui: &mut egui::Ui, observer: &FuzzyObserver, joint: usize) {
    let m = observer.memberships();
    let phi = observer.joint_activations(joint).unwrap_or_default();
    let weights = observer.joint_weights(joint);
    let inputs = observer.last_inputs(joint);
    let names = input_names(observer.inputs());
    ui.horizontal_top(|ui| {
        ui.vertical(|ui| {
            for (k, grid) in observer.grids().iter().enumerate() {
                membership_ui(ui, grid, inputs[k], names[k]);
            }
        });
        // The rule grid: rows the first input's memberships, columns the second's.
        let active = phi
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, _)| k);
        weights_ui(ui, weights, m, active, names);
        ui.vertical(|ui| {
            let mut contributions: Vec<(usize, f64)> = weights
                .iter()
                .zip(&phi)
                .map(|(w, p)| w * p)
                .enumerate()
                .collect();
            let estimate: f64 = contributions.iter().map(|c| c.1).sum();
            contributions.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
            ui.label(format!("d_hat = sum w_k phi_k = {estimate:.3} N m"));
            let mut shown = 0.0;
            for &(k, c) in contributions.iter().take(STRONGEST) {
                shown += c;
                ui.monospace(tr!(
                    "workbench-observer-rule",
                    row = k / m + 1,
                    column = k % m + 1,
                    contribution = format!("{c:+.3}"),
                    weight = format!("{:+.2}", weights[k]),
                    activation = format!("{:.3}", phi[k])
                ));
            }
            ui.weak(tr!(
                "workbench-observer-strongest",
                strongest = STRONGEST,
                shown = format!("{shown:.3}"),
                others = phi.len().saturating_sub(STRONGEST),
                rest = format!("{:.3}", estimate - shown)
            ));
        });
    });
}

/// One input's membership functions over its span, the input's value and the activations.
fn membership_ui(ui: &mut egui::Ui, grid: &crate::fuzzy::MembershipGrid, input: f64, name: &str) {
    let (rect, _) = ui.allocate_exact_size(MEMBERSHIP_SIZE, egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let m = grid.count();
    let spacing = grid.centre(1) - grid.centre(0);
    let (low, high) = (grid.centre(0) - spacing, grid.centre(m - 1) + spacing);
    let plot = rect.shrink2(egui::vec2(2.0, 12.0));
    let x_of = |x: f64| plot.min.x + ((x - low) / (high - low)) as f32 * plot.width();
    let y_of = |mu: f64| plot.max.y - mu as f32 * plot.height();
    let text = ui.visuals().text_color();
    let faint = ui.visuals().weak_text_color();
    let mut mu = [0.0; crate::fuzzy::MAX_MEMBERSHIPS];
    let samples = 60;
    for k in 0..m {
        let points: Vec<egui::Pos2> = (0..=samples)
            .map(|j| {
                let x = low + (high - low) * j as f64 / samples as f64;
                grid.normalized(x, &mut mu);
                egui::pos2(x_of(x), y_of(mu[k]))
            })
            .collect();
        painter.add(egui::Shape::line(points, egui::Stroke::new(1.0, faint)));
    }
    let clamped = input.clamp(low, high);
    grid.normalized(input, &mut mu);
    let x = x_of(clamped);
    painter.line_segment(
        [egui::pos2(x, plot.min.y), egui::pos2(x, plot.max.y)],
        egui::Stroke::new(1.5, text),
    );
    for &value in &mu[..m] {
        if value > 0.01 {
            painter.circle_filled(egui::pos2(x, y_of(value)), 3.0, text);
        }
    }
    let outside = if input == clamped {
        String::new()
    } else {
        tr!("workbench-observer-beyond-span")
    };
    painter.text(
        rect.left_top(),
        egui::Align2::LEFT_TOP,
        format!("{name} = {input:.4}{outside}"),
        egui::FontId::proportional(10.0),
        text,
    );
}

/// A signed weight's colour: red positive, blue negative, its strength against `scale`.
fn weight_colour(w: f64, scale: f64) -> egui::Color32 {
    let t = if scale > 0.0 {
        (w.abs() / scale).min(1.0) as f32
    } else {
        0.0
    };
    let base = if w >= 0.0 {
        egui::Color32::from_rgb(215, 60, 50)
    } else {
        egui::Color32::from_rgb(50, 110, 215)
    };
    egui::Color32::from_gray(128).lerp_to_gamma(base, t)
}

/// The m x m weights, the most active rule outlined.
fn weights_ui(
    ui: &mut egui::Ui,
    weights: &[f64],
    m: usize,
    active: Option<usize>,
    names: [&str; 2],
) {
    let size = egui::vec2(m as f32 * WEIGHT_CELL + 30.0, m as f32 * WEIGHT_CELL + 30.0);
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let scale = weights.iter().fold(0.0f64, |a, w| a.max(w.abs()));
    let origin = rect.min + egui::vec2(16.0, 14.0);
    let cell = |k: usize| {
        egui::Rect::from_min_size(
            origin + egui::vec2((k % m) as f32 * WEIGHT_CELL, (k / m) as f32 * WEIGHT_CELL),
            egui::vec2(WEIGHT_CELL - 1.0, WEIGHT_CELL - 1.0),
        )
    };
    for (k, &w) in weights.iter().enumerate().take(m * m) {
        painter.rect_filled(cell(k), 0.0, weight_colour(w, scale));
    }
    let text = ui.visuals().text_color();
    if let Some(k) = active {
        painter.rect_stroke(
            cell(k),
            0.0,
            egui::Stroke::new(2.0, text),
            egui::StrokeKind::Outside,
        );
    }
    let font = egui::FontId::proportional(10.0);
    painter.text(
        rect.left_top() + egui::vec2(16.0, 0.0),
        egui::Align2::LEFT_TOP,
        tr!(
            "workbench-observer-weights-columns",
            input = names[1].split(',').next().unwrap_or("")
        ),
        font.clone(),
        text,
    );
    painter.text(
        rect.left_top() + egui::vec2(0.0, 14.0),
        egui::Align2::LEFT_TOP,
        names[0].split(',').next().unwrap_or(""),
        font,
        text,
    );
    response.on_hover_text(tr!(
        "workbench-observer-weights-hover",
        rules = m * m,
        strongest = format!("{scale:.3}")
    ));
}

fn conventional_ui(ui: &mut egui::Ui, observer: &FuzzyObserver, joint: usize) {
    let weights = observer.joint_weights(joint);
    let (low, high) = weights
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &w| {
            (lo.min(w), hi.max(w))
        });
    let width = (high - low).max(1e-12);
    let mut counts = [0usize; HISTOGRAM_BINS];
    for &w in weights {
        let bin = (((w - low) / width) * HISTOGRAM_BINS as f64) as usize;
        counts[bin.min(HISTOGRAM_BINS - 1)] += 1;
    }
    ui.label(tr!(
        "workbench-observer-conventional",
        count = weights.len(),
        low = format!("{low:.3}"),
        high = format!("{high:.3}")
    ));
    let (rect, _) = ui.allocate_exact_size(egui::vec2(360.0, 60.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let most = counts.iter().copied().max().unwrap_or(1).max(1) as f32;
    let bar = rect.width() / HISTOGRAM_BINS as f32;
    for (k, &count) in counts.iter().enumerate() {
        let height = rect.height() * count as f32 / most;
        let centre = low + width * (k as f64 + 0.5) / HISTOGRAM_BINS as f64;
        painter.rect_filled(
            egui::Rect::from_min_max(
                egui::pos2(rect.min.x + k as f32 * bar, rect.max.y - height),
                egui::pos2(rect.min.x + (k + 1) as f32 * bar - 1.0, rect.max.y),
            ),
            0.0,
            weight_colour(centre, low.abs().max(high.abs())),
        );
    }
}

/// V(t) and 1/2 s' M s of the run, with the scrubbed time marked.
fn energy_plot_ui(ui: &mut egui::Ui, run: &Run, scrub: Option<f64>) {
    let recorder = run.simulation.recorder();
    let times: Vec<f64> = recorder.values(Signal::Time).collect();
    let line = |signal: ScalarSignal| -> PlotPoints<'static> {
        let values: Vec<f64> = recorder.values(Signal::Scalar(signal)).collect();
        // At most about 600 points: every k-th sample.
        let every = (times.len() / 600).max(1);
        times
            .iter()
            .zip(&values)
            .step_by(every)
            .map(|(&t, &v)| [t, v])
            .collect::<Vec<_>>()
            .into()
    };
    ui.label(egui::RichText::new(tr!("workbench-observer-energy")).small());
    Plot::new("observer energy")
        .height(110.0)
        .legend(Legend::default())
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            plot_ui.line(Line::new("V(t)", line(ScalarSignal::Lyapunov)));
            plot_ui.line(Line::new("1/2 s'M s", line(ScalarSignal::TrackingEnergy)));
            plot_ui.line(
                Line::new("1/2 s'M0 s", line(ScalarSignal::NominalTrackingEnergy))
                    .style(egui_plot::LineStyle::Dashed { length: 6.0 }),
            );
            if let Some(t) = scrub {
                plot_ui.vline(egui_plot::VLine::new(tr!("workbench-observer-scrubbed"), t));
            }
        });
}
