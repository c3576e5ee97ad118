//! Writing a lesson in the app: "Record a lesson" starts from the live configuration; each
//! "Record step" keeps the changes since the previous step (as `set` paths), the views shown and
//! highlighted, a title and a text, and optionally a goal on a live metric (a controller, a
//! metric, a comparison, a threshold), whose solution is recorded next from the settings that
//! meet it. The lesson is checked like any other and exported as JSON.

use crate::app::action::Action;
use crate::app::error::AppError;
use crate::app::io::files;
use crate::app::lang::{names, tr};
use crate::app::layout::rects;
use crate::config::Config;
use crate::control::ControllerKind;
use crate::lesson::{self, Base, Goal, Lesson, Step};
use crate::metrics::{self, Comparison};
use crate::presets;
use crate::view::View;
use eframe::egui;

/// The goal being built for the next step.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalDraft {
    pub controller: ControllerKind,
    pub metric: &'static str,
    pub comparison: Comparison,
    pub threshold: f64,
    pub text: String,
}

/// The next step being written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepDraft {
    pub title: String,
    pub text: String,
    pub highlight: Vec<View>,
    pub goal: Option<GoalDraft>,
}

/// A lesson being recorded.
#[derive(Debug, Clone)]
pub struct Recording {
    pub title: String,
    pub summary: String,
    base: Base,
    base_config: Config,
    steps: Vec<Step>,
    /// The configuration each recorded step starts from.
    starts: Vec<Config>,
    /// A step whose goal waits for its solution: the settings that meet it.
    awaiting_solution: bool,
    pub draft: StepDraft,
}

impl Recording {
    /// A recording from `config`: the base is its preset if it is exactly one, else the whole
    /// configuration.
    pub fn start(config: &Config) -> Self {
        let base = match presets::load(&config.name) {
            Ok(preset) if preset == *config => Base::Preset(config.name.clone()),
            _ => Base::Config(Box::new(config.clone())),
        };
        Self {
            title: String::new(),
            summary: String::new(),
            base,
            base_config: config.clone(),
            steps: Vec::new(),
            starts: Vec::new(),
            awaiting_solution: false,
            draft: StepDraft::default(),
        }
    }

    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The last step's goal waits for the settings that meet it.
    pub fn awaiting_solution(&self) -> bool {
        self.awaiting_solution
    }

    /// What the previous step started from (the base before the first).
    fn previous(&self) -> &Config {
        self.starts.last().unwrap_or(&self.base_config)
    }

    /// The changes the next step would record on `config`.
    pub fn pending_changes(&self, config: &Config) -> Result<lesson::Changes, String> {
        lesson::changes_between(self.previous(), config)
    }

    /// Records the draft as a step starting from `config`, showing `shown`; with a goal, the
    /// next thing recorded is its solution.
    pub fn record_step(&mut self, config: &Config, shown: Vec<View>) -> Result<(), String> {
        if self.awaiting_solution {
            return Err(tr!("teaching-record-solution-first"));
        }
        let draft = &self.draft;
        if draft.title.trim().is_empty() || draft.text.trim().is_empty() {
            return Err(tr!("teaching-record-needs-text"));
        }
        let set = self.pending_changes(config)?;
        let goal = draft.goal.as_ref().map(|goal| Goal {
            text: if goal.text.trim().is_empty() {
                tr!(
                    "teaching-record-goal-text",
                    controller = names::controller(goal.controller),
                    metric = goal.metric,
                    comparison = goal.comparison.symbol(),
                    threshold = crate::format::short_number(goal.threshold)
                )
            } else {
                goal.text.clone()
            },
            all: vec![format!(
                "{}.{} {} {}",
                goal.controller.name(),
                goal.metric,
                goal.comparison.symbol(),
                crate::format::short_number(goal.threshold)
            )],
            at: None,
            solution: lesson::Changes::new(),
        });
        let awaiting = goal.is_some();
        self.steps.push(Step {
            title: draft.title.trim().to_string(),
            text: draft.text.trim().to_string(),
            set,
            show: shown,
            highlight: draft.highlight.clone(),
            predict: None,
            goal,
            law: None,
            translations: Default::default(),
        });
        self.starts.push(config.clone());
        // Checked now, so a goal on a metric its controller does not measure is refused here
        // rather than at export (its solution is checked once recorded).
        if let Err(error) = self.check_steps() {
            self.remove_last();
            return Err(error);
        }
        self.awaiting_solution = awaiting;
        self.draft = StepDraft::default();
        Ok(())
    }

    /// The steps so far checked as a lesson; a goal's empty solution (to be recorded) is let
    /// through.
    fn check_steps(&self) -> Result<(), String> {
        let mut lesson = self.draft_lesson();
        lesson.title = "(recording)".into();
        match lesson.check() {
            Ok(()) => Ok(()),
            Err(error) => Err(error.to_string().replace('\n', "; ")),
        }
    }

    /// Takes the last recorded step back (with its goal and solution).
    pub fn remove_last(&mut self) {
        self.steps.pop();
        self.starts.pop();
        self.awaiting_solution = false;
    }

    /// The settings of `config` meet the last step's goal: what "Show me" will apply, as the
    /// changes from the step's start.
    pub fn record_solution(&mut self, config: &Config) -> Result<(), String> {
        let start = self
            .starts
            .last()
            .ok_or_else(|| tr!("teaching-record-no-step"))?;
        let solution = lesson::changes_between(start, config)?;
        if solution.is_empty() {
            return Err(tr!("teaching-record-solution-empty"));
        }
        let goal = self
            .steps
            .last_mut()
            .and_then(|step| step.goal.as_mut())
            .ok_or_else(|| tr!("teaching-record-no-goal"))?;
        goal.solution = solution;
        self.awaiting_solution = false;
        Ok(())
    }

    fn draft_lesson(&self) -> Lesson {
        Lesson {
            schema_version: lesson::SCHEMA_VERSION,
            title: self.title.trim().to_string(),
            summary: self.summary.trim().to_string(),
            base: self.base.clone(),
            set: lesson::Changes::new(),
            steps: self.steps.clone(),
            translations: Default::default(),
        }
    }

    /// The lesson as recorded so far, checked like any lesson (through its JSON, as it will
    /// be read back).
    pub fn lesson(&self) -> Result<Lesson, lesson::LessonError> {
        let text = serde_json::to_string_pretty(&self.draft_lesson()).unwrap_or_default();
        Lesson::from_json(&text)
    }

    /// The checked lesson's JSON, as exported.
    pub fn to_json(&self) -> Result<String, lesson::LessonError> {
        Ok(serde_json::to_string_pretty(&self.lesson()?).unwrap_or_default() + "\n")
    }
}

/// The recorder's window state.
#[derive(Default)]
pub struct RecordView {
    pub open: bool,
    pub recording: Option<Recording>,
    /// What the last button met, shown under it.
    message: Option<Result<String, String>>,
}

/// What the recorder reads.
pub struct RecordInputs<'a> {
    pub config: &'a Config,
    /// The views the app shows now: a recorded step's `show`.
    pub shown: Vec<View>,
}

impl RecordView {
    /// Saves the recorded lesson's JSON `text` under its title.
    pub fn export(&self, text: String) -> Result<(), AppError> {
        let title = self.recording.as_ref().map_or("", |r| r.title.as_str());
        let stem = files::file_stem(&title.trim().to_lowercase().replace(' ', "-"));
        files::save_text(&format!("{stem}.json"), "application/json", text)?;
        Ok(())
    }

    pub fn show(&mut self, ui: &mut egui::Ui, inputs: &RecordInputs<'_>) -> Vec<Action> {
        let mut actions = Vec::new();
        let Some(recording) = &mut self.recording else {
            ui.label(tr!("teaching-record-intro"));
            let start = ui.button(tr!("teaching-record-start"));
            rects::record(ui.ctx(), "record.start", start.rect);
            if start.clicked() {
                self.recording = Some(Recording::start(inputs.config));
                self.message = None;
            }
            return actions;
        };
        egui::Grid::new("record lesson")
            .num_columns(2)
            .show(ui, |ui| {
                ui.label(tr!("teaching-record-lesson-title"));
                ui.text_edit_singleline(&mut recording.title);
                ui.end_row();
                ui.label(tr!("teaching-record-summary"));
                ui.text_edit_singleline(&mut recording.summary);
                ui.end_row();
            });
        ui.horizontal(|ui| {
            ui.label(tr!("teaching-record-steps", count = recording.steps.len()));
            if ui
                .add_enabled(
                    !recording.steps.is_empty(),
                    egui::Button::new(tr!("teaching-record-remove-last")),
                )
                .clicked()
            {
                recording.remove_last();
            }
        });
        for (k, step) in recording.steps.iter().enumerate() {
            ui.weak(format!("{}. {}", k + 1, step.title));
        }
        ui.separator();
        if recording.awaiting_solution {
            ui.label(tr!("teaching-record-solution-intro"));
            let solution = ui.button(tr!("teaching-record-solution"));
            rects::record(ui.ctx(), "record.solution", solution.rect);
            if solution.clicked() {
                self.message = Some(
                    recording
                        .record_solution(inputs.config)
                        .map(|()| tr!("teaching-record-solution-done")),
                );
            }
        } else if step_form_ui(ui, recording, inputs) {
            let outcome = recording.record_step(inputs.config, inputs.shown.clone());
            self.message = Some(outcome.map(|()| tr!("teaching-record-step-done")));
        }
        ui.separator();
        let mut discard = false;
        let mut message = None;
        ui.horizontal(|ui| {
            let export = ui.add_enabled(
                !recording.steps.is_empty() && !recording.awaiting_solution,
                egui::Button::new(tr!("teaching-record-export")),
            );
            rects::record(ui.ctx(), "record.export", export.rect);
            if export.clicked() {
                match recording.to_json() {
                    Ok(text) => actions.push(Action::ExportLesson(text)),
                    Err(error) => message = Some(Err(error.to_string())),
                }
            }
            discard = ui.button(tr!("teaching-record-discard")).clicked();
        });
        if message.is_some() {
            self.message = message;
        }
        if discard {
            self.recording = None;
            self.message = None;
        }
        match &self.message {
            Some(Ok(text)) => {
                ui.weak(text);
            }
            Some(Err(text)) => {
                ui.colored_label(ui.visuals().error_fg_color, text);
            }
            None => {}
        }
        actions
    }
}

/// The next step's fields; true when "Record step" was pressed.
fn step_form_ui(ui: &mut egui::Ui, recording: &mut Recording, inputs: &RecordInputs<'_>) -> bool {
    let changes = recording.pending_changes(inputs.config);
    let draft = &mut recording.draft;
    let number = recording.steps.len() + 1;
    ui.label(egui::RichText::new(tr!("teaching-record-step-heading", step = number)).strong());
    ui.horizontal(|ui| {
        ui.label(tr!("teaching-record-title"));
        let title = ui.text_edit_singleline(&mut draft.title);
        rects::record(ui.ctx(), "record.title", title.rect);
    });
    let text = ui.add(
        egui::TextEdit::multiline(&mut draft.text)
            .hint_text(tr!("teaching-record-text-hint"))
            .desired_rows(3),
    );
    rects::record(ui.ctx(), "record.text", text.rect);
    match &changes {
        Err(problem) => {
            ui.colored_label(ui.visuals().error_fg_color, problem);
        }
        Ok(changes) if changes.is_empty() => {
            ui.weak(tr!("teaching-record-no-changes"));
        }
        Ok(changes) => {
            let listed: Vec<String> = changes.iter().map(|(p, v)| format!("{p} = {v}")).collect();
            ui.weak(tr!("teaching-record-keeps", changes = listed.join(", ")));
        }
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(tr!("teaching-record-highlight"));
        for view in &inputs.shown {
            let mut marked = draft.highlight.contains(view);
            if ui.checkbox(&mut marked, view.name()).changed() {
                if marked {
                    draft.highlight.push(*view);
                } else {
                    draft.highlight.retain(|v| v != view);
                }
            }
        }
    });
    goal_form_ui(ui, draft, inputs.config);
    let record = ui.button("Record step");
    rects::record(ui.ctx(), "record.step", record.rect);
    record.clicked()
}

/// The optional goal: one condition on a live metric.
fn goal_form_ui(ui: &mut egui::Ui, draft: &mut StepDraft, config: &Config) {
    let mut wanted = draft.goal.is_some();
    ui.checkbox(&mut wanted, tr!("teaching-record-goal"));
    match (&mut draft.goal, wanted) {
        (None, true) => {
            draft.goal = config.controllers.first().map(|&controller| GoalDraft {
                controller,
                metric: "max_abs_e_after_2s",
                comparison: Comparison::Below,
                threshold: 1e-3,
                text: String::new(),
            });
        }
        (Some(_), false) => draft.goal = None,
        _ => {}
    }
    let Some(goal) = &mut draft.goal else {
        return;
    };
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::from_id_salt("record goal controller")
            .selected_text(goal.controller.name())
            .show_ui(ui, |ui| {
                for &kind in &config.controllers {
                    ui.selectable_value(&mut goal.controller, kind, kind.name());
                }
            });
        egui::ComboBox::from_id_salt("record goal metric")
            .selected_text(goal.metric)
            .show_ui(ui, |ui| {
                for metric in metrics::METRICS {
                    if (metric.measured_by)(goal.controller) {
                        ui.selectable_value(&mut goal.metric, metric.key, metric.key);
                    }
                }
            });
        egui::ComboBox::from_id_salt("record goal comparison")
            .selected_text(goal.comparison.symbol())
            .show_ui(ui, |ui| {
                for (symbol, comparison) in Comparison::ALL {
                    ui.selectable_value(&mut goal.comparison, comparison, symbol);
                }
            });
        ui.add(egui::DragValue::new(&mut goal.threshold).speed(0.0))
            .on_hover_text(tr!("teaching-record-threshold-hover"));
    });
    ui.horizontal(|ui| {
        ui.label(tr!("teaching-record-goal-text-label"));
        ui.text_edit_singleline(&mut goal.text);
    });
}
