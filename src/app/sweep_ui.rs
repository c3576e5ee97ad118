//! The sweep map window: two parameters and their ranges, a metric, a map computed in the
//! background (progress, cancel), drawn as a heat map with a colour bar, a hover readout and
//! marks for the runs that diverged or that the step-size predictor rejects. A click loads a
//! cell's setting into the live runs.

use super::background::SweepTask;
use super::{FuzzyArmApp, Notice};
use crate::config::significant;
use crate::control::ControllerKind;
use eframe::egui;
use fuzzyarm_tune::sweep::{Axis, CellOutcome, SweepMap, SweepMetric, SweepSpec, colour};
use fuzzyarm_tune::{DEFAULT_RANGES, Parameter};

/// The parameters the workbench offers, with a label.
pub const PARAMETERS: [(&str, &str); 12] = [
    ("control.c", "c, 1/s"),
    ("control.observer.beta", "beta"),
    ("control.l2.lambda", "lambda"),
    ("control.smc.k", "K (SMC), N m"),
    ("control.smc.boundary_layer", "boundary layer"),
    ("control.pd.kp", "Kp"),
    ("control.pd.kd", "Kd"),
    ("control.observer.memberships", "memberships m"),
    ("control.observer.width_factor", "membership width"),
    ("plant.friction.coulomb", "Coulomb friction, N m"),
    ("plant.mass_scale", "mass mismatch (scale)"),
    ("simulation.control_period", "control period, s"),
];

pub fn parameter_label(path: &str) -> &str {
    PARAMETERS
        .iter()
        .find(|(p, _)| *p == path)
        .map_or(path, |(_, label)| label)
}

/// A parameter with its default range.
pub fn default_parameter(path: &str) -> Parameter {
    let (low, high, log) = DEFAULT_RANGES
        .iter()
        .find(|(p, ..)| *p == path)
        .map_or((0.0, 1.0, false), |&(_, low, high, log)| (low, high, log));
    Parameter {
        path: path.to_string(),
        low,
        high,
        log,
    }
}

/// The map's height in points (the colour bar beside it).
const MAP_HEIGHT: f32 = 300.0;
const COLOUR_BAR_WIDTH: f32 = 14.0;
/// Room for the colour bar's labels.
const COLOUR_BAR_LABELS: f32 = 64.0;
const AXIS_LABELS: f32 = 18.0;
/// Wall time a sweep may take of each frame in the browser, s (natively it runs on threads).
pub const SWEEP_BUDGET_SECONDS: f64 = 0.08;

/// The form and the map.
pub struct SweepPanel {
    pub open: bool,
    pub controller: ControllerKind,
    pub x: Parameter,
    pub y: Parameter,
    pub x_cells: usize,
    pub y_cells: usize,
    pub metric: SweepMetric,
    pub task: Option<SweepTask>,
    /// The cell last loaded into the live runs.
    pub loaded: Option<usize>,
    /// Where the start button and the map were drawn (published for the browser test).
    pub start_rect: Option<egui::Rect>,
    pub map_rect: Option<egui::Rect>,
    /// The top bar's button that opens the window.
    pub toggle_rect: Option<egui::Rect>,
}

impl Default for SweepPanel {
    fn default() -> Self {
        let mut x = default_parameter("control.c");
        x.low = 5.0;
        let mut y = default_parameter("control.observer.beta");
        y.low = 10.0;
        Self {
            open: false,
            controller: ControllerKind::Proposed,
            x,
            y,
            x_cells: 20,
            y_cells: 20,
            metric: SweepMetric::MaxAbsEAfter2s,
            task: None,
            loaded: None,
            start_rect: None,
            toggle_rect: None,
            map_rect: None,
        }
    }
}

impl SweepPanel {
    pub fn running(&self) -> bool {
        self.task.as_ref().is_some_and(SweepTask::running)
    }

    pub fn poll(&mut self, budget: f64) {
        if let Some(task) = &mut self.task {
            task.poll(budget);
        }
    }

    fn spec(&self) -> Result<SweepSpec, String> {
        if self.x.path == self.y.path {
            return Err("choose two different parameters".into());
        }
        let axis = |parameter: &Parameter, cells| {
            let checked = Parameter::new(
                &parameter.path,
                Some(&format!("{}..{}", parameter.low, parameter.high)),
            )
            .map_err(|e| e.to_string())?;
            Axis::new(
                Parameter {
                    log: parameter.log && parameter.low > 0.0,
                    ..checked
                },
                cells,
            )
            .map_err(|e| e.to_string())
        };
        Ok(SweepSpec {
            controller: self.controller,
            x: axis(&self.x, self.x_cells)?,
            y: axis(&self.y, self.y_cells)?,
            metric: self.metric,
        })
    }
}

fn parameter_ui(ui: &mut egui::Ui, id: &str, parameter: &mut Parameter, cells: &mut usize) {
    ui.horizontal(|ui| {
        let label = ui.label(format!("{id}:"));
        egui::ComboBox::from_id_salt(id)
            .selected_text(parameter_label(&parameter.path))
            .width(170.0)
            .show_ui(ui, |ui| {
                for (path, label) in PARAMETERS {
                    if ui.selectable_label(parameter.path == path, label).clicked() {
                        *parameter = default_parameter(path);
                    }
                }
            })
            .response
            .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        let speed = (parameter.high - parameter.low).abs() * 0.005;
        ui.add(
            egui::DragValue::new(&mut parameter.low)
                .speed(speed)
                .prefix("from "),
        );
        ui.add(
            egui::DragValue::new(&mut parameter.high)
                .speed(speed)
                .prefix("to "),
        );
        ui.checkbox(&mut parameter.log, "log")
            .on_hover_text("cells evenly spaced on a logarithmic scale (a positive range)");
        ui.add(
            egui::DragValue::new(cells)
                .range(fuzzyarm_tune::sweep::AXIS_CELLS)
                .suffix(" cells"),
        );
    });
}

pub fn sweep_window(ctx: &egui::Context, app: &mut FuzzyArmApp) {
    let mut open = app.sweep.open;
    egui::Window::new("Sweep map")
        .frame(super::window_frame(ctx, app.plots.smooth))
        .open(&mut open)
        .default_width(460.0)
        .default_pos([340.0, 90.0])
        .resizable(false)
        .show(ctx, |ui| sweep_ui(ui, app));
    app.sweep.open = open;
}

fn sweep_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    let panel = &mut app.sweep;
    let controllers = app.session.config().controllers.clone();
    ui.horizontal(|ui| {
        let label = ui.label("controller");
        egui::ComboBox::from_id_salt("sweep controller")
            .selected_text(panel.controller.name())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    ui.selectable_value(&mut panel.controller, kind, kind.name());
                }
            })
            .response
            .labelled_by(label.id);
        let label = ui.label("metric");
        egui::ComboBox::from_id_salt("sweep metric")
            .selected_text(panel.metric.label())
            .width(180.0)
            .show_ui(ui, |ui| {
                for metric in SweepMetric::ALL {
                    ui.selectable_value(&mut panel.metric, metric, metric.label());
                }
            })
            .response
            .labelled_by(label.id);
    });
    if !controllers.contains(&panel.controller) {
        ui.weak(format!(
            "{} is not among the live runs: the map still runs it on this configuration",
            panel.controller.name()
        ));
    }
    parameter_ui(ui, "x", &mut panel.x, &mut panel.x_cells);
    parameter_ui(ui, "y", &mut panel.y, &mut panel.y_cells);
    let spec = panel.spec();
    ui.horizontal(|ui| {
        if panel.running() {
            if ui.button("Cancel").clicked()
                && let Some(task) = &mut panel.task
            {
                task.cancel();
            }
        } else {
            let start = ui
                .add_enabled(spec.is_ok(), egui::Button::new("Compute map"))
                .on_hover_text(
                    "one run per cell over the horizon, in the background: natively on threads, \
                     in the browser in a slice of every frame",
                );
            panel.start_rect = Some(start.rect);
            if start.clicked()
                && let Ok(spec) = &spec
            {
                panel.loaded = None;
                panel.task = Some(SweepTask::start(app.session.config(), spec.clone()));
            }
        }
        if let Err(problem) = &spec {
            ui.colored_label(ui.visuals().error_fg_color, problem);
        } else if let Ok(spec) = &spec {
            ui.weak(format!(
                "{} runs of {} s",
                spec.cell_count(),
                app.session.config().simulation.horizon
            ));
        }
    });
    let Some(task) = &panel.task else {
        ui.weak("no map yet");
        return;
    };
    let (done, total) = (task.map.done(), task.map.cells.len());
    let state = if task.running() {
        "computing"
    } else if task.cancelled {
        "cancelled"
    } else if task.failure.is_some() {
        "stopped"
    } else {
        "done"
    };
    ui.add(
        egui::ProgressBar::new(done as f32 / total.max(1) as f32)
            .text(format!(
                "{state}: {done} / {total} runs, {:.1} s",
                task.elapsed()
            ))
            .desired_height(16.0),
    );
    if let Some(failure) = &task.failure {
        ui.colored_label(ui.visuals().error_fg_color, failure);
    }
    let (clicked, grid) = map_ui(ui, &task.map, &task.base, panel.loaded);
    panel.map_rect = Some(grid);
    if let Some(index) = clicked {
        let spec = task.map.spec.clone();
        match spec.config(app.session.config(), index) {
            Ok(config) => {
                let (x, y) = spec.values(app.session.config(), index);
                app.sweep.loaded = Some(index);
                app.apply_config(config);
                if !matches!(app.notice, Some(Notice::Error(_))) {
                    app.notice = Some(Notice::Info(format!(
                        "loaded the map's cell: {} = {}, {} = {}",
                        spec.x.parameter.path,
                        crate::config::short_number(x),
                        spec.y.parameter.path,
                        crate::config::short_number(y)
                    )));
                }
            }
            Err(error) => {
                app.notice = Some(Notice::Error(super::error::AppError::Sweep(error)));
            }
        }
    }
}

/// Text for a value on the colour bar or in the readout: four significant digits.
fn value_text(value: f64) -> String {
    significant(value, 4)
}

/// Draws the map; returns the cell clicked, and the cells' rectangle.
fn map_ui(
    ui: &mut egui::Ui,
    map: &SweepMap,
    base: &crate::config::Config,
    loaded: Option<usize>,
) -> (Option<usize>, egui::Rect) {
    let spec = &map.spec;
    let scale = map.scale();
    let width = ui.available_width().max(200.0);
    let (rect, response) = ui.allocate_exact_size(
        egui::vec2(width, MAP_HEIGHT + 3.0 * AXIS_LABELS),
        egui::Sense::click(),
    );
    let grid = egui::Rect::from_min_max(
        rect.min + egui::vec2(AXIS_LABELS + 44.0, AXIS_LABELS),
        egui::pos2(
            rect.max.x - COLOUR_BAR_WIDTH - COLOUR_BAR_LABELS,
            rect.min.y + AXIS_LABELS + MAP_HEIGHT,
        ),
    );
    let painter = ui.painter_at(rect);
    let (columns, rows) = (spec.x.cells, spec.y.cells);
    let cell_size = egui::vec2(grid.width() / columns as f32, grid.height() / rows as f32);
    let cell_rect = |index: usize| {
        let (column, row) = spec.position(index);
        // Row 0 (the low end of y) at the bottom.
        let min = egui::pos2(
            grid.min.x + column as f32 * cell_size.x,
            grid.max.y - (row + 1) as f32 * cell_size.y,
        );
        egui::Rect::from_min_size(min, cell_size)
    };
    let text = ui.visuals().text_color();
    let missing = ui.visuals().faint_bg_color;
    for (index, cell) in map.cells.iter().enumerate() {
        let r = cell_rect(index);
        let Some(cell) = cell else {
            painter.rect_filled(r, 0.0, missing);
            continue;
        };
        let fill = match (&cell.outcome, scale) {
            (CellOutcome::Measured(v), Some(scale)) => {
                let [red, green, blue] = colour(scale.position(*v));
                egui::Color32::from_rgb(red, green, blue)
            }
            (CellOutcome::Diverged(_), _) => egui::Color32::from_gray(110),
            _ => egui::Color32::from_gray(60),
        };
        painter.rect_filled(r, 0.0, fill);
        if matches!(cell.outcome, CellOutcome::Diverged(_)) {
            let d = r.shrink(r.width().min(r.height()) * 0.2);
            let stroke = egui::Stroke::new(1.5, egui::Color32::BLACK);
            painter.line_segment([d.left_top(), d.right_bottom()], stroke);
            painter.line_segment([d.right_top(), d.left_bottom()], stroke);
        }
        if cell.rejected {
            painter.circle_stroke(
                r.center(),
                r.width().min(r.height()) * 0.25,
                egui::Stroke::new(1.5, egui::Color32::WHITE),
            );
        }
    }
    if let Some(index) = loaded.filter(|&i| i < map.cells.len()) {
        painter.rect_stroke(
            cell_rect(index),
            0.0,
            egui::Stroke::new(2.0, text),
            egui::StrokeKind::Inside,
        );
    }
    // Axis labels: the ends and the middle of each range.
    let font = egui::FontId::proportional(11.0);
    let dt = base.simulation.dt;
    let short = |v: f64| significant(v, 3);
    for (i, anchor) in [
        (0, egui::Align2::LEFT_TOP),
        (columns / 2, egui::Align2::CENTER_TOP),
        (columns - 1, egui::Align2::RIGHT_TOP),
    ] {
        let x = grid.min.x + (i as f32 + 0.5) * cell_size.x;
        painter.text(
            egui::pos2(x, grid.max.y + 2.0),
            anchor,
            short(spec.x.value(i, dt)),
            font.clone(),
            text,
        );
    }
    painter.text(
        egui::pos2(grid.center().x, grid.max.y + AXIS_LABELS),
        egui::Align2::CENTER_TOP,
        parameter_label(&spec.x.parameter.path),
        font.clone(),
        text,
    );
    for (j, anchor) in [
        (0, egui::Align2::RIGHT_BOTTOM),
        (rows / 2, egui::Align2::RIGHT_CENTER),
        (rows - 1, egui::Align2::RIGHT_TOP),
    ] {
        let y = grid.max.y - (j as f32 + 0.5) * cell_size.y;
        painter.text(
            egui::pos2(grid.min.x - 3.0, y),
            anchor,
            short(spec.y.value(j, dt)),
            font.clone(),
            text,
        );
    }
    let y_name = painter.layout_no_wrap(
        parameter_label(&spec.y.parameter.path).to_string(),
        font.clone(),
        text,
    );
    painter.add(
        egui::epaint::TextShape::new(
            egui::pos2(rect.min.x, grid.center().y + y_name.size().x / 2.0),
            y_name,
            text,
        )
        .with_angle(-std::f32::consts::FRAC_PI_2),
    );
    colour_bar_ui(&painter, grid, scale, map.spec.metric, text, &font);
    // The readout and the click.
    let hovered = response.hover_pos().filter(|p| grid.contains(*p)).map(|p| {
        let column = (((p.x - grid.min.x) / cell_size.x) as usize).min(columns - 1);
        let row = (((grid.max.y - p.y) / cell_size.y) as usize).min(rows - 1);
        spec.index(column, row)
    });
    if let Some(index) = hovered {
        painter.rect_stroke(
            cell_rect(index),
            0.0,
            egui::Stroke::new(1.0, text),
            egui::StrokeKind::Inside,
        );
        let (x, y) = spec.values(base, index);
        response.clone().on_hover_ui_at_pointer(|ui| {
            ui.label(format!(
                "{} = {}\n{} = {}",
                spec.x.parameter.path,
                short(x),
                spec.y.parameter.path,
                short(y)
            ));
            match map.cells[index].as_ref() {
                None => ui.weak("not computed yet"),
                Some(cell) => {
                    let outcome = match &cell.outcome {
                        CellOutcome::Measured(v) => {
                            format!("{} = {}", spec.metric.label(), value_text(*v))
                        }
                        CellOutcome::Unmeasured => {
                            format!("{} does not measure this metric", spec.controller.name())
                        }
                        CellOutcome::Diverged(d) => {
                            format!("diverged at t = {:.3} s: {}", d.time, d.reason)
                        }
                        CellOutcome::Invalid(message) => format!("not a valid setting: {message}"),
                    };
                    ui.label(outcome);
                    if let Some(metrics) = &cell.metrics {
                        let peak = metrics.peak_abs_tau.iter().copied().fold(0.0, f64::max);
                        ui.weak(format!("peak |tau| = {peak:.1} N m"));
                    }
                    if cell.rejected {
                        ui.colored_label(
                            ui.visuals().warn_fg_color,
                            "the step-size predictor rejects this setting",
                        );
                    }
                    ui.weak("click: load this setting into the live runs")
                }
            };
        });
    }
    ui.horizontal_wrapped(|ui| {
        ui.weak(
            "crossed grey: diverged   white ring: the step-size predictor rejects it   \
             dark: not measured or not valid",
        );
    });
    (hovered.filter(|_| response.clicked()), grid)
}

fn colour_bar_ui(
    painter: &egui::Painter,
    grid: egui::Rect,
    scale: Option<fuzzyarm_tune::sweep::ColourScale>,
    metric: SweepMetric,
    text: egui::Color32,
    font: &egui::FontId,
) {
    let bar = egui::Rect::from_min_max(
        egui::pos2(grid.max.x + 8.0, grid.min.y),
        egui::pos2(grid.max.x + 8.0 + COLOUR_BAR_WIDTH, grid.max.y),
    );
    // The metric names the map, above it.
    painter.text(
        egui::pos2(grid.center().x, grid.min.y - 3.0),
        egui::Align2::CENTER_BOTTOM,
        metric.label(),
        font.clone(),
        text,
    );
    let Some(scale) = scale else {
        return;
    };
    let steps = 40;
    for k in 0..steps {
        let (t0, t1) = (k as f32 / steps as f32, (k + 1) as f32 / steps as f32);
        let [r, g, b] = colour(f64::from(t0));
        painter.rect_filled(
            egui::Rect::from_min_max(
                egui::pos2(bar.min.x, bar.max.y - t1 * bar.height()),
                egui::pos2(bar.max.x, bar.max.y - t0 * bar.height()),
            ),
            0.0,
            egui::Color32::from_rgb(r, g, b),
        );
    }
    for (t, anchor) in [
        (0.0, egui::Align2::LEFT_BOTTOM),
        (0.5, egui::Align2::LEFT_CENTER),
        (1.0, egui::Align2::LEFT_TOP),
    ] {
        painter.text(
            egui::pos2(bar.max.x + 3.0, bar.max.y - t * bar.height()),
            anchor,
            value_text(scale.value(f64::from(t))),
            font.clone(),
            text,
        );
    }
    if scale.log {
        painter.text(
            egui::pos2(bar.max.x + 3.0, bar.max.y + 2.0),
            egui::Align2::LEFT_TOP,
            "log",
            font.clone(),
            text,
        );
    }
}
