//! What a tuning judges a run by: limits on metrics that hold for every joint, and the metric
//! it minimises.

use crate::error::TuneError;
use fuzzyarm_core::metrics::{self, Better, Comparison, Metric, Metrics};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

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

/// The value that decides whether `limit` holds on every joint of a run's `metrics`.
pub(crate) fn limit_value(metrics: &Metrics, limit: &Limit) -> f64 {
    limit
        .comparison
        .deciding((limit.metric.values)(metrics).unwrap_or(&[]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_parse_or_name_the_problem() {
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
