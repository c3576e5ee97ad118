//! A lesson under way and its panel: the step's text, the goal's state on the live runs,
//! previous and next, a reset of the step and "Show me" (the goal's solution). Opened from the
//! top bar's Lessons menu or by `#lesson=NAME&step=K`.

use super::library::LessonSource;
use super::predict::{Prediction, predict_ui};
use crate::app::access;
use crate::app::action::{Action, Window};
use crate::app::error::LessonOpenError;
use crate::app::lang::{names, tr};
use crate::app::layout::rects;
use crate::app::style::{HIGHLIGHT, MET, text_color_on};
use crate::config::Config;
use crate::lesson::{self, Condition, GoalState, Lesson, Step, Verdict};
use crate::session::Session;
use crate::view::View;
use eframe::egui;

/// The lesson under way.
#[derive(Debug, Clone)]
pub struct OpenLesson {
    /// The file's stem.
    pub name: String,
    pub source: LessonSource,
    pub lesson: Lesson,
    /// From 0.
    pub step: usize,
    /// The step's goal conditions, parsed.
    conditions: Vec<Condition>,
    /// The step's prediction, while it waits for the student and once revealed.
    pub prediction: Option<Prediction>,
}

impl OpenLesson {
    /// A shipped lesson at step `step` (from 0), and the configuration it starts from.
    pub fn open(name: &str, step: usize) -> Result<(Self, Config), LessonOpenError> {
        Self::new(name, LessonSource::Shipped, lesson::load(name)?, step)
    }

    /// A lesson's text from `source`, checked like a shipped one, at step `step` (from 0).
    pub fn from_text(
        name: &str,
        source: LessonSource,
        text: &str,
        step: usize,
    ) -> Result<(Self, Config), LessonOpenError> {
        let lesson = Lesson::from_json(text).map_err(|error| LessonOpenError::Rejected {
            origin: source.location(name),
            errors: error.errors(),
        })?;
        Self::new(name, source, lesson, step)
    }

    /// `lesson` (checked) at step `step` (from 0).
    pub fn new(
        name: &str,
        source: LessonSource,
        lesson: Lesson,
        step: usize,
    ) -> Result<(Self, Config), LessonOpenError> {
        if step >= lesson.steps.len() {
            return Err(LessonOpenError::Step {
                name: name.into(),
                steps: lesson.steps.len(),
                step: step + 1,
            });
        }
        let open = Self {
            name: name.into(),
            source,
            lesson,
            step,
            conditions: Vec::new(),
            prediction: None,
        };
        open.at(step, false)
    }

    /// The same lesson at step `step` (from 0, clamped to the last), with the goal's solution
    /// on top when `solved`, and the step's configuration: the base with the changes of the
    /// lesson and of every step up to this one.
    pub fn at(&self, step: usize, solved: bool) -> Result<(Self, Config), LessonOpenError> {
        let step = step.min(self.lesson.steps.len().saturating_sub(1));
        let failure = |message: String| LessonOpenError::Enter {
            name: self.name.clone(),
            step: step + 1,
            message,
        };
        let mut config = self
            .lesson
            .config_at(step)
            .map_err(|e| failure(e.to_string()))?;
        // On the step's own settings, as the lesson's check measured it (not the solution's).
        let prediction = match self.lesson.steps[step].predict.as_ref() {
            Some(predict) => {
                let previous = step
                    .checked_sub(1)
                    .and_then(|j| self.lesson.config_at(j).ok());
                Some(Prediction::new(predict, &config, previous.as_ref()).map_err(failure)?)
            }
            None => None,
        };
        // The conditions read the runs the solution has (as the lesson's check parsed them).
        let conditions = match self.lesson.steps[step].goal.as_ref() {
            Some(goal) => {
                let solved_config = lesson::apply(&config, &goal.solution).map_err(failure)?;
                let conditions = goal.conditions(&solved_config).map_err(failure)?;
                if solved {
                    config = solved_config;
                }
                conditions
            }
            None => Vec::new(),
        };
        let open = Self {
            name: self.name.clone(),
            source: self.source.clone(),
            lesson: self.lesson.clone(),
            step,
            conditions,
            prediction,
        };
        Ok((open, config))
    }

    pub fn current(&self) -> &Step {
        &self.lesson.steps[self.step]
    }

    /// The runs wait at t = 0 for the student's prediction.
    pub fn awaiting_prediction(&self) -> bool {
        self.prediction.as_ref().is_some_and(Prediction::waiting)
    }

    /// Measures the prediction's answer once the runs have reached its time.
    pub fn update_prediction(&mut self, session: &Session) {
        if let Some(prediction) = &mut self.prediction {
            prediction.update(&self.lesson, self.step, session);
        }
    }

    /// The step's goal on `session`'s live runs (None: no goal in this step).
    pub fn goal_state(&self, session: &Session) -> Option<GoalState> {
        let goal = self.current().goal.as_ref()?;
        Some(goal.judge(&self.conditions, session))
    }

    /// The preset's name while `config` is exactly the lesson's base preset, else empty.
    pub fn preset(&self, config: &Config) -> String {
        match &self.lesson.base {
            lesson::Base::Preset(name)
                if crate::presets::load(name).is_ok_and(|p| p == *config) =>
            {
                name.clone()
            }
            _ => String::new(),
        }
    }

    /// The lesson as the page status publishes it: name, step (from 1), the goal's verdict.
    pub fn status(&self, session: &Session) -> LessonStatus<'_> {
        LessonStatus {
            name: &self.name,
            source: self.source.kind(),
            location: self.source.location(&self.name),
            step: self.step + 1,
            steps: self.lesson.steps.len(),
            title: &self.current().title,
            goal: self.goal_state(session).map(|s| s.verdict),
            predict: self.prediction.as_ref().map(Prediction::status),
        }
    }
}

/// The open lesson in the page status (and the course page's `get-state`).
#[derive(serde::Serialize)]
pub struct LessonStatus<'a> {
    pub name: &'a str,
    pub source: &'static str,
    pub location: String,
    /// From 1.
    pub step: usize,
    pub steps: usize,
    pub title: &'a str,
    pub goal: Option<crate::lesson::Verdict>,
    pub predict: Option<super::predict::PredictionStatus<'a>>,
}

/// What the panel reads.
pub struct LessonInputs<'a> {
    pub open: Option<&'a OpenLesson>,
    /// A lesson from outside that did not check: what the panel lists first.
    pub rejected: Option<&'a LessonOpenError>,
    pub session: &'a Session,
    /// An embedded page: no Close, and no observer window to offer.
    pub embedded: bool,
    pub observer_open: bool,
}

/// The lesson's panel; its buttons' places go to the registry.
pub fn lesson_ui(ui: &mut egui::Ui, inputs: &LessonInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    if let Some(rejected) = inputs.rejected {
        actions.extend(rejected_ui(ui, rejected));
        if inputs.open.is_none() {
            return actions;
        }
        ui.separator();
    }
    let Some(open) = inputs.open else {
        let names = lesson::names().collect::<Vec<_>>().join(", ");
        ui.label(tr!("teaching-no-lesson", names = names));
        return Vec::new();
    };
    let (step, count) = (open.step, open.lesson.steps.len());
    let current = open.current();
    // The lesson's own translation of what it says, where it has one.
    let lang = crate::app::lang::current().code();
    let words = current.words(lang);
    ui.horizontal(|ui| {
        ui.heading(open.lesson.title_in(lang));
    });
    ui.label(
        egui::RichText::new(tr!(
            "teaching-step-of",
            step = step + 1,
            count = count,
            title = words.title
        ))
        .strong(),
    );
    ui.separator();
    actions.extend(text_ui(ui, current, inputs));
    if let (Some(_), Some(prediction)) = (&current.predict, &open.prediction) {
        ui.separator();
        egui::Frame::group(ui.style()).show(ui, |ui| {
            actions.extend(predict_ui(ui, words, prediction, inputs.session.time()));
        });
    }
    if let (Some(goal), Some(state)) = (words.goal, open.goal_state(inputs.session)) {
        ui.separator();
        egui::Frame::group(ui.style()).show(ui, |ui| {
            actions.extend(goal_ui(ui, goal, &state, inputs.session.time(), step));
        });
    }
    ui.separator();
    ui.horizontal(|ui| {
        let button = |ui: &mut egui::Ui, name: &str, enabled: bool, text: String| {
            let response = ui.add_enabled(enabled, egui::Button::new(text));
            rects::record(ui.ctx(), format!("lesson.{name}"), response.rect);
            response
        };
        if button(ui, "previous", step > 0, tr!("teaching-previous")).clicked() {
            actions.push(Action::GoToStep {
                step: step - 1,
                solved: false,
            });
        }
        if button(ui, "next", step + 1 < count, tr!("teaching-next")).clicked() {
            actions.push(Action::GoToStep {
                step: step + 1,
                solved: false,
            });
        }
        if button(ui, "reset", true, tr!("teaching-reset-step"))
            .on_hover_text(tr!("teaching-reset-step-hover"))
            .clicked()
        {
            actions.push(Action::GoToStep {
                step,
                solved: false,
            });
        }
        if !inputs.embedded && ui.button(tr!("teaching-close")).clicked() {
            actions.push(Action::CloseLesson);
        }
    });
    actions
}

/// Why a lesson from outside was not opened: each problem with its path, and Dismiss.
fn rejected_ui(ui: &mut egui::Ui, rejected: &LessonOpenError) -> Option<Action> {
    let colour = ui.visuals().error_fg_color;
    ui.colored_label(colour, egui::RichText::new(rejected.message()).strong());
    if let LessonOpenError::Rejected { errors, .. } = rejected {
        for error in errors {
            ui.horizontal_wrapped(|ui| {
                ui.label(egui::RichText::new(&error.path).code());
                ui.colored_label(colour, crate::app::lang::messages::problem(error));
            });
        }
        ui.weak(tr!("teaching-rejected-fix"));
    }
    let dismiss = ui.button(tr!("teaching-dismiss"));
    rects::record(ui.ctx(), "lesson.dismiss", dismiss.rect);
    dismiss.clicked().then_some(Action::DismissLessonProblems)
}

/// The step's text, the views to look at, and the observer's window offered where the step
/// points at it.
fn text_ui(ui: &mut egui::Ui, current: &Step, inputs: &LessonInputs<'_>) -> Vec<Action> {
    let highlight: Vec<String> = current.highlight.iter().map(|v| names::view(*v)).collect();
    let highlight = highlight.join(", ");
    let wants_observer = !inputs.embedded
        && (current.show.contains(&View::Observer) || current.highlight.contains(&View::Observer));
    let mut actions = Vec::new();
    egui::ScrollArea::vertical()
        .id_salt("lesson text")
        .max_height((ui.available_height() - 190.0).max(120.0))
        .show(ui, |ui| {
            marked_up_ui(ui, current.words(crate::app::lang::current().code()).text);
            if !highlight.is_empty() {
                ui.colored_label(
                    text_color_on(ui, HIGHLIGHT),
                    tr!("teaching-look-at", views = highlight.as_str()),
                );
            }
            if wants_observer
                && !inputs.observer_open
                && ui.button(tr!("teaching-open-observer")).clicked()
            {
                actions.push(Action::SetWindow(Window::Observer, true));
            }
        });
    actions
}

/// The goal of step `step`: its text, each condition with its values, the verdict, Run to end
/// and Show me.
fn goal_ui(ui: &mut egui::Ui, text: &str, state: &GoalState, now: f64, step: usize) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.label(egui::RichText::new(tr!("teaching-goal")).strong());
    ui.add(egui::Label::new(text).wrap());
    for condition in &state.conditions {
        let (mark, colour) = match condition.holds {
            Some(true) => (tr!("teaching-condition-holds"), text_color_on(ui, MET)),
            Some(false) => (tr!("teaching-condition-fails"), ui.visuals().error_fg_color),
            None => (
                tr!("teaching-condition-waits"),
                ui.visuals().weak_text_color(),
            ),
        };
        ui.horizontal_wrapped(|ui| {
            ui.colored_label(colour, mark);
            ui.label(egui::RichText::new(&condition.condition).code());
            if let Some(value) = &condition.value {
                ui.weak(value);
            }
        });
    }
    let (words, colour) = verdict_text(ui, state, now);
    let verdict = ui.colored_label(colour, egui::RichText::new(words).strong());
    // Said when the goal is judged; "waiting" changes every frame and is not.
    if state.verdict != Verdict::Waiting {
        access::mark_live(ui.ctx(), verdict.id, egui::accesskit::Live::Polite);
    }
    ui.horizontal_wrapped(|ui| {
        let run = ui
            .add_enabled(
                state.verdict == Verdict::Waiting,
                egui::Button::new(tr!("teaching-run-to-end")),
            )
            .on_hover_text(tr!("teaching-run-to-end-hover"));
        rects::record(ui.ctx(), "lesson.run_to_end", run.rect);
        if run.clicked() {
            actions.push(Action::RunToEnd);
        }
        let show = ui
            .button(tr!("teaching-show-me"))
            .on_hover_text(tr!("teaching-show-me-hover"));
        rects::record(ui.ctx(), "lesson.show_me", show.rect);
        if show.clicked() {
            actions.push(Action::GoToStep { step, solved: true });
        }
    });
    actions
}

/// The verdict in words, with its colour.
fn verdict_text(ui: &egui::Ui, state: &GoalState, now: f64) -> (String, egui::Color32) {
    match state.verdict {
        Verdict::Met => (tr!("teaching-goal-met"), text_color_on(ui, MET)),
        Verdict::NotMet => (
            tr!("teaching-goal-not-met", at = format!("{:.1}", state.at)),
            ui.visuals().error_fg_color,
        ),
        Verdict::Waiting => (
            tr!(
                "teaching-goal-waiting",
                at = format!("{:.1}", state.at),
                now = format!("{now:.1}")
            ),
            ui.visuals().weak_text_color(),
        ),
    }
}

/// `text` with `*emphasis*` and `` `code` `` as one wrapped label per paragraph.
fn marked_up_ui(ui: &mut egui::Ui, text: &str) {
    for paragraph in text.split("\n\n") {
        let mut job = egui::text::LayoutJob::default();
        let style = ui.style().clone();
        for (kind, piece) in spans(paragraph.trim()) {
            let rich = egui::RichText::new(piece);
            let rich = match kind {
                Span::Plain => rich,
                Span::Emphasis => rich.strong(),
                Span::Code => rich.code(),
            };
            rich.append_to(
                &mut job,
                &style,
                egui::FontSelection::Default,
                egui::Align::Center,
            );
        }
        ui.add(egui::Label::new(job).wrap());
        ui.add_space(4.0);
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Span {
    Plain,
    Emphasis,
    Code,
}

/// Splits a paragraph at `*` and `` ` `` marks; an unclosed mark is plain text.
fn spans(text: &str) -> Vec<(Span, &str)> {
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let next = rest.find(['*', '`']);
        let Some(at) = next else {
            out.push((Span::Plain, rest));
            break;
        };
        let mark = &rest[at..at + 1];
        let closing = rest[at + 1..].find(mark).map(|i| at + 1 + i);
        let Some(end) = closing else {
            out.push((Span::Plain, rest));
            break;
        };
        if at > 0 {
            out.push((Span::Plain, &rest[..at]));
        }
        let kind = if mark == "*" {
            Span::Emphasis
        } else {
            Span::Code
        };
        out.push((kind, &rest[at + 1..end]));
        rest = &rest[end + 1..];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_split_into_spans_and_an_unclosed_mark_stays_text() {
        assert_eq!(
            spans("a *b* and `s = e' + c e`."),
            [
                (Span::Plain, "a "),
                (Span::Emphasis, "b"),
                (Span::Plain, " and "),
                (Span::Code, "s = e' + c e"),
                (Span::Plain, "."),
            ]
        );
        assert_eq!(spans("2 * 3"), [(Span::Plain, "2 * 3")]);
        assert_eq!(spans("`x`"), [(Span::Code, "x")]);
    }
}
