//! The lesson document: its types as a file holds them, its schema, the shipped documents,
//! and the error that rejects one.

use crate::check::FieldError;
use crate::config::Config;
use crate::view::View;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The lesson document's version; a lesson of another version is rejected.
pub const SCHEMA_VERSION: u32 = 1;

/// Name and JSON text of every shipped lesson, in teaching order.
pub const SHIPPED: &[(&str, &str)] = &[
    (
        "three-laws",
        include_str!("../../../../assets/lessons/three-laws.json"),
    ),
    (
        "chattering",
        include_str!("../../../../assets/lessons/chattering.json"),
    ),
    (
        "l2-bound",
        include_str!("../../../../assets/lessons/l2-bound.json"),
    ),
    (
        "observer-learns",
        include_str!("../../../../assets/lessons/observer-learns.json"),
    ),
    (
        "rule-count",
        include_str!("../../../../assets/lessons/rule-count.json"),
    ),
    (
        "robust-adaptation",
        include_str!("../../../../assets/lessons/robust-adaptation.json"),
    ),
    (
        "your-law",
        include_str!("../../../../assets/lessons/your-law.json"),
    ),
];

pub fn names() -> impl Iterator<Item = &'static str> {
    SHIPPED.iter().map(|(name, _)| *name)
}

/// Changes to a configuration: dotted paths as `--set` takes them, to JSON values.
pub type Changes = BTreeMap<String, serde_json::Value>;

/// A lesson document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Must be 1.
    pub schema_version: u32,
    pub title: String,
    /// One or two sentences: what the lesson shows.
    pub summary: String,
    /// Where every step starts from.
    pub base: Base,
    /// Changes to the base before the first step.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub set: Changes,
    /// At least one.
    pub steps: Vec<Step>,
    /// The title and summary in other languages, by tag (`es`, `zh-CN`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub translations: Translations<LessonText>,
}

/// A lesson's starting configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Base {
    /// A shipped preset by name (`fuzzyarm preset list`).
    Preset(String),
    /// A whole configuration document (`assets/config.schema.json`).
    Config(Box<Config>),
}

/// One step of a lesson. Entering it sets the configuration to the base with the changes of
/// the lesson and of every step up to this one, and restarts the runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub title: String,
    /// A few sentences. `*text*` is emphasised; `` `text` `` is set as code or math
    /// (`s = e' + c e`). A blank line starts a paragraph.
    pub text: String,
    /// Changes applied on entering the step, on top of the earlier steps'.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub set: Changes,
    /// The views shown (empty: all of them).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub show: Vec<View>,
    /// The views to look at, marked in the app.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub highlight: Vec<View>,
    /// A question asked before the step's runs start: they wait for the answer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub predict: Option<Predict>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<Goal>,
    /// The law's editor, opened on entering the step with a template as the scripted law.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub law: Option<StepLaw>,
    /// The step's texts in other languages, by tag (`es`, `zh-CN`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub translations: Translations<StepText>,
}

/// A step's scripted law: a template (`fuzzyarm law template`), applied after the step's
/// `set` and run as `script` beside its controllers, for the student to change in the editor
/// the step opens. A goal judges its run as `script.METRIC`; a solution may set
/// `control.script.source` to a law that meets it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StepLaw {
    /// pd, computed_torque, sliding_mode or l2.
    pub template: String,
    /// The built-in observer beside it, its estimate in `x.dhat`.
    #[serde(default)]
    pub observer: bool,
}

impl StepLaw {
    /// `config` with the template as its scripted law, `script` among its controllers.
    pub fn apply(&self, config: &mut Config) -> Result<(), String> {
        let Some(template) = crate::control::templates::template(&self.template) else {
            let names: Vec<&str> = crate::control::templates::TEMPLATES
                .iter()
                .map(|t| t.name)
                .collect();
            return Err(format!(
                "no template named '{}'; the templates are {}",
                self.template,
                names.join(", ")
            ));
        };
        config.set_scripted_law(crate::control::ScriptedLawParameters {
            source: template.source.to_string(),
            observer: self.observer,
        });
        Ok(())
    }
}

/// A prediction: the student answers before the runs start; once they reach the judging time
/// the measured answer is shown beside the student's, with the lesson's sentence. The right
/// answer is measured on the runs, never written in the lesson.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Predict {
    /// The question, shown while the runs wait.
    pub question: String,
    /// What is measured, which sets the choices offered.
    pub answer: Answer,
    /// Shown with the measured answer: what it means.
    pub reveal: String,
    /// Simulated time at which the answer is measured, s (default: the horizon).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at: Option<f64>,
}

/// What a prediction measures. A per-joint metric counts by its largest joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Answer {
    /// The step's controller with the largest value of a metric (`max_abs_e_after_2s`); the
    /// choices are the step's controllers that measure it.
    Largest(String),
    /// The step's controller with the smallest value of a metric.
    Smallest(String),
    /// Whether `controller.metric` comes out larger, smaller or about the same (within the
    /// relative `tolerance`) as on the previous step's configuration.
    Change {
        of: String,
        #[serde(default = "default_tolerance")]
        tolerance: f64,
    },
    /// The value of `controller.metric`: a number right within the relative `tolerance`.
    Number {
        of: String,
        #[serde(default = "default_tolerance")]
        tolerance: f64,
    },
}

fn default_tolerance() -> f64 {
    0.1
}

/// What a step asks for, checked on the live runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// The goal in words, shown above its conditions.
    pub text: String,
    /// Conditions that must all hold, each `left op right` with op one of `<`, `<=`, `>`,
    /// `>=`, `=`. A side is a number, a run's metric `controller.metric`
    /// (`proposed.max_abs_e_after_2s`; per-joint metrics hold for every joint, and `l2_margin`
    /// is B / J_s), a configuration path (`control.l2.lambda`), or, after `=`, a word
    /// (`simulation.evaluation = continuous`).
    pub all: Vec<String>,
    /// Simulated time at which the metrics are judged, s (default: the horizon).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at: Option<f64>,
    /// Changes that meet the goal from the step's start: what "Show me" applies.
    pub solution: Changes,
}

/// Why a lesson was rejected: every problem, each with its field path.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LessonError {
    #[error("no lesson named '{name}'; the lessons are: {}", names().collect::<Vec<_>>().join(", "))]
    Unknown { name: String },
    #[error("{}", .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"))]
    Invalid(Vec<FieldError>),
}

impl LessonError {
    /// Every problem with its field path (an unknown name at `name`).
    pub fn errors(&self) -> Vec<FieldError> {
        match self {
            LessonError::Unknown { .. } => vec![invalid("name", self.to_string())],
            LessonError::Invalid(errors) => errors.clone(),
        }
    }
}

/// A document that does not parse, with the path where it fails.
pub(super) fn document_error(error: serde_path_to_error::Error<serde_json::Error>) -> FieldError {
    let path = error.path().to_string();
    invalid(
        if path == "." {
            "(document)".into()
        } else {
            path
        },
        error.into_inner().to_string(),
    )
}

pub(super) fn invalid(path: impl Into<String>, message: impl Into<String>) -> FieldError {
    FieldError::new(path, message)
}

/// `at`, or the horizon of `config`, and never beyond the horizon.
pub(super) fn judging_time(at: Option<f64>, config: &Config) -> f64 {
    at.unwrap_or(config.simulation.horizon)
        .min(config.simulation.horizon)
}

/// The JSON Schema of a lesson, as shipped in `assets/lesson.schema.json`.
pub fn json_schema() -> String {
    crate::config::schema_text::<Lesson>()
}

/// Translations by language tag (`es`, `zh-CN`).
pub type Translations<T> = BTreeMap<String, T>;

/// A lesson's title and summary in one language.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LessonText {
    pub title: String,
    pub summary: String,
}

/// A step's texts in one language. `question` and `reveal` belong to a step with a
/// prediction, `goal` to one with a goal.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StepText {
    pub title: String,
    pub text: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub question: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reveal: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<String>,
}
