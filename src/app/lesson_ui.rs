//! The lesson panel: a lesson's step with its text, the goal's state on the live runs,
//! previous and next, a reset of the step and "Show me" (the goal's solution). Opened from the
//! top bar's Lessons menu or by `#lesson=NAME&step=K`.

use super::{FuzzyArmApp, Notice};
use crate::lesson::{self, Condition, GoalState, Lesson, Verdict, View};
use eframe::egui;

/// The colour that marks the views a step points at.
pub const HIGHLIGHT: egui::Color32 = egui::Color32::from_rgb(245, 190, 40);

/// The lesson under way.
#[derive(Clone)]
pub struct OpenLesson {
    pub name: String,
    pub lesson: Lesson,
    /// From 0.
    pub step: usize,
    /// The step's goal conditions, parsed.
    conditions: Vec<Condition>,
}

impl OpenLesson {
    pub fn goal_state(&self, app: &FuzzyArmApp) -> Option<GoalState> {
        let goal = self.lesson.steps[self.step].goal.as_ref()?;
        Some(goal.judge(&self.conditions, app.session()))
    }

    fn highlights(&self, view: View) -> bool {
        self.lesson.steps[self.step].highlight.contains(&view)
    }
}

#[derive(Default)]
pub struct LessonPanel {
    pub open: Option<OpenLesson>,
    /// The buttons' rectangles (published to the web page for the browser test).
    pub rects: LessonRects,
}

#[derive(Default, Clone, Copy)]
pub struct LessonRects {
    pub menu: Option<egui::Rect>,
    pub previous: Option<egui::Rect>,
    pub next: Option<egui::Rect>,
    pub reset: Option<egui::Rect>,
    pub show_me: Option<egui::Rect>,
    pub run_to_end: Option<egui::Rect>,
}

impl LessonPanel {
    /// Whether the open lesson's step marks `view`.
    pub fn highlights(&self, view: View) -> bool {
        self.open.as_ref().is_some_and(|open| open.highlights(view))
    }
}

/// Why a lesson could not be opened.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LessonOpenError {
    #[error("{0}")]
    Load(#[from] lesson::LessonError),
    #[error("lesson '{name}' has steps 1 to {steps}; there is no step {step}")]
    Step {
        name: String,
        steps: usize,
        step: usize,
    },
    #[error("#lesson: step '{0}' is not a step number (1, 2, ...)")]
    BadStep(String),
    #[error("lesson '{name}', step {step}: {message}")]
    Enter {
        name: String,
        step: usize,
        message: String,
    },
}

impl FuzzyArmApp {
    /// Opens a shipped lesson at step `step` (from 0); on error nothing changes.
    pub fn open_lesson(&mut self, name: &str, step: usize) -> Result<(), LessonOpenError> {
        let lesson = lesson::load(name)?;
        if step >= lesson.steps.len() {
            return Err(LessonOpenError::Step {
                name: name.into(),
                steps: lesson.steps.len(),
                step: step + 1,
            });
        }
        let open = OpenLesson {
            name: name.into(),
            lesson,
            step,
            conditions: Vec::new(),
        };
        self.enter_step(open, step, false)
    }

    /// Enters step `step` of `open`: the step's configuration (with the goal's solution when
    /// `solved_step`), runs restarted from t = 0, the step's views shown.
    fn enter_step(
        &mut self,
        mut open: OpenLesson,
        step: usize,
        solved_step: bool,
    ) -> Result<(), LessonOpenError> {
        let failure = |message: String| LessonOpenError::Enter {
            name: open.name.clone(),
            step: step + 1,
            message,
        };
        let mut config = open
            .lesson
            .config_at(step)
            .map_err(|e| failure(e.to_string()))?;
        let goal = open.lesson.steps[step].goal.as_ref();
        // The conditions read the runs the solution has (as the lesson's check parsed them).
        let conditions = match goal {
            Some(goal) => {
                let solved = lesson::apply(&config, &goal.solution).map_err(failure)?;
                let conditions = goal.conditions(&solved).map_err(failure)?;
                if solved_step {
                    config = solved;
                }
                conditions
            }
            None => Vec::new(),
        };
        // The preset's name while the step is exactly the preset, else a custom configuration.
        let preset = match &open.lesson.base {
            lesson::Base::Preset(name) if crate::presets::load(name).is_ok_and(|p| p == config) => {
                name.clone()
            }
            _ => String::new(),
        };
        self.try_apply(config).map_err(|e| failure(e.to_string()))?;
        self.preset = preset;
        // The panel says what changed; "restarted from t = 0" would only repeat it.
        self.notice = None;
        self.reset();
        self.playing = true;
        // An embedded page shows its own views; the whole app those the step names.
        let shown = &open.lesson.steps[step].show;
        if self.embed.is_none() && !shown.is_empty() {
            self.plots.shown = super::embed::Embed::plots_of(shown);
            // The observer's window would cover the plots on a classroom screen: the panel
            // offers to open it, and a step without it closes it.
            if !shown.contains(&View::Observer) {
                self.observer.open = false;
            }
        } else if self.embed.is_none() {
            self.plots.shown = [true; super::plots_ui::PLOT_COUNT];
        }
        open.step = step;
        open.conditions = conditions;
        self.lesson.open = Some(open);
        Ok(())
    }

    /// Moves to step `step` of the open lesson (from 0), or reapplies it (reset); with
    /// `solved`, its goal's solution on top.
    pub fn go_to_step(&mut self, step: usize, solved: bool) {
        let Some(open) = self.lesson.open.take() else {
            return;
        };
        let step = step.min(open.lesson.steps.len() - 1);
        let kept = open.clone();
        if let Err(error) = self.enter_step(open, step, solved) {
            self.notice = Some(Notice::Error(super::error::AppError::Lesson(error)));
            // Stay where it was; the configuration was not touched.
            self.lesson.open = Some(kept);
        }
    }

    pub fn close_lesson(&mut self) {
        self.lesson.open = None;
        self.plots.shown = [true; super::plots_ui::PLOT_COUNT];
    }
}

/// Each shipped lesson's name, title and summary, loaded once: loading checks every step's
/// configuration, too much to redo in each frame the menu is open.
fn menu_entries() -> &'static [(&'static str, String, String)] {
    static ENTRIES: std::sync::OnceLock<Vec<(&'static str, String, String)>> =
        std::sync::OnceLock::new();
    ENTRIES.get_or_init(|| {
        lesson::names()
            .filter_map(|name| {
                let shipped = lesson::load(name).ok()?;
                Some((name, shipped.title, shipped.summary))
            })
            .collect()
    })
}

/// The Lessons menu of the top bar.
pub fn lessons_menu_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    let mut chosen = None;
    let response = ui.menu_button("Lessons", |ui| {
        for (name, title, summary) in menu_entries() {
            let current = app.lesson.open.as_ref().is_some_and(|o| o.name == *name);
            if ui
                .selectable_label(current, title)
                .on_hover_text(summary)
                .clicked()
            {
                chosen = Some(name);
                ui.close();
            }
        }
    });
    app.lesson.rects.menu = Some(response.response.rect);
    if let Some(name) = chosen
        && let Err(error) = app.open_lesson(name, 0)
    {
        app.notice = Some(Notice::Error(super::error::AppError::Lesson(error)));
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

/// The verdict in words, with its colour.
fn verdict_text(ui: &egui::Ui, state: &GoalState, now: f64) -> (String, egui::Color32) {
    match state.verdict {
        Verdict::Met => ("Goal met".into(), egui::Color32::from_rgb(60, 180, 90)),
        Verdict::NotMet => (
            format!("Not met (judged at t = {:.1} s)", state.at),
            ui.visuals().error_fg_color,
        ),
        Verdict::Waiting => (
            format!(
                "Judged at t = {:.1} s (now {:.1} s); the values so far:",
                state.at, now
            ),
            ui.visuals().weak_text_color(),
        ),
    }
}

/// The panel's contents: the step, its goal, and the way through the lesson.
pub fn lesson_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    let Some(open) = app.lesson.open.as_ref() else {
        ui.label(format!(
            "No lesson open: choose one from the Lessons menu, or add &lesson=NAME to the link \
             ({}).",
            lesson::names().collect::<Vec<_>>().join(", ")
        ));
        return;
    };
    let (step, count) = (open.step, open.lesson.steps.len());
    let current = &open.lesson.steps[step];
    let state = open.goal_state(app);
    ui.horizontal(|ui| {
        ui.heading(&open.lesson.title);
    });
    ui.label(
        egui::RichText::new(format!("Step {} of {count}: {}", step + 1, current.title)).strong(),
    );
    ui.separator();
    let text = current.text.clone();
    let goal_text = current.goal.as_ref().map(|goal| goal.text.clone());
    let highlight: Vec<&str> = current.highlight.iter().map(|v| v.name()).collect();
    let highlight = highlight.join(", ");
    let wants_observer = app.embed.is_none()
        && (current.show.contains(&View::Observer) || current.highlight.contains(&View::Observer));
    let observer_open = app.observer.open;
    let mut open_observer = false;
    egui::ScrollArea::vertical()
        .id_salt("lesson text")
        .max_height((ui.available_height() - 190.0).max(120.0))
        .show(ui, |ui| {
            marked_up_ui(ui, &text);
            if !highlight.is_empty() {
                ui.colored_label(HIGHLIGHT, format!("Look at: {highlight}"));
            }
            if wants_observer && !observer_open && ui.button("Open Inside the observer").clicked() {
                open_observer = true;
            }
        });
    if open_observer {
        app.observer.open = true;
    }
    let mut action = None;
    if let (Some(goal_text), Some(state)) = (goal_text, state) {
        ui.separator();
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.label(egui::RichText::new("Goal").strong());
            ui.add(egui::Label::new(goal_text).wrap());
            for condition in &state.conditions {
                let (mark, colour) = match condition.holds {
                    Some(true) => ("holds", egui::Color32::from_rgb(60, 180, 90)),
                    Some(false) => ("fails", ui.visuals().error_fg_color),
                    None => ("waits", ui.visuals().weak_text_color()),
                };
                ui.horizontal_wrapped(|ui| {
                    ui.colored_label(colour, mark);
                    ui.label(egui::RichText::new(&condition.condition).code());
                    if let Some(value) = &condition.value {
                        ui.weak(value);
                    }
                });
            }
            let (words, colour) = verdict_text(ui, &state, app.session().time());
            ui.colored_label(colour, egui::RichText::new(words).strong());
            ui.horizontal_wrapped(|ui| {
                let run = ui
                    .add_enabled(
                        state.verdict == Verdict::Waiting,
                        egui::Button::new("Run to end"),
                    )
                    .on_hover_text("simulate to the end of the horizon as fast as the machine can");
                app.lesson.rects.run_to_end = Some(run.rect);
                if run.clicked() {
                    action = Some(Action::RunToEnd);
                }
                let show = ui
                    .button("Show me")
                    .on_hover_text("restart the step with changes that meet the goal");
                app.lesson.rects.show_me = Some(show.rect);
                if show.clicked() {
                    action = Some(Action::ShowMe);
                }
            });
        });
    } else {
        app.lesson.rects.run_to_end = None;
        app.lesson.rects.show_me = None;
    }
    ui.separator();
    ui.horizontal(|ui| {
        let previous = ui.add_enabled(step > 0, egui::Button::new("Previous"));
        app.lesson.rects.previous = Some(previous.rect);
        if previous.clicked() {
            action = Some(Action::Step(step - 1));
        }
        let next = ui.add_enabled(step + 1 < count, egui::Button::new("Next"));
        app.lesson.rects.next = Some(next.rect);
        if next.clicked() {
            action = Some(Action::Step(step + 1));
        }
        let reset = ui
            .button("Reset step")
            .on_hover_text("the step's own settings again, from t = 0");
        app.lesson.rects.reset = Some(reset.rect);
        if reset.clicked() {
            action = Some(Action::Step(step));
        }
        if app.embed.is_none() && ui.button("Close").clicked() {
            action = Some(Action::Close);
        }
    });
    match action {
        Some(Action::Step(k)) => app.go_to_step(k, false),
        Some(Action::ShowMe) => app.go_to_step(step, true),
        Some(Action::RunToEnd) => app.run_to_end(),
        Some(Action::Close) => app.close_lesson(),
        None => {}
    }
}

enum Action {
    Step(usize),
    ShowMe,
    RunToEnd,
    Close,
}

/// The lesson as the page status publishes it: name, step (from 1), the goal's verdict.
pub fn status(app: &FuzzyArmApp) -> serde_json::Value {
    let Some(open) = app.lesson.open.as_ref() else {
        return serde_json::Value::Null;
    };
    let rect = |r: Option<egui::Rect>| r.map(|r| [r.min.x, r.min.y, r.width(), r.height()]);
    let rects = app.lesson.rects;
    serde_json::json!({
        "name": open.name,
        "step": open.step + 1,
        "steps": open.lesson.steps.len(),
        "title": open.lesson.steps[open.step].title,
        "goal": open.goal_state(app).map(|s| s.verdict),
        "rects": {
            "previous": rect(rects.previous),
            "next": rect(rects.next),
            "reset": rect(rects.reset),
            "show_me": rect(rects.show_me),
            "run_to_end": rect(rects.run_to_end),
        },
    })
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
