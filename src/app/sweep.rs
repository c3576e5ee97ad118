//! The sweep map window: two parameters and their ranges, a metric, a map computed in the
//! background ([`Job`]: a rayon pool natively, the batch workers or frame slices in the
//! browser) with progress and
//! cancel, drawn as a heat map with a colour bar, a hover readout and marks for the runs that
//! diverged or that the step-size predictor rejects. A click loads a cell's setting into the
//! live runs.

use super::action::Action;
use super::job::{Job, Runner, State, Work};
use super::rects;
use super::style;
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::{short_number, significant};
use crate::metrics::{METRICS, Metric};
use eframe::egui;
use fuzzyarm_tune::sweep::{Axis, Cell, CellOutcome, ColourScale, SweepMap, SweepSpec, colour};
use fuzzyarm_tune::{Parameter, TUNABLE};

/// A parameter with its default range ([`TUNABLE`]; 0..1 for another).
pub fn default_parameter(path: &str) -> Parameter {
    Parameter::new(path, None).unwrap_or(Parameter {
        path: path.to_string(),
        low: 0.0,
        high: 1.0,
        log: false,
    })
}

/// A parameter's label (its path when it has none).
pub fn parameter_label(path: &str) -> &str {
    fuzzyarm_tune::tunable_at(path).map_or(path, |t| t.label)
}

/// The map's height in points (the colour bar beside it).
const MAP_HEIGHT: f32 = 300.0;
const COLOUR_BAR_WIDTH: f32 = 14.0;
/// Room for the colour bar's labels.
const COLOUR_BAR_LABELS: f32 = 64.0;
const AXIS_LABELS: f32 = 18.0;
/// Wall time a sweep may take of each frame in the browser, s (natively it runs on threads).
pub const SWEEP_BUDGET_SECONDS: f64 = 0.08;

/// Threads a sweep runs on natively: all cores but one, which the live runs and the frame keep.
#[cfg(not(target_arch = "wasm32"))]
pub fn sweep_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().saturating_sub(1).max(1))
}

/// A map's cells, computed one run each.
pub struct SweepWork {
    base: Config,
    spec: SweepSpec,
    #[cfg(target_arch = "wasm32")]
    engine: PageEngine,
}

/// How the page computes a map: on its workers, or in its frames.
#[cfg(target_arch = "wasm32")]
enum PageEngine {
    Workers {
        batch: super::pool::Batch,
        /// Per cell: no reply yet.
        pending: Vec<bool>,
        left: usize,
    },
    Frames {
        job: Box<fuzzyarm_tune::sweep::SweepJob>,
        why: String,
    },
}

impl SweepWork {
    pub fn new(base: &Config, spec: SweepSpec) -> Self {
        #[cfg(target_arch = "wasm32")]
        let engine = {
            let batch = fuzzyarm_tune::batch::Task::cells(base, &spec)
                .and_then(|tasks| super::pool::Batch::submit(&tasks));
            let cells = spec.cell_count();
            match batch {
                Ok(batch) => PageEngine::Workers {
                    batch,
                    pending: vec![true; cells],
                    left: cells,
                },
                Err(why) => PageEngine::Frames {
                    job: Box::new(fuzzyarm_tune::sweep::SweepJob::new(base, spec.clone())),
                    why,
                },
            }
        };
        Self {
            base: base.clone(),
            spec,
            #[cfg(target_arch = "wasm32")]
            engine,
        }
    }

    /// Takes in the workers' cells; on a problem, the cells still to come go to the frames.
    #[cfg(target_arch = "wasm32")]
    fn collect(&mut self, report: &mut dyn FnMut((usize, Cell))) -> Option<bool> {
        use fuzzyarm_tune::batch::Reply;
        let PageEngine::Workers {
            batch,
            pending,
            left,
        } = &mut self.engine
        else {
            return None;
        };
        let problem = match batch.poll() {
            Ok(replies) => replies.into_iter().find_map(|(task, reply)| match reply {
                Reply::Cell { cell, .. } if pending.get(task) == Some(&true) => {
                    pending[task] = false;
                    *left -= 1;
                    report((task, Cell::from(cell)));
                    None
                }
                Reply::Failed(why) => Some(format!("a worker could not compute a cell: {why}")),
                _ => None,
            }),
            Err(why) => Some(why),
        };
        let Some(why) = problem else {
            return Some(*left == 0);
        };
        let remaining = (0..pending.len()).filter(|&i| pending[i]).collect();
        self.engine = PageEngine::Frames {
            job: Box::new(fuzzyarm_tune::sweep::SweepJob::over(
                &self.base,
                self.spec.clone(),
                remaining,
            )),
            why,
        };
        None
    }
}

impl Work for SweepWork {
    /// A cell's index and the cell.
    type Update = (usize, Cell);

    #[cfg(not(target_arch = "wasm32"))]
    fn run(
        self,
        report: &(dyn Fn(Self::Update) -> bool + Sync),
        cancel: &std::sync::atomic::AtomicBool,
    ) -> bool {
        use rayon::prelude::*;
        use std::sync::atomic::Ordering;
        let Ok(pool) = rayon::ThreadPoolBuilder::new()
            .num_threads(sweep_threads())
            .build()
        else {
            return false;
        };
        let gone = std::sync::atomic::AtomicBool::new(false);
        pool.install(|| {
            (0..self.spec.cell_count())
                .into_par_iter()
                .for_each(|index| {
                    if cancel.load(Ordering::Relaxed) || gone.load(Ordering::Relaxed) {
                        return;
                    }
                    let cell = fuzzyarm_tune::sweep::evaluate_cell(&self.base, &self.spec, index);
                    if !report((index, cell)) {
                        gone.store(true, Ordering::Relaxed);
                    }
                });
        });
        !(cancel.load(Ordering::Relaxed) || gone.load(Ordering::Relaxed))
    }

    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool {
        if let Some(finished) = self.collect(report) {
            return finished;
        }
        match &mut self.engine {
            PageEngine::Frames { job, .. } => {
                job.advance(budget, |index, cell| report((index, cell)))
            }
            PageEngine::Workers { .. } => false,
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> super::job::Runner {
        use super::job::Runner;
        match &self.engine {
            PageEngine::Workers { batch, .. } => Runner::Workers(batch.workers()),
            PageEngine::Frames { why, .. } => Runner::Frames(why.clone()),
        }
    }
}

/// A map being computed, or done.
pub struct SweepTask {
    pub map: SweepMap,
    /// The configuration the map was computed on.
    pub base: Config,
    job: Job<SweepWork>,
}

impl SweepTask {
    pub fn start(base: &Config, spec: SweepSpec) -> Self {
        Self {
            map: SweepMap::new(spec.clone()),
            base: base.clone(),
            job: Job::start(SweepWork::new(base, spec)),
        }
    }

    pub fn running(&self) -> bool {
        self.job.running()
    }

    pub fn state(&self) -> State {
        self.job.state()
    }

    pub fn elapsed(&self) -> f64 {
        self.job.elapsed()
    }

    pub fn runner(&self) -> &Runner {
        self.job.runner()
    }

    /// Collects finished cells; in the browser, works for about `budget` seconds first.
    pub fn poll(&mut self, budget: f64) {
        self.job.poll(budget, place_in(&mut self.map.cells));
    }

    /// Stops after the cells under way; the finished ones stay on the map.
    pub fn cancel(&mut self) {
        self.job.cancel(place_in(&mut self.map.cells));
    }

    /// How the map stands, in a word.
    fn state_word(&self) -> &'static str {
        match self.state() {
            State::Running => "computing",
            State::Cancelled => "cancelled",
            State::Stopped => "stopped",
            State::Finished => "done",
        }
    }
}

/// Puts each finished cell in its place.
fn place_in(cells: &mut [Option<Cell>]) -> impl FnMut((usize, Cell)) + '_ {
    |(index, cell)| {
        if let Some(slot) = cells.get_mut(index) {
            *slot = Some(cell);
        }
    }
}

/// What the map is computed for: a controller, two parameters and their cells, a metric.
pub struct SweepForm {
    pub controller: ControllerKind,
    pub x: Parameter,
    pub y: Parameter,
    pub x_cells: usize,
    pub y_cells: usize,
    pub metric: &'static Metric,
}

impl Default for SweepForm {
    fn default() -> Self {
        let mut x = default_parameter("control.c");
        x.low = 5.0;
        let mut y = default_parameter("control.observer.beta");
        // The map opens on the region where the observer adapts and the torque stays near the
        // arm's 850 N m (beyond 1e5 the peak passes it on paper-friction); the tuner searches on
        // to 1e6.
        y.low = 10.0;
        y.high = 1e5;
        Self {
            controller: ControllerKind::Proposed,
            x,
            y,
            x_cells: 20,
            y_cells: 20,
            metric: crate::metrics::metric("max_abs_e_after_2s").unwrap_or(&METRICS[0]),
        }
    }
}

impl SweepForm {
    pub fn spec(&self) -> Result<SweepSpec, String> {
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

/// The window: the form and the map.
#[derive(Default)]
pub struct SweepView {
    pub open: bool,
    pub form: SweepForm,
    pub task: Option<SweepTask>,
    /// The cell last loaded into the live runs.
    pub loaded: Option<usize>,
}

impl SweepView {
    pub fn running(&self) -> bool {
        self.task.as_ref().is_some_and(SweepTask::running)
    }

    /// Running on the frames' time ([`Runner::needs_every_frame`]).
    pub fn needs_every_frame(&self) -> bool {
        self.task
            .as_ref()
            .is_some_and(|task| task.running() && task.runner().needs_every_frame())
    }

    pub fn poll(&mut self, budget: f64) {
        if let Some(task) = &mut self.task {
            task.poll(budget);
        }
    }

    /// The window over `ctx`, on the live configuration.
    pub fn window(&mut self, ctx: &egui::Context, smooth: bool, config: &Config) -> Vec<Action> {
        let mut open = self.open;
        let shown = style::window(
            ctx,
            "Sweep map",
            (smooth, &mut open),
            (460.0, [340.0, 90.0]),
            |ui| self.show(ui, config),
        );
        self.open = open;
        shown.unwrap_or_default()
    }

    fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        form_ui(ui, &mut self.form, config);
        let spec = self.form.spec();
        ui.horizontal(|ui| {
            if self.running() {
                if ui.button("Cancel").clicked()
                    && let Some(task) = &mut self.task
                {
                    task.cancel();
                }
            } else {
                let start = ui
                    .add_enabled(spec.is_ok(), egui::Button::new("Compute map"))
                    .on_hover_text(
                        "one run per cell over the horizon, in the background: natively on \
                         threads, in the browser on Web Workers (every core while paused), or \
                         in a slice of every frame where there are none",
                    );
                rects::record(ui.ctx(), "sweep.start", start.rect);
                if start.clicked()
                    && let Ok(spec) = &spec
                {
                    self.loaded = None;
                    self.task = Some(SweepTask::start(config, spec.clone()));
                }
            }
            match &spec {
                Err(problem) => {
                    ui.colored_label(ui.visuals().error_fg_color, problem);
                }
                Ok(spec) => {
                    ui.weak(format!(
                        "{} runs of {} s",
                        spec.cell_count(),
                        config.simulation.horizon
                    ));
                }
            }
        });
        let Some(task) = &self.task else {
            ui.weak("no map yet");
            return Vec::new();
        };
        progress_ui(ui, task);
        let (clicked, grid) = map_ui(ui, &task.map, &task.base, self.loaded);
        rects::record(ui.ctx(), "sweep.map", grid);
        let Some(index) = clicked else {
            return Vec::new();
        };
        let spec = &task.map.spec;
        match spec.config(config, index) {
            Ok(loaded) => {
                let (x, y) = spec.values(config, index);
                self.loaded = Some(index);
                vec![Action::ApplyAndSay {
                    config: Box::new(loaded),
                    note: format!(
                        "loaded the map's cell: {} = {}, {} = {}",
                        spec.x.parameter.path,
                        short_number(x),
                        spec.y.parameter.path,
                        short_number(y)
                    ),
                }]
            }
            Err(error) => vec![Action::Fail(super::error::AppError::Sweep(error))],
        }
    }

    /// The map's state for the page status.
    pub fn status(&self) -> serde_json::Value {
        let Some(task) = &self.task else {
            return serde_json::Value::Null;
        };
        serde_json::json!({
            "running": task.running(),
            "cancelled": task.state() == State::Cancelled,
            "done": task.map.done(),
            "cells": task.map.cells.len(),
            "seconds": task.elapsed(),
            "runner": task.runner().describe(),
            "workers": match task.runner() {
                Runner::Workers(n) => *n,
                _ => 0,
            },
            "fallback": match task.runner() {
                Runner::Frames(why) => Some(why.as_str()),
                _ => None,
            },
            "controller": task.map.spec.controller.name(),
            "x": task.map.spec.x.parameter.path,
            "y": task.map.spec.y.parameter.path,
            "lowest": task.map.lowest().and_then(|(_, cell)| cell.value()),
            "median_cell_ms": task.map.median_run_seconds().map(|s| 1000.0 * s),
        })
    }
}

/// The controller, the metric and the two axes.
fn form_ui(ui: &mut egui::Ui, form: &mut SweepForm, config: &Config) {
    ui.horizontal(|ui| {
        let label = ui.label("controller");
        egui::ComboBox::from_id_salt("sweep controller")
            .selected_text(form.controller.name())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    ui.selectable_value(&mut form.controller, kind, kind.name());
                }
            })
            .response
            .labelled_by(label.id);
        let label = ui.label("metric");
        egui::ComboBox::from_id_salt("sweep metric")
            .selected_text(form.metric.label_with_unit())
            .width(180.0)
            .show_ui(ui, |ui| {
                for metric in METRICS {
                    ui.selectable_value(&mut form.metric, metric, metric.label_with_unit());
                }
            })
            .response
            .labelled_by(label.id);
    });
    if !config.controllers.contains(&form.controller) {
        ui.weak(format!(
            "{} is not among the live runs: the map still runs it on this configuration",
            form.controller.name()
        ));
    }
    parameter_ui(ui, "x", &mut form.x, &mut form.x_cells);
    parameter_ui(ui, "y", &mut form.y, &mut form.y_cells);
}

fn parameter_ui(ui: &mut egui::Ui, id: &str, parameter: &mut Parameter, cells: &mut usize) {
    ui.horizontal(|ui| {
        let label = ui.label(format!("{id}:"));
        egui::ComboBox::from_id_salt(id)
            .selected_text(parameter_label(&parameter.path))
            .width(170.0)
            .show_ui(ui, |ui| {
                for tunable in TUNABLE {
                    if ui
                        .selectable_label(parameter.path == tunable.path, tunable.label)
                        .clicked()
                    {
                        *parameter = default_parameter(tunable.path);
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

fn progress_ui(ui: &mut egui::Ui, task: &SweepTask) {
    let (done, total) = (task.map.done(), task.map.cells.len());
    ui.add(
        egui::ProgressBar::new(done as f32 / total.max(1) as f32)
            .text(format!(
                "{}: {done} / {total} runs, {:.1} s on {}",
                task.state_word(),
                task.elapsed(),
                task.runner().describe()
            ))
            .desired_height(16.0),
    );
    if let Runner::Frames(why) = task.runner() {
        ui.label(format!(
            "No batch workers ({why}): the map is computed in a slice of each frame, slower."
        ))
        .on_hover_text(
            "README, \"The web build\": the page's workers and what happens without them",
        );
    }
    if task.state() == State::Stopped && !task.map.complete() {
        ui.colored_label(
            ui.visuals().error_fg_color,
            "the sweep's threads stopped before the map was complete",
        );
    }
}

/// Text for a value on the colour bar or in the readout: four significant digits.
fn value_text(value: f64) -> String {
    significant(value, 4)
}

/// Where the map's cells are drawn.
struct Grid {
    rect: egui::Rect,
    columns: usize,
    rows: usize,
    cell: egui::Vec2,
}

impl Grid {
    fn new(rect: egui::Rect, spec: &SweepSpec) -> Self {
        let rect = egui::Rect::from_min_max(
            rect.min + egui::vec2(AXIS_LABELS + 44.0, AXIS_LABELS),
            egui::pos2(
                rect.max.x - COLOUR_BAR_WIDTH - COLOUR_BAR_LABELS,
                rect.min.y + AXIS_LABELS + MAP_HEIGHT,
            ),
        );
        let (columns, rows) = (spec.x.cells, spec.y.cells);
        let cell = egui::vec2(rect.width() / columns as f32, rect.height() / rows as f32);
        Self {
            rect,
            columns,
            rows,
            cell,
        }
    }

    /// Cell `index`'s rectangle; row 0 (the low end of y) at the bottom.
    fn cell_rect(&self, spec: &SweepSpec, index: usize) -> egui::Rect {
        let (column, row) = spec.position(index);
        let min = egui::pos2(
            self.rect.min.x + column as f32 * self.cell.x,
            self.rect.max.y - (row + 1) as f32 * self.cell.y,
        );
        egui::Rect::from_min_size(min, self.cell)
    }

    /// The cell under `pointer`.
    fn cell_at(&self, spec: &SweepSpec, pointer: egui::Pos2) -> Option<usize> {
        self.rect.contains(pointer).then(|| {
            let column =
                (((pointer.x - self.rect.min.x) / self.cell.x) as usize).min(self.columns - 1);
            let row = (((self.rect.max.y - pointer.y) / self.cell.y) as usize).min(self.rows - 1);
            spec.index(column, row)
        })
    }
}

/// Draws the map; returns the cell clicked, and the cells' rectangle.
fn map_ui(
    ui: &mut egui::Ui,
    map: &SweepMap,
    base: &Config,
    loaded: Option<usize>,
) -> (Option<usize>, egui::Rect) {
    let spec = &map.spec;
    let scale = map.scale();
    let width = ui.available_width().max(200.0);
    let (rect, response) = ui.allocate_exact_size(
        egui::vec2(width, MAP_HEIGHT + 3.0 * AXIS_LABELS),
        egui::Sense::click(),
    );
    let grid = Grid::new(rect, spec);
    let painter = ui.painter_at(rect);
    let text = ui.visuals().text_color();
    cells_ui(&painter, &grid, map, scale, ui.visuals().faint_bg_color);
    if let Some(index) = loaded.filter(|&i| i < map.cells.len()) {
        painter.rect_stroke(
            grid.cell_rect(spec, index),
            0.0,
            egui::Stroke::new(2.0, text),
            egui::StrokeKind::Inside,
        );
    }
    axes_ui(&painter, &grid, rect, spec, base.simulation.dt, text);
    colour_bar_ui(&painter, grid.rect, scale, spec.metric, text);
    let hovered = response.hover_pos().and_then(|p| grid.cell_at(spec, p));
    if let Some(index) = hovered {
        painter.rect_stroke(
            grid.cell_rect(spec, index),
            0.0,
            egui::Stroke::new(1.0, text),
            egui::StrokeKind::Inside,
        );
        response
            .clone()
            .on_hover_ui_at_pointer(|ui| readout_ui(ui, map, base, index));
    }
    ui.horizontal_wrapped(|ui| {
        ui.weak(
            "crossed grey: diverged   white ring: the step-size predictor rejects it   \
             dark: not measured or not valid",
        );
    });
    (hovered.filter(|_| response.clicked()), grid.rect)
}

/// Each cell in its colour, with the marks for a divergence and a rejected step.
fn cells_ui(
    painter: &egui::Painter,
    grid: &Grid,
    map: &SweepMap,
    scale: Option<ColourScale>,
    missing: egui::Color32,
) {
    for (index, cell) in map.cells.iter().enumerate() {
        let r = grid.cell_rect(&map.spec, index);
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
}

/// The axes' labels: the ends and the middle of each range, and the parameters' names.
fn axes_ui(
    painter: &egui::Painter,
    grid: &Grid,
    rect: egui::Rect,
    spec: &SweepSpec,
    dt: f64,
    text: egui::Color32,
) {
    let font = egui::FontId::proportional(11.0);
    let short = |v: f64| significant(v, 3);
    let (columns, rows, cell) = (grid.columns, grid.rows, grid.cell);
    for (i, anchor) in [
        (0, egui::Align2::LEFT_TOP),
        (columns / 2, egui::Align2::CENTER_TOP),
        (columns - 1, egui::Align2::RIGHT_TOP),
    ] {
        let x = grid.rect.min.x + (i as f32 + 0.5) * cell.x;
        painter.text(
            egui::pos2(x, grid.rect.max.y + 2.0),
            anchor,
            short(spec.x.value(i, dt)),
            font.clone(),
            text,
        );
    }
    painter.text(
        egui::pos2(grid.rect.center().x, grid.rect.max.y + AXIS_LABELS),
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
        let y = grid.rect.max.y - (j as f32 + 0.5) * cell.y;
        painter.text(
            egui::pos2(grid.rect.min.x - 3.0, y),
            anchor,
            short(spec.y.value(j, dt)),
            font.clone(),
            text,
        );
    }
    let y_name = painter.layout_no_wrap(
        parameter_label(&spec.y.parameter.path).to_string(),
        font,
        text,
    );
    painter.add(
        egui::epaint::TextShape::new(
            egui::pos2(rect.min.x, grid.rect.center().y + y_name.size().x / 2.0),
            y_name,
            text,
        )
        .with_angle(-std::f32::consts::FRAC_PI_2),
    );
}

/// The hovered cell: its two values, the metric, the peak torque, or why there is none.
fn readout_ui(ui: &mut egui::Ui, map: &SweepMap, base: &Config, index: usize) {
    let spec = &map.spec;
    let short = |v: f64| significant(v, 3);
    let (x, y) = spec.values(base, index);
    ui.label(format!(
        "{} = {}\n{} = {}",
        spec.x.parameter.path,
        short(x),
        spec.y.parameter.path,
        short(y)
    ));
    let Some(cell) = map.cells[index].as_ref() else {
        ui.weak("not computed yet");
        return;
    };
    let outcome = match &cell.outcome {
        CellOutcome::Measured(v) => {
            format!("{} = {}", spec.metric.label_with_unit(), value_text(*v))
        }
        CellOutcome::Unmeasured => {
            format!("{} does not measure this metric", spec.controller.name())
        }
        CellOutcome::Diverged(d) => format!("diverged at t = {:.3} s: {}", d.time, d.reason),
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
    ui.weak("click: load this setting into the live runs");
}

fn colour_bar_ui(
    painter: &egui::Painter,
    grid: egui::Rect,
    scale: Option<ColourScale>,
    metric: &Metric,
    text: egui::Color32,
) {
    let font = egui::FontId::proportional(11.0);
    let bar = egui::Rect::from_min_max(
        egui::pos2(grid.max.x + 8.0, grid.min.y),
        egui::pos2(grid.max.x + 8.0 + COLOUR_BAR_WIDTH, grid.max.y),
    );
    // The metric names the map, above it.
    painter.text(
        egui::pos2(grid.center().x, grid.min.y - 3.0),
        egui::Align2::CENTER_BOTTOM,
        metric.label_with_unit(),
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
            font,
            text,
        );
    }
}
