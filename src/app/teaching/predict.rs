//! A lesson step's prediction: the question while the runs wait at t = 0, the student's
//! choice, then, once the runs reach the judging time, the measured answer beside the choice
//! with the lesson's sentence. The answer is measured on the runs (`lesson::Measure`), never
//! read from the lesson.

use crate::app::action::Action;
use crate::app::lang::{names, tr};
use crate::app::layout::rects;
use crate::app::style::{MET, text_color_on};
use crate::config::Config;
use crate::lesson::{self, Choice, Direction, Lesson, Measure, Measured, Predict, StepWords};
use crate::session::Session;
use eframe::egui;

/// A prediction under way.
#[derive(Debug, Clone)]
pub struct Prediction {
    pub measure: Measure,
    /// The step's configuration as it opens: what the answer is measured on, whatever the
    /// student changes before the reveal (Show me included).
    config: Config,
    /// The simulated time the answer is measured at, s.
    pub at: f64,
    pub chosen: Option<Choice>,
    /// The measured answer once the runs reached `at`, or why it could not be measured.
    pub measured: Option<Result<Measured, String>>,
}

impl Prediction {
    /// `predict` on its step's configuration `config` (the previous step's: `previous`).
    pub fn new(
        predict: &Predict,
        config: &Config,
        previous: Option<&Config>,
    ) -> Result<Self, String> {
        Ok(Self {
            measure: predict.measure(config, previous)?,
            config: config.clone(),
            at: predict.judging_time(config),
            chosen: None,
            measured: None,
        })
    }

    /// The runs wait for the student's answer.
    pub fn waiting(&self) -> bool {
        self.chosen.is_none()
    }

    /// Measures the answer once the live runs it reads have reached the judging time or
    /// stopped. The live runs serve when they are the step's own and stopped exactly at the
    /// horizon; otherwise (settings changed, Show me, an earlier judging time the frames ran
    /// past) the step's configuration runs alone to exactly that time. A change first runs the
    /// previous step's configuration to the same time.
    pub fn update(&mut self, lesson: &Lesson, step: usize, session: &Session) {
        if self.chosen.is_none() || self.measured.is_some() {
            return;
        }
        let kinds = self.measure.controllers();
        if !kinds
            .iter()
            .all(|&kind| lesson::reached(session, kind, self.at))
        {
            return;
        }
        let previous = match self.measure {
            Measure::Change { .. } => match lesson.previous_value(step, &self.measure, self.at) {
                Ok(value) => Some(value),
                Err(problem) => {
                    self.measured = Some(Err(problem));
                    return;
                }
            },
            _ => None,
        };
        let live = session.config() == &self.config
            && self.at >= self.config.simulation.horizon
            && session.horizon_reached();
        self.measured = Some(if live {
            self.measure.answer(session, previous)
        } else {
            let mut alone = self.config.clone();
            alone.controllers = kinds;
            lesson::run_to(alone, self.at).and_then(|runs| self.measure.answer(&runs, previous))
        });
    }

    /// Whether the choice was the measured answer (None: not revealed yet).
    pub fn right(&self) -> Option<bool> {
        let chosen = self.chosen?;
        match self.measured.as_ref()? {
            Ok(measured) => Some(self.measure.is_right(chosen, measured)),
            Err(_) => None,
        }
    }

    /// As the page status publishes it.
    pub fn status(&self) -> PredictionStatus<'_> {
        PredictionStatus {
            choices: self
                .measure
                .choices()
                .into_iter()
                .map(choice_name)
                .collect(),
            chosen: self.chosen.map(choice_name),
            waiting: self.waiting(),
            at: self.at,
            measured: self.measured.as_ref().map(|m| match m {
                Ok(measured) => MeasuredStatus::Answer {
                    answer: choice_name(measured.answer),
                    values: &measured.values,
                },
                Err(problem) => MeasuredStatus::Problem { problem },
            }),
            right: self.right(),
        }
    }
}

/// A step's prediction in the page status.
#[derive(serde::Serialize)]
pub struct PredictionStatus<'a> {
    pub choices: Vec<String>,
    pub chosen: Option<String>,
    pub waiting: bool,
    pub at: f64,
    pub measured: Option<MeasuredStatus<'a>>,
    pub right: Option<bool>,
}

/// The measured answer, or why there is none.
#[derive(serde::Serialize)]
#[serde(untagged)]
pub enum MeasuredStatus<'a> {
    Answer { answer: String, values: &'a str },
    Problem { problem: &'a str },
}

/// A choice's name in the status and in the names of its button's place.
pub fn choice_name(choice: Choice) -> String {
    match choice {
        Choice::Controller(kind) => kind.name().to_string(),
        Choice::Direction(direction) => format!("{direction:?}").to_lowercase(),
        Choice::Number(value) => value.to_string(),
    }
}

/// A choice as its button and the reveal say it.
pub fn choice_text(choice: Choice) -> String {
    match choice {
        Choice::Controller(kind) => names::controller(kind),
        Choice::Direction(Direction::Larger) => tr!("teaching-direction-larger"),
        Choice::Direction(Direction::Smaller) => tr!("teaching-direction-smaller"),
        Choice::Direction(Direction::Same) => tr!("teaching-direction-same"),
        Choice::Number(_) => choice.to_string(),
    }
}

/// The prediction's box: the question and the choices, or the choice and the runs' progress,
/// or the reveal; the question and the reveal in the reader's language (`texts`).
pub fn predict_ui(
    ui: &mut egui::Ui,
    texts: StepWords<'_>,
    prediction: &Prediction,
    now: f64,
) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.label(egui::RichText::new(tr!("teaching-predict")).strong());
    ui.add(egui::Label::new(texts.question.unwrap_or_default()).wrap());
    let Some(chosen) = prediction.chosen else {
        actions.extend(choices_ui(ui, prediction));
        ui.weak(tr!("teaching-predict-waiting"));
        return actions;
    };
    ui.label(tr!("teaching-predicted", choice = choice_text(chosen)));
    match &prediction.measured {
        None => {
            ui.weak(tr!(
                "teaching-predict-measured-at",
                at = format!("{:.1}", prediction.at),
                now = format!("{now:.1}")
            ));
            let run = ui
                .button(tr!("teaching-run-to-answer"))
                .on_hover_text(tr!("teaching-run-to-end-hover"));
            rects::record(ui.ctx(), "predict.run_to_end", run.rect);
            if run.clicked() {
                actions.push(Action::RunToEnd);
            }
        }
        Some(Err(problem)) => {
            ui.colored_label(
                ui.visuals().error_fg_color,
                tr!("teaching-predict-not-measured", problem = problem.as_str()),
            );
        }
        Some(Ok(measured)) => {
            let right = prediction.measure.is_right(chosen, measured);
            let (words, colour) = if right {
                (tr!("teaching-predict-right"), text_color_on(ui, MET))
            } else {
                (
                    tr!(
                        "teaching-predict-measured",
                        answer = choice_text(measured.answer)
                    ),
                    ui.visuals().warn_fg_color,
                )
            };
            ui.colored_label(colour, egui::RichText::new(words).strong());
            ui.add(egui::Label::new(egui::RichText::new(&measured.values).small()).wrap());
            ui.add(egui::Label::new(texts.reveal.unwrap_or_default()).wrap());
        }
    }
    actions
}

/// A button per choice, or a number typed and committed.
fn choices_ui(ui: &mut egui::Ui, prediction: &Prediction) -> Option<Action> {
    let mut chosen = None;
    let choices = prediction.measure.choices();
    if choices.is_empty() {
        // The text being typed lives in egui's memory: the view only returns actions.
        let id = egui::Id::unique("fuzzyarm predicted number");
        let mut text: String = ui.data_mut(|d| d.get_temp(id).unwrap_or_default());
        let unit = prediction.measure.metric().unit;
        ui.horizontal(|ui| {
            let field = ui.add(egui::TextEdit::singleline(&mut text).desired_width(100.0));
            rects::record(ui.ctx(), "predict.number", field.rect);
            ui.label(unit);
            let value = text.trim().parse::<f64>().ok().filter(|v| v.is_finite());
            let commit = ui.add_enabled(
                value.is_some(),
                egui::Button::new(tr!("teaching-predict-commit")),
            );
            rects::record(ui.ctx(), "predict.commit", commit.rect);
            if commit.clicked() {
                chosen = value.map(Choice::Number);
            }
        });
        ui.data_mut(|d| d.insert_temp(id, text));
    } else {
        ui.horizontal_wrapped(|ui| {
            for choice in choices {
                let button = ui.button(choice_text(choice));
                rects::record(
                    ui.ctx(),
                    format!("predict.choice.{}", choice_name(choice)),
                    button.rect,
                );
                if button.clicked() {
                    chosen = Some(choice);
                }
            }
        });
    }
    chosen.map(Action::Predict)
}
