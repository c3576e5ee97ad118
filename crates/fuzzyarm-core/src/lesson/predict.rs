//! A prediction measured: the choices it offers, the answer measured on the runs (or on the
//! previous step's configuration, run alone), and whether a student's choice is right.

use super::document::{Answer, Lesson, Predict, judging_time};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::significant;
use crate::metrics::{self, Metric};
use crate::session::Session;
use serde::Serialize;
use std::fmt;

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
