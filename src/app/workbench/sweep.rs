//! The sweep map window: two parameters and their ranges, a metric, a map computed in the
//! background ([`Job`]: a rayon pool natively, the batch workers or frame slices in the
//! browser) with progress and
//! cancel, drawn as a heat map with a colour bar, a hover readout and marks for the runs that
//! diverged or that the step-size predictor rejects. A click loads a cell's setting into the
//! live runs.

use super::job::{Job, Runner, RunnerStatus, State, Task, Work};
use super::parameter::{controller_ui, default_parameter, metric_with_unit, parameter_label};
use super::start::start_row;
use super::sweep_map::map_ui;
use crate::app::action::{Action, Window};
use crate::app::lang::tr;
use crate::app::layout::rects;
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::short_number;
use crate::metrics::{METRICS, Metric};
use eframe::egui;
use fuzzyarm_tune::sweep::{Axis, Cell, SweepMap, SweepSpec};
use fuzzyarm_tune::{Parameter, TUNABLE};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::AtomicBool;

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
    engine: super::pool::PageEngine<Box<fuzzyarm_tune::sweep::SweepJob>>,
}

impl SweepWork {
    pub fn new(base: &Config, spec: SweepSpec) -> Self {
        #[cfg(target_arch = "wasm32")]
        let engine = super::pool::PageEngine::start(
            spec.cell_count(),
            fuzzyarm_tune::batch::Task::cells(base, &spec),
            |cells| {
                Box::new(fuzzyarm_tune::sweep::SweepJob::over(
                    base,
                    spec.clone(),
                    cells,
                ))
            },
        );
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
        let take = |index, reply| match reply {
            Reply::Cell { cell, .. } => {
                report((index, Cell::from(cell)));
                true
            }
            _ => false,
        };
        let (base, spec) = (&self.base, &self.spec);
        self.engine.collect("compute a cell", take, |cells| {
            Box::new(fuzzyarm_tune::sweep::SweepJob::over(
                base,
                spec.clone(),
                cells,
            ))
        })
    }
}

impl Work for SweepWork {
    /// A cell's index and the cell.
    type Update = (usize, Cell);

    #[cfg(not(target_arch = "wasm32"))]
    fn run(self, report: super::job::Report<'_, Self::Update>, cancel: &AtomicBool) -> bool {
        let cells = (self.spec.cell_count(), sweep_threads());
        super::job::run_parallel(cells, cancel, report, |index| {
            (
                index,
                fuzzyarm_tune::sweep::evaluate_cell(&self.base, &self.spec, index),
            )
        })
    }

    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool {
        if let Some(finished) = self.collect(report) {
            return finished;
        }
        match &mut self.engine {
            super::pool::PageEngine::Frames { frames, .. } => {
                frames.advance(budget, |index, cell| report((index, cell)))
            }
            super::pool::PageEngine::Workers { .. } => false,
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> super::job::Runner {
        self.engine.runner()
    }
}

/// A map being computed, or done.
pub struct SweepTask {
    pub map: SweepMap,
    /// The configuration the map was computed on.
    pub base: Config,
    job: Job<SweepWork>,
}

impl Task for SweepTask {
    super::job::job_in_field!(SweepWork);
    /// Puts each finished cell in its place; on a cancel, the finished ones stay on the map.
    fn arrived(&mut self, cells: Vec<(usize, Cell)>, _: &Runner) {
        for (index, cell) in cells {
            if let Some(slot) = self.map.cells.get_mut(index) {
                *slot = Some(cell);
            }
        }
    }
}

impl SweepTask {
    pub fn start(base: &Config, spec: SweepSpec) -> Self {
        Self {
            map: SweepMap::new(spec.clone()),
            base: base.clone(),
            job: Job::start(SweepWork::new(base, spec)),
        }
    }

    /// How the map stands, in a word.
    fn state_word(&self) -> String {
        match self.state() {
            State::Running => tr!("workbench-state-computing"),
            State::Cancelled => tr!("workbench-state-cancelled"),
            State::Stopped => tr!("workbench-state-stopped"),
            State::Finished => tr!("workbench-state-done"),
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
            return Err(tr!("workbench-sweep-same-parameters"));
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

/// The map's state in the page status.
#[derive(serde::Serialize)]
pub struct SweepStatus<'a> {
    pub running: bool,
    pub cancelled: bool,
    pub done: usize,
    pub cells: usize,
    pub seconds: f64,
    #[serde(flatten)]
    pub runner: RunnerStatus<'a>,
    pub controller: &'static str,
    pub x: &'a str,
    pub y: &'a str,
    pub lowest: Option<f64>,
    pub median_cell_ms: Option<f64>,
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
    /// Computes the form's map on `config` (the Start button's action).
    pub fn start(&mut self, config: &Config) -> Result<(), String> {
        let spec = self.form.spec()?;
        self.loaded = None;
        self.task = Some(SweepTask::start(config, spec));
        Ok(())
    }

    pub fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        form_ui(ui, &mut self.form, config);
        let spec = self.form.spec();
        let running = self.task.as_ref().is_some_and(Task::running);
        let mut actions = start_row(ui, (Window::Sweep, running), &spec, |ui, spec| {
            let horizon = config.simulation.horizon;
            ui.weak(tr!(
                "workbench-sweep-runs-of",
                count = spec.cell_count(),
                horizon = format!("{horizon}")
            ));
        });
        let Some(task) = &self.task else {
            ui.weak(tr!("workbench-sweep-no-map"));
            return actions;
        };
        progress_ui(ui, task);
        let (clicked, grid) = map_ui(ui, &task.map, &task.base, self.loaded);
        rects::record(ui.ctx(), "sweep.map", grid);
        let Some(index) = clicked else {
            return actions;
        };
        let spec = &task.map.spec;
        actions.push(match spec.config(config, index) {
            Ok(loaded) => {
                let (x, y) = spec.values(config, index);
                self.loaded = Some(index);
                Action::ApplyAndSay {
                    config: Box::new(loaded),
                    note: tr!(
                        "workbench-sweep-loaded",
                        x = spec.x.parameter.path.as_str(),
                        x_value = short_number(x),
                        y = spec.y.parameter.path.as_str(),
                        y_value = short_number(y)
                    ),
                }
            }
            Err(error) => Action::Fail(crate::app::error::AppError::Sweep(error)),
        });
        actions
    }

    /// The map's state for the page status.
    pub fn status(&self) -> Option<SweepStatus<'_>> {
        let task = self.task.as_ref()?;
        Some(SweepStatus {
            running: task.running(),
            cancelled: task.state() == State::Cancelled,
            done: task.map.done(),
            cells: task.map.cells.len(),
            seconds: task.elapsed(),
            runner: task.runner().status(),
            controller: task.map.spec.controller.name(),
            x: &task.map.spec.x.parameter.path,
            y: &task.map.spec.y.parameter.path,
            lowest: task.map.lowest().and_then(|(_, cell)| cell.value()),
            median_cell_ms: task.map.median_run_seconds().map(|s| 1000.0 * s),
        })
    }
}

/// The controller, the metric and the two axes.
fn form_ui(ui: &mut egui::Ui, form: &mut SweepForm, config: &Config) {
    ui.horizontal(|ui| {
        controller_ui(ui, "sweep controller", &mut form.controller);
        let label = ui.label(tr!("workbench-metric"));
        egui::ComboBox::from_id_salt("sweep metric")
            .selected_text(metric_with_unit(form.metric))
            .width(180.0)
            .show_ui(ui, |ui| {
                for metric in METRICS {
                    ui.selectable_value(&mut form.metric, metric, metric_with_unit(metric));
                }
            })
            .response
            .labelled_by(label.id);
    });
    if !config.controllers.contains(&form.controller) {
        ui.weak(tr!(
            "workbench-sweep-not-live",
            controller = form.controller.name()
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
                        .selectable_label(
                            parameter.path == tunable.path,
                            parameter_label(tunable.path),
                        )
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
                .prefix(tr!("workbench-range-from")),
        );
        ui.add(
            egui::DragValue::new(&mut parameter.high)
                .speed(speed)
                .prefix(tr!("workbench-range-to")),
        );
        ui.checkbox(&mut parameter.log, tr!("workbench-log"))
            .on_hover_text(tr!("workbench-sweep-log-hover"));
        ui.add(
            egui::DragValue::new(cells)
                .range(fuzzyarm_tune::sweep::AXIS_CELLS)
                .suffix(tr!("workbench-sweep-cells-suffix")),
        );
    });
}

fn progress_ui(ui: &mut egui::Ui, task: &SweepTask) {
    let (done, total) = (task.map.done(), task.map.cells.len());
    ui.add(
        egui::ProgressBar::new(done as f32 / total.max(1) as f32)
            .text(tr!(
                "workbench-progress-runs",
                state = task.state_word(),
                done = done,
                total = total,
                seconds = format!("{:.1}", task.elapsed()),
                runner = task.runner().shown()
            ))
            .desired_height(16.0),
    );
    if let Runner::Frames(why) = task.runner() {
        ui.label(tr!("workbench-sweep-no-workers", why = why.as_str()))
            .on_hover_text(tr!("workbench-no-workers-hover"));
    }
    if task.state() == State::Stopped && !task.map.complete() {
        ui.colored_label(
            ui.visuals().error_fg_color,
            tr!("workbench-sweep-stopped-incomplete"),
        );
    }
}
