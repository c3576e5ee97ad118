//! What to tune: the controller, the parameters, the cost and the limits, and, over uncertain
//! plants, how the plants' costs are read.

use crate::error::TuneError;
use crate::limit::{Limit, metric_by_key};
use crate::parameter::Parameter;
use crate::robust;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::Metric;
use fuzzyarm_core::uncertainty::Uncertainty;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// What to tune.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TuneSpec {
    pub controller: ControllerKind,
    pub parameters: Vec<Parameter>,
    /// A metric where lower is better ([`cost_metric`](crate::cost_metric)); the cost is its
    /// worst joint's value.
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
    /// `0, 1, ...` up to `samples` plants in all. More corners than `samples` is an error
    /// ([`TuneError::Corners`]): no corner is dropped.
    pub fn plant_values(&self) -> Result<Vec<Vec<f64>>, TuneError> {
        let corners = if self.corners {
            self.uncertainty.corners()
        } else {
            Vec::new()
        };
        let samples = self.uncertainty.samples;
        if corners.len() > samples {
            return Err(TuneError::Corners {
                corners: corners.len(),
                samples,
            });
        }
        let random = (0..samples - corners.len()).map(|index| self.uncertainty.sample(index));
        Ok(corners.into_iter().chain(random).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let error = too_few.plant_values().unwrap_err();
        assert_eq!(
            error,
            TuneError::Corners {
                corners: 4,
                samples: 3
            }
        );
        assert!(
            error
                .to_string()
                .starts_with("--samples 3: the box has 4 corners")
        );
        // The fresh check is random plants only, four times as many, of the next seed.
        let fresh = too_few.fresh();
        assert!(!fresh.corners);
        assert_eq!((fresh.uncertainty.samples, fresh.uncertainty.seed), (12, 2));
    }
}
