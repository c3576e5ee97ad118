//! Linked time plots: position error, velocity error, torque, estimated vs true disturbance.
//! Every series is decimated to the plot's width (min and max per pixel column), so the full
//! history of every controller at 1 kHz stays cheap to draw, and then simplified to the points
//! that change the drawn line by more than [`SIMPLIFY_TOLERANCE_PIXELS`]: a smooth curve needs
//! a few dozen, and every point costs two triangles, which a software renderer pays per frame.

use super::controller_color;
use crate::session::Session;
use crate::sim::{JointSignal, ScalarSignal, Signal};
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
    /// Where each plot was drawn last frame, by title (published to the web page for tests).
    pub drawn: Vec<(&'static str, egui::Rect)>,
    /// Each plot with its title above it, by title: an exported plot's picture.
    pub pictured: Vec<(&'static str, egui::Rect)>,
    /// Each plot's vertical scale last frame, physical pixels per data unit, by title: the
    /// simplification's tolerance in data units (none before a plot's first frame).
    pub y_pixels_per_unit: Vec<(&'static str, f64)>,
    /// Anti-aliased drawing (egui's feathering), filled panels and filled plot backgrounds. Off
    /// by default on a renderer without a GPU, where they cost most of the frame.
    pub smooth: bool,
    /// The scrubbed time, s (None: the live time). The plots draw a cursor there, the arm view
    /// shows that instant, and "Fork here" restarts every run from it.
    pub scrub: Option<f64>,
    /// Which of the plots are drawn, in the column's order: position error, velocity error,
    /// torque, disturbance, L2 bound (an embedded page shows some).
    pub shown: [bool; PLOT_COUNT],
    /// The window and joint controls above the plots and the timeline below them (off in an
    /// embedded page, which keeps the legend).
    pub controls: bool,
    /// The plots a lesson's step points at, framed in its colour.
    pub highlighted: [bool; PLOT_COUNT],
    /// Axis labels with units and a legend by controller, for an exported picture (drawn only
    /// then: a legend costs a software renderer its pixels every frame).
    pub labelled: bool,
    /// One plot alone in the column's whole height, for its exported picture.
    pub solo: Option<usize>,
}

impl PlotSettings {
    /// The plots drawn this frame: the shown ones, or the one being pictured.
    fn visible(&self) -> [bool; PLOT_COUNT] {
        match self.solo {
            Some(solo) => std::array::from_fn(|i| i == solo),
            None => self.shown,
        }
    }
}

/// The plots' titles (their ids), in the column's order.
pub const PLOT_TITLES: [&str; PLOT_COUNT] = [
    QUANTITIES[0].title,
    QUANTITIES[1].title,
    QUANTITIES[2].title,
    "disturbance",
    "L2 bound",
];

/// What the user asked of the timeline this frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TimelineAction {
    /// Scrubbing began (the app pauses).
    pub scrubbed: bool,
    /// Fork every run at this time.
    pub fork: Option<f64>,
}

impl Default for PlotSettings {
    fn default() -> Self {
        Self {
            window: PlotWindow::Scrolling { seconds: 5.0 },
            joints: [true; crate::linalg::MAX_JOINTS],
            drawn: Vec::new(),
            pictured: Vec::new(),
            y_pixels_per_unit: Vec::new(),
            smooth: true,
            scrub: None,
            shown: [true; PLOT_COUNT],
            controls: true,
            highlighted: [false; PLOT_COUNT],
            labelled: false,
            solo: None,
        }
    }
}

/// Plots the central panel holds; each gets at least [`MIN_PLOT_HEIGHT`] points, and the column
/// scrolls when the window is shorter than that.
pub const PLOT_COUNT: usize = 5;
const MIN_PLOT_HEIGHT: f32 = 70.0;
/// Space of a plot's title line and the gap after it, points.
const PLOT_TITLE_HEIGHT: f32 = 22.0;

/// Min/max decimation of `(x, y)` samples (x increasing) over `[x0, x1]` into at most two points
/// per pixel column, appended to `out`: the column's minimum and maximum, both at the column's
/// first sample time (within one pixel, where exactly does not show), the one nearer the
/// column's first value first so the line continues from the previous column. Non-finite
/// values are skipped. This is the sample-by-sample reference of [`Columns::decimate`].
pub fn decimate(
    samples: impl Iterator<Item = (f64, f64)>,
    x0: f64,
    x1: f64,
    columns: usize,
    out: &mut Vec<[f64; 2]>,
) {
    let scale = columns.max(1) as f64 / (x1 - x0).max(f64::MIN_POSITIVE);
    // (column, time of its first sample, first value, min, max)
    let mut current: Option<(usize, f64, f64, f64, f64)> = None;
    for (x, y) in samples {
        if x < x0 || x > x1 {
            continue;
        }
        let column = ((x - x0) * scale) as usize;
        match &mut current {
            Some((c, _, _, low, high)) if *c == column => {
                if y.is_finite() {
                    *low = low.min(y);
                    *high = high.max(y);
                }
            }
            _ => {
                if let Some(column) = current.take() {
                    emit(column.1, column.2, column.3, column.4, out);
                }
                let start = if y.is_finite() { y } else { f64::NAN };
                current = Some((
                    column,
                    x,
                    start,
                    start.min(f64::INFINITY),
                    start.max(f64::NEG_INFINITY),
                ));
            }
        }
    }
    if let Some(column) = current {
        emit(column.1, column.2, column.3, column.4, out);
    }
}

/// How far a simplified line may stray from the decimated one, physical pixels: under half of
/// the one-pixel line, so the two look the same.
pub const SIMPLIFY_TOLERANCE_PIXELS: f64 = 0.4;

/// Douglas-Peucker simplification, its scratch space reused from line to line.
#[derive(Default)]
pub struct Simplifier {
    stack: Vec<(usize, usize)>,
    keep: Vec<bool>,
}

impl Simplifier {
    /// Simplifies `points` into `out` (cleared first): keeps the first and the last point,
    /// and drops only points within `tolerance` of the kept polyline, distances measured with
    /// x scaled by `x_scale` and y by `y_scale` (data units to pixels).
    pub fn simplify(
        &mut self,
        points: &[[f64; 2]],
        (x_scale, y_scale): (f64, f64),
        tolerance: f64,
        out: &mut Vec<[f64; 2]>,
    ) {
        out.clear();
        let n = points.len();
        if n <= 2 || !(x_scale.is_finite() && y_scale.is_finite() && tolerance > 0.0) {
            out.extend_from_slice(points);
            return;
        }
        let pixel = |p: [f64; 2]| (p[0] * x_scale, p[1] * y_scale);
        let (stack, keep) = (&mut self.stack, &mut self.keep);
        keep.clear();
        keep.resize(n, false);
        keep[0] = true;
        keep[n - 1] = true;
        stack.clear();
        stack.push((0, n - 1));
        while let Some((first, last)) = stack.pop() {
            let (ax, ay) = pixel(points[first]);
            let (bx, by) = pixel(points[last]);
            let (dx, dy) = (bx - ax, by - ay);
            let length_squared = dx * dx + dy * dy;
            // Squared distances: no square root per point.
            let (mut worst, mut worst_squared) = (0, tolerance * tolerance);
            for (i, &point) in points.iter().enumerate().take(last).skip(first + 1) {
                let (px, py) = pixel(point);
                // Distance to the segment (not the infinite line): a spike back past an end
                // point must stay.
                let along = if length_squared > 0.0 {
                    (((px - ax) * dx + (py - ay) * dy) / length_squared).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (ex, ey) = (px - ax - along * dx, py - ay - along * dy);
                let squared = ex * ex + ey * ey;
                // Not-a-number coordinates (none reach here from the decimation) are kept.
                if squared.is_nan() || squared > worst_squared {
                    worst = i;
                    worst_squared = if squared.is_nan() {
                        f64::INFINITY
                    } else {
                        squared
                    };
                }
            }
            if worst != 0 {
                keep[worst] = true;
                stack.push((first, worst));
                stack.push((worst, last));
            }
        }
        out.extend(
            points
                .iter()
                .zip(keep.iter())
                .filter(|(_, keep)| **keep)
                .map(|(point, _)| *point),
        );
    }
}

/// One column's two points (or one, or none if it held no finite value).
#[inline]
fn emit(t: f64, first: f64, low: f64, high: f64, out: &mut Vec<[f64; 2]>) {
    if low > high {
        return;
    }
    let start = if first.is_finite() { first } else { low };
    let (a, b) = if start - low <= high - start {
        (low, high)
    } else {
        (high, low)
    };
    out.push([t, a]);
    if b != a {
        out.push([t, b]);
    }
}

/// Where each pixel column starts in a run's visible samples: computed once per run and frame
/// from the time series, shared by all of that run's plotted signals.
pub struct Columns {
    /// Index of the first visible sample.
    pub from: usize,
    /// Times of the visible samples.
    pub times: Vec<f64>,
    /// Start of each non-empty column in `times`, with `times.len()` at the end.
    pub starts: Vec<usize>,
}

impl Columns {
    pub fn new(recorder: &crate::sim::Recorder, x0: f64, x1: f64, columns: usize) -> Self {
        let from = recorder.first_at_or_after(x0);
        let times: Vec<f64> = recorder
            .values_from(Signal::Time, from)
            .take_while(|&t| t <= x1)
            .collect();
        let scale = columns.max(1) as f64 / (x1 - x0).max(f64::MIN_POSITIVE);
        let mut starts = Vec::with_capacity(columns + 1);
        let mut previous = usize::MAX;
        for (i, &t) in times.iter().enumerate() {
            let column = ((t - x0) * scale) as usize;
            if column != previous {
                starts.push(i);
                previous = column;
            }
        }
        starts.push(times.len());
        Self {
            from,
            times,
            starts,
        }
    }

    /// Min/max decimation of `values` (aligned with `times`), as [`decimate`] does it but a
    /// column at a time: the min and max folds vectorise (`f64::min` skips NaN).
    pub fn decimate(&self, values: &[f64], out: &mut Vec<[f64; 2]>) {
        for bounds in self.starts.windows(2) {
            let column = &values[bounds[0]..bounds[1]];
            // Non-finite values (log10 of 0, NaN) are skipped as the reference does: as NaN,
            // which `f64::min` and `f64::max` ignore.
            let finite = |v: &f64| if v.is_finite() { *v } else { f64::NAN };
            let low = column.iter().map(finite).fold(f64::INFINITY, f64::min);
            let high = column.iter().map(finite).fold(f64::NEG_INFINITY, f64::max);
            let low = if low.is_finite() { low } else { f64::INFINITY };
            let high = if high.is_finite() {
                high
            } else {
                f64::NEG_INFINITY
            };
            emit(self.times[bounds[0]], column[0], low, high, out);
        }
    }
}

/// A plot line of simplified points. egui_plot's "band" drawing, which merges points less than
/// a pixel apart into one column's range and fills between neighbouring columns, is off: it
/// assumes a point in every column, and between the far-apart points of a simplified step it
/// fills a triangle where the line has a corner.
fn series_line<'a>(name: String, points: PlotPoints<'a>) -> Line<'a> {
    Line::new(name, points).allow_band(false)
}

/// A plotted per-joint quantity: one recorded signal, one plot.
struct Quantity {
    title: &'static str,
    /// The y axis of an exported picture.
    symbol: &'static str,
    unit: &'static str,
    signal: JointSignal,
}

const QUANTITIES: [Quantity; 3] = [
    Quantity {
        title: "position error e",
        symbol: "e",
        unit: "rad",
        signal: JointSignal::Error,
    },
    Quantity {
        title: "velocity error e'",
        symbol: "e'",
        unit: "rad/s",
        signal: JointSignal::VelocityError,
    },
    Quantity {
        title: "torque tau",
        symbol: "tau",
        unit: "N m",
        signal: JointSignal::Torque,
    },
];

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

/// Height kept under the plots for the timeline and the cursor's values, points.
const TIMELINE_HEIGHT: f32 = 52.0;

/// The plot column: the live runs, and each of `designs` (name, runs) as ghost traces, then
/// the timeline.
pub fn plots_ui(
    ui: &mut egui::Ui,
    session: &Session,
    designs: &[(&str, &Session)],
    settings: &mut PlotSettings,
) -> TimelineAction {
    let mut action = TimelineAction::default();
    let joints = session.config().dof();
    let width = ui.available_width();
    settings.drawn.clear();
    settings.pictured.clear();
    if !settings.controls {
        ui.horizontal_wrapped(|ui| {
            for run in session.runs() {
                ui.colored_label(controller_color(run.kind), run.kind.name());
            }
        });
    }
    // Wrapped, so the row never widens the column past the window.
    if settings.controls {
        ui.horizontal_wrapped(|ui| {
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
            ui.separator();
            ui.checkbox(&mut settings.smooth, "smooth").on_hover_text(
            "anti-aliased lines, filled panels and filled plot backgrounds. Off by default when \
             the page or the window has no GPU (a software renderer such as SwiftShader): there \
             they take most of each frame, and turning them off about triples the frame rate",
        );
        });
    }
    let (x0, x1) = x_range(session, settings.window);
    let timeline = if settings.controls {
        TIMELINE_HEIGHT
    } else {
        0.0
    };
    let count = settings.visible().iter().filter(|s| **s).count().max(1) as f32;
    let height =
        ((ui.available_height() - 8.0 - timeline) / count - PLOT_TITLE_HEIGHT).max(MIN_PLOT_HEIGHT);
    let before = settings.scrub;
    egui::ScrollArea::vertical()
        .auto_shrink([false, true])
        .max_height((ui.available_height() - timeline).max(MIN_PLOT_HEIGHT))
        .show(ui, |ui| {
            ui.set_max_width(width);
            plot_column_ui(ui, session, designs, settings, (x0, x1), width, height);
        });
    if settings.controls {
        timeline_ui(ui, session, settings, width, &mut action);
    }
    action.scrubbed |= settings.scrub.is_some() && settings.scrub != before;
    action
}

/// The timeline: a slider over the time every run can fork at, "Fork here" and "Live", and
/// the runs' values at the scrubbed time.
fn timeline_ui(
    ui: &mut egui::Ui,
    session: &Session,
    settings: &mut PlotSettings,
    width: f32,
    action: &mut TimelineAction,
) {
    let (oldest, now) = session.forkable();
    if let Some(t) = settings.scrub
        && !(oldest..=now).contains(&t)
    {
        settings.scrub = Some(t.clamp(oldest, now));
    }
    ui.horizontal(|ui| {
        let mut t = settings.scrub.unwrap_or(now);
        ui.spacing_mut().slider_width = (width - 330.0).max(120.0);
        let slider = ui
            .add(
                egui::Slider::new(&mut t, oldest..=now.max(oldest + 1e-6))
                    .text("time")
                    .suffix(" s")
                    // Shown to the millisecond, not rounded to it: a rounded value would read
                    // as a drag every frame.
                    .custom_formatter(|value, _| format!("{value:.3}")),
            )
            .on_hover_text(
                "scrub the kept history (or drag on any plot): the plots mark the time, the \
                 arm view shows that instant, and Fork here restarts every run from there",
            );
        if slider.changed() {
            settings.scrub = Some(t);
        }
        let scrubbing = settings.scrub.is_some();
        if ui
            .add_enabled(scrubbing, egui::Button::new("Fork here"))
            .on_hover_text(
                "go back to this time in every run and go on from there with the current \
                 gains; the history before it is kept",
            )
            .clicked()
        {
            action.fork = settings.scrub;
        }
        if ui
            .add_enabled(scrubbing, egui::Button::new("Live"))
            .on_hover_text("back to the newest time")
            .clicked()
        {
            settings.scrub = None;
        }
    });
    if let Some(t) = settings.scrub {
        // One line, cut at the column's edge; the whole of it on hover.
        let text = cursor_values(session, t);
        ui.add(egui::Label::new(egui::RichText::new(&text).small().monospace()).truncate())
            .on_hover_text(text);
    } else {
        ui.label(
            egui::RichText::new("drag the time slider or a plot to scrub the history")
                .small()
                .weak(),
        );
    }
}

/// Each run's e, tau, d_hat (joint 1) and weight norm |W| at the sample nearest `t`.
fn cursor_values(session: &Session, t: f64) -> String {
    let mut parts = vec![format!("t = {t:.3} s:")];
    for run in session.runs() {
        let recorder = run.simulation.recorder();
        let i = recorder
            .first_at_or_after(t)
            .min(recorder.len().saturating_sub(1));
        if recorder.is_empty() {
            continue;
        }
        let value = |signal| recorder.value(signal, i);
        let mut text = format!(
            "{} e {:.2e} tau {:.1}",
            run.kind.name(),
            value(Signal::Joint(JointSignal::Error, 0)),
            value(Signal::Joint(JointSignal::Torque, 0)),
        );
        if run.kind.has_observer() {
            text.push_str(&format!(
                " d_hat {:.1} |W| {:.2}",
                value(Signal::Joint(JointSignal::Estimate, 0)),
                value(Signal::Scalar(ScalarSignal::WeightNorm)),
            ));
        }
        parts.push(text);
    }
    parts.join("   ")
}

/// A run whose signals are plotted: a live one, or a pinned design's (drawn as a ghost).
struct Trace<'a> {
    run: &'a crate::session::Run,
    /// The run's pixel columns, found once per frame and shared by all of its signals.
    columns: Columns,
    /// Appended to the legend names: empty for a live run, " (design name)" for a design's.
    suffix: String,
    ghost: bool,
}

impl Trace<'_> {
    fn color(&self) -> egui::Color32 {
        let color = controller_color(self.run.kind);
        if self.ghost {
            color.gamma_multiply(GHOST_OPACITY)
        } else {
            color
        }
    }
}

/// How much of its colour a pinned design's trace keeps.
pub const GHOST_OPACITY: f32 = 0.35;

fn plot_column_ui(
    ui: &mut egui::Ui,
    session: &Session,
    designs: &[(&str, &Session)],
    settings: &mut PlotSettings,
    (x0, x1): (f64, f64),
    width: f32,
    height: f32,
) {
    let joints = session.config().dof();
    let columns = (width * ui.ctx().pixels_per_point()) as usize;
    let link = egui::Id::unique("fuzzyarm linked plots");
    let trace = |run, suffix: String, ghost| Trace {
        run,
        columns: Columns::new(run.simulation.recorder(), x0, x1, columns),
        suffix,
        ghost,
    };
    // The designs first, so the live lines are drawn over their ghosts.
    let mut traces: Vec<Trace<'_>> = designs
        .iter()
        .flat_map(|(name, design)| {
            design
                .runs()
                .iter()
                .map(move |run| (run, format!(" ({name})")))
        })
        .map(|(run, suffix)| trace(run, suffix, true))
        .collect();
    traces.extend(
        session
            .runs()
            .iter()
            .map(|run| trace(run, String::new(), false)),
    );
    let x_pixels_per_unit = columns as f64 / (x1 - x0);
    let pixels_per_point = f64::from(ui.ctx().pixels_per_point());
    let y_scales = std::mem::take(&mut settings.y_pixels_per_unit);
    let y_pixels_per_unit = |id: &str| {
        y_scales
            .iter()
            .find(|(drawn, _)| *drawn == id)
            .map_or(f64::NAN, |(_, scale)| *scale)
    };
    let (mut values, mut decimated) = (Vec::new(), Vec::new());
    let mut simplifier = Simplifier::default();
    let mut series = |trace: &Trace<'_>,
                      signal: Signal,
                      map: fn(f64) -> f64,
                      y_pixels_per_unit: f64|
     -> PlotPoints<'static> {
        let mut points = Vec::new();
        let columns = &trace.columns;
        values.clear();
        values.extend(
            trace
                .run
                .simulation
                .recorder()
                .values_from(signal, columns.from)
                .take(columns.times.len())
                .map(map),
        );
        decimated.clear();
        columns.decimate(&values, &mut decimated);
        simplifier.simplify(
            &decimated,
            (x_pixels_per_unit, y_pixels_per_unit),
            SIMPLIFY_TOLERANCE_PIXELS,
            &mut points,
        );
        PlotPoints::from(points)
    };
    let identity = |v: f64| v;
    let shown = settings.visible();
    let cursor = settings.scrub;
    let mut scrubbed_to = None;
    let drawn = &mut settings.drawn;
    let pictured = &mut settings.pictured;
    let scales = &mut settings.y_pixels_per_unit;
    // A lesson's marks are for the screen, not for a picture.
    let highlighted = if settings.labelled {
        [false; PLOT_COUNT]
    } else {
        settings.highlighted
    };
    let labelled = settings.labelled;
    // A line's name: short on screen; in an exported picture the controller's label alone, so
    // the legend has one entry per controller (joints differ by line style, as the title says).
    let line_name = |trace: &Trace<'_>, what: &str, joint: Option<usize>| match joint {
        _ if labelled => format!("{}{what}{}", trace.run.kind.label(), trace.suffix),
        Some(joint) => format!(
            "{}{what} j{}{}",
            trace.run.kind.name(),
            joint + 1,
            trace.suffix
        ),
        None => format!("{}{what}{}", trace.run.kind.name(), trace.suffix),
    };
    let joints_note = if labelled && joints > 1 {
        "; joint 1 solid, joint 2 dashed"
    } else {
        ""
    };
    let mut plot = |ui: &mut egui::Ui,
                    index: usize,
                    title: String,
                    y_label: &str,
                    log_scale: bool,
                    lines: &mut dyn FnMut(&mut egui_plot::PlotUi<'_>)| {
        let id = PLOT_TITLES[index];
        let title = format!("{title}{joints_note}");
        let title = egui::RichText::new(title).small().strong();
        let caption = ui
            .label(if highlighted[index] {
                title.color(super::lesson_ui::HIGHLIGHT)
            } else {
                title
            })
            .rect;
        let mut plot = Plot::new(id)
            .width(width)
            .height(height)
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .allow_scroll(false)
            // Dragging scrubs the time instead of panning (the x range follows the runs).
            .allow_drag(false)
            // A filled background is a textured fill of every plot's area, which a software
            // renderer pays for per pixel.
            .show_background(settings.smooth);
        if !settings.smooth {
            // Grid lines at least 20 points apart instead of 8: the fine ones are faint, and
            // each costs its pixels (10 ms a frame in SwiftShader at 1400x900).
            plot = plot.grid_spacing(20.0..=300.0);
        }
        if labelled {
            plot = plot
                .x_axis_label("t (s)")
                .y_axis_label(y_label)
                .legend(egui_plot::Legend::default().position(egui_plot::Corner::RightTop));
        }
        if log_scale {
            plot = plot
                .y_axis_formatter(|mark, _| format!("{:.0e}", 10f64.powf(mark.value)))
                .label_formatter(|hover| match hover {
                    egui_plot::HoverPosition::NearDataPoint {
                        plot_name,
                        position,
                        ..
                    } => Some(format!(
                        "{plot_name}\nt = {:.3} s\n{:.3e}",
                        position.x,
                        10f64.powf(position.y)
                    )),
                    egui_plot::HoverPosition::Elsewhere { .. } => None,
                });
        }
        // In a scope, whose rectangle is the plot's with its axes.
        let scoped = ui.scope(|ui| {
            plot.show(ui, |plot_ui| {
                plot_ui.set_plot_bounds_x(x0..=x1);
                plot_ui.set_auto_bounds([false, true]);
                lines(plot_ui);
                if let Some(t) = cursor {
                    plot_ui.vline(
                        egui_plot::VLine::new("scrubbed time", t)
                            .color(egui::Color32::from_gray(140))
                            .style(LineStyle::Dashed { length: 4.0 }),
                    );
                }
            })
        });
        let (response, with_axes) = (scoped.inner, scoped.response.rect);
        let pressed = response.response.dragged() || response.response.clicked();
        if pressed && let Some(position) = response.response.interact_pointer_pos() {
            scrubbed_to = Some(response.transform.value_from_position(position).x);
        }
        if highlighted[index] {
            ui.painter().rect_stroke(
                response.response.rect,
                2.0,
                egui::Stroke::new(2.0, super::lesson_ui::HIGHLIGHT),
                egui::StrokeKind::Outside,
            );
        }
        drawn.push((id, response.response.rect));
        pictured.push((id, caption.union(with_axes)));
        scales.push((
            id,
            response.transform.dpos_dvalue_y().abs() * pixels_per_point,
        ));
    };
    for (index, quantity) in QUANTITIES.iter().enumerate().filter(|(i, _)| shown[*i]) {
        let y_scale = y_pixels_per_unit(quantity.title);
        plot(
            ui,
            index,
            format!("{} ({})", quantity.title, quantity.unit),
            &format!("{} ({})", quantity.symbol, quantity.unit),
            false,
            &mut |plot_ui| {
                for trace in &traces {
                    for joint in (0..joints).filter(|&j| settings.joints[j]) {
                        plot_ui.line(
                            series_line(
                                line_name(trace, "", Some(joint)),
                                series(
                                    trace,
                                    Signal::Joint(quantity.signal, joint),
                                    identity,
                                    y_scale,
                                ),
                            )
                            .color(trace.color())
                            .style(joint_style(joint)),
                        );
                    }
                }
            },
        );
    }
    let y_scale = y_pixels_per_unit(PLOT_TITLES[3]);
    if shown[3] {
        plot(
            ui,
            3,
            "disturbance: estimate d_hat (bright) vs true d (faint), N m".into(),
            "d_hat, d (N m)",
            false,
            &mut |plot_ui| {
                for trace in traces.iter().filter(|t| t.run.kind.has_observer()) {
                    for joint in (0..joints).filter(|&j| settings.joints[j]) {
                        let color = trace.color();
                        plot_ui.line(
                            series_line(
                                line_name(trace, " d", Some(joint)),
                                series(
                                    trace,
                                    Signal::Joint(JointSignal::Disturbance, joint),
                                    identity,
                                    y_scale,
                                ),
                            )
                            .color(color.gamma_multiply(0.35))
                            .width(3.0)
                            .style(joint_style(joint)),
                        );
                        plot_ui.line(
                            series_line(
                                line_name(trace, " d_hat", Some(joint)),
                                series(
                                    trace,
                                    Signal::Joint(JointSignal::Estimate, joint),
                                    identity,
                                    y_scale,
                                ),
                            )
                            .color(color)
                            .style(joint_style(joint)),
                        );
                    }
                }
            },
        );
    }
    let y_scale = y_pixels_per_unit(PLOT_TITLES[4]);
    if shown[4] {
        plot(
        ui,
        4,
        "L2 bound of Eq. 12: J_s(t) = int |s|^2 dt (solid) <= B(t) = lambda^2 int |d|^2 dt + s(0)'M0 s(0) (dashed), log scale".into(),
        "J_s, B (rad^2/s)",
        true,
        &mut |plot_ui| {
            for trace in traces.iter().filter(|t| t.run.kind.is_l2_family()) {
                let color = trace.color();
                plot_ui.line(
                    series_line(
                        line_name(trace, " J_s", None),
                        series(
                            trace,
                            Signal::Scalar(ScalarSignal::SlidingEnergy),
                            f64::log10,
                            y_scale,
                        ),
                    )
                    .color(color),
                );
                plot_ui.line(
                    series_line(
                        line_name(trace, " B", None),
                        series(
                            trace,
                            Signal::Scalar(ScalarSignal::L2Bound),
                            f64::log10,
                            y_scale,
                        ),
                    )
                    .color(color)
                    .style(LineStyle::Dashed { length: 8.0 }),
                );
            }
        },
    );
    }
    if let Some(t) = scrubbed_to {
        settings.scrub = Some(t);
    }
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
    fn column_decimation_matches_the_sample_by_sample_one() {
        let mut recorder = crate::sim::Recorder::new(1, 5000);
        let mut sample = crate::sim::Sample::at(0.0);
        for i in 0..6000 {
            sample.t = i as f64 * 1e-3;
            sample[JointSignal::Error][0] = match i {
                // Non-finite values inside a column are skipped by both.
                3000 => f64::NEG_INFINITY,
                3001 => f64::NAN,
                _ => (sample.t * 37.0).sin() * (1.0 + sample.t),
            };
            recorder.push(&sample);
        }
        let (x0, x1, width) = (2.3, 5.7, 333);
        let mut expected = Vec::new();
        decimate(
            recorder
                .values(Signal::Time)
                .zip(recorder.values(Signal::Joint(JointSignal::Error, 0))),
            x0,
            x1,
            width,
            &mut expected,
        );
        let columns = Columns::new(&recorder, x0, x1, width);
        let values: Vec<f64> = recorder
            .values_from(Signal::Joint(JointSignal::Error, 0), columns.from)
            .take(columns.times.len())
            .collect();
        let mut got = Vec::new();
        columns.decimate(&values, &mut got);
        assert_eq!(got, expected);
        assert!(got.len() <= 2 * width + 2);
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
    /// Distance in pixels from `point` to the polyline `line`.
    fn distance_to(line: &[[f64; 2]], point: [f64; 2], (sx, sy): (f64, f64)) -> f64 {
        line.windows(2)
            .map(|w| {
                let (ax, ay, bx, by) = (w[0][0] * sx, w[0][1] * sy, w[1][0] * sx, w[1][1] * sy);
                let (px, py) = (point[0] * sx, point[1] * sy);
                let (dx, dy) = (bx - ax, by - ay);
                let l2 = dx * dx + dy * dy;
                let u = if l2 > 0.0 {
                    (((px - ax) * dx + (py - ay) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (px - ax - u * dx).hypot(py - ay - u * dy)
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn simplification_stays_within_its_tolerance_and_drops_most_of_a_smooth_curve() {
        // 800 columns over 4 s, y at 50 pixels per unit: a sine of 100 pixels' amplitude and
        // an 800-pixel period. Its curvature is at most A (2 pi / P)^2 = 6.2e-3 per pixel, and a
        // chord of length L strays k L^2 / 8 from the arc, so segments of 22 pixels fit the
        // 0.4-pixel tolerance: about 36 for the curve. Douglas-Peucker is not optimal; allow 80.
        let scales = (200.0, 50.0);
        let smooth: Vec<[f64; 2]> = (0..800)
            .map(|i| {
                let x = i as f64 / 200.0;
                [x, 2.0 * (std::f64::consts::TAU * x / 4.0).sin()]
            })
            .collect();
        let mut simplifier = Simplifier::default();
        let mut out = Vec::new();
        simplifier.simplify(&smooth, scales, SIMPLIFY_TOLERANCE_PIXELS, &mut out);
        assert!(out.len() <= 80, "{} points kept of 800", out.len());
        // A chattering signal with a spike, in min/max pairs at the same x as the decimation
        // makes them: most points stay, and none is lost beyond the tolerance.
        let mut rough = Vec::new();
        for i in 0..800 {
            let x = i as f64 / 200.0;
            let base = (x * 3.0).sin() + if i == 400 { 8.0 } else { 0.0 };
            rough.push([x, base - 0.3 * ((i * 7919) % 13) as f64 / 13.0]);
            rough.push([x, base + 0.3]);
        }
        for line in [&smooth, &rough] {
            simplifier.simplify(line, scales, SIMPLIFY_TOLERANCE_PIXELS, &mut out);
            assert_eq!(out.first(), line.first());
            assert_eq!(out.last(), line.last());
            for &point in line.iter() {
                let distance = distance_to(&out, point, scales);
                assert!(
                    distance <= SIMPLIFY_TOLERANCE_PIXELS + 1e-9,
                    "{point:?} is {distance} pixels from the simplified line"
                );
            }
        }
        let spike = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!(spike > 8.0, "the spike survives: {spike}");
        // Without a scale yet (a plot's first frame) nothing is dropped.
        simplifier.simplify(
            &rough,
            (200.0, f64::NAN),
            SIMPLIFY_TOLERANCE_PIXELS,
            &mut out,
        );
        assert_eq!(out, rough);
    }
}
