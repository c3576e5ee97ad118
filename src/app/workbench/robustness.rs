//! The robustness window: an uncertainty over the plant (fields with distributions, a sample
//! count and a seed), every chosen controller on each sampled plant in the background ([`Job`]:
//! threads natively, the batch workers or frame slices in the browser), the envelopes of the
//! position error and the torque over the plants (min-max and 5-95% bands) drawn behind the
//! nominal run, a table of a metric's spread, and the worst plant loadable as the live run.

use super::job::{Job, Runner, RunnerStatus, State, Task, Work};
use super::parameter::{labelled, metric_row_label, plants_and_seed};
use super::start::start_row;
use crate::app::action::{Action, Window};
use crate::app::lang::{names, tr};
use crate::app::layout::rects;
use crate::app::style::{controller_color, controller_label};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{Better, METRICS, Metric};
use crate::uncertainty::Uncertainty;
use eframe::egui;
use fuzzyarm_tune::robust::{self, Band, RobustReport, SampleRun, TracedRun, trace_times};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::AtomicBool;

/// Wall time the robustness runs may take of each frame in the browser without workers, s; a
/// run is never split, so a frame may take longer.
pub const ROBUST_BUDGET_SECONDS: f64 = 0.08;

/// A run of the window: a controller and a plant (None: the nominal one).
type Item = (ControllerKind, Option<usize>);

/// The uncertainty of a form's text (one field per line, as the command line writes them),
/// checked over `config` as a document's.
pub fn uncertainty_of_text(
    config: &Config,
    text: &str,
    samples: usize,
    seed: u64,
) -> Result<Uncertainty, String> {
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .collect();
    let uncertainty = Uncertainty::parse(&lines, samples, seed)?;
    config
        .check_uncertainty(&uncertainty)
        .map_err(|error| error.to_string())?;
    Ok(uncertainty)
}

/// Every run of a robustness view.
pub struct RobustWork {
    base: Config,
    uncertainty: Uncertainty,
    items: Vec<Item>,
    #[cfg(target_arch = "wasm32")]
    /// In the frames: the items still to run, in order.
    engine: super::pool::PageEngine<std::vec::IntoIter<usize>>,
}

impl RobustWork {
    fn new(base: &Config, uncertainty: &Uncertainty, controllers: &[ControllerKind]) -> Self {
        let items = robust::traced_runs(controllers, uncertainty.samples);
        #[cfg(target_arch = "wasm32")]
        let engine = super::pool::PageEngine::start(
            items.len(),
            fuzzyarm_tune::batch::Task::traces(base, uncertainty, controllers),
            Vec::into_iter,
        );
        Self {
            base: base.clone(),
            uncertainty: uncertainty.clone(),
            items,
            #[cfg(target_arch = "wasm32")]
            engine,
        }
    }

    fn run_item(&self, (kind, index): Item) -> Result<TracedRun, String> {
        robust::run_traced(&self.base, &self.uncertainty, kind, index)
    }

    /// Takes in the workers' runs; on a problem, the runs still to come go to the frames.
    #[cfg(target_arch = "wasm32")]
    fn collect(&mut self, report: &mut dyn FnMut(Result<TracedRun, String>)) -> Option<bool> {
        use fuzzyarm_tune::batch::Reply;
        let take = |_, reply| match reply {
            Reply::Trace(run) => {
                report(Ok(TracedRun::from(run)));
                true
            }
            _ => false,
        };
        self.engine.collect("run a plant", take, Vec::into_iter)
    }
}

impl Work for RobustWork {
    type Update = Result<TracedRun, String>;

    #[cfg(not(target_arch = "wasm32"))]
    fn run(self, report: super::job::Report<'_, Self::Update>, cancel: &AtomicBool) -> bool {
        let runs = (self.items.len(), super::sweep::sweep_threads());
        super::job::run_parallel(runs, cancel, report, |index| {
            self.run_item(self.items[index])
        })
    }

    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool {
        if let Some(finished) = self.collect(report) {
            return finished;
        }
        let started = web_time::Instant::now();
        loop {
            let super::pool::PageEngine::Frames { frames, .. } = &mut self.engine else {
                return false;
            };
            let Some(index) = frames.next() else {
                return true;
            };
            report(self.run_item(self.items[index]));
            if started.elapsed().as_secs_f64() >= budget {
                return false;
            }
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> super::job::Runner {
        self.engine.runner()
    }
}

/// The runs being done, or done, and what they sum up to.
pub struct RobustTask {
    pub base: Config,
    pub uncertainty: Uncertainty,
    pub controllers: Vec<ControllerKind>,
    /// Per controller: the nominal run, and the sample runs by index.
    pub nominal: Vec<Option<TracedRun>>,
    pub samples: Vec<Vec<Option<TracedRun>>>,
    pub error: Option<String>,
    /// Per controller, the report over its finished samples, made when a run comes in.
    pub reports: Vec<RobustReport>,
    job: Job<RobustWork>,
}

impl Task for RobustTask {
    super::job::job_in_field!(RobustWork);
    fn arrived(&mut self, runs: Vec<Result<TracedRun, String>>, _: &Runner) {
        self.take(runs);
    }
}

impl RobustTask {
    pub fn start(
        base: &Config,
        uncertainty: Uncertainty,
        controllers: Vec<ControllerKind>,
    ) -> Self {
        let count = controllers.len();
        Self {
            job: Job::start(RobustWork::new(base, &uncertainty, &controllers)),
            base: base.clone(),
            nominal: vec![None; count],
            samples: vec![vec![None; uncertainty.samples]; count],
            reports: Vec::new(),
            uncertainty,
            controllers,
            error: None,
        }
    }

    /// Runs done, of all.
    pub fn done(&self) -> (usize, usize) {
        let done =
            self.nominal.iter().flatten().count() + self.samples.iter().flatten().flatten().count();
        (
            done,
            self.controllers.len() * (self.uncertainty.samples + 1),
        )
    }

    fn take(&mut self, arrived: Vec<Result<TracedRun, String>>) {
        if arrived.is_empty() {
            return;
        }
        for run in arrived {
            let run = match run {
                Ok(run) => run,
                Err(error) => {
                    self.error.get_or_insert(error);
                    continue;
                }
            };
            let Some(c) = self.controllers.iter().position(|&k| k == run.controller) else {
                continue;
            };
            match run.index {
                None => self.nominal[c] = Some(run),
                Some(i) => {
                    if let Some(slot) = self.samples[c].get_mut(i) {
                        *slot = Some(run);
                    }
                }
            }
        }
        self.reports = self
            .controllers
            .iter()
            .zip(&self.samples)
            .map(|(&kind, runs)| {
                let finished: Vec<SampleRun> = runs
                    .iter()
                    .flatten()
                    .filter_map(|run| {
                        let index = run.index?;
                        Some(SampleRun {
                            index,
                            values: self.uncertainty.sample(index),
                            metrics: run.metrics.clone(),
                            divergence: run.divergence.clone(),
                        })
                    })
                    .collect();
                robust::report(&self.base, &self.uncertainty, kind, &finished)
            })
            .collect();
    }

    /// Controller `c`'s band of a signal (error or torque) of `joint` over its finished samples.
    fn band(&self, c: usize, joint: usize, torque: bool) -> Band {
        Band::over(self.samples[c].iter().flatten().filter_map(|run| {
            let signal = if torque {
                &run.trace.torque
            } else {
                &run.trace.error
            };
            signal.get(joint).map(Vec::as_slice)
        }))
    }
}

/// What the window runs: the uncertainty as the command line writes it, and the controllers.
pub struct RobustnessForm {
    /// One uncertain field per line: `plant.mass_scale=0.7..1.5`, `plant.friction.coulomb=30~10`.
    pub parameters: String,
    pub samples: usize,
    pub seed: u64,
    pub controllers: Vec<(ControllerKind, bool)>,
    pub metric: &'static Metric,
    pub joint: usize,
}

impl Default for RobustnessForm {
    fn default() -> Self {
        Self {
            parameters: "plant.mass_scale=0.7..1.5\nplant.friction.coulomb=0..60".into(),
            samples: 32,
            seed: 1,
            // The L2 law with and without the observer: the paper's question. PD's error and
            // SMC's chattering would set the plots' scales; a tick brings them in.
            controllers: ControllerKind::ALL
                .into_iter()
                .map(|kind| {
                    let ticked = matches!(kind, ControllerKind::L2 | ControllerKind::Proposed);
                    (kind, ticked)
                })
                .collect(),
            metric: crate::metrics::metric("max_abs_e_after_2s").unwrap_or(&METRICS[0]),
            joint: 0,
        }
    }
}

impl RobustnessForm {
    /// The uncertainty over `config`, checked as a document's, and the controllers `config`
    /// runs that are ticked; each problem in words.
    pub fn spec(&self, config: &Config) -> Result<(Uncertainty, Vec<ControllerKind>), String> {
        let uncertainty = uncertainty_of_text(config, &self.parameters, self.samples, self.seed)?;
        let controllers: Vec<ControllerKind> = self
            .controllers
            .iter()
            .filter(|(kind, ticked)| *ticked && config.controllers.contains(kind))
            .map(|(kind, _)| *kind)
            .collect();
        if controllers.is_empty() {
            return Err(tr!("workbench-robust-no-controller"));
        }
        Ok((uncertainty, controllers))
    }
}

/// The window's state.
#[derive(Default)]
pub struct RobustnessView {
    pub open: bool,
    pub form: RobustnessForm,
    pub task: Option<RobustTask>,
}

impl RobustnessView {
    /// Runs the form's plants from `config` (the Start button's action).
    pub fn start(&mut self, config: &Config) -> Result<(), String> {
        let (uncertainty, controllers) = self.form.spec(config)?;
        self.task = Some(RobustTask::start(config, uncertainty, controllers));
        Ok(())
    }

    pub fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        let running = self.task.as_ref().is_some_and(Task::running);
        ui.add_enabled_ui(!running, |ui| form_ui(ui, &mut self.form, config));
        let spec = self.form.spec(config);
        let mut actions = start_row(ui, (Window::Robustness, running), &spec, |_, _| {});
        let Some(task) = &self.task else {
            ui.weak(tr!("workbench-robust-no-runs"));
            return actions;
        };
        progress_ui(ui, task);
        let joint = self.form.joint.min(task.base.dof().saturating_sub(1));
        envelopes_ui(ui, task, joint);
        metric_ui(ui, &mut self.form.metric);
        actions.extend(table_ui(ui, task, self.form.metric));
        actions
    }

    /// The runs' state for the page status.
    pub fn status(&self) -> Option<RobustStatus<'_>> {
        let task = self.task.as_ref()?;
        let (done, runs) = task.done();
        let metric = self.form.metric.key;
        let spreads = (task.controllers.iter().zip(&task.reports))
            .map(|(kind, report)| SpreadStatus {
                controller: kind.name(),
                spread: report.metrics.get(metric),
                diverged: report.diverged.len(),
            })
            .collect();
        Some(RobustStatus {
            running: task.running(),
            done,
            runs,
            samples: task.uncertainty.samples,
            seconds: task.elapsed(),
            runner: task.runner().status(),
            error: task.error.as_deref(),
            metric,
            spreads,
        })
    }
}

/// The robustness runs in the page status.
#[derive(serde::Serialize)]
pub struct RobustStatus<'a> {
    pub running: bool,
    pub done: usize,
    pub runs: usize,
    pub samples: usize,
    pub seconds: f64,
    #[serde(flatten)]
    pub runner: RunnerStatus<'a>,
    pub error: Option<&'a str>,
    pub metric: &'static str,
    pub spreads: Vec<SpreadStatus<'a>>,
}

/// A controller's spread of the chosen metric over the plants.
#[derive(serde::Serialize)]
pub struct SpreadStatus<'a> {
    pub controller: &'static str,
    pub spread: Option<&'a fuzzyarm_tune::robust::Spread>,
    pub diverged: usize,
}

fn form_ui(ui: &mut egui::Ui, form: &mut RobustnessForm, config: &Config) {
    ui.label(tr!("workbench-robust-fields"));
    ui.add(
        egui::TextEdit::multiline(&mut form.parameters)
            .desired_rows(2)
            .desired_width(f32::INFINITY)
            .code_editor(),
    )
    .on_hover_text(tr!(
        "workbench-robust-fields-hover",
        fields = crate::uncertainty::UNCERTAIN_FIELDS
            .iter()
            .map(|field| field.path)
            .collect::<Vec<_>>()
            .join(", ")
    ));
    ui.horizontal(|ui| {
        plants_and_seed(ui, &mut form.samples, 2..=1000, &mut form.seed);
        if config.dof() > 1 {
            let mut shown = form.joint + 1;
            labelled(
                ui,
                &tr!("workbench-joint"),
                egui::DragValue::new(&mut shown).range(1..=config.dof()),
            );
            form.joint = shown - 1;
        }
    });
    ui.horizontal_wrapped(|ui| {
        for (kind, ticked) in &mut form.controllers {
            if config.controllers.contains(kind) {
                ui.checkbox(ticked, kind.name())
                    .on_hover_text(names::controller(*kind));
            }
        }
    });
}

fn progress_ui(ui: &mut egui::Ui, task: &RobustTask) {
    let (done, runs) = task.done();
    let state = match task.state() {
        State::Running => tr!("workbench-state-running"),
        State::Cancelled => tr!("workbench-state-cancelled"),
        State::Stopped => tr!("workbench-state-stopped"),
        State::Finished => tr!("workbench-state-done"),
    };
    ui.add(
        egui::ProgressBar::new(done as f32 / runs.max(1) as f32)
            .text(tr!(
                "workbench-progress-runs",
                state = state,
                done = done,
                total = runs,
                seconds = format!("{:.1}", task.elapsed()),
                runner = task.runner().shown()
            ))
            .desired_height(16.0),
    );
    if let Some(error) = &task.error {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
}

/// The position error's and the torque's envelopes, one plot each.
fn envelopes_ui(ui: &mut egui::Ui, task: &RobustTask, joint: usize) {
    let times = trace_times(task.base.simulation.horizon);
    for (torque, name, unit) in [(false, "position error", "rad"), (true, "torque", "N m")] {
        let (joint_number, plants) = (joint + 1, task.uncertainty.samples);
        ui.label(if torque {
            tr!(
                "workbench-robust-envelope-torque",
                joint = joint_number,
                plants = plants
            )
        } else {
            tr!(
                "workbench-robust-envelope-error",
                joint = joint_number,
                plants = plants
            )
        });
        let bands: Vec<(egui::Color32, Band)> = (0..task.controllers.len())
            .map(|c| {
                (
                    controller_color(task.controllers[c]),
                    task.band(c, joint, torque),
                )
            })
            .collect();
        let plot = egui_plot::Plot::new(format!("robust {name}"))
            .height(150.0)
            .allow_drag(false)
            .allow_scroll(false)
            .allow_zoom(false)
            .show_background(false)
            .x_axis_label("t (s)")
            .y_axis_label(unit);
        // The bands go behind the plot's lines: their shape's place is taken first.
        let behind = ui.painter().add(egui::Shape::Noop);
        let response = plot.show(ui, |plot_ui| {
            for (c, (colour, band)) in bands.iter().enumerate() {
                // The bands' ends, invisible, so the bounds hold them.
                let ends: Vec<[f64; 2]> = times
                    .iter()
                    .zip(band.min.iter().zip(&band.max))
                    .filter(|(_, (lo, hi))| !lo.is_nan() && !hi.is_nan())
                    .flat_map(|(&t, (&lo, &hi))| [[t, lo], [t, hi]])
                    .collect();
                plot_ui.points(egui_plot::Points::new("", ends).radius(0.0).color(*colour));
                if let Some(nominal) = &task.nominal[c] {
                    let signal = if torque {
                        &nominal.trace.torque
                    } else {
                        &nominal.trace.error
                    };
                    if let Some(values) = signal.get(joint) {
                        let points: Vec<[f64; 2]> = times
                            .iter()
                            .zip(values)
                            .filter(|(_, v)| !v.is_nan())
                            .map(|(&t, &v)| [t, v])
                            .collect();
                        plot_ui.line(
                            egui_plot::Line::new(task.controllers[c].name(), points)
                                .color(*colour)
                                .width(1.5),
                        );
                    }
                }
            }
        });
        let mut mesh = egui::Mesh::default();
        for (colour, band) in &bands {
            for (lo, hi, alpha) in [(&band.min, &band.max, 0.18), (&band.p5, &band.p95, 0.35)] {
                band_mesh(
                    &mut mesh,
                    &response.transform,
                    &times,
                    lo,
                    hi,
                    colour.gamma_multiply(alpha),
                );
            }
        }
        ui.painter().set(behind, egui::Shape::mesh(mesh));
        rects::record(
            ui.ctx(),
            format!("robust.{}", if torque { "torque" } else { "error" }),
            response.response.rect,
        );
    }
}

/// Adds the band between `lo` and `hi` over `times` to `mesh`, in screen coordinates; a point
/// where either is NaN breaks the band.
fn band_mesh(
    mesh: &mut egui::Mesh,
    transform: &egui_plot::PlotTransform,
    times: &[f64],
    lo: &[f64],
    hi: &[f64],
    colour: egui::Color32,
) {
    let mut previous: Option<u32> = None;
    for ((&t, &low), &high) in times.iter().zip(lo).zip(hi) {
        if low.is_nan() || high.is_nan() {
            previous = None;
            continue;
        }
        let index = mesh.vertices.len() as u32;
        for y in [low, high] {
            let position = transform.position_from_point(&egui_plot::PlotPoint::new(t, y));
            mesh.colored_vertex(position, colour);
        }
        if let Some(before) = previous {
            mesh.add_triangle(before, before + 1, index);
            mesh.add_triangle(before + 1, index + 1, index);
        }
        previous = Some(index);
    }
}

/// The table's metric.
fn metric_ui(ui: &mut egui::Ui, metric: &mut &'static Metric) {
    ui.horizontal(|ui| {
        let label = ui.label(tr!("workbench-metric"));
        egui::ComboBox::from_id_salt("robust metric")
            .selected_text(metric.key)
            .width(190.0)
            .show_ui(ui, |ui| {
                for candidate in METRICS {
                    ui.selectable_value(metric, candidate, candidate.key)
                        .on_hover_text(metric_row_label(candidate));
                }
            })
            .response
            .labelled_by(label.id);
    });
}

/// The chosen metric's spread per controller, with its worst plant to load.
fn table_ui(ui: &mut egui::Ui, task: &RobustTask, metric: &'static Metric) -> Vec<Action> {
    let mut actions = Vec::new();
    let row_label = metric_row_label(metric);
    ui.label(match metric.better {
        Better::Lower => tr!("workbench-robust-table-maximises", metric = row_label),
        Better::Higher => tr!("workbench-robust-table-minimises", metric = row_label),
    });
    egui::Grid::new("robust table")
        .striped(true)
        .show(ui, |ui| {
            for heading in [
                tr!("workbench-controller"),
                tr!("workbench-robust-min"),
                "p50".into(),
                "p95".into(),
                tr!("workbench-robust-max"),
                tr!("workbench-robust-diverged"),
                String::new(),
            ] {
                ui.strong(heading);
            }
            ui.end_row();
            for (kind, report) in task.controllers.iter().zip(&task.reports) {
                controller_label(ui, *kind, kind.name());
                match report.metrics.get(metric.key) {
                    Some(spread) => {
                        for value in [spread.min, spread.p50, spread.p95, spread.max] {
                            ui.label(significant(value, 4));
                        }
                    }
                    None => {
                        for _ in 0..4 {
                            ui.weak("-");
                        }
                    }
                }
                ui.label(report.diverged.len().to_string());
                match report.worst.iter().find(|w| w.metric == metric.key) {
                    Some(worst) if !task.running() => {
                        let load = ui
                            .button(tr!("workbench-robust-load", plant = worst.sample))
                            .on_hover_text(tr!("workbench-robust-load-hover"));
                        let name = format!("robust.load.{}", kind.name());
                        rects::record(ui.ctx(), name, load.rect);
                        if load.clicked() {
                            actions.push(Action::ApplyAndSay {
                                config: Box::new(worst.config.clone()),
                                note: tr!(
                                    "workbench-robust-loaded",
                                    controller = kind.name(),
                                    metric = metric.key,
                                    plant = worst.sample,
                                    seed = task.uncertainty.seed.to_string()
                                ),
                            });
                        }
                    }
                    _ => {
                        ui.weak("");
                    }
                }
                ui.end_row();
            }
        });
    actions
}
