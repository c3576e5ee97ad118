//! The auto-tune window: minimise a metric of one controller's run over chosen parameters
//! within ranges, subject to limits on others, over the configuration's plant or over uncertain
//! ones ([`super::tuning`] runs it in the background), with progress and cancel. The result is
//! applied to the live runs and pinned against the design it started from.

use super::job::{Runner, RunnerStatus, State, Task};
use super::parameter::{
    controller_ui, default_parameter, metric_row_label, parameter_label, plants_and_seed,
};
use super::start::start_row;
use super::tuning::{FreshCheck, STOPPED, TuneTask};
use crate::app::action::{Action, DesignAction, Window};
use crate::app::lang::{messages, tr};
use crate::app::layout::rects;
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{Better, METRICS, Metric};
use eframe::egui;
use fuzzyarm_tune::{Comparison, Limit, Parameter, RobustObjective, Statistic, TUNABLE, TuneSpec};

/// What to tune.
pub struct TuneForm {
    pub controller: ControllerKind,
    /// Every parameter on offer, and whether it is tuned.
    pub parameters: Vec<(bool, Parameter)>,
    /// A metric where lower is better.
    pub cost: &'static Metric,
    pub limits: Vec<Limit>,
    pub evaluations: usize,
    /// Over uncertain plants: the cost is `statistic` of the plants' costs, the limits hold
    /// on every plant.
    pub robust: bool,
    /// The uncertain fields, one per line as the command line writes them.
    pub uncertain: String,
    pub plants: usize,
    pub seed: u64,
    pub statistic: Statistic,
    pub corners: bool,
}

impl Default for TuneForm {
    fn default() -> Self {
        // The example: c, lambda and beta for max|e| after 2 s, under 850 N m.
        let tuned = ["control.c", "control.l2.lambda", "control.observer.beta"];
        let metric = |key| crate::metrics::metric(key).unwrap_or(&METRICS[0]);
        Self {
            controller: ControllerKind::Proposed,
            parameters: TUNABLE
                .iter()
                .map(|t| (tuned.contains(&t.path), default_parameter(t.path)))
                .collect(),
            cost: metric("max_abs_e_after_2s"),
            limits: vec![Limit {
                metric: metric("peak_abs_tau"),
                comparison: Comparison::AtMost,
                bound: 850.0,
            }],
            // The command line's budget: with beta searched up to 1e6, 200 runs stop at 2.98x
            // on paper-friction, 400 reach 5.60x (docs/performance.md, "The tuner").
            evaluations: 400,
            robust: false,
            uncertain: "plant.mass_scale=0.7..1.5\nplant.friction.coulomb=0..60".into(),
            plants: 16,
            seed: 1,
            statistic: Statistic::Max,
            corners: true,
        }
    }
}

impl TuneForm {
    /// The uncertain plants, checked over `config` as a document's.
    fn robust(&self, config: &Config) -> Result<Option<RobustObjective>, String> {
        if !self.robust {
            return Ok(None);
        }
        let uncertainty = super::robustness::uncertainty_of_text(
            config,
            &self.uncertain,
            self.plants,
            self.seed,
        )?;
        let robust = RobustObjective {
            uncertainty,
            statistic: self.statistic,
            corners: self.corners,
        };
        robust.plant_values().map_err(|error| error.to_string())?;
        Ok(Some(robust))
    }

    fn spec(&self, config: &Config) -> Result<TuneSpec, String> {
        let parameters: Vec<Parameter> = self
            .parameters
            .iter()
            .filter(|(tuned, _)| *tuned)
            .map(|(_, p)| {
                Parameter::new(&p.path, Some(&format!("{}..{}", p.low, p.high)))
                    .map(|checked| Parameter {
                        log: p.log && p.low > 0.0,
                        ..checked
                    })
                    .map_err(|e| e.to_string())
            })
            .collect::<Result<_, _>>()?;
        if parameters.is_empty() {
            return Err(tr!("workbench-tune-no-parameter"));
        }
        Ok(TuneSpec {
            controller: self.controller,
            parameters,
            cost: self.cost,
            limits: self.limits.clone(),
            max_evaluations: self.evaluations,
            robust: self.robust(config)?,
        })
    }
}

/// The tuning in the page status.
#[derive(serde::Serialize)]
pub struct TuneStatus<'a> {
    pub running: bool,
    pub evaluations: Option<usize>,
    pub max_evaluations: usize,
    pub start_cost: Option<f64>,
    pub best_cost: Option<f64>,
    /// The tuned fields whose best lies at an end of its range.
    pub at_edge: Option<Vec<String>>,
    #[serde(flatten)]
    pub time: TuneTimes,
    pub robust: bool,
    pub fresh: Option<FreshStatus<'a>>,
    #[serde(flatten)]
    pub runner: RunnerStatus<'a>,
    pub error: Option<&'a str>,
}

/// How long the tuning took, and where the search ran (before its fresh check).
#[derive(serde::Serialize)]
pub struct TuneTimes {
    pub seconds: f64,
    pub tuned_seconds: Option<f64>,
    pub tuned_runner: Option<String>,
}

/// A robust tuning's check on fresh plants, or why it failed.
#[derive(serde::Serialize)]
#[serde(untagged)]
pub enum FreshStatus<'a> {
    Failed {
        error: &'a str,
    },
    Checked {
        samples: Option<usize>,
        seed: Option<u64>,
        start: FreshSide<'a>,
        best: FreshSide<'a>,
        seconds: f64,
    },
}

/// The start's or the best's outcome on the fresh plants.
#[derive(serde::Serialize)]
pub struct FreshSide<'a> {
    pub cost: f64,
    pub worst: Option<f64>,
    pub diverged: Option<&'a str>,
    pub feasible: bool,
    pub infeasible_plants: Option<usize>,
    pub violated: &'a [String],
}

impl<'a> FreshSide<'a> {
    fn of(e: &'a fuzzyarm_tune::Evaluation) -> Self {
        Self {
            cost: e.cost,
            worst: fresh_worst(e),
            diverged: e.divergence.as_ref().map(|d| d.reason.as_str()),
            feasible: e.feasible,
            infeasible_plants: e.robust.as_ref().map(|r| r.infeasible_samples),
            violated: &e.violated,
        }
    }
}

impl<'a> FreshStatus<'a> {
    fn of(fresh: &'a Option<Result<FreshCheck, String>>) -> Option<Self> {
        Some(match fresh.as_ref()? {
            Err(why) => FreshStatus::Failed { error: why },
            Ok(check) => {
                let robust = check.spec.robust.as_ref();
                FreshStatus::Checked {
                    samples: robust.map(|r| r.uncertainty.samples),
                    seed: robust.map(|r| r.uncertainty.seed),
                    start: FreshSide::of(&check.start),
                    best: FreshSide::of(&check.best),
                    seconds: check.seconds,
                }
            }
        })
    }
}

/// The window: the form, the progress and the result.
#[derive(Default)]
pub struct TuneView {
    pub open: bool,
    pub form: TuneForm,
    pub task: Option<TuneTask>,
}

impl TuneView {
    /// Tunes the form's spec from `config` (the Start button's action).
    pub fn start(&mut self, config: &Config) -> Result<(), String> {
        let spec = self.form.spec(config)?;
        self.task = Some(TuneTask::start(config, spec));
        Ok(())
    }

    pub fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        let running = self.task.as_ref().is_some_and(Task::running);
        ui.add_enabled_ui(!running, |ui| form_ui(ui, &mut self.form));
        let spec = self.form.spec(config);
        let mut actions = start_row(ui, (Window::Tune, running), &spec, |_, _| {});
        if let Some(task) = &self.task {
            actions.extend(result_ui(ui, task));
        }
        actions
    }

    /// The tuning's state for the page status.
    pub fn status(&self) -> Option<TuneStatus<'_>> {
        let task = self.task.as_ref()?;
        let best = task.best.as_ref();
        Some(TuneStatus {
            running: task.running(),
            evaluations: task.progress.map(|p| p.evaluations),
            max_evaluations: task.spec.max_evaluations,
            start_cost: task.start.as_ref().map(|e| e.cost),
            best_cost: best.map(|e| e.cost),
            at_edge: best.map(|e| fuzzyarm_tune::at_edge(&task.spec, &e.values)),
            time: TuneTimes {
                seconds: task.elapsed(),
                tuned_seconds: task.tuned_seconds,
                tuned_runner: task.tuned_runner.as_ref().map(Runner::describe),
            },
            robust: task.spec.robust.is_some(),
            fresh: FreshStatus::of(&task.fresh),
            runner: task.runner().status(),
            error: task.error.as_deref().or(task.stopped().then_some(STOPPED)),
        })
    }
}

/// A robust tuning's start and best on the fresh plants: whether the gains hold beyond the
/// plants they were tuned on.
fn fresh_ui(ui: &mut egui::Ui, task: &TuneTask) {
    let Some(robust) = &task.spec.robust else {
        return;
    };
    let fresh = robust.fresh().uncertainty;
    let plants = tr!(
        "workbench-tune-fresh-plants",
        count = fresh.samples,
        seed = fresh.seed.to_string()
    );
    match &task.fresh {
        None if task.checking() => {
            ui.weak(tr!("workbench-tune-checking", plants = plants.as_str()));
        }
        None => {}
        Some(Err(why)) => {
            ui.colored_label(
                ui.visuals().error_fg_color,
                tr!(
                    "workbench-tune-check-failed",
                    plants = plants.as_str(),
                    why = why.as_str()
                ),
            );
        }
        Some(Ok(check)) => {
            let (start, best) = (fresh_worst(&check.start), fresh_worst(&check.best));
            let compared = match (start, best) {
                (Some(start), Some(best)) => tr!(
                    "workbench-tune-fresh-compared",
                    start = format!("{start:.4e}"),
                    best = format!("{best:.4e}"),
                    ratio = format!("{:.2}", start / best)
                ),
                _ => tr!(
                    "workbench-tune-fresh-outcomes",
                    start = fresh_outcome(&check.start),
                    best = fresh_outcome(&check.best)
                ),
            };
            ui.label(tr!(
                "workbench-tune-fresh-result",
                plants = plants.as_str(),
                cost = task.spec.cost.key,
                compared = compared,
                seconds = format!("{:.1}", check.seconds),
                runner = task.runner().shown()
            ));
            if check.best.feasible {
                ui.weak(tr!("workbench-tune-fresh-held"));
            } else {
                let (failed, samples) = check
                    .best
                    .robust
                    .as_ref()
                    .map_or((0, 0), |r| (r.infeasible_samples, r.samples));
                let why: Vec<String> = check
                    .best
                    .divergence
                    .iter()
                    .map(|d| tr!("workbench-tune-diverged", reason = messages::reason(d)))
                    .chain(check.best.violated.iter().cloned())
                    .collect();
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    tr!(
                        "workbench-tune-fresh-fails",
                        failed = failed,
                        samples = samples,
                        why = why.join("; ")
                    ),
                );
            }
        }
    }
}

/// The worst fresh plant's cost, None when a plant diverged (it has none).
fn fresh_worst(evaluation: &fuzzyarm_tune::Evaluation) -> Option<f64> {
    evaluation
        .robust
        .as_ref()
        .and_then(|r| r.cost_spread)
        .filter(|_| evaluation.divergence.is_none())
        .map(|s| s.max)
}

/// A point's worst fresh plant in words.
fn fresh_outcome(evaluation: &fuzzyarm_tune::Evaluation) -> String {
    match (fresh_worst(evaluation), &evaluation.divergence) {
        (Some(worst), _) => format!("{worst:.4e}"),
        (None, Some(divergence)) => {
            tr!(
                "workbench-tune-diverged",
                reason = messages::reason(divergence)
            )
        }
        (None, None) => tr!("workbench-tune-not-measured"),
    }
}

/// A picker of the metrics `allowed` takes.
fn metric_combo(
    ui: &mut egui::Ui,
    id: &str,
    metric: &mut &'static Metric,
    allowed: impl Fn(&Metric) -> bool,
) {
    egui::ComboBox::from_id_salt(id)
        .selected_text(metric.key)
        .width(170.0)
        .show_ui(ui, |ui| {
            for candidate in METRICS.iter().filter(|m| allowed(m)) {
                ui.selectable_value(metric, candidate, candidate.key)
                    .on_hover_text(metric_row_label(candidate));
            }
        });
}

fn form_ui(ui: &mut egui::Ui, form: &mut TuneForm) {
    ui.horizontal(|ui| {
        controller_ui(ui, "tune controller", &mut form.controller);
        // A robust point is a run on every plant.
        ui.label(if form.robust {
            tr!("workbench-tune-points-at-most")
        } else {
            tr!("workbench-tune-runs-at-most")
        });
        let evaluations = ui.add(egui::DragValue::new(&mut form.evaluations).range(10..=2000));
        rects::record(ui.ctx(), "tune.evaluations", evaluations.rect);
    });
    ui.horizontal(|ui| {
        ui.label(tr!("workbench-tune-minimise"));
        // A cost is minimised: a metric better when higher can only be a limit.
        metric_combo(ui, "tune cost", &mut form.cost, |m| {
            m.better == Better::Lower
        });
    });
    ui.label(tr!("workbench-tune-subject-to"));
    limits_ui(ui, &mut form.limits);
    robust_ui(ui, form);
    ui.label(tr!("workbench-tune-over-ranges"));
    egui::ScrollArea::vertical()
        .max_height(170.0)
        .id_salt("tune parameters")
        .show(ui, |ui| {
            egui::Grid::new("tune parameters grid")
                .num_columns(4)
                .show(ui, |ui| {
                    for (tuned, parameter) in &mut form.parameters {
                        ui.checkbox(tuned, parameter_label(&parameter.path));
                        let speed = (parameter.high - parameter.low).abs() * 0.005;
                        ui.add_enabled(
                            *tuned,
                            egui::DragValue::new(&mut parameter.low).speed(speed),
                        );
                        ui.add_enabled(
                            *tuned,
                            egui::DragValue::new(&mut parameter.high).speed(speed),
                        );
                        let log = egui::Checkbox::new(&mut parameter.log, tr!("workbench-log"));
                        ui.add_enabled(*tuned, log);
                        ui.end_row();
                    }
                });
        });
}

/// Over uncertain plants: the fields, the plants, the seed, the statistic and the corners.
fn robust_ui(ui: &mut egui::Ui, form: &mut TuneForm) {
    let robust = ui
        .checkbox(&mut form.robust, tr!("workbench-tune-robust"))
        .on_hover_text(tr!("workbench-tune-robust-hover"));
    rects::record(ui.ctx(), "tune.robust", robust.rect);
    if !form.robust {
        return;
    }
    ui.add(
        egui::TextEdit::multiline(&mut form.uncertain)
            .desired_rows(2)
            .desired_width(f32::INFINITY)
            .code_editor(),
    );
    ui.horizontal(|ui| {
        plants_and_seed(ui, &mut form.plants, 1..=256, &mut form.seed);
        let label = ui.label(tr!("workbench-tune-statistic"));
        egui::ComboBox::from_id_salt("tune statistic")
            .selected_text(form.statistic.name())
            .width(60.0)
            .show_ui(ui, |ui| {
                for statistic in Statistic::ALL {
                    ui.selectable_value(&mut form.statistic, statistic, statistic.name());
                }
            })
            .response
            .labelled_by(label.id);
        ui.checkbox(&mut form.corners, tr!("workbench-tune-corners"))
            .on_hover_text(tr!("workbench-tune-corners-hover"));
    });
}

fn limits_ui(ui: &mut egui::Ui, limits: &mut Vec<Limit>) {
    let mut remove = None;
    for (index, limit) in limits.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            metric_combo(ui, &format!("limit {index}"), &mut limit.metric, |_| true);
            egui::ComboBox::from_id_salt(format!("limit {index} comparison"))
                .selected_text(match limit.comparison {
                    Comparison::AtMost | Comparison::Below => "<=",
                    Comparison::AtLeast | Comparison::Above => ">=",
                })
                .width(44.0)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut limit.comparison, Comparison::AtMost, "<=");
                    ui.selectable_value(&mut limit.comparison, Comparison::AtLeast, ">=");
                });
            let speed = limit.bound.abs() * 0.01;
            ui.add(egui::DragValue::new(&mut limit.bound).speed(speed));
            if ui.small_button(tr!("workbench-tune-remove")).clicked() {
                remove = Some(index);
            }
        });
    }
    if let Some(index) = remove {
        limits.remove(index);
    }
    if ui.small_button(tr!("workbench-tune-add-limit")).clicked() {
        limits.push(Limit {
            metric: crate::metrics::metric("peak_abs_tau").unwrap_or(&METRICS[0]),
            comparison: Comparison::AtMost,
            bound: 1000.0,
        });
    }
}

/// The search's progress bar: its state, evaluations out of the budget, time and runner.
fn progress_ui(ui: &mut egui::Ui, task: &TuneTask) {
    let (evaluations, max) = task.progress.map_or((0, task.spec.max_evaluations), |p| {
        (p.evaluations, p.max_evaluations)
    });
    let state = match task.state() {
        State::Running if task.checking() => tr!("workbench-state-checking"),
        State::Running => tr!("workbench-state-tuning"),
        State::Cancelled => tr!("workbench-state-cancelled"),
        State::Finished | State::Stopped => tr!("workbench-state-done"),
    };
    let seconds = format!(
        "{:.1}",
        task.tuned_seconds.unwrap_or_else(|| task.elapsed())
    );
    let runner = task.tuned_runner.as_ref().unwrap_or(task.runner()).shown();
    let progress = if task.spec.robust.is_some() {
        tr!(
            "workbench-progress-points",
            state = state,
            done = evaluations,
            total = max,
            seconds = seconds,
            runner = runner
        )
    } else {
        tr!(
            "workbench-progress-runs",
            state = state,
            done = evaluations,
            total = max,
            seconds = seconds,
            runner = runner
        )
    };
    ui.add(
        egui::ProgressBar::new((evaluations as f32 / max.max(1) as f32).min(1.0))
            .text(progress)
            .desired_height(16.0),
    );
}

/// The progress, the best against the start, and "Apply and pin".
fn result_ui(ui: &mut egui::Ui, task: &TuneTask) -> Vec<Action> {
    if let Some(error) = &task.error {
        ui.colored_label(ui.visuals().error_fg_color, error);
        return Vec::new();
    }
    if task.stopped() {
        ui.colored_label(ui.visuals().error_fg_color, tr!("workbench-tune-stopped"));
        return Vec::new();
    }
    progress_ui(ui, task);
    let cost = task.spec.cost.key;
    match (&task.best, task.start.as_ref().map(|s| s.cost)) {
        (Some(best), Some(start)) => {
            let over = task.spec.robust.as_ref().map_or(String::new(), |r| {
                tr!(
                    "workbench-tune-over-plants",
                    statistic = r.statistic.name(),
                    count = r.uncertainty.samples
                )
            });
            ui.label(tr!(
                "workbench-tune-best",
                cost = cost,
                over = over,
                best = format!("{:.4e}", best.cost),
                start = format!("{start:.4e}"),
                ratio = format!("{:.2}", start / best.cost)
            ));
            let values: Vec<String> = task
                .spec
                .parameters
                .iter()
                .zip(&best.values)
                .map(|(p, v)| format!("{} = {}", p.path, significant(*v, 4)))
                .collect();
            ui.weak(values.join(", "));
            let at_edge = fuzzyarm_tune::at_edge(&task.spec, &best.values);
            if !at_edge.is_empty() {
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    tr!("workbench-tune-at-edge", fields = at_edge.join(", ")),
                );
            }
        }
        (None, Some(start)) => {
            ui.label(tr!(
                "workbench-tune-none-feasible",
                cost = cost,
                start = format!("{start:.4e}")
            ));
        }
        _ => {
            ui.weak(tr!("workbench-tune-evaluating-start"));
        }
    }
    fresh_ui(ui, task);
    let (Some(start), Some(best)) = (&task.start, &task.best) else {
        return Vec::new();
    };
    // The search's result is final once it finished, whether or not the check is done.
    let clicked = (!task.running() || task.checking())
        && ui
            .button(tr!("workbench-tune-apply-pin"))
            .on_hover_text(tr!("workbench-tune-apply-pin-hover"))
            .clicked();
    if !clicked {
        return Vec::new();
    }
    vec![Action::Design(DesignAction::PinTuned {
        start: Box::new(task.base.clone()),
        best: Box::new(best.config.clone()),
        note: tr!(
            "workbench-tune-applied",
            ratio = format!("{:.2}", start.cost / best.cost),
            cost = cost
        ),
    })]
}
