//! A goal's conditions: parsed against a step's configuration, judged on the live runs.

use super::document::{Goal, judging_time};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{self, Comparison, Metric};
use crate::model::Push;
use crate::session::Session;
use serde::Serialize;
use std::fmt;

/// A configuration path's value, as numbers (a per-joint list gives one per joint) or text.
#[derive(Debug, Clone, PartialEq)]
enum Reading {
    Numbers(Vec<f64>),
    Text(String),
}

/// A figure of the pushes.
pub type PushReading = fn(&[Push]) -> f64;

/// What a goal reads of the pushes on the arm (the pointer's are recorded there as they act,
/// an entry about every 0.1 s): how many entries, the largest force (N) and the time they act
/// in all (s).
pub const PUSH_READINGS: &[(&str, PushReading)] = &[
    ("plant.pushes.count", |pushes| pushes.len() as f64),
    ("plant.pushes.peak", |pushes| {
        let size = |p: &Push| p.force.iter().map(|f| f * f).sum::<f64>().sqrt();
        pushes.iter().map(size).fold(0.0, f64::max)
    }),
    ("plant.pushes.seconds", |pushes| {
        pushes.iter().map(|p| (p.to - p.from).max(0.0)).sum()
    }),
];

/// Reads `path` (`control.c`, `control.pd.kp`, `controllers[0]`, or one of
/// [`PUSH_READINGS`]) from `config`.
fn read_parameter(config: &Config, path: &str) -> Result<Reading, String> {
    if let Some((_, read)) = PUSH_READINGS.iter().find(|(name, _)| *name == path) {
        return Ok(Reading::Numbers(vec![read(&config.plant.pushes)]));
    }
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

/// Whether `kind`'s run on `session` has reached `at` s or stopped (or does not run).
pub fn reached(session: &Session, kind: ControllerKind, at: f64) -> bool {
    let tolerance = 0.5 * session.config().simulation.dt;
    session
        .runs()
        .iter()
        .find(|r| r.kind == kind)
        .is_none_or(|run| run.diverged().is_some() || run.simulation.time() >= at - tolerance)
}
