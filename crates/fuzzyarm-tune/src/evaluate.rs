//! One point of a tuning: the configuration with the parameters set, run (on its plant, or on
//! every uncertain plant) and judged against the spec's cost and limits.

use crate::error::TuneError;
use crate::limit::{Limit, limit_value};
use crate::parameter::Parameter;
use crate::robust::{self, Spread};
use crate::spec::TuneSpec;
use fuzzyarm_core::config::Config;
use fuzzyarm_core::metrics::{Comparison, Metrics};
use fuzzyarm_core::sim::{self, Divergence};
use serde::{Deserialize, Serialize};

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
            // The sentence names the plant: it is shown as written.
            breach: None,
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
