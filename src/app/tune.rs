//! The auto-tune window: minimise a metric of one controller's run over chosen parameters
//! within ranges, subject to limits on others (argmin's Nelder-Mead, see `fuzzyarm-tune`), in
//! the background ([`Job`]: a thread natively, a batch worker or frame slices in the browser)
//! with progress and cancel. The result is applied to the live runs and pinned against the
//! design it started from.

use super::action::{Action, DesignAction};
use super::job::{Job, Runner, State, Work};
use super::rects;
use super::style;
use super::sweep::{default_parameter, parameter_label};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{Better, METRICS, Metric};
use eframe::egui;
use fuzzyarm_tune::{
    Comparison, Evaluation, Limit, Parameter, Progress, RobustObjective, Statistic, TUNABLE,
    TuneSpec, Tuner,
};

/// Wall time an auto-tune may take of each frame in the browser, s; an iteration (one to a few
/// runs) is never split, so a frame may take longer.
pub const TUNE_BUDGET_SECONDS: f64 = 0.05;

/// What a tuning reports.
pub enum TuneUpdate {
    /// The start, evaluated.
    Started(Box<Evaluation>),
    /// An iteration's progress, and the best so far.
    Stepped(Progress, Option<Box<Evaluation>>),
    /// Why it could not start.
    Failed(String),
}

/// A tuning: the tuner once the start is evaluated.
pub struct TuneWork {
    base: Config,
    spec: TuneSpec,
    #[cfg(target_arch = "wasm32")]
    engine: PageTune,
}

/// Evaluates the start; None (reported) if the tuning cannot start.
fn begin(base: &Config, spec: &TuneSpec, report: &mut dyn FnMut(TuneUpdate)) -> Option<Tuner> {
    match Tuner::new(base, spec.clone()) {
        Ok(tuner) => {
            report(TuneUpdate::Started(Box::new(tuner.start().clone())));
            Some(tuner)
        }
        Err(error) => {
            report(TuneUpdate::Failed(error.to_string()));
            None
        }
    }
}

/// How the page tunes: on one of its workers (Nelder-Mead's iterations depend on each other,
/// so one worker runs them all), or in its frames.
#[cfg(target_arch = "wasm32")]
enum PageTune {
    Worker(super::pool::Batch),
    Frames {
        tuner: Option<Box<Tuner>>,
        why: String,
    },
}

impl TuneWork {
    fn new(base: &Config, spec: &TuneSpec) -> Self {
        #[cfg(target_arch = "wasm32")]
        let engine = match fuzzyarm_tune::batch::Task::tune(base, spec)
            .and_then(|task| super::pool::Batch::submit(&[task]))
        {
            Ok(batch) => PageTune::Worker(batch),
            Err(why) => PageTune::Frames { tuner: None, why },
        };
        Self {
            base: base.clone(),
            spec: spec.clone(),
            #[cfg(target_arch = "wasm32")]
            engine,
        }
    }

    /// Takes in the worker's reports: whether the tuning ended, or None on a problem (the
    /// tuning then starts again in the frames: it is deterministic, so it ends the same).
    #[cfg(target_arch = "wasm32")]
    fn collect(&mut self, report: &mut dyn FnMut(TuneUpdate)) -> Option<bool> {
        use fuzzyarm_tune::batch::Reply;
        let PageTune::Worker(batch) = &mut self.engine else {
            return None;
        };
        let (base, spec) = (&self.base, &self.spec);
        let problem = match batch.poll() {
            Ok(replies) => {
                let mut ended = false;
                let mut problem = None;
                for (_, reply) in replies {
                    match reply {
                        Reply::TuneStarted(start) => match start.evaluation(base, spec) {
                            Ok(start) => report(TuneUpdate::Started(Box::new(start))),
                            Err(why) => problem = Some(why),
                        },
                        Reply::TuneStepped { progress, best } => {
                            match best.map(|best| best.evaluation(base, spec)).transpose() {
                                Ok(best) => {
                                    report(TuneUpdate::Stepped(progress, best.map(Box::new)))
                                }
                                Err(why) => problem = Some(why),
                            }
                            ended |= progress.finished;
                        }
                        // The tuning could not start: the same reason the frames would find.
                        Reply::Failed(why) => {
                            report(TuneUpdate::Failed(why));
                            ended = true;
                        }
                        _ => {}
                    }
                }
                match problem {
                    None => return Some(ended),
                    Some(why) => why,
                }
            }
            Err(why) => why,
        };
        self.engine = PageTune::Frames {
            tuner: None,
            why: problem,
        };
        None
    }
}

impl Work for TuneWork {
    type Update = TuneUpdate;

    #[cfg(not(target_arch = "wasm32"))]
    fn run(
        self,
        report: &(dyn Fn(Self::Update) -> bool + Sync),
        cancel: &std::sync::atomic::AtomicBool,
    ) -> bool {
        let Some(mut tuner) = begin(&self.base, &self.spec, &mut |update| {
            report(update);
        }) else {
            return true;
        };
        loop {
            let progress = tuner.step();
            let best = tuner.best().map(Box::new);
            if !report(TuneUpdate::Stepped(progress, best)) {
                return false;
            }
            if progress.finished {
                return true;
            }
            if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                return false;
            }
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool {
        if let Some(ended) = self.collect(report) {
            return ended;
        }
        let PageTune::Frames { tuner, .. } = &mut self.engine else {
            return false;
        };
        let Some(tuner) = tuner else {
            // The start's run is this frame's work.
            *tuner = begin(&self.base, &self.spec, report).map(Box::new);
            return tuner.is_none();
        };
        let started = web_time::Instant::now();
        let progress = loop {
            let progress = tuner.step();
            if progress.finished || started.elapsed().as_secs_f64() >= budget {
                break progress;
            }
        };
        report(TuneUpdate::Stepped(progress, tuner.best().map(Box::new)));
        progress.finished
    }

    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> super::job::Runner {
        use super::job::Runner;
        match &self.engine {
            PageTune::Worker(_) => Runner::Workers(1),
            PageTune::Frames { why, .. } => Runner::Frames(why.clone()),
        }
    }
}

/// What a tuning has reported so far.
pub struct TuneTask {
    pub spec: TuneSpec,
    pub base: Config,
    pub start: Option<Evaluation>,
    pub best: Option<Evaluation>,
    pub progress: Option<Progress>,
    /// Why the tuning could not start, or stopped.
    pub error: Option<String>,
    job: Job<TuneWork>,
}

impl TuneTask {
    pub fn start(base: &Config, spec: TuneSpec) -> Self {
        let work = TuneWork::new(base, &spec);
        Self {
            spec,
            base: base.clone(),
            start: None,
            best: None,
            progress: None,
            error: None,
            job: Job::start(work),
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

    fn take(&mut self, update: TuneUpdate) {
        match update {
            TuneUpdate::Started(start) => self.start = Some(*start),
            TuneUpdate::Stepped(progress, best) => {
                self.progress = Some(progress);
                self.best = best.map(|b| *b);
            }
            TuneUpdate::Failed(error) => self.error = Some(error),
        }
    }

    /// Collects the reports; in the browser, steps the search for about `budget` seconds (at
    /// least one iteration, a few runs).
    pub fn poll(&mut self, budget: f64) {
        self.collect(|job, report| job.poll(budget, report));
        if self.state() == State::Stopped && self.error.is_none() {
            self.error = Some("the tuning stopped unexpectedly".into());
        }
    }

    /// Stops after the iteration under way; the best so far stays.
    pub fn cancel(&mut self) {
        self.collect(|job, report| job.cancel(report));
    }

    /// Takes in what `with` has the job report.
    fn collect(&mut self, with: impl FnOnce(&mut Job<TuneWork>, &mut dyn FnMut(TuneUpdate))) {
        let mut updates = Vec::new();
        with(&mut self.job, &mut |update| updates.push(update));
        updates.into_iter().for_each(|update| self.take(update));
    }
}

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
            return Err("choose at least one parameter".into());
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

/// The window: the form, the progress and the result.
#[derive(Default)]
pub struct TuneView {
    pub open: bool,
    pub form: TuneForm,
    pub task: Option<TuneTask>,
}

impl TuneView {
    pub fn running(&self) -> bool {
        self.task.as_ref().is_some_and(TuneTask::running)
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

    /// The window over `ctx`, tuning from the live configuration.
    pub fn window(&mut self, ctx: &egui::Context, smooth: bool, config: &Config) -> Vec<Action> {
        let mut open = self.open;
        let shown = style::window(
            ctx,
            "Auto-tune",
            (smooth, &mut open),
            (440.0, [360.0, 110.0]),
            |ui| self.show(ui, config),
        );
        self.open = open;
        shown.unwrap_or_default()
    }

    fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        let running = self.running();
        ui.add_enabled_ui(!running, |ui| form_ui(ui, &mut self.form));
        let spec = self.form.spec(config);
        ui.horizontal(|ui| {
            if running {
                if ui.button("Cancel").clicked()
                    && let Some(task) = &mut self.task
                {
                    task.cancel();
                }
            } else {
                let start = ui
                    .add_enabled(spec.is_ok(), egui::Button::new("Tune"))
                    .on_hover_text(
                        "Nelder-Mead from the live configuration; a run that diverges or breaks \
                         a limit is infeasible and pushed back from",
                    );
                rects::record(ui.ctx(), "tune.start", start.rect);
                if start.clicked()
                    && let Ok(spec) = &spec
                {
                    self.task = Some(TuneTask::start(config, spec.clone()));
                }
            }
            if let Err(problem) = &spec {
                ui.colored_label(ui.visuals().error_fg_color, problem);
            }
        });
        match &self.task {
            Some(task) => result_ui(ui, task),
            None => Vec::new(),
        }
    }

    /// The tuning's state for the page status.
    pub fn status(&self) -> serde_json::Value {
        let Some(task) = &self.task else {
            return serde_json::Value::Null;
        };
        serde_json::json!({
            "running": task.running(),
            "evaluations": task.progress.map(|p| p.evaluations),
            "start_cost": task.start.as_ref().map(|e| e.cost),
            "best_cost": task.best.as_ref().map(|e| e.cost),
            "at_edge": task.best.as_ref().map(|e| fuzzyarm_tune::at_edge(&task.spec, &e.values)),
            "seconds": task.elapsed(),
            "runner": task.runner().describe(),
            "fallback": match task.runner() {
                Runner::Frames(why) => Some(why.as_str()),
                _ => None,
            },
            "error": task.error,
        })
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
                    .on_hover_text(candidate.row_label());
            }
        });
}

fn form_ui(ui: &mut egui::Ui, form: &mut TuneForm) {
    ui.horizontal(|ui| {
        let label = ui.label("controller");
        egui::ComboBox::from_id_salt("tune controller")
            .selected_text(form.controller.name())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    ui.selectable_value(&mut form.controller, kind, kind.name());
                }
            })
            .response
            .labelled_by(label.id);
        ui.label("runs at most");
        ui.add(egui::DragValue::new(&mut form.evaluations).range(10..=2000));
    });
    ui.horizontal(|ui| {
        ui.label("minimise the worst joint's");
        // A cost is minimised: a metric better when higher can only be a limit.
        metric_combo(ui, "tune cost", &mut form.cost, |m| {
            m.better == Better::Lower
        });
    });
    ui.label("subject to, on every joint:");
    limits_ui(ui, &mut form.limits);
    robust_ui(ui, form);
    ui.label("over (ranges searched):");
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
                        ui.add_enabled(*tuned, egui::Checkbox::new(&mut parameter.log, "log"));
                        ui.end_row();
                    }
                });
        });
}

/// Over uncertain plants: the fields, the plants, the seed, the statistic and the corners.
fn robust_ui(ui: &mut egui::Ui, form: &mut TuneForm) {
    ui.checkbox(&mut form.robust, "over uncertain plants")
        .on_hover_text(
            "every point runs on the same sampled plants: the cost is a statistic of theirs, \
             and the limits hold on every plant",
        );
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
        let label = ui.label("plants");
        ui.add(egui::DragValue::new(&mut form.plants).range(1..=256))
            .labelled_by(label.id);
        let label = ui.label("seed");
        ui.add(egui::DragValue::new(&mut form.seed))
            .labelled_by(label.id);
        let label = ui.label("statistic");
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
        ui.checkbox(&mut form.corners, "corners").on_hover_text(
            "the uniform box's corners among the plants, where an effect that grows with a \
             parameter is at its worst",
        );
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
            if ui.small_button("remove").clicked() {
                remove = Some(index);
            }
        });
    }
    if let Some(index) = remove {
        limits.remove(index);
    }
    if ui.small_button("add a limit").clicked() {
        limits.push(Limit {
            metric: crate::metrics::metric("peak_abs_tau").unwrap_or(&METRICS[0]),
            comparison: Comparison::AtMost,
            bound: 1000.0,
        });
    }
}

/// The progress, the best against the start, and "Apply and pin".
fn result_ui(ui: &mut egui::Ui, task: &TuneTask) -> Vec<Action> {
    if let Some(error) = &task.error {
        ui.colored_label(ui.visuals().error_fg_color, error);
        return Vec::new();
    }
    let (evaluations, max) = task.progress.map_or((0, task.spec.max_evaluations), |p| {
        (p.evaluations, p.max_evaluations)
    });
    let state = match task.state() {
        State::Running => "tuning",
        State::Cancelled => "cancelled",
        State::Finished | State::Stopped => "done",
    };
    ui.add(
        egui::ProgressBar::new((evaluations as f32 / max.max(1) as f32).min(1.0))
            .text(format!(
                "{state}: {evaluations} / {max} runs, {:.1} s on {}",
                task.elapsed(),
                task.runner().describe()
            ))
            .desired_height(16.0),
    );
    let cost = task.spec.cost.key;
    match (&task.best, task.start.as_ref().map(|s| s.cost)) {
        (Some(best), Some(start)) => {
            let over = task.spec.robust.as_ref().map_or(String::new(), |r| {
                format!(" ({} over {} plants)", r.statistic, r.uncertainty.samples)
            });
            ui.label(format!(
                "best {cost}{over} = {:.4e} (start {start:.4e}, {:.2}x lower)",
                best.cost,
                start / best.cost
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
                    format!(
                        "at the edge of its range: {} (a wider range may find better)",
                        at_edge.join(", ")
                    ),
                );
            }
        }
        (None, Some(start)) => {
            ui.label(format!(
                "no feasible setting yet (start {cost} = {start:.4e})"
            ));
        }
        _ => {
            ui.weak("evaluating the start");
        }
    }
    let (Some(start), Some(best)) = (&task.start, &task.best) else {
        return Vec::new();
    };
    let clicked = !task.running()
        && ui
            .button("Apply and pin")
            .on_hover_text(
                "pin the starting configuration and the tuned one as designs, compared, and \
                 run the tuned one live",
            )
            .clicked();
    if !clicked {
        return Vec::new();
    }
    vec![Action::Design(DesignAction::PinTuned {
        start: Box::new(task.base.clone()),
        best: Box::new(best.config.clone()),
        note: format!(
            "applied the tuned setting ({:.2}x lower {cost}), compared with the start",
            start.cost / best.cost
        ),
    })]
}
