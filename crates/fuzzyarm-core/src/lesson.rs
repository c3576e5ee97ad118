//! Lessons: the paper's argument walked through in steps. A lesson starts from a preset or a
//! whole configuration; each step has a short text, the changes applied on entering it, the
//! views it shows and highlights, and optionally a goal: conditions on the live runs' metrics
//! and on the configuration, which an app checks and reports. The shipped lessons are
//! `assets/lessons/*.json` (embedded at build time), their schema `assets/lesson.schema.json`.

use crate::check::FieldError;
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{self, Comparison, Metric};
use crate::presets;
use crate::session::Session;
use crate::view::View;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

/// The lesson document's version; a lesson of another version is rejected.
pub const SCHEMA_VERSION: u32 = 1;

/// Name and JSON text of every shipped lesson, in teaching order.
pub const SHIPPED: &[(&str, &str)] = &[
    (
        "three-laws",
        include_str!("../../../assets/lessons/three-laws.json"),
    ),
    (
        "chattering",
        include_str!("../../../assets/lessons/chattering.json"),
    ),
    (
        "l2-bound",
        include_str!("../../../assets/lessons/l2-bound.json"),
    ),
    (
        "observer-learns",
        include_str!("../../../assets/lessons/observer-learns.json"),
    ),
    (
        "rule-count",
        include_str!("../../../assets/lessons/rule-count.json"),
    ),
];

/// A web build's list of its lessons, `lessons/index.json` beside the page: each name is a
/// file `lessons/NAME.json` there. A teacher adds a lesson to a deployed site by adding its
/// file and its name, without a rebuild. A name of a shipped lesson is the shipped lesson.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonIndex {
    pub lessons: Vec<String>,
}

impl LessonIndex {
    /// The shipped lessons' index, as the web build ships it.
    pub fn shipped() -> Self {
        Self {
            lessons: names().map(String::from).collect(),
        }
    }

    /// Parses an index; every bad name is listed with its path.
    pub fn from_json(text: &str) -> Result<Self, LessonError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let index: LessonIndex = serde_path_to_error::deserialize(deserializer)
            .map_err(|error| LessonError::Invalid(vec![document_error(error)]))?;
        let mut errors = Vec::new();
        for (k, name) in index.lessons.iter().enumerate() {
            if let Err(problem) = check_name(name) {
                errors.push(invalid(format!("lessons[{k}]"), problem));
            } else if index.lessons[..k].contains(name) {
                errors.push(invalid(
                    format!("lessons[{k}]"),
                    format!("'{name}' is listed twice"),
                ));
            }
        }
        if errors.is_empty() {
            Ok(index)
        } else {
            Err(LessonError::Invalid(errors))
        }
    }

    /// One name per line, as a teacher edits it.
    pub fn to_json(&self) -> String {
        let lines: Vec<String> = self
            .lessons
            .iter()
            .map(|name| format!("    {}", serde_json::Value::from(name.as_str())))
            .collect();
        format!("{{\n  \"lessons\": [\n{}\n  ]\n}}\n", lines.join(",\n"))
    }
}

/// A lesson's name is its file's stem: letters, digits, `-` and `_`, at most 64.
pub fn check_name(name: &str) -> Result<(), String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
    if name.is_empty() || name.len() > 64 || !name.chars().all(allowed) {
        Err(format!(
            "'{name}' is no lesson name: 1 to 64 letters, digits, '-' or '_' (the file NAME.json)"
        ))
    } else {
        Ok(())
    }
}

/// The lesson name a file or URL gives: its last segment without `.json` and without a query
/// or fragment (`lessons/my-lesson.json?v=2` is `my-lesson`).
pub fn name_of(location: &str) -> String {
    let path = location.split(['?', '#']).next().unwrap_or_default();
    let file = path.rsplit(['/', '\\']).next().unwrap_or_default();
    let stem = file.strip_suffix(".json").unwrap_or(file);
    if stem.is_empty() {
        "lesson".into()
    } else {
        stem.into()
    }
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

/// A relative tolerance a prediction may give: 0 would demand every digit, above 1 any sign.
const TOLERANCE: crate::check::Range = crate::check::Range::positive(1.0);

/// A way a metric moved from the previous step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Larger,
    Smaller,
    Same,
}

impl Direction {
    pub const ALL: [Direction; 3] = [Direction::Larger, Direction::Smaller, Direction::Same];

    pub fn words(self) -> &'static str {
        match self {
            Direction::Larger => "larger",
            Direction::Smaller => "smaller",
            Direction::Same => "about the same",
        }
    }
}

/// A student's answer, or the measured one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Choice {
    Controller(ControllerKind),
    Direction(Direction),
    Number(f64),
}

impl fmt::Display for Choice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Choice::Controller(kind) => write!(f, "{}", kind.label()),
            Choice::Direction(direction) => write!(f, "{}", direction.words()),
            Choice::Number(value) => write!(f, "{}", significant(*value, 3)),
        }
    }
}

/// A prediction resolved against its step: the metric, the runs it reads, the choices.
#[derive(Debug, Clone, PartialEq)]
pub enum Measure {
    Extreme {
        metric: &'static Metric,
        largest: bool,
        among: Vec<ControllerKind>,
    },
    Change {
        controller: ControllerKind,
        metric: &'static Metric,
        tolerance: f64,
    },
    Number {
        controller: ControllerKind,
        metric: &'static Metric,
        tolerance: f64,
    },
}

/// The measured answer, and the values it was decided on, as text.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    pub answer: Choice,
    pub values: String,
}

/// A metric's value on a run, counted by its largest joint.
fn worst(metric: &Metric, metrics: &metrics::Metrics) -> Option<f64> {
    (metric.values)(metrics)?
        .iter()
        .copied()
        .reduce(f64::max)
        .filter(|v| v.is_finite())
}

/// `controller.metric` parsed, and checked against the controllers of `config`.
fn controller_metric(
    text: &str,
    config: &Config,
) -> Result<(ControllerKind, &'static Metric), String> {
    let (head, rest) = text
        .split_once('.')
        .ok_or_else(|| format!("'{text}': expected controller.metric"))?;
    let controller =
        ControllerKind::from_name(head).ok_or_else(|| format!("'{head}' is no controller"))?;
    let metric = metrics::parse_metric(rest)?;
    if !(metric.measured_by)(controller) {
        return Err(format!("{head} does not measure {rest}"));
    }
    if !config.controllers.contains(&controller) {
        return Err(format!(
            "{head} is not among the step's controllers ({})",
            config.controller_names()
        ));
    }
    Ok((controller, metric))
}

impl Predict {
    /// The prediction on its step's configuration `config`, with the previous step's
    /// (None on the first step): what it measures, or why it cannot be measured there.
    pub fn measure(&self, config: &Config, previous: Option<&Config>) -> Result<Measure, String> {
        let extreme = |key: &str, largest: bool| -> Result<Measure, String> {
            let metric = metrics::parse_metric(key)?;
            let among: Vec<ControllerKind> = config
                .controllers
                .iter()
                .copied()
                .filter(|&kind| (metric.measured_by)(kind))
                .collect();
            if among.len() < 2 {
                return Err(format!(
                    "fewer than two of the step's controllers ({}) measure {key}: nothing to choose between",
                    config.controller_names()
                ));
            }
            Ok(Measure::Extreme {
                metric,
                largest,
                among,
            })
        };
        let tolerance_ok = |tolerance: f64| {
            if TOLERANCE.contains(tolerance) {
                Ok(())
            } else {
                Err(format!("tolerance must be in {TOLERANCE}, got {tolerance}"))
            }
        };
        match &self.answer {
            Answer::Largest(key) => extreme(key, true),
            Answer::Smallest(key) => extreme(key, false),
            Answer::Change { of, tolerance } => {
                tolerance_ok(*tolerance)?;
                let (controller, metric) = controller_metric(of, config)?;
                let previous = previous.ok_or_else(|| {
                    "the first step has no previous step to compare with".to_string()
                })?;
                if !previous.controllers.contains(&controller) {
                    return Err(format!(
                        "{} does not run in the previous step ({})",
                        controller.name(),
                        previous.controller_names()
                    ));
                }
                // Both values over the same window of time.
                let at = self.judging_time(config);
                if at > previous.simulation.horizon {
                    return Err(format!(
                        "it is measured at t = {at} s, past the previous step's horizon ({} s)",
                        previous.simulation.horizon
                    ));
                }
                Ok(Measure::Change {
                    controller,
                    metric,
                    tolerance: *tolerance,
                })
            }
            Answer::Number { of, tolerance } => {
                tolerance_ok(*tolerance)?;
                let (controller, metric) = controller_metric(of, config)?;
                Ok(Measure::Number {
                    controller,
                    metric,
                    tolerance: *tolerance,
                })
            }
        }
    }

    /// The judging time on `config`: `at`, or the horizon, and never beyond the horizon.
    pub fn judging_time(&self, config: &Config) -> f64 {
        judging_time(self.at, config)
    }
}

impl Measure {
    /// The choices offered (none: a number is typed).
    pub fn choices(&self) -> Vec<Choice> {
        match self {
            Measure::Extreme { among, .. } => {
                among.iter().map(|&k| Choice::Controller(k)).collect()
            }
            Measure::Change { .. } => Direction::ALL.map(Choice::Direction).to_vec(),
            Measure::Number { .. } => Vec::new(),
        }
    }

    /// The controllers whose runs the answer reads.
    pub fn controllers(&self) -> Vec<ControllerKind> {
        match self {
            Measure::Extreme { among, .. } => among.clone(),
            Measure::Change { controller, .. } | Measure::Number { controller, .. } => {
                vec![*controller]
            }
        }
    }

    /// The metric the answer reads.
    pub fn metric(&self) -> &'static Metric {
        match self {
            Measure::Extreme { metric, .. }
            | Measure::Change { metric, .. }
            | Measure::Number { metric, .. } => metric,
        }
    }

    /// The answer measured on `session`'s runs (at the judging time); `previous` is the
    /// metric on the previous step's configuration, for a change.
    pub fn answer(&self, session: &Session, previous: Option<f64>) -> Result<Measured, String> {
        let value = |kind: ControllerKind| -> Result<f64, String> {
            let run = session
                .runs()
                .iter()
                .find(|r| r.kind == kind)
                .ok_or_else(|| format!("{} is not running", kind.name()))?;
            worst(self.metric(), &run.simulation.metrics())
                .ok_or_else(|| format!("{} has no {} yet", kind.name(), self.metric().key))
        };
        let shown = |v: f64| format!("{} {}", significant(v, 3), self.metric().unit);
        match self {
            Measure::Extreme { largest, among, .. } => {
                let values = among
                    .iter()
                    .map(|&kind| value(kind).map(|v| (kind, v)))
                    .collect::<Result<Vec<_>, _>>()?;
                let pick = values
                    .iter()
                    .copied()
                    .reduce(|a, b| if (b.1 > a.1) == *largest { b } else { a })
                    .ok_or("no run")?;
                let listed: Vec<String> = values
                    .iter()
                    .map(|(kind, v)| format!("{} {}", kind.name(), shown(*v)))
                    .collect();
                Ok(Measured {
                    answer: Choice::Controller(pick.0),
                    values: listed.join(", "),
                })
            }
            Measure::Change {
                controller,
                tolerance,
                ..
            } => {
                let now = value(*controller)?;
                let before = previous.ok_or("the previous step's value is not measured")?;
                Ok(Measured {
                    answer: Choice::Direction(direction(before, now, *tolerance)),
                    values: format!(
                        "{}: {} before, {} now",
                        controller.name(),
                        shown(before),
                        shown(now)
                    ),
                })
            }
            Measure::Number { controller, .. } => {
                let now = value(*controller)?;
                Ok(Measured {
                    answer: Choice::Number(now),
                    values: format!("{}: {}", controller.name(), shown(now)),
                })
            }
        }
    }

    /// Whether `chosen` is the measured answer (a number within the tolerance).
    pub fn is_right(&self, chosen: Choice, measured: &Measured) -> bool {
        match (self, chosen, measured.answer) {
            (Measure::Number { tolerance, .. }, Choice::Number(guess), Choice::Number(value)) => {
                (guess - value).abs() <= tolerance * value.abs()
            }
            _ => chosen == measured.answer,
        }
    }
}

/// How `now` compares with `before`: the same within `tolerance` of `before`, relative.
pub fn direction(before: f64, now: f64, tolerance: f64) -> Direction {
    if (now - before).abs() <= tolerance * before.abs() {
        Direction::Same
    } else if now > before {
        Direction::Larger
    } else {
        Direction::Smaller
    }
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

pub fn names() -> impl Iterator<Item = &'static str> {
    SHIPPED.iter().map(|(name, _)| *name)
}

/// A shipped lesson, parsed and checked.
pub fn load(name: &str) -> Result<Lesson, LessonError> {
    let (_, text) = SHIPPED
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| LessonError::Unknown { name: name.into() })?;
    Lesson::from_json(text)
}

/// A document that does not parse, with the path where it fails.
fn document_error(error: serde_path_to_error::Error<serde_json::Error>) -> FieldError {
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

fn invalid(path: impl Into<String>, message: impl Into<String>) -> FieldError {
    FieldError {
        path: path.into(),
        message: message.into(),
    }
}

/// A configuration path's value, as numbers (a per-joint list gives one per joint) or text.
#[derive(Debug, Clone, PartialEq)]
enum Reading {
    Numbers(Vec<f64>),
    Text(String),
}

/// Reads `path` (`control.c`, `control.pd.kp`, `controllers[0]`) from `config`.
fn read_parameter(config: &Config, path: &str) -> Result<Reading, String> {
    let document = serde_json::to_value(config).map_err(|e| e.to_string())?;
    let mut value = &document;
    for key in path.split('.') {
        let (name, index) = match key.split_once('[') {
            Some((name, rest)) => (
                name,
                Some(
                    rest.strip_suffix(']')
                        .and_then(|i| i.parse::<usize>().ok())
                        .ok_or_else(|| format!("bad index in '{key}'"))?,
                ),
            ),
            None => (key, None),
        };
        value = value
            .get(name)
            .ok_or_else(|| format!("'{path}' is no field of the configuration"))?;
        if let Some(index) = index {
            value = value
                .get(index)
                .ok_or_else(|| format!("index {index} of '{name}' is out of range"))?;
        }
    }
    match value {
        serde_json::Value::Number(n) => Ok(Reading::Numbers(vec![n.as_f64().unwrap_or(f64::NAN)])),
        serde_json::Value::String(s) => Ok(Reading::Text(s.clone())),
        serde_json::Value::Bool(b) => Ok(Reading::Text(b.to_string())),
        // An optional value left unset (a control period of null means dt).
        serde_json::Value::Null if path == "simulation.control_period" => {
            Ok(Reading::Numbers(vec![config.simulation.dt]))
        }
        serde_json::Value::Null => Ok(Reading::Text("null".into())),
        serde_json::Value::Array(items) if items.iter().all(serde_json::Value::is_number) => Ok(
            Reading::Numbers(items.iter().filter_map(serde_json::Value::as_f64).collect()),
        ),
        _ => Err(format!(
            "'{path}' is not a number, a list of numbers or a word"
        )),
    }
}

/// One side of a condition.
#[derive(Debug, Clone, PartialEq)]
pub enum Operand {
    Number(f64),
    Metric {
        controller: ControllerKind,
        metric: &'static Metric,
    },
    Parameter(String),
    Word(String),
}

impl Operand {
    fn parse(text: &str, config: &Config) -> Result<Operand, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err("a side of the condition is empty".into());
        }
        if let Ok(number) = text.parse::<f64>() {
            return if number.is_finite() {
                Ok(Operand::Number(number))
            } else {
                Err(format!("'{text}' is not a finite number"))
            };
        }
        if let Some((head, rest)) = text.split_once('.')
            && let Some(controller) = ControllerKind::from_name(head)
        {
            let metric = metrics::parse_metric(rest)?;
            if !(metric.measured_by)(controller) {
                return Err(format!("{head} does not measure {rest}"));
            }
            return Ok(Operand::Metric { controller, metric });
        }
        // A dotted text must be a field; another is a field if the configuration has it.
        match read_parameter(config, text) {
            Ok(_) => Ok(Operand::Parameter(text.to_string())),
            Err(problem) if text.contains('.') => Err(problem),
            Err(_) => Ok(Operand::Word(text.to_string())),
        }
    }
}

impl fmt::Display for Operand {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Operand::Number(n) => write!(f, "{}", crate::format::short_number(*n)),
            Operand::Metric { controller, metric } => {
                write!(f, "{}.{}", controller.name(), metric.key)
            }
            Operand::Parameter(path) => write!(f, "{path}"),
            Operand::Word(word) => write!(f, "{word}"),
        }
    }
}

/// How a condition relates its sides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    Compare(Comparison),
    Equals,
}

/// A goal's condition, parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    pub left: Operand,
    pub relation: Relation,
    pub right: Operand,
}

impl Condition {
    /// Parses `left op right`, checking its metrics against the controllers of `config` and
    /// its paths against its fields.
    pub fn parse(text: &str, config: &Config) -> Result<Condition, String> {
        let (left, relation, right) = match Comparison::split(text) {
            Some((left, comparison, right)) => (left, Relation::Compare(comparison), right),
            None => {
                let (left, right) = text.split_once('=').ok_or_else(|| {
                    format!("'{text}': expected left op right, op one of <, <=, >, >=, =")
                })?;
                (left, Relation::Equals, right)
            }
        };
        let left = Operand::parse(left, config).map_err(|e| format!("'{text}': {e}"))?;
        let right = Operand::parse(right, config).map_err(|e| format!("'{text}': {e}"))?;
        for side in [&left, &right] {
            if let Operand::Metric { controller, .. } = side
                && !config.controllers.contains(controller)
            {
                return Err(format!(
                    "'{text}': {} is not among the step's controllers ({})",
                    controller.name(),
                    config.controller_names()
                ));
            }
        }
        let words = matches!(left, Operand::Word(_)) || matches!(right, Operand::Word(_));
        if words && relation != Relation::Equals {
            return Err(format!("'{text}': a word can only be compared with ="));
        }
        if matches!(left, Operand::Number(_) | Operand::Word(_))
            && matches!(right, Operand::Number(_) | Operand::Word(_))
        {
            return Err(format!(
                "'{text}': one side must be a metric or a configuration field"
            ));
        }
        Ok(Condition {
            left,
            relation,
            right,
        })
    }

    /// Whether the condition reads a run's metric (and so waits for the judging time).
    pub fn reads_metrics(&self) -> bool {
        [&self.left, &self.right]
            .iter()
            .any(|side| matches!(side, Operand::Metric { .. }))
    }

    fn controllers(&self) -> impl Iterator<Item = ControllerKind> + '_ {
        [&self.left, &self.right]
            .into_iter()
            .filter_map(|side| match side {
                Operand::Metric { controller, .. } => Some(*controller),
                _ => None,
            })
    }

    /// The condition on the live runs and configuration of `session`.
    pub fn judge(&self, session: &Session) -> ConditionState {
        let reading = |side: &Operand| -> Result<Reading, String> {
            match side {
                Operand::Number(n) => Ok(Reading::Numbers(vec![*n])),
                Operand::Word(word) => Ok(Reading::Text(word.clone())),
                Operand::Parameter(path) => read_parameter(session.config(), path),
                Operand::Metric { controller, metric } => {
                    let run = session
                        .runs()
                        .iter()
                        .find(|r| r.kind == *controller)
                        .ok_or_else(|| format!("{} is not running", controller.name()))?;
                    (metric.values)(&run.simulation.metrics())
                        .map(|values| Reading::Numbers(values.to_vec()))
                        .ok_or_else(|| {
                            if (metric.measured_by)(*controller) {
                                format!("{} not measured yet", metric.key)
                            } else {
                                format!("{} does not measure {}", controller.name(), metric.key)
                            }
                        })
                }
            }
        };
        let outcome = reading(&self.left).and_then(|left| {
            let right = reading(&self.right)?;
            Ok(compare(&left, self.relation, &right))
        });
        match outcome {
            Ok((holds, shown)) => ConditionState {
                condition: self.to_string(),
                value: Some(shown),
                holds: Some(holds),
            },
            Err(problem) => ConditionState {
                condition: self.to_string(),
                value: Some(problem),
                holds: None,
            },
        }
    }
}

/// Whether `left relation right` holds for every joint, and the deciding value(s) as text.
fn compare(left: &Reading, relation: Relation, right: &Reading) -> (bool, String) {
    match (left, right) {
        (Reading::Numbers(a), Reading::Numbers(b)) => {
            let pairs: Vec<(f64, f64)> = match (a.len(), b.len()) {
                (1, _) => b.iter().map(|&y| (a[0], y)).collect(),
                (_, 1) => a.iter().map(|&x| (x, b[0])).collect(),
                _ => a.iter().copied().zip(b.iter().copied()).collect(),
            };
            let holds_for = |&(x, y): &(f64, f64)| match relation {
                Relation::Compare(comparison) => comparison.holds(x, y),
                Relation::Equals => x == y,
            };
            let holds = !pairs.is_empty() && pairs.iter().all(holds_for);
            // Shown: the joint that decides (the first that fails, else the closest call).
            let deciding = pairs
                .iter()
                .find(|p| !holds_for(p))
                .or_else(|| {
                    pairs.iter().min_by(|p, q| {
                        let gap = |(x, y): &&(f64, f64)| (x - y).abs();
                        gap(p).total_cmp(&gap(q))
                    })
                })
                .copied();
            let shown = deciding.map_or_else(
                || "no value".to_string(),
                |(x, y)| format!("{} vs {}", significant(x, 3), significant(y, 3)),
            );
            (holds, shown)
        }
        (Reading::Text(a), Reading::Text(b)) => (relation == Relation::Equals && a == b, a.clone()),
        (Reading::Text(a), Reading::Numbers(_)) | (Reading::Numbers(_), Reading::Text(a)) => {
            (false, a.clone())
        }
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let symbol = match self.relation {
            Relation::Compare(comparison) => comparison.symbol(),
            Relation::Equals => "=",
        };
        write!(f, "{} {symbol} {}", self.left, self.right)
    }
}

/// One condition's state on the live runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionState {
    pub condition: String,
    /// The values compared (left vs right), or why there are none.
    pub value: Option<String>,
    /// None: cannot be judged (a run missing, a figure not measured).
    pub holds: Option<bool>,
}

/// A goal's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Met,
    NotMet,
    /// The runs have not reached the judging time; the conditions show the values so far.
    Waiting,
}

/// A goal judged on the live runs.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalState {
    pub verdict: Verdict,
    /// The simulated time the metrics are judged at, s.
    pub at: f64,
    pub conditions: Vec<ConditionState>,
}

impl Goal {
    /// The conditions, parsed against `config` (the step's configuration with the solution).
    pub fn conditions(&self, config: &Config) -> Result<Vec<Condition>, String> {
        self.all
            .iter()
            .map(|text| Condition::parse(text, config))
            .collect()
    }

    /// The judging time on `config`: `at`, or the horizon, and never beyond the horizon.
    pub fn judging_time(&self, config: &Config) -> f64 {
        judging_time(self.at, config)
    }

    /// The goal's state on `session`'s live runs. Metrics are judged once every run they read
    /// has reached the judging time or stopped; conditions on the configuration at once.
    pub fn judge(&self, conditions: &[Condition], session: &Session) -> GoalState {
        let at = self.judging_time(session.config());
        let reached = |kind: ControllerKind| reached(session, kind, at);
        let states: Vec<ConditionState> = conditions.iter().map(|c| c.judge(session)).collect();
        let all_hold = states.iter().all(|s| s.holds == Some(true));
        let waiting = conditions
            .iter()
            .any(|c| c.controllers().any(|kind| !reached(kind)));
        let verdict = if waiting {
            Verdict::Waiting
        } else if all_hold {
            Verdict::Met
        } else {
            Verdict::NotMet
        };
        GoalState {
            verdict,
            at,
            conditions: states,
        }
    }
}

impl Lesson {
    /// Parses and checks a lesson: its fields (with paths), the base, every step's
    /// configuration, every goal's conditions and solution. Every problem is listed.
    pub fn from_json(text: &str) -> Result<Lesson, LessonError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let lesson: Lesson = serde_path_to_error::deserialize(deserializer)
            .map_err(|error| LessonError::Invalid(vec![document_error(error)]))?;
        lesson.check()?;
        Ok(lesson)
    }

    /// Checks a lesson built in memory (a recording) as a file's would be checked.
    pub fn check(&self) -> Result<(), LessonError> {
        let mut errors = Vec::new();
        if self.schema_version != SCHEMA_VERSION {
            errors.push(invalid(
                "schema_version",
                format!("must be {SCHEMA_VERSION}, got {}", self.schema_version),
            ));
        }
        if self.title.trim().is_empty() {
            errors.push(invalid("title", "must not be empty"));
        }
        if self.steps.is_empty() {
            errors.push(invalid("steps", "a lesson needs at least one step"));
        }
        // Past a configuration that cannot be built, the later steps' cannot either: that
        // problem is named once, at the step that has it.
        let mut buildable = match self.base_config() {
            Err(error) => {
                errors.push(error);
                false
            }
            Ok(_) => true,
        };
        for (k, step) in self.steps.iter().enumerate() {
            let at = |field: &str| format!("steps[{k}].{field}");
            if step.title.trim().is_empty() {
                errors.push(invalid(at("title"), "must not be empty"));
            }
            if step.text.trim().is_empty() {
                errors.push(invalid(at("text"), "must not be empty"));
            }
            if !buildable {
                continue;
            }
            match self.config_at(k) {
                Ok(config) => {
                    if let Some(goal) = &step.goal {
                        errors.extend(goal_problems(goal, &config, &at("goal")));
                    }
                    if let Some(predict) = &step.predict {
                        let previous = k.checked_sub(1).and_then(|j| self.config_at(j).ok());
                        errors.extend(predict_problems(
                            predict,
                            &config,
                            previous.as_ref(),
                            &at("predict"),
                        ));
                    }
                }
                Err(error) => {
                    errors.push(error);
                    buildable = false;
                }
            }
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(LessonError::Invalid(errors))
        }
    }

    /// The base with the lesson's own changes.
    fn base_config(&self) -> Result<Config, FieldError> {
        let base = match &self.base {
            Base::Preset(name) => {
                presets::load(name).map_err(|e| invalid("base.preset", e.to_string()))?
            }
            Base::Config(config) => {
                config
                    .validate()
                    .map_err(|e| invalid("base.config", e.to_string()))?;
                (**config).clone()
            }
        };
        apply(&base, &self.set).map_err(|e| invalid("set", e))
    }

    /// The configuration on entering step `k` (from 0): the base, with the lesson's changes
    /// and those of steps 0 to k in order.
    pub fn config_at(&self, k: usize) -> Result<Config, FieldError> {
        if k >= self.steps.len() {
            return Err(invalid(
                "steps",
                format!("no step {}; the lesson has {}", k + 1, self.steps.len()),
            ));
        }
        let mut config = self.base_config()?;
        for (j, step) in self.steps[..=k].iter().enumerate() {
            config =
                apply(&config, &step.set).map_err(|e| invalid(format!("steps[{j}].set"), e))?;
        }
        Ok(config)
    }
}

/// The changes that turn `from` into `to`, as `set` paths: each field that differs, by its
/// dotted path (a list, or an object whose fields come and go, whole). Applying them to `from`
/// gives `to` exactly.
pub fn changes_between(from: &Config, to: &Config) -> Result<Changes, String> {
    let (from, to) = (
        serde_json::to_value(from).map_err(|e| e.to_string())?,
        serde_json::to_value(to).map_err(|e| e.to_string())?,
    );
    let mut changes = Changes::new();
    differences("", &from, &to, &mut changes)?;
    Ok(changes)
}

fn differences(
    path: &str,
    from: &serde_json::Value,
    to: &serde_json::Value,
    changes: &mut Changes,
) -> Result<(), String> {
    use serde_json::Value;
    match (from, to) {
        (Value::Object(a), Value::Object(b)) => {
            let same_fields = a.len() == b.len() && a.keys().all(|key| b.contains_key(key));
            if !same_fields && !path.is_empty() {
                changes.insert(path.to_string(), to.clone());
                return Ok(());
            }
            for (key, value) in b {
                let inner = if path.is_empty() {
                    key.clone()
                } else {
                    format!("{path}.{key}")
                };
                match a.get(key) {
                    Some(old) => differences(&inner, old, value, changes)?,
                    None => return Err(format!("'{inner}' is not a field of the configuration")),
                }
            }
            Ok(())
        }
        _ => {
            if from != to {
                changes.insert(path.to_string(), to.clone());
            }
            Ok(())
        }
    }
}

/// `config` with `changes` applied, or what is wrong.
pub fn apply(config: &Config, changes: &Changes) -> Result<Config, String> {
    config
        .with_changes(changes.iter().map(|(path, value)| (path.as_str(), value)))
        .map_err(|e| e.to_string().replace('\n', "; "))
}

/// A judging time `at` past the horizon of `config`, named at `path.at`.
fn time_problem(at: Option<f64>, config: &Config, path: &str) -> Option<FieldError> {
    let horizon = config.simulation.horizon;
    at.filter(|&at| !(at > 0.0 && at <= horizon)).map(|at| {
        invalid(
            format!("{path}.at"),
            format!("must be in (0, {horizon}] s (the horizon), got {at}"),
        )
    })
}

/// Whether `kind`'s run on `session` has reached `at` s or stopped (or does not run).
pub fn reached(session: &Session, kind: ControllerKind, at: f64) -> bool {
    let tolerance = 0.5 * session.config().simulation.dt;
    session
        .runs()
        .iter()
        .find(|r| r.kind == kind)
        .is_none_or(|run| run.diverged().is_some() || run.simulation.time() >= at - tolerance)
}

/// `at`, or the horizon of `config`, and never beyond the horizon.
fn judging_time(at: Option<f64>, config: &Config) -> f64 {
    at.unwrap_or(config.simulation.horizon)
        .min(config.simulation.horizon)
}

fn goal_problems(goal: &Goal, config: &Config, path: &str) -> Vec<FieldError> {
    let mut errors = Vec::new();
    if goal.all.is_empty() {
        errors.push(invalid(
            format!("{path}.all"),
            "a goal needs at least one condition",
        ));
    }
    errors.extend(time_problem(goal.at, config, path));
    match apply(config, &goal.solution) {
        Err(error) => errors.push(invalid(format!("{path}.solution"), error)),
        Ok(solved) => {
            for (i, text) in goal.all.iter().enumerate() {
                if let Err(error) = Condition::parse(text, &solved) {
                    errors.push(invalid(format!("{path}.all[{i}]"), error));
                }
            }
        }
    }
    errors
}

fn predict_problems(
    predict: &Predict,
    config: &Config,
    previous: Option<&Config>,
    path: &str,
) -> Vec<FieldError> {
    let mut errors = Vec::new();
    if predict.question.trim().is_empty() {
        errors.push(invalid(format!("{path}.question"), "must not be empty"));
    }
    if predict.reveal.trim().is_empty() {
        errors.push(invalid(format!("{path}.reveal"), "must not be empty"));
    }
    errors.extend(time_problem(predict.at, config, path));
    if let Err(problem) = predict.measure(config, previous) {
        errors.push(invalid(
            format!("{path}.answer"),
            format!("cannot be measured on the step's runs: {problem}"),
        ));
    }
    errors
}

/// `config`'s runs, stepped to `at` s, never past the horizon (or until they all stop): what
/// a prediction measures away from the live runs, the same way as they are measured.
pub fn run_to(config: Config, at: f64) -> Result<Session, String> {
    if !at.is_finite() {
        return Err(format!("cannot run to t = {at} s"));
    }
    let at = at.min(config.simulation.horizon);
    let steps = (at / config.simulation.dt).round() as u64;
    let mut session = Session::new(config).map_err(|e| e.to_string())?;
    session.step_for(steps, f64::INFINITY);
    Ok(session)
}

impl Lesson {
    /// The value a change prediction of step `k` compares with: its metric on the previous
    /// step's configuration, run alone to the judging time.
    pub fn previous_value(&self, k: usize, measure: &Measure, at: f64) -> Result<f64, String> {
        let Measure::Change {
            controller, metric, ..
        } = measure
        else {
            return Err("only a change compares with the previous step".into());
        };
        let j = k
            .checked_sub(1)
            .ok_or("the first step has no previous step")?;
        let mut config = self.config_at(j).map_err(|e| e.to_string())?;
        config.controllers = vec![*controller];
        let session = run_to(config, at)?;
        let run = session.runs().first().ok_or("no run")?;
        worst(metric, &run.simulation.metrics())
            .ok_or_else(|| format!("{} measured no {}", controller.name(), metric.key))
    }
}

/// The JSON Schema of a lesson, as shipped in `assets/lesson.schema.json`.
pub fn json_schema() -> String {
    crate::config::schema_text::<Lesson>()
}
