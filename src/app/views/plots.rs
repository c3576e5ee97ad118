//! The plot column: every plot of the core's table ([`PLOTS`]) the layout shows, x axes and
//! cursors linked, each series decimated and simplified to the plot's width ([`super::decimate`]);
//! above them the window and joint choices, below them the timeline that scrubs the kept
//! history and forks from it.

use super::decimate::{Columns, SIMPLIFY_TOLERANCE_PIXELS, Simplifier};
use super::describe;
use super::markers::{MARKER_RADIUS, controller_marker, legend_entry_ui, marker_points};
use crate::app::access;
use crate::app::action::Action;
use crate::app::lang::{names, tr};
use crate::app::layout::rects;
use crate::app::style::{
    GHOST_OPACITY, HIGHLIGHT, controller_color, controller_label, text_color_on,
};
use crate::linalg::MAX_JOINTS;
use crate::plots::{Line, PLOTS, Plot, Role, Scale};
use crate::session::{Run, Session};
use crate::sim::{JointSignal, ScalarSignal, Signal};
use eframe::egui;
use egui_plot::{LineStyle, PlotPoints};

/// Which part of the history the plots show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlotWindow {
    /// The last `seconds` of simulated time.
    Scrolling { seconds: f64 },
    /// Everything kept (bounded by the recorder's capacity).
    FullHistory,
}

/// Each plot gets at least this height, points; the column scrolls when the window is shorter.
const MIN_PLOT_HEIGHT: f32 = 70.0;
/// Space of a plot's title line and the gap after it, points.
const PLOT_TITLE_HEIGHT: f32 = 22.0;
/// Height kept under the plots for the timeline and the cursor's values, points.
const TIMELINE_HEIGHT: f32 = 52.0;

/// What the plot column reads.
pub struct PlotInputs<'a> {
    pub session: &'a Session,
    /// The shown designs' names and runs, drawn as ghosts.
    pub designs: &'a [(&'a str, &'a Session)],
    /// The plots to draw, in order.
    pub plots: &'a [&'static Plot],
    /// The plots a lesson's step points at, by name, framed in its colour.
    pub highlighted: &'a [&'static str],
    /// The scrubbed time (None: the live time).
    pub scrub: Option<f64>,
    /// Filled plot backgrounds and the finer grid.
    pub smooth: bool,
    /// The window and joint choices above and the timeline below (the whole app, not an
    /// embedded page).
    pub controls: bool,
    /// The "plots" menu applies (a lesson's step chooses its own plots).
    pub choose: bool,
    /// Axis labels with units and a legend by controller, for an exported picture (drawn only
    /// then: a legend costs a software renderer its pixels every frame).
    pub labelled: bool,
    /// A phone's stacked views: each plot this tall, in the page's own scrolling, scrubbed by
    /// a tap so that a swipe over a plot scrolls the page (None: the column fills its height).
    pub stacked: Option<f32>,
}

/// The plot column's own state: the time window, the plots and joints drawn, each plot's
/// scale.
pub struct PlotsView {
    pub window: PlotWindow,
    /// The plots the whole app draws, by name (a lesson's step may choose others).
    pub chosen: Vec<&'static str>,
    /// Which joints are drawn.
    pub joints: [bool; MAX_JOINTS],
    /// Each plot's vertical scale last frame, physical pixels per data unit, by name: the
    /// simplification's tolerance in data units (none before a plot's first frame).
    y_pixels_per_unit: Vec<(&'static str, f64)>,
}

impl Default for PlotsView {
    fn default() -> Self {
        Self {
            window: PlotWindow::Scrolling { seconds: 5.0 },
            chosen: PLOTS.iter().filter(|p| p.shown).map(|p| p.name).collect(),
            joints: [true; MAX_JOINTS],
            y_pixels_per_unit: Vec::new(),
        }
    }
}

/// A run whose signals are plotted: a live one, or a pinned design's (drawn as a ghost).
struct Trace<'a> {
    run: &'a Run,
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

impl PlotsView {
    /// The column in `ui`'s width and height: the choices, the plots, the timeline.
    pub fn show(&mut self, ui: &mut egui::Ui, inputs: &PlotInputs<'_>) -> Vec<Action> {
        let mut actions = Vec::new();
        let session = inputs.session;
        let width = ui.available_width();
        if inputs.controls {
            // Wrapped, so the row never widens the column past the window.
            ui.horizontal_wrapped(|ui| actions.extend(self.choices_ui(ui, inputs)));
        } else {
            ui.horizontal_wrapped(|ui| {
                for run in session.runs() {
                    controller_label(ui, run.kind, run.kind.name());
                }
            });
        }
        let (x0, x1) = x_range(session, self.window);
        let timeline = if inputs.controls {
            TIMELINE_HEIGHT
        } else {
            0.0
        };
        if let Some(height) = inputs.stacked {
            let scrubbed = self.column_ui(ui, inputs, (x0, x1), width, height);
            actions.extend(scrubbed.map(Action::Scrub));
            if inputs.controls {
                actions.extend(timeline_ui(ui, session, inputs.scrub, width));
            }
            return actions;
        }
        let count = inputs.plots.len().max(1) as f32;
        let height = ((ui.available_height() - 8.0 - timeline) / count - PLOT_TITLE_HEIGHT)
            .max(MIN_PLOT_HEIGHT);
        egui::ScrollArea::vertical()
            .auto_shrink([false, true])
            .max_height((ui.available_height() - timeline).max(MIN_PLOT_HEIGHT))
            .show(ui, |ui| {
                ui.set_max_width(width);
                let scrubbed = self.column_ui(ui, inputs, (x0, x1), width, height);
                actions.extend(scrubbed.map(Action::Scrub));
            });
        if inputs.controls {
            actions.extend(timeline_ui(ui, session, inputs.scrub, width));
        }
        actions
    }

    /// The scrolling window or the full history, the runs' colours, the joints, smooth drawing.
    fn choices_ui(&mut self, ui: &mut egui::Ui, inputs: &PlotInputs<'_>) -> Option<Action> {
        // First in the row: at its end a narrow column squeezed the button into two lines.
        self.plots_menu_ui(ui, inputs.choose);
        ui.separator();
        let scrolling = matches!(self.window, PlotWindow::Scrolling { .. });
        if ui
            .selectable_label(scrolling, tr!("views-plots-scrolling"))
            .clicked()
            && !scrolling
        {
            self.window = PlotWindow::Scrolling { seconds: 5.0 };
        }
        if let PlotWindow::Scrolling { seconds } = &mut self.window {
            if inputs.stacked.is_some() {
                // A row of its own on a phone: wrapped, its label would pass the edge.
                ui.end_row();
            }
            let rail = egui::Slider::new(seconds, 0.5..=20.0)
                .logarithmic(true)
                .suffix(" s")
                .text(tr!("views-plots-window"));
            let window = ui.add(rail);
            super::slider_keys::jump(ui, window, seconds, (0.5, 20.0), true);
        }
        if ui
            .selectable_label(!scrolling, tr!("views-plots-full-history"))
            .clicked()
        {
            self.window = PlotWindow::FullHistory;
        }
        ui.separator();
        for run in inputs.session.runs() {
            legend_entry_ui(ui, run.kind, run.kind.name());
        }
        ui.separator();
        let joints = inputs.session.config().dof();
        for (joint, shown) in self.joints.iter_mut().enumerate().take(joints) {
            ui.checkbox(
                shown,
                tr!(
                    "views-plots-joint",
                    joint = (joint + 1).to_string(),
                    style = joint_style_name(joint)
                ),
            );
        }
        if joints > 2 {
            let all = self.joints[..joints].iter().all(|shown| *shown);
            if ui
                .small_button(if all {
                    tr!("views-plots-only-joint-1")
                } else {
                    tr!("views-plots-all-joints")
                })
                .clicked()
            {
                for (joint, shown) in self.joints.iter_mut().enumerate().take(joints) {
                    *shown = !all || joint == 0;
                }
            }
        }
        ui.separator();
        let mut smooth = inputs.smooth;
        ui.checkbox(&mut smooth, tr!("views-plots-smooth"))
            .on_hover_text(tr!("views-plots-smooth-hover"));
        (smooth != inputs.smooth).then_some(Action::SetSmooth(smooth))
    }

    /// The "plots" menu: which plots the whole app draws (disabled while a lesson's step
    /// chooses them).
    fn plots_menu_ui(&mut self, ui: &mut egui::Ui, choose: bool) {
        let menu = ui.add_enabled_ui(choose, |ui| {
            ui.menu_button(tr!("views-plots-menu"), |ui| {
                for plot in PLOTS {
                    let mut shown = self.chosen.contains(&plot.name);
                    if ui
                        .checkbox(&mut shown, names::plot_label(plot))
                        .on_hover_text(caption(plot))
                        .changed()
                    {
                        self.chosen.retain(|name| *name != plot.name);
                        if shown {
                            self.chosen.push(plot.name);
                        }
                    }
                }
            })
        });
        let menu = menu.inner.response;
        if choose {
            menu.on_hover_text(tr!("views-plots-menu-hover"));
        } else {
            menu.on_disabled_hover_text(tr!("views-plots-menu-disabled-hover"));
        }
    }

    /// Every plot of `inputs.plots`; returns the time a drag or a key on one scrubbed to
    /// (`Some(None)`: back to the live time).
    fn column_ui(
        &mut self,
        ui: &mut egui::Ui,
        inputs: &PlotInputs<'_>,
        (x0, x1): (f64, f64),
        width: f32,
        height: f32,
    ) -> Option<Option<f64>> {
        let columns = (width * ui.ctx().pixels_per_point()) as usize;
        let traces = traces(inputs, (x0, x1), columns);
        let mut drawer = Drawer {
            joints: inputs.session.config().dof(),
            shown_joints: self.joints,
            x_range: (x0, x1),
            x_pixels_per_unit: columns as f64 / (x1 - x0),
            size: egui::vec2(width, height),
            link: egui::Id::unique("fuzzyarm linked plots"),
            inputs,
            scales: std::mem::take(&mut self.y_pixels_per_unit),
            simplifier: Simplifier::default(),
            values: Vec::new(),
            decimated: Vec::new(),
        };
        let mut scrubbed = None;
        let mut scales = Vec::new();
        for plot in inputs.plots {
            let (dragged_to, scale) = drawer.plot_ui(ui, plot, &traces);
            scrubbed = scrubbed.or(dragged_to);
            scales.push((plot.name, scale));
        }
        self.y_pixels_per_unit = scales;
        scrubbed
    }
}

/// The runs to draw: the designs' first, so the live lines are drawn over their ghosts.
fn traces<'a>(inputs: &PlotInputs<'a>, (x0, x1): (f64, f64), columns: usize) -> Vec<Trace<'a>> {
    let trace = |run: &'a Run, suffix: String, ghost| Trace {
        run,
        columns: Columns::new(run.simulation.recorder(), x0, x1, columns),
        suffix,
        ghost,
    };
    let mut traces: Vec<Trace<'a>> = inputs
        .designs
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
        inputs
            .session
            .runs()
            .iter()
            .map(|run| trace(run, String::new(), false)),
    );
    traces
}

/// What every plot of one frame shares, and the scratch its series reuse.
struct Drawer<'a> {
    joints: usize,
    shown_joints: [bool; MAX_JOINTS],
    x_range: (f64, f64),
    x_pixels_per_unit: f64,
    size: egui::Vec2,
    link: egui::Id,
    inputs: &'a PlotInputs<'a>,
    /// Last frame's vertical scales, by plot name.
    scales: Vec<(&'static str, f64)>,
    simplifier: Simplifier,
    values: Vec<f64>,
    decimated: Vec<[f64; 2]>,
}

impl Drawer<'_> {
    /// One plot with its caption; returns the time a drag or a key on it scrubbed to
    /// (`Some(None)`: back to the live time), and its vertical scale (physical pixels per data
    /// unit).
    fn plot_ui(
        &mut self,
        ui: &mut egui::Ui,
        plot: &'static Plot,
        traces: &[Trace<'_>],
    ) -> (Option<Option<f64>>, f64) {
        let inputs = self.inputs;
        // A lesson's marks are for the screen, not for a picture.
        let highlighted = !inputs.labelled && inputs.highlighted.contains(&plot.name);
        let joints_note = if inputs.labelled && plot.per_joint() && self.joints > 1 {
            let styles: Vec<String> = (0..self.joints)
                .filter(|&j| self.shown_joints[j])
                .map(|j| {
                    tr!(
                        "views-plots-joint-note",
                        joint = (j + 1).to_string(),
                        style = joint_style_name(j)
                    )
                })
                .collect();
            format!("; {}", styles.join(", "))
        } else {
            String::new()
        };
        let title = egui::RichText::new(format!("{}{joints_note}", caption(plot)))
            .small()
            .strong();
        let caption = ui.label(if highlighted {
            title.color(text_color_on(ui, HIGHLIGHT))
        } else {
            title
        });
        let y_scale = self
            .scales
            .iter()
            .find(|(name, _)| *name == plot.name)
            .map_or(f64::NAN, |(_, scale)| *scale);
        let (x0, x1) = self.x_range;
        let cursor = inputs.scrub;
        // In a scope, whose rectangle is the plot's with its axes.
        let scoped = ui.scope(|ui| {
            plot_frame(plot, self.link, self.size, inputs).show(ui, |plot_ui| {
                plot_ui.set_plot_bounds_x(x0..=x1);
                plot_ui.set_auto_bounds([false, true]);
                for trace in traces.iter().filter(|t| {
                    plot.runs
                        .include(t.run.kind, &t.run.simulation.config().control)
                }) {
                    for line in plot.lines {
                        self.lines_ui(plot_ui, plot, line, trace, y_scale);
                    }
                }
                if let Some(t) = cursor {
                    plot_ui.vline(
                        egui_plot::VLine::new(tr!("views-plots-scrubbed-time"), t)
                            .color(egui::Color32::from_gray(140))
                            .style(LineStyle::Dashed { length: 4.0 }),
                    );
                }
            })
        });
        let (response, with_axes) = (scoped.inner, scoped.response.rect);
        let live = || traces.iter().filter(|t| !t.ghost).map(|t| t.run);
        access::describe_by(ui.ctx(), response.response.id, caption.id, || {
            describe::plot(plot, live(), &self.shown_joints, cursor)
        });
        let pressed = response.response.dragged() || response.response.clicked();
        let dragged = pressed
            .then(|| response.response.interact_pointer_pos())
            .flatten()
            .map(|position| Some(response.transform.value_from_position(position).x));
        let scrubbed = dragged.or_else(|| {
            let focused = response.response.has_focus();
            let live = inputs.session.time().min(self.x_range.1);
            let at = (cursor, live);
            focused.then(|| scrub_key(ui, response.response.id, at, self.x_range))?
        });
        if highlighted {
            ui.painter().rect_stroke(
                response.response.rect,
                2.0,
                egui::Stroke::new(2.0, HIGHLIGHT),
                egui::StrokeKind::Outside,
            );
        }
        rects::record(
            ui.ctx(),
            format!("plot:{}", plot.name),
            response.response.rect,
        );
        rects::record(
            ui.ctx(),
            format!("picture:{}", plot.name),
            caption.rect.union(with_axes),
        );
        let pixels_per_point = f64::from(ui.ctx().pixels_per_point());
        let scale = response.transform.dpos_dvalue_y().abs() * pixels_per_point;
        (scrubbed, scale)
    }

    /// One table line of one run: a line per shown joint, or one.
    fn lines_ui(
        &mut self,
        plot_ui: &mut egui_plot::PlotUi<'_>,
        plot: &Plot,
        line: &Line,
        trace: &Trace<'_>,
        y_scale: f64,
    ) {
        let map: fn(f64) -> f64 = match plot.scale {
            Scale::Linear => |v| v,
            Scale::Log => f64::log10,
        };
        // Each shown joint, or once for a scalar.
        let per_joint = line.series.per_joint();
        let shown = self.shown_joints;
        let joints = (0..self.joints)
            .filter(move |&j| shown[j])
            .map(Some)
            .take(if per_joint { usize::MAX } else { 0 })
            .chain((!per_joint).then_some(None));
        // A script's signal by the name it gave, in a style of its own; a slot without a name
        // is not drawn.
        let Some(line_label) = line.name_in(trace.run.simulation.recorder()) else {
            return;
        };
        for joint in joints {
            let points = self.series(trace, line.series.signal(joint.unwrap_or(0)), map, y_scale);
            let name = line_name(trace, line_label, joint, self.inputs.labelled);
            if line.role == Role::Main {
                let markers = marker_points(&points, trace.run.kind);
                let shape = controller_marker(trace.run.kind);
                let marked = egui_plot::Points::new(name.clone(), markers)
                    .shape(shape)
                    .radius(MARKER_RADIUS)
                    .filled(true)
                    .color(trace.color());
                plot_ui.points(marked);
            }
            let mut drawn = egui_plot::Line::new(name, PlotPoints::from(points))
                .allow_band(false)
                .color(trace.color());
            drawn = match (line.role, joint) {
                (Role::Truth, _) => drawn.color(trace.color().gamma_multiply(0.35)).width(3.0),
                (Role::Bound, _) => drawn.style(LineStyle::Dashed { length: 8.0 }),
                (Role::Main, _) => drawn,
            };
            if let Some(style) = joint.or(line.script_slot()) {
                drawn = drawn.style(joint_style(style));
            }
            plot_ui.line(drawn);
        }
    }

    /// A run's signal over the visible window, decimated to the pixel columns and simplified.
    fn series(
        &mut self,
        trace: &Trace<'_>,
        signal: Signal,
        map: fn(f64) -> f64,
        y_pixels_per_unit: f64,
    ) -> Vec<[f64; 2]> {
        let columns = &trace.columns;
        self.values.clear();
        self.values.extend(
            trace
                .run
                .simulation
                .recorder()
                .values_from(signal, columns.from)
                .take(columns.times.len())
                .map(map),
        );
        self.decimated.clear();
        columns.decimate(&self.values, &mut self.decimated);
        let mut points = Vec::new();
        self.simplifier.simplify(
            &self.decimated,
            (self.x_pixels_per_unit, y_pixels_per_unit),
            SIMPLIFY_TOLERANCE_PIXELS,
            &mut points,
        );
        points
    }
}

/// Arrow presses from one end of the shown window to the other.
const SCRUB_STEPS: f64 = 100.0;

/// A focused plot's keys: Left and Right scrub by a hundredth of the shown window (from the
/// `live` time at first), Home to the window's start, End back to the live time. The plot
/// keeps the arrows while in focus (egui would move the focus with them).
fn scrub_key(
    ui: &egui::Ui,
    id: egui::Id,
    (scrub, live): (Option<f64>, f64),
    (x0, x1): (f64, f64),
) -> Option<Option<f64>> {
    let arrows = egui::EventFilter {
        horizontal_arrows: true,
        ..Default::default()
    };
    ui.memory_mut(|m| m.set_focus_lock_filter(id, arrows));
    let pressed = |key| ui.input_mut(|input| input.consume_key(egui::Modifiers::NONE, key));
    let from = scrub.unwrap_or(live);
    let step = (x1 - x0) / SCRUB_STEPS;
    if pressed(egui::Key::ArrowLeft) {
        Some(Some((from - step).max(x0)))
    } else if pressed(egui::Key::ArrowRight) {
        Some(Some((from + step).min(live)))
    } else if pressed(egui::Key::Home) {
        Some(Some(x0))
    } else if pressed(egui::Key::End) {
        Some(None)
    } else {
        None
    }
}

/// The plot's frame: size, linked axes, no pan, the scale's axis labels.
fn plot_frame(
    plot: &Plot,
    link: egui::Id,
    size: egui::Vec2,
    inputs: &PlotInputs<'_>,
) -> egui_plot::Plot<'static> {
    let mut frame = egui_plot::Plot::new(plot.name)
        .width(size.x)
        .height(size.y)
        .link_axis(link, [true, false])
        .link_cursor(link, [true, false])
        .allow_scroll(false)
        // Dragging scrubs the time instead of panning (the x range follows the runs).
        .allow_drag(false)
        // A filled background is a textured fill of every plot's area, which a software
        // renderer pays for per pixel.
        .show_background(inputs.smooth);
    if inputs.stacked.is_some() {
        // A finger's swipe scrolls the page; a tap scrubs.
        frame = frame
            .sense(egui::Sense::click())
            .allow_axis_zoom_drag(false)
            .allow_zoom(false)
            .allow_double_click_reset(false)
            .allow_boxed_zoom(false);
    }
    if !inputs.smooth {
        // Grid lines at least 20 points apart instead of 8: the fine ones are faint, and
        // each costs its pixels (10 ms a frame in SwiftShader at 1400x900).
        frame = frame.grid_spacing(20.0..=300.0);
    }
    if inputs.labelled {
        // A picture or a clip shows no readout of where the pointer happens to be.
        frame = frame
            .show_x(false)
            .show_y(false)
            .show_crosshair(false)
            .x_axis_label("t (s)")
            .y_axis_label(plot.axis_label())
            .legend(egui_plot::Legend::default().position(egui_plot::Corner::RightTop));
    }
    if plot.scale == Scale::Log {
        frame = frame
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
    frame
}

/// A line's name: short on screen; in an exported picture the controller's label alone, so
/// the legend has one entry per controller (joints differ by line style, as the title says).
fn line_name(trace: &Trace<'_>, name: &str, joint: Option<usize>, labelled: bool) -> String {
    let what = if name.is_empty() {
        String::new()
    } else {
        format!(" {name}")
    };
    match joint {
        _ if labelled => format!(
            "{}{what}{}",
            names::controller(trace.run.kind),
            trace.suffix
        ),
        Some(joint) => format!(
            "{}{what} j{}{}",
            trace.run.kind.name(),
            joint + 1,
            trace.suffix
        ),
        None => format!("{}{what}{}", trace.run.kind.name(), trace.suffix),
    }
}

/// One line style per joint (up to seven).
const JOINT_STYLES: [LineStyle; crate::linalg::MAX_JOINTS] = [
    LineStyle::Solid,
    LineStyle::Dashed { length: 8.0 },
    LineStyle::Dotted { spacing: 5.0 },
    LineStyle::Dashed { length: 3.0 },
    LineStyle::Dotted { spacing: 10.0 },
    LineStyle::Dashed { length: 20.0 },
    LineStyle::Dotted { spacing: 2.5 },
];

fn joint_style(joint: usize) -> LineStyle {
    JOINT_STYLES[joint.min(JOINT_STYLES.len() - 1)]
}

/// The name the joint picker gives a joint's line style.
fn joint_style_name(joint: usize) -> String {
    match joint.min(JOINT_STYLES.len() - 1) {
        0 => tr!("views-line-solid"),
        1 => tr!("views-line-dashed"),
        2 => tr!("views-line-dotted"),
        3 => tr!("views-line-short-dashes"),
        4 => tr!("views-line-sparse-dots"),
        5 => tr!("views-line-long-dashes"),
        _ => tr!("views-line-dense-dots"),
    }
}

/// What a plot shows and its unit: `title (unit)`, as the core's `Plot::caption` reads.
fn caption(plot: &Plot) -> String {
    tr!(
        "views-plot-caption",
        title = names::plot_title(plot),
        unit = plot.unit
    )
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

/// The timeline: a slider over the time every run can fork at, "Fork here" and "Live", and
/// the runs' values at the scrubbed time.
fn timeline_ui(
    ui: &mut egui::Ui,
    session: &Session,
    scrub: Option<f64>,
    width: f32,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let (oldest, now) = session.forkable();
    let scrub = match scrub {
        Some(t) if !(oldest..=now).contains(&t) => {
            let clamped = t.clamp(oldest, now);
            actions.push(Action::Scrub(Some(clamped)));
            Some(clamped)
        }
        other => other,
    };
    // Wrapped: on a phone the buttons go under the slider rather than past the edge.
    ui.horizontal_wrapped(|ui| {
        let mut t = scrub.unwrap_or(now);
        ui.spacing_mut().slider_width = (width - 330.0).max(110.0);
        let newest = now.max(oldest + 1e-6);
        let slider = ui
            .add(
                egui::Slider::new(&mut t, oldest..=newest)
                    .text(tr!("views-timeline-time"))
                    .suffix(" s")
                    // Shown to the millisecond, not rounded to it: a rounded value would read
                    // as a drag every frame.
                    .custom_formatter(|value, _| format!("{value:.3}")),
            )
            .on_hover_text(tr!("views-timeline-time-hover"));
        let slider = super::slider_keys::jump(ui, slider, &mut t, (oldest, newest), false);
        if slider.changed() {
            actions.push(Action::Scrub(Some(t)));
        }
        let scrubbing = scrub.is_some();
        if ui
            .add_enabled(scrubbing, egui::Button::new(tr!("views-timeline-fork")))
            .on_hover_text(tr!("views-timeline-fork-hover"))
            .clicked()
            && let Some(t) = scrub
        {
            actions.push(Action::Fork(t));
        }
        if ui
            .add_enabled(scrubbing, egui::Button::new(tr!("views-timeline-live")))
            .on_hover_text(tr!("views-timeline-live-hover"))
            .clicked()
        {
            actions.push(Action::Scrub(None));
        }
    });
    if let Some(t) = scrub {
        // One line, cut at the column's edge; the whole of it on hover.
        let text = cursor_values(session, t);
        ui.add(egui::Label::new(egui::RichText::new(&text).small().monospace()).truncate())
            .on_hover_text(text);
    } else {
        ui.label(
            egui::RichText::new(tr!("views-timeline-hint"))
                .small()
                .weak(),
        );
    }
    actions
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
        if run.simulation.controller().observer().is_some() {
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
