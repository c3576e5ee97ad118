//! Gain tuning: minimise one metric of a run, the largest over the joints, subject to limits
//! on other metrics that hold for every joint, over chosen parameters within ranges.
//!
//! The optimiser is argmin's Nelder-Mead, driven one iteration at a time ([`Tuner::step`]) so a
//! caller can show progress, cancel, or spread the work over frames. It works in coordinates
//! scaled to [0, 1] per parameter (logarithmic where a range spans decades), so one simplex
//! size suits every parameter. A run that diverges, or breaks a limit, is infeasible: its
//! objective is a penalty above every feasible cost, graded by how far it is from feasible, so
//! the search is pushed back rather than stopped. When the simplex has collapsed the search
//! restarts around the best point with a smaller simplex, until the evaluation budget is spent.

use argmin::core::{CostFunction, Error as ArgminError, IterState, Problem, Solver, State};
use argmin::solver::neldermead::NelderMead;
use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
pub use fuzzyarm_core::metrics::Comparison;
use fuzzyarm_core::metrics::{self, Better, Metric, Metrics};
use fuzzyarm_core::sim::{self, Divergence};
use fuzzyarm_core::uncertainty::Uncertainty;
use robust::Spread;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::fmt;
use std::str::FromStr;

pub mod batch;
pub mod robust;
pub mod shard;
pub mod sweep;

/// A tuned parameter: a configuration path and the range searched.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// A path as `--set` takes it, e.g. `control.observer.beta`. A per-joint list (e.g.
    /// `control.pd.kp`) is set to one value on every joint.
    pub path: String,
    pub low: f64,
    pub high: f64,
    /// Searched on a logarithmic scale.
    pub log: bool,
}

/// How a field holds its values: any number, a whole count, or a whole number (at least one)
/// of integration steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Values {
    Real,
    Whole,
    StepsOfDt,
}

/// A field one tunes or sweeps, with its default range: wider than the sliders, narrower than
/// what a document may hold, logarithmic where it spans decades.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tunable {
    /// A path as `--set` takes it.
    pub path: &'static str,
    /// A label with the unit, for a picker.
    pub label: &'static str,
    pub low: f64,
    pub high: f64,
    pub log: bool,
    pub values: Values,
}

const fn tunable(
    path: &'static str,
    label: &'static str,
    (low, high): (f64, f64),
    log: bool,
    values: Values,
) -> Tunable {
    Tunable {
        path,
        label,
        low,
        high,
        log,
        values,
    }
}

/// Every field the tuner and the sweep maps offer by default, in the pickers' order. A field
/// not listed can still be tuned with an explicit range (`--range`).
pub const TUNABLE: &[Tunable] = &[
    tunable("control.c", "c, 1/s", (1.0, 200.0), true, Values::Real),
    // Up to 1e6: at the presets' dt of 1e-4 s the observer's adaptation outruns the RK4 step
    // beyond about 3e6 (a sweep of paper-friction diverges from 5.6e6), so 1e6 keeps a
    // factor of three from it. 1e5 cut off the best point of paper-friction (1.3e5).
    tunable(
        "control.observer.beta",
        "beta",
        (1.0, 1e6),
        true,
        Values::Real,
    ),
    tunable(
        "control.l2.lambda",
        "lambda",
        (0.005, 1.0),
        true,
        Values::Real,
    ),
    tunable(
        "control.smc.k",
        "K (SMC), N m",
        (1.0, 1e3),
        true,
        Values::Real,
    ),
    tunable(
        "control.smc.boundary_layer",
        "boundary layer, rad/s",
        (0.0, 1.0),
        false,
        Values::Real,
    ),
    tunable(
        "control.pd.kp",
        "Kp, N m/rad",
        (1.0, 1e4),
        true,
        Values::Real,
    ),
    tunable(
        "control.pd.kd",
        "Kd, N m s/rad",
        (0.1, 1e3),
        true,
        Values::Real,
    ),
    tunable(
        "control.observer.memberships",
        "memberships m",
        (2.0, 9.0),
        false,
        Values::Whole,
    ),
    tunable(
        "control.observer.width_factor",
        "membership width",
        (0.25, 4.0),
        true,
        Values::Real,
    ),
    tunable(
        "plant.friction.coulomb",
        "Coulomb friction, N m",
        (0.0, 100.0),
        false,
        Values::Real,
    ),
    tunable(
        "plant.mass_scale",
        "mass mismatch (scale)",
        (0.5, 2.0),
        true,
        Values::Real,
    ),
    tunable(
        "simulation.control_period",
        "control period, s",
        (1e-4, 1e-2),
        true,
        Values::StepsOfDt,
    ),
];

/// The tunable field at `path`.
pub fn tunable_at(path: &str) -> Option<&'static Tunable> {
    TUNABLE.iter().find(|t| t.path == path)
}

/// [`TUNABLE`] as README's Markdown table (`fuzzyarm parameters` prints it; a test keeps
/// README's copy the same).
pub fn tunable_table() -> String {
    let mut table = String::from(
        "| field | label | default range | scale | values |\n| --- | --- | --- | --- | --- |\n",
    );
    for t in TUNABLE {
        let values = match t.values {
            Values::Real => "any",
            Values::Whole => "whole numbers",
            Values::StepsOfDt => "whole steps of dt",
        };
        table.push_str(&format!(
            "| `{}` | {} | {} .. {} | {} | {values} |\n",
            t.path,
            t.label,
            t.low,
            t.high,
            if t.log { "log" } else { "linear" },
        ));
    }
    table
}

impl Parameter {
    /// The parameter with its default range, or `--range`'s text `low..high` (logarithmic when
    /// the default is, or when the range spans more than a decade and is positive).
    pub fn new(path: &str, range: Option<&str>) -> Result<Self, TuneError> {
        let default = tunable_at(path);
        let (low, high, log) = match (range, default) {
            (Some(text), _) => {
                let (low, high) = parse_range(text).ok_or_else(|| TuneError::Range {
                    path: path.to_string(),
                    message: format!("expected low..high, got '{text}'"),
                })?;
                let log = default.map_or(low > 0.0 && high / low > 10.0, |d| d.log && low > 0.0);
                (low, high, log)
            }
            (None, Some(default)) => (default.low, default.high, default.log),
            (None, None) => {
                return Err(TuneError::Range {
                    path: path.to_string(),
                    message: format!(
                        "no default range; give one with --range {path}=low..high (defaults exist for {})",
                        TUNABLE
                            .iter()
                            .map(|t| t.path)
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        };
        if !(low.is_finite() && high.is_finite() && low < high) {
            return Err(TuneError::Range {
                path: path.to_string(),
                message: format!("the range must be finite with low < high, got {low}..{high}"),
            });
        }
        Ok(Self {
            path: path.to_string(),
            low,
            high,
            log,
        })
    }

    /// The value at scaled coordinate `x` (clamped to [0, 1]).
    pub fn value(&self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.5 } else { x.clamp(0.0, 1.0) };
        // The ends exactly (exp of a log is a rounding away).
        if x == 0.0 || x == 1.0 {
            return if x == 0.0 { self.low } else { self.high };
        }
        let value = if self.log {
            (self.low.ln() + x * (self.high.ln() - self.low.ln())).exp()
        } else {
            self.low + x * (self.high - self.low)
        };
        // The ends exactly, not a rounding beyond them.
        value.clamp(self.low, self.high)
    }

    /// The nearest value the field can hold: a count is whole, a control period a whole
    /// number (at least one) of integration steps `dt`.
    pub fn quantised(&self, value: f64, dt: f64) -> f64 {
        match tunable_at(&self.path).map_or(Values::Real, |t| t.values) {
            Values::Whole => value.round(),
            Values::StepsOfDt => (value / dt).round().max(1.0) * dt,
            Values::Real => value,
        }
    }

    /// The scaled coordinate of `value` (clamped to [0, 1]).
    pub fn coordinate(&self, value: f64) -> f64 {
        let x = if self.log {
            (value.max(self.low).ln() - self.low.ln()) / (self.high.ln() - self.low.ln())
        } else {
            (value - self.low) / (self.high - self.low)
        };
        if x.is_nan() { 0.5 } else { x.clamp(0.0, 1.0) }
    }
}

fn parse_range(text: &str) -> Option<(f64, f64)> {
    let (low, high) = text.split_once("..")?;
    Some((low.trim().parse().ok()?, high.trim().parse().ok()?))
}

/// A limit on a metric, holding for every joint: `peak_abs_tau<=850`. Its serde form is its
/// text, which `Display` writes and `FromStr` reads back exactly (the bound as Rust's shortest
/// round-trip decimal).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub struct Limit {
    pub metric: &'static Metric,
    pub comparison: Comparison,
    pub bound: f64,
}

impl FromStr for Limit {
    type Err = TuneError;

    fn from_str(text: &str) -> Result<Self, TuneError> {
        let bad = |message: String| TuneError::Limit {
            limit: text.to_string(),
            message,
        };
        let (metric, comparison, bound) = Comparison::split(text)
            .ok_or_else(|| bad("expected metric<=value (or <, >=, >)".into()))?;
        let metric = metrics::parse_metric(metric.trim()).map_err(bad)?;
        let bound: f64 = bound
            .trim()
            .parse()
            .map_err(|_| bad(format!("'{bound}' is not a number")))?;
        if !bound.is_finite() {
            return Err(bad("the bound must be finite".into()));
        }
        Ok(Self {
            metric,
            comparison,
            bound,
        })
    }
}

impl From<Limit> for String {
    fn from(limit: Limit) -> String {
        limit.to_string()
    }
}

impl TryFrom<String> for Limit {
    type Error = TuneError;

    fn try_from(text: String) -> Result<Self, TuneError> {
        text.parse()
    }
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}{}",
            self.metric.key,
            self.comparison.symbol(),
            self.bound
        )
    }
}

/// A metric read back from its key (the serde form of `&'static Metric`).
pub(crate) fn metric_by_key<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<&'static Metric, D::Error> {
    let key = String::deserialize(deserializer)?;
    metrics::parse_metric(&key).map_err(serde::de::Error::custom)
}

/// The metric a tuning minimises: one where lower is better, its worst joint's value.
pub fn cost_metric(key: &str) -> Result<&'static Metric, TuneError> {
    let bad = |message: String| TuneError::Cost {
        cost: key.to_string(),
        message,
    };
    let metric = metrics::parse_metric(key).map_err(bad)?;
    if metric.better != Better::Lower {
        return Err(bad(format!(
            "{key} is better when higher, and a cost is minimised: make it a limit \
             (--limit '{key}>=...')"
        )));
    }
    Ok(metric)
}

/// What to tune.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TuneSpec {
    pub controller: ControllerKind,
    pub parameters: Vec<Parameter>,
    /// A metric where lower is better ([`cost_metric`]); the cost is its worst joint's value.
    #[serde(deserialize_with = "metric_by_key")]
    pub cost: &'static Metric,
    pub limits: Vec<Limit>,
    /// Evaluations (points, each a run per sample when robust) to spend, at most; an
    /// iteration under way may add up to one more than the parameter count.
    pub max_evaluations: usize,
    /// Tune over uncertain plants instead of the one plant of the configuration.
    #[serde(default)]
    pub robust: Option<RobustObjective>,
}

impl TuneSpec {
    /// The spec that checks a robust tuning's points on plants it was not tuned on
    /// ([`RobustObjective::fresh`]); None when the tuning is not robust.
    pub fn fresh(&self) -> Option<TuneSpec> {
        self.robust.as_ref().map(|robust| TuneSpec {
            robust: Some(robust.fresh()),
            ..self.clone()
        })
    }
}

/// How a robust tuning reads a point's costs over its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Statistic {
    /// The worst plant's.
    Max,
    /// The 95th percentile ([`robust::percentile`]).
    P95,
    Mean,
}

impl Statistic {
    pub const ALL: [Statistic; 3] = [Statistic::Max, Statistic::P95, Statistic::Mean];

    pub fn name(self) -> &'static str {
        match self {
            Statistic::Max => "max",
            Statistic::P95 => "p95",
            Statistic::Mean => "mean",
        }
    }

    /// The statistic of `values` (none NaN; at least one).
    pub fn of(self, values: &[f64]) -> f64 {
        match self {
            Statistic::Max => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Statistic::P95 => {
                let mut sorted = values.to_vec();
                sorted.sort_by(f64::total_cmp);
                robust::percentile(&sorted, 0.95)
            }
            Statistic::Mean => values.iter().sum::<f64>() / values.len() as f64,
        }
    }
}

impl FromStr for Statistic {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        Statistic::ALL
            .into_iter()
            .find(|statistic| statistic.name() == text.trim())
            .ok_or_else(|| format!("'{text}': use max, p95 or mean"))
    }
}

impl fmt::Display for Statistic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A tuning over uncertain plants. Every point runs on the same plants (common random
/// numbers), so its cost is deterministic and two points differ by their gains alone. The cost
/// is the statistic of the samples' costs; the limits must hold on every sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobustObjective {
    pub uncertainty: Uncertainty,
    pub statistic: Statistic,
    /// The plants start with the corners of the uniform parameters' box
    /// ([`Uncertainty::corners`]), then `samples` less their count of random ones. An effect
    /// that grows with a parameter (the torque's peak with the mass and the friction) is at
    /// its worst at a corner, which a few random plants miss.
    #[serde(default)]
    pub corners: bool,
}

impl RobustObjective {
    /// The check of a result on plants it was not tuned on: random ones of the next seed, four
    /// times the samples (at most the document's limit), no corners.
    pub fn fresh(&self) -> Self {
        let samples = (self.uncertainty.samples * 4).min(Uncertainty::SAMPLES.high as usize);
        Self {
            uncertainty: Uncertainty {
                samples,
                seed: self.uncertainty.seed.wrapping_add(1),
                ..self.uncertainty.clone()
            },
            statistic: self.statistic,
            corners: false,
        }
    }

    /// The plants' values, one list per plant: the corners if asked for, then random samples
    /// `0, 1, ...` up to `samples` plants in all.
    pub fn plant_values(&self) -> Result<Vec<Vec<f64>>, TuneError> {
        let corners = if self.corners {
            self.uncertainty.corners()
        } else {
            Vec::new()
        };
        let samples = self.uncertainty.samples;
        if corners.len() > samples {
            return Err(TuneError::Start(format!(
                "the box has {} corners: --corners needs --samples of at least that, got {samples}",
                corners.len()
            )));
        }
        let random = (0..samples - corners.len()).map(|index| self.uncertainty.sample(index));
        Ok(corners.into_iter().chain(random).collect())
    }
}

/// Why a tuning could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TuneError {
    #[error("--range {path}: {message}")]
    Range { path: String, message: String },
    #[error("--limit {limit}: {message}")]
    Limit { limit: String, message: String },
    #[error("--cost {cost}: {message}")]
    Cost { cost: String, message: String },
    #[error("--params {path}: {message}")]
    Parameter { path: String, message: String },
    #[error("the starting configuration: {0}")]
    Start(String),
}

/// One evaluated configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The cost metric's largest value over the joints (infinite if the run diverged).
    pub cost: f64,
    /// No divergence and every limit held.
    pub feasible: bool,
    pub metrics: Metrics,
    pub divergence: Option<Divergence>,
    /// The limits that failed, as text.
    pub violated: Vec<String>,
    /// How far from feasible: each limit's excess relative to its bound (the worst plant's,
    /// when robust), summed; 0 when every limit holds.
    pub violation: f64,
    /// Robust: the spread of the cost over the plants (`cost` is its statistic), and the
    /// plants that broke a limit or diverged.
    pub robust: Option<RobustEvaluation>,
    #[serde(skip)]
    pub config: Config,
    /// The tuned parameters' values, in the spec's order.
    pub values: Vec<f64>,
}

/// A point's evaluation over uncertain plants.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobustEvaluation {
    /// The cost's spread over the plants that ran to the horizon (None if none did).
    pub cost_spread: Option<Spread>,
    pub samples: usize,
    /// Plants on which a limit failed or the run diverged.
    pub infeasible_samples: usize,
    /// The plant with the highest cost (the first diverged one, if one did): `metrics` are
    /// its.
    pub worst_sample: usize,
}

/// Where a tuning stands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    pub evaluations: usize,
    pub max_evaluations: usize,
    /// The best feasible cost so far (infinite while none is feasible).
    pub best_cost: f64,
    pub finished: bool,
}

/// Penalty scale for infeasible points: above every feasible cost of the search.
const INFEASIBLE: f64 = 1e6;
/// Simplex sizes (in scaled coordinates) of the first search and of each restart.
const SIMPLEX_SIZES: [f64; 4] = [0.25, 0.12, 0.06, 0.03];
/// A search stops when its simplex's costs agree to this fraction of the start's cost.
const COST_TOLERANCE: f64 = 1e-4;

struct Record {
    evaluations: usize,
    best: Option<Evaluation>,
}

/// The objective argmin minimises: the scaled point's configuration, run and judged.
struct Objective<'a> {
    base: &'a Config,
    spec: &'a TuneSpec,
    /// The feasible cost scale: penalties sit above `INFEASIBLE` times it.
    scale: f64,
    record: &'a RefCell<Record>,
}

impl Objective<'_> {
    fn objective(&self, evaluation: &Evaluation) -> f64 {
        if evaluation.feasible {
            return evaluation.cost;
        }
        // Graded, so the simplex can walk back to feasibility.
        let violation = if evaluation.divergence.is_some() {
            1e3
        } else {
            evaluation.violation
        };
        INFEASIBLE * self.scale * (1.0 + violation)
    }
}

impl CostFunction for Objective<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, ArgminError> {
        let values: Vec<f64> = self
            .spec
            .parameters
            .iter()
            .zip(x)
            .map(|(p, &x)| p.value(x))
            .collect();
        let mut record = self.record.borrow_mut();
        record.evaluations += 1;
        let evaluation = match evaluate(self.base, self.spec, &values) {
            Ok(evaluation) => evaluation,
            // A point the document rejects (none should: ranges sit inside the checks).
            Err(_) => return Ok(INFEASIBLE * self.scale * 1e3),
        };
        let objective = self.objective(&evaluation);
        let better = evaluation.feasible
            && record
                .best
                .as_ref()
                .is_none_or(|best| !best.feasible || evaluation.cost < best.cost);
        if better || record.best.is_none() {
            record.best = Some(evaluation);
        }
        Ok(objective)
    }
}

fn limit_value(metrics: &Metrics, limit: &Limit) -> f64 {
    // The value that decides whether the limit holds on every joint.
    limit
        .comparison
        .deciding((limit.metric.values)(metrics).unwrap_or(&[]))
}

/// The configuration with `parameters` set to `values`.
pub fn configure(
    base: &Config,
    parameters: &[Parameter],
    values: &[f64],
) -> Result<Config, String> {
    let document = serde_json::to_value(base).map_err(|e| e.to_string())?;
    let mut config = base.clone();
    for (parameter, &value) in parameters.iter().zip(values) {
        let value = parameter.quantised(value, base.simulation.dt);
        let pointer = format!("/{}", parameter.path.replace('.', "/"));
        let assignment = match document.pointer(&pointer) {
            Some(serde_json::Value::Array(items)) => format!(
                "{}={}",
                parameter.path,
                serde_json::Value::from(vec![value; items.len()])
            ),
            Some(serde_json::Value::Number(_)) => format!("{}={value}", parameter.path),
            // An optional number left unset (a control period of null means dt).
            Some(serde_json::Value::Null) => format!("{}={value}", parameter.path),
            Some(_) => return Err(format!("{} is not a number", parameter.path)),
            None => {
                return Err(format!(
                    "{} is no field of the configuration",
                    parameter.path
                ));
            }
        };
        config = config
            .with_override(&assignment)
            .map_err(|e| e.to_string())?;
    }
    Ok(config)
}

/// The tuned parameters' values in `config` (a list's largest entry).
pub fn current_values(config: &Config, spec: &TuneSpec) -> Result<Vec<f64>, TuneError> {
    let document = serde_json::to_value(config).map_err(|e| TuneError::Start(e.to_string()))?;
    spec.parameters
        .iter()
        .map(|parameter| {
            let pointer = format!("/{}", parameter.path.replace('.', "/"));
            let bad = |message: &str| TuneError::Parameter {
                path: parameter.path.clone(),
                message: message.to_string(),
            };
            match document.pointer(&pointer) {
                Some(serde_json::Value::Number(n)) => n.as_f64().ok_or_else(|| bad("not a number")),
                Some(serde_json::Value::Null) if parameter.path == "simulation.control_period" => {
                    Ok(config.simulation.dt)
                }
                Some(serde_json::Value::Array(items)) => items
                    .iter()
                    .map(|v| v.as_f64().ok_or_else(|| bad("not a list of numbers")))
                    .try_fold(f64::NEG_INFINITY, |acc, v| v.map(|v| acc.max(v))),
                Some(_) => Err(bad("not a number or a per-joint list of numbers")),
                None => Err(bad("no field of the configuration")),
            }
        })
        .collect()
}

/// Runs the configuration with the parameters at `values` and judges it: on its own plant, or
/// on every sampled plant when the spec is robust.
pub fn evaluate(base: &Config, spec: &TuneSpec, values: &[f64]) -> Result<Evaluation, String> {
    let config = configure(base, &spec.parameters, values)?;
    let Some(robust) = &spec.robust else {
        let run = sim::run_metrics(&config, spec.controller).map_err(|e| e.to_string())?;
        let judged = judge(spec, &run);
        return Ok(Evaluation {
            cost: judged.cost,
            feasible: judged.feasible(&run),
            violated: judged.violated.iter().map(ToString::to_string).collect(),
            violation: judged.violation,
            robust: None,
            metrics: run.metrics,
            divergence: run.divergence,
            config,
            values: values.to_vec(),
        });
    };
    let plants = robust.plant_values().map_err(|e| e.to_string())?;
    let runs = robust::run_plants(&config, &robust.uncertainty, &plants, spec.controller)?;
    let judged: Vec<Judged> = runs.iter().map(|run| judge(spec, run)).collect();
    let diverged = runs.iter().position(|run| run.divergence.is_some());
    let costs: Vec<f64> = judged
        .iter()
        .map(|j| j.cost)
        .filter(|c| c.is_finite())
        .collect();
    let worst_sample = diverged.unwrap_or_else(|| {
        (0..runs.len())
            .max_by(|&a, &b| judged[a].cost.total_cmp(&judged[b].cost).then(b.cmp(&a)))
            .unwrap_or(0)
    });
    let cost = if diverged.is_some() || costs.len() < runs.len() || costs.is_empty() {
        f64::INFINITY
    } else {
        robust.statistic.of(&costs)
    };
    let infeasible_samples = judged
        .iter()
        .zip(&runs)
        .filter(|(j, run)| !j.feasible(run))
        .count();
    // Each limit's worst excess over the plants, and on how many it failed.
    let mut violated = Vec::new();
    let mut violation = 0.0;
    for (l, limit) in spec.limits.iter().enumerate() {
        let failed = judged
            .iter()
            .filter(|j| j.violated.contains(&limit))
            .count();
        if failed > 0 {
            violated.push(format!("{limit} (on {failed} of {} plants)", runs.len()));
        }
        violation += judged.iter().map(|j| j.excess[l]).fold(0.0, f64::max);
    }
    let mut cost_spread_values = costs.clone();
    let worst = runs.into_iter().nth(worst_sample).ok_or("no samples")?;
    Ok(Evaluation {
        cost,
        feasible: infeasible_samples == 0 && cost.is_finite(),
        violated,
        violation,
        robust: Some(RobustEvaluation {
            cost_spread: Spread::of(&mut cost_spread_values),
            samples: judged.len(),
            infeasible_samples,
            worst_sample,
        }),
        metrics: worst.metrics,
        divergence: worst.divergence.map(|d| Divergence {
            reason: format!("plant {worst_sample}: {}", d.reason),
            ..d
        }),
        config,
        values: values.to_vec(),
    })
}

/// One run judged against the spec.
struct Judged<'a> {
    /// The cost metric's worst joint's value; infinite if the run diverged.
    cost: f64,
    violated: Vec<&'a Limit>,
    /// Per limit, the excess relative to the bound (0 where it holds).
    excess: Vec<f64>,
    violation: f64,
}

impl Judged<'_> {
    fn feasible(&self, run: &sim::BatchOutput) -> bool {
        run.divergence.is_none() && self.violated.is_empty() && self.cost.is_finite()
    }
}

fn judge<'a>(spec: &'a TuneSpec, run: &sim::BatchOutput) -> Judged<'a> {
    let cost = if run.divergence.is_some() {
        f64::INFINITY
    } else {
        spec.cost.worst(&run.metrics).unwrap_or(f64::INFINITY)
    };
    let violated = spec
        .limits
        .iter()
        .filter(|limit| {
            !limit
                .comparison
                .holds(limit_value(&run.metrics, limit), limit.bound)
        })
        .collect();
    let excess: Vec<f64> = spec
        .limits
        .iter()
        .map(|limit| {
            let value = limit_value(&run.metrics, limit);
            let excess = match limit.comparison {
                Comparison::AtMost | Comparison::Below => value - limit.bound,
                Comparison::AtLeast | Comparison::Above => limit.bound - value,
            };
            (excess / limit.bound.abs().max(1e-12)).max(0.0)
        })
        .collect();
    Judged {
        cost,
        violated,
        violation: excess.iter().sum(),
        excess,
    }
}

/// The tuned parameters within 1% of an end of their range (in scaled coordinates): a best
/// point there may lie beyond the range, which a wider `--range` would find.
pub fn at_edge(spec: &TuneSpec, values: &[f64]) -> Vec<String> {
    const EDGE: f64 = 0.01;
    spec.parameters
        .iter()
        .zip(values)
        .filter(|&(parameter, &value)| {
            let x = parameter.coordinate(value);
            !(EDGE..=1.0 - EDGE).contains(&x)
        })
        .map(|(parameter, _)| parameter.path.clone())
        .collect()
}

type SearchState = IterState<Vec<f64>, (), (), (), (), f64>;

/// A tuning in progress: the start, the best so far, and the search.
pub struct Tuner {
    base: Config,
    spec: TuneSpec,
    start: Evaluation,
    record: RefCell<Record>,
    scale: f64,
    /// Index into [`SIMPLEX_SIZES`] of the search under way.
    round: usize,
    search: Option<(NelderMead<Vec<f64>, f64>, SearchState)>,
    finished: bool,
}

impl Tuner {
    /// Checks the spec against `base`, and evaluates the start (the configuration as given).
    pub fn new(base: &Config, spec: TuneSpec) -> Result<Self, TuneError> {
        base.validate()
            .map_err(|e| TuneError::Start(e.to_string()))?;
        if spec.parameters.is_empty() {
            return Err(TuneError::Start("no parameters to tune".into()));
        }
        if let Some(robust) = &spec.robust {
            robust.plant_values()?;
            // A tuned field that is uncertain too would be overwritten on every plant.
            let uncertain = |path: &str| {
                robust
                    .uncertainty
                    .parameters
                    .iter()
                    .any(|u| u.path.split('[').next() == Some(path))
            };
            if let Some(parameter) = spec.parameters.iter().find(|p| uncertain(&p.path)) {
                return Err(TuneError::Parameter {
                    path: parameter.path.clone(),
                    message: "is uncertain too: tune a gain, or leave the field certain".into(),
                });
            }
        }
        let values = current_values(base, &spec)?;
        let start = evaluate(base, &spec, &values).map_err(TuneError::Start)?;
        if spec.cost.worst(&start.metrics).is_none() {
            return Err(TuneError::Cost {
                cost: spec.cost.key.to_string(),
                message: format!("{} does not measure it", spec.controller),
            });
        }
        for limit in &spec.limits {
            if (limit.metric.values)(&start.metrics).is_none() {
                return Err(TuneError::Limit {
                    limit: limit.to_string(),
                    message: format!("{} does not measure {}", spec.controller, limit.metric.key),
                });
            }
        }
        let scale = if start.cost.is_finite() && start.cost > 0.0 {
            start.cost
        } else {
            1.0
        };
        let best = start.feasible.then(|| start.clone());
        Ok(Self {
            base: base.clone(),
            spec,
            start,
            record: RefCell::new(Record {
                evaluations: 1,
                best,
            }),
            scale,
            round: 0,
            search: None,
            finished: false,
        })
    }

    pub fn start(&self) -> &Evaluation {
        &self.start
    }

    /// The best feasible evaluation so far (the start if it was feasible and nothing beat it).
    pub fn best(&self) -> Option<Evaluation> {
        self.record
            .borrow()
            .best
            .clone()
            .filter(|best| best.feasible)
    }

    pub fn progress(&self) -> Progress {
        let record = self.record.borrow();
        Progress {
            evaluations: record.evaluations,
            max_evaluations: self.spec.max_evaluations,
            best_cost: record
                .best
                .as_ref()
                .filter(|b| b.feasible)
                .map_or(f64::INFINITY, |b| b.cost),
            finished: self.finished,
        }
    }

    /// One Nelder-Mead iteration (a few runs; the first call of a search evaluates its simplex).
    /// Returns the progress; `finished` once the budget is spent or the smallest simplex has
    /// converged.
    pub fn step(&mut self) -> Progress {
        if self.finished || self.record.borrow().evaluations >= self.spec.max_evaluations {
            self.finished = true;
            return self.progress();
        }
        let objective = Objective {
            base: &self.base,
            spec: &self.spec,
            scale: self.scale,
            record: &self.record,
        };
        let mut problem = Problem::new(objective);
        let searching = match self.search.take() {
            Some((mut solver, state)) => match solver.next_iter(&mut problem, state) {
                Ok((state, _)) => {
                    let converged =
                        Solver::<Objective<'_>, SearchState>::terminate(&mut solver, &state)
                            .terminated()
                            || state.get_best_cost() <= 0.0;
                    (!converged).then_some((solver, state))
                }
                Err(_) => None,
            },
            None => {
                let size = SIMPLEX_SIZES[self.round];
                let centre: Vec<f64> = self.centre();
                let simplex = simplex_around(&centre, size);
                let solver = NelderMead::new(simplex)
                    .with_sd_tolerance(COST_TOLERANCE * self.scale)
                    .ok();
                solver.and_then(|mut solver| {
                    solver
                        .init(&mut problem, IterState::new())
                        .ok()
                        .map(|(state, _)| (solver, state))
                })
            }
        };
        match searching {
            Some(search) => self.search = Some(search),
            None => {
                // This search converged: the next one restarts around the best, smaller.
                self.round += 1;
                if self.round >= SIMPLEX_SIZES.len() {
                    self.finished = true;
                }
            }
        }
        if self.record.borrow().evaluations >= self.spec.max_evaluations {
            self.finished = true;
        }
        self.progress()
    }

    /// Steps until finished, calling `report` after each iteration; `report` returning false
    /// cancels (the best so far is kept).
    pub fn run(&mut self, mut report: impl FnMut(&Progress) -> bool) -> Progress {
        loop {
            let progress = self.step();
            if !report(&progress) || progress.finished {
                return progress;
            }
        }
    }

    /// The scaled coordinates of the best point so far, or of the start.
    fn centre(&self) -> Vec<f64> {
        let record = self.record.borrow();
        let values = record
            .best
            .as_ref()
            .filter(|b| b.feasible)
            .map_or(&self.start.values, |b| &b.values);
        self.spec
            .parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| p.coordinate(v))
            .collect()
    }
}

/// `centre` and one vertex per axis, `size` away, stepping inwards from an edge of [0, 1].
fn simplex_around(centre: &[f64], size: f64) -> Vec<Vec<f64>> {
    let mut simplex = vec![centre.to_vec()];
    for axis in 0..centre.len() {
        let mut vertex = centre.to_vec();
        vertex[axis] = if centre[axis] + size <= 1.0 {
            centre[axis] + size
        } else {
            centre[axis] - size
        };
        simplex.push(vertex);
    }
    simplex
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_coordinates_round_trip_on_both_scales() {
        for parameter in [
            Parameter::new("control.observer.beta", None).unwrap(),
            Parameter::new("control.smc.boundary_layer", None).unwrap(),
        ] {
            for x in [0.0, 0.25, 0.5, 1.0] {
                let back = parameter.coordinate(parameter.value(x));
                assert!(
                    (back - x).abs() < 1e-12,
                    "{}: {x} -> {back}",
                    parameter.path
                );
            }
            assert_eq!(parameter.value(-1.0), parameter.low);
            assert_eq!(parameter.value(2.0), parameter.high);
        }
        let beta = Parameter::new("control.observer.beta", None).unwrap();
        // Logarithmic: the middle of 1..1e6 is 1000, not 500 000.
        assert!((beta.value(0.5) - 1e3).abs() < 1e-9);
    }

    #[test]
    fn limits_and_ranges_parse_or_name_the_problem() {
        let limit: Limit = "peak_abs_tau<=850".parse().unwrap();
        assert_eq!(
            (limit.metric.key, limit.comparison, limit.bound),
            ("peak_abs_tau", Comparison::AtMost, 850.0)
        );
        assert_eq!(limit.to_string(), "peak_abs_tau<=850");
        let greater: Limit = "rms_e > 1e-3".parse().unwrap();
        assert_eq!(greater.comparison, Comparison::Above);
        for bad in [
            "peak_abs_tau",
            "nonsense<=1",
            "peak_abs_tau<=x",
            "peak_abs_tau<=inf",
        ] {
            let error = bad.parse::<Limit>().unwrap_err().to_string();
            assert!(error.starts_with(&format!("--limit {bad}:")), "{error}");
        }
        let c = Parameter::new("control.c", Some("5..200")).unwrap();
        assert_eq!((c.low, c.high, c.log), (5.0, 200.0, true));
        assert!(Parameter::new("control.c", Some("200..5")).is_err());
        // A field without a default range needs one, and is linear unless it spans decades.
        assert!(Parameter::new("plant.payload_mass", None).is_err());
        let custom = Parameter::new("plant.payload_mass", Some("0.5..2")).unwrap();
        assert!(!custom.log);
        assert!(
            Parameter::new("plant.payload_mass", Some("0.1..20"))
                .unwrap()
                .log
        );
        // A default's scale holds for a given range too.
        assert!(
            Parameter::new("plant.mass_scale", Some("0.8..1.2"))
                .unwrap()
                .log
        );
    }

    #[test]
    fn statistics_read_the_plants_costs_as_named() {
        let costs = [4.0, 1.0, 3.0, 2.0, 5.0];
        assert_eq!(Statistic::Max.of(&costs), 5.0);
        assert_eq!(Statistic::Mean.of(&costs), 3.0);
        // Sorted 1..5, h = 4 * 0.95 = 3.8: 4 + 0.8 (5 - 4).
        assert!((Statistic::P95.of(&costs) - 4.8).abs() < 1e-12);
        assert_eq!("p95".parse::<Statistic>(), Ok(Statistic::P95));
        assert!("median".parse::<Statistic>().is_err());
    }

    #[test]
    fn the_corners_come_first_among_the_plants_and_need_room() {
        let uncertainty = Uncertainty::parse(
            &["plant.mass_scale=0.7..1.5", "plant.friction.coulomb=0..60"],
            6,
            1,
        )
        .unwrap();
        let robust = RobustObjective {
            uncertainty: uncertainty.clone(),
            statistic: Statistic::Max,
            corners: true,
        };
        let plants = robust.plant_values().unwrap();
        assert_eq!(plants.len(), 6);
        assert_eq!(&plants[..4], &uncertainty.corners()[..]);
        // Then the random samples from 0 on: the same plants as without corners.
        assert_eq!(plants[4], uncertainty.sample(0));
        assert_eq!(plants[5], uncertainty.sample(1));
        let too_few = RobustObjective {
            uncertainty: Uncertainty {
                samples: 3,
                ..uncertainty
            },
            ..robust
        };
        let error = too_few.plant_values().unwrap_err().to_string();
        assert!(error.contains("4 corners"), "{error}");
        // The fresh check is random plants only, four times as many, of the next seed.
        let fresh = too_few.fresh();
        assert!(!fresh.corners);
        assert_eq!((fresh.uncertainty.samples, fresh.uncertainty.seed), (12, 2));
    }

    #[test]
    fn every_metric_is_a_limit_and_those_better_lower_a_cost() {
        for metric in metrics::METRICS {
            let limit: Limit = format!("{}<=1", metric.key).parse().unwrap();
            assert_eq!(limit.metric, metric);
            assert_eq!(
                cost_metric(metric.key).is_ok(),
                metric.better == Better::Lower,
                "{}",
                metric.key
            );
        }
        let error = cost_metric("l2_margin").unwrap_err().to_string();
        assert!(error.contains("better when higher"), "{error}");
    }
}
