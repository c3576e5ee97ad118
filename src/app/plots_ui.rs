//! Linked time plots: position error, velocity error, torque, estimated vs true disturbance.
//! Every series is decimated to the plot's width (min and max per pixel column), so the full
//! history of every controller at 1 kHz stays cheap to draw.

use super::controller_color;
use super::session::Session;
use crate::sim::Signal;
use eframe::egui;
use egui_plot::{Line, LineStyle, Plot, PlotPoints};

/// Which part of the history the plots show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlotWindow {
    /// The last `seconds` of simulated time.
    Scrolling { seconds: f64 },
    /// Everything kept (bounded by the recorder's capacity).
    FullHistory,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PlotSettings {
    pub window: PlotWindow,
    /// Which joints are drawn.
    pub joints: [bool; crate::linalg::MAX_JOINTS],
}

impl Default for PlotSettings {
    fn default() -> Self {
        Self {
            window: PlotWindow::Scrolling { seconds: 5.0 },
            joints: [true; crate::linalg::MAX_JOINTS],
        }
    }
}

/// Min/max decimation of `(x, y)` samples (x increasing) over `[x0, x1]` into at most two points
/// per column, each column's extremes kept in time order, appended to `out`.
pub fn decimate(
    samples: impl Iterator<Item = (f64, f64)>,
    x0: f64,
    x1: f64,
    columns: usize,
    out: &mut Vec<[f64; 2]>,
) {
    let columns = columns.max(1);
    let scale = columns as f64 / (x1 - x0).max(f64::MIN_POSITIVE);
    let mut current: Option<(usize, [f64; 2], [f64; 2])> = None;
    let flush = |bucket: (usize, [f64; 2], [f64; 2]), out: &mut Vec<[f64; 2]>| {
        let (_, low, high) = bucket;
        let (first, second) = if low[0] <= high[0] {
            (low, high)
        } else {
            (high, low)
        };
        out.push(first);
        if second != first {
            out.push(second);
        }
    };
    for (x, y) in samples {
        if x < x0 || x > x1 || !y.is_finite() {
            continue;
        }
        let column = ((x - x0) * scale) as usize;
        match &mut current {
            Some((c, low, high)) if *c == column => {
                if y < low[1] {
                    *low = [x, y];
                }
                if y > high[1] {
                    *high = [x, y];
                }
            }
            _ => {
                if let Some(bucket) = current.take() {
                    flush(bucket, out);
                }
                current = Some((column, [x, y], [x, y]));
            }
        }
    }
    if let Some(bucket) = current {
        flush(bucket, out);
    }
}

/// The plotted quantity: a recorder signal group (index into JOINT_SIGNALS).
struct Quantity {
    title: &'static str,
    unit: &'static str,
    group: usize,
}

const QUANTITIES: [Quantity; 3] = [
    Quantity {
        title: "position error e",
        unit: "rad",
        group: 2,
    },
    Quantity {
        title: "velocity error e'",
        unit: "rad/s",
        group: 3,
    },
    Quantity {
        title: "torque tau",
        unit: "N m",
        group: 5,
    },
];
const TRUE_DISTURBANCE: usize = 6;
const ESTIMATE: usize = 7;

fn joint_style(joint: usize) -> LineStyle {
    match joint {
        0 => LineStyle::Solid,
        1 => LineStyle::Dashed { length: 8.0 },
        _ => LineStyle::Dotted { spacing: 5.0 },
    }
}

/// The x range shown, from the session's recorded span.
fn x_range(session: &Session, window: PlotWindow) -> (f64, f64) {
    let now = session.time();
    let oldest = session
        .runs()
        .iter()
        .filter_map(|r| r.simulation.recorder().values(Signal::Time).next())
        .reduce(f64::min)
        .unwrap_or(0.0);
    match window {
        PlotWindow::Scrolling { seconds } => (now.max(seconds) - seconds, now.max(seconds)),
        PlotWindow::FullHistory => (oldest, now.max(oldest + 1e-3)),
    }
}

pub fn plots_ui(ui: &mut egui::Ui, session: &Session, settings: &mut PlotSettings) {
    let joints = session.config().dof();
    ui.horizontal(|ui| {
        let scrolling = matches!(settings.window, PlotWindow::Scrolling { .. });
        if ui.selectable_label(scrolling, "scrolling").clicked() && !scrolling {
            settings.window = PlotWindow::Scrolling { seconds: 5.0 };
        }
        if let PlotWindow::Scrolling { seconds } = &mut settings.window {
            ui.add(
                egui::Slider::new(seconds, 0.5..=20.0)
                    .logarithmic(true)
                    .suffix(" s")
                    .text("window"),
            );
        }
        if ui.selectable_label(!scrolling, "full history").clicked() {
            settings.window = PlotWindow::FullHistory;
        }
        ui.separator();
        for run in session.runs() {
            ui.colored_label(controller_color(run.kind), run.kind.name());
        }
        ui.separator();
        for (joint, shown) in settings.joints.iter_mut().enumerate().take(joints) {
            let style = match joint {
                0 => "solid",
                1 => "dashed",
                _ => "dotted",
            };
            ui.checkbox(shown, format!("joint {} ({style})", joint + 1));
        }
    });
    let (x0, x1) = x_range(session, settings.window);
    let height = ((ui.available_height() - 8.0) / 4.0 - 6.0).max(60.0);
    let columns = (ui.available_width() * ui.ctx().pixels_per_point()) as usize;
    let link = egui::Id::unique("fuzzyarm linked plots");
    let mut buffer = Vec::new();
    let mut series =
        |run: &super::session::Run, group: usize, joint: usize| -> PlotPoints<'static> {
            buffer.clear();
            let recorder = run.simulation.recorder();
            decimate(
                recorder
                    .values(Signal::Time)
                    .zip(recorder.values(Signal::Joint(group, joint))),
                x0,
                x1,
                columns,
                &mut buffer,
            );
            PlotPoints::from(buffer.clone())
        };
    let plot = |ui: &mut egui::Ui,
                id: &str,
                title: String,
                lines: &mut dyn FnMut(&mut egui_plot::PlotUi<'_>)| {
        ui.label(egui::RichText::new(title).small().strong());
        Plot::new(id)
            .height(height)
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .allow_scroll(false)
            .show(ui, |plot_ui| {
                plot_ui.set_plot_bounds_x(x0..=x1);
                plot_ui.set_auto_bounds([false, true]);
                lines(plot_ui);
            });
    };
    for quantity in QUANTITIES {
        plot(
            ui,
            quantity.title,
            format!("{} ({})", quantity.title, quantity.unit),
            &mut |plot_ui| {
                for run in session.runs() {
                    for joint in (0..joints).filter(|&j| settings.joints[j]) {
                        plot_ui.line(
                            Line::new(
                                format!("{} j{}", run.kind.name(), joint + 1),
                                series(run, quantity.group, joint),
                            )
                            .color(controller_color(run.kind))
                            .style(joint_style(joint)),
                        );
                    }
                }
            },
        );
    }
    plot(
        ui,
        "disturbance",
        "disturbance: estimate d_hat (bright) vs true d (faint), N m".into(),
        &mut |plot_ui| {
            for run in session.runs().iter().filter(|r| r.kind.has_observer()) {
                for joint in (0..joints).filter(|&j| settings.joints[j]) {
                    let color = controller_color(run.kind);
                    plot_ui.line(
                        Line::new(
                            format!("{} d j{}", run.kind.name(), joint + 1),
                            series(run, TRUE_DISTURBANCE, joint),
                        )
                        .color(color.gamma_multiply(0.35))
                        .width(3.0)
                        .style(joint_style(joint)),
                    );
                    plot_ui.line(
                        Line::new(
                            format!("{} d_hat j{}", run.kind.name(), joint + 1),
                            series(run, ESTIMATE, joint),
                        )
                        .color(color)
                        .style(joint_style(joint)),
                    );
                }
            }
        },
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_bounds_the_point_count() {
        // 10 000 samples of a fast oscillation into 100 columns.
        let samples: Vec<(f64, f64)> = (0..10_000)
            .map(|i| {
                let x = i as f64 * 1e-3;
                (x, (x * 300.0).sin() + if i == 5_000 { 10.0 } else { 0.0 })
            })
            .collect();
        let mut out = Vec::new();
        decimate(samples.iter().copied(), 0.0, 10.0, 100, &mut out);
        assert!(out.len() <= 202, "{} points", out.len());
        let max = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!((max - 10.0).abs() < 1.0 + 1e-9, "the spike survives: {max}");
        assert!(
            out.windows(2).all(|w| w[0][0] <= w[1][0]),
            "time order kept"
        );
    }

    #[test]
    fn decimation_skips_samples_outside_the_range_and_non_finite_ones() {
        let mut out = Vec::new();
        decimate(
            [(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (5.0, 4.0)].into_iter(),
            0.5,
            3.0,
            10,
            &mut out,
        );
        assert_eq!(out, vec![[2.0, 3.0]]);
    }
}
