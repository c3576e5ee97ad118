//! Monte-Carlo runs over uncertain plants: one controller on every sample of an
//! [`Uncertainty`], and the spread of each metric over the samples.
//!
//! A sample's run is a batch run of its own configuration ([`Config::sampled_plant`]), so any
//! sample can be run again alone, on another machine or in a page's worker, to the same bits.
//! A metric's spread is over the samples that ran to the horizon, each sample's value being its
//! worst joint's (the largest where lower is better, as a cost or a limit reads it).

use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::{Better, METRICS, Metrics};
use fuzzyarm_core::sim::{self, Divergence, JointSignal, Recorder, Signal};
use fuzzyarm_core::uncertainty::Uncertainty;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One sample's run.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleRun {
    pub index: usize,
    /// The drawn values, one per uncertain parameter.
    pub values: Vec<f64>,
    pub metrics: Metrics,
    /// Set if the run stopped early: the sample is left out of the spreads.
    pub divergence: Option<Divergence>,
}

/// Runs `kind` on sample `index` of `uncertainty` over `base`.
pub fn run_sample(
    base: &Config,
    uncertainty: &Uncertainty,
    kind: ControllerKind,
    index: usize,
) -> Result<SampleRun, String> {
    let config = base.sampled_plant(uncertainty, index);
    let output =
        sim::run_metrics(&config, kind).map_err(|error| format!("sample {index}: {error}"))?;
    Ok(SampleRun {
        index,
        values: uncertainty.sample(index),
        metrics: output.metrics,
        divergence: output.divergence,
    })
}

/// `kind` on `config` with each of `plants`' values set ([`Config::with_plant_values`]), in
/// order; on every thread natively, one after the other in wasm (a page's worker is one
/// thread).
pub fn run_plants(
    config: &Config,
    uncertainty: &Uncertainty,
    plants: &[Vec<f64>],
    kind: ControllerKind,
) -> Result<Vec<sim::BatchOutput>, String> {
    let run = |(index, values): (usize, &Vec<f64>)| {
        sim::run_metrics(&config.with_plant_values(uncertainty, values), kind)
            .map_err(|error| format!("plant {index}: {error}"))
    };
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        plants.par_iter().enumerate().map(run).collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        plants.iter().enumerate().map(run).collect()
    }
}

/// A metric's spread over the samples: its smallest, median, 95th percentile and largest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub min: f64,
    pub p50: f64,
    pub p95: f64,
    pub max: f64,
}

impl Spread {
    /// Over `values` (none NaN), or None if there are none. Percentiles interpolate linearly
    /// between the order statistics (`h = (n - 1) q`, as numpy's default and R's type 7).
    pub fn of(values: &mut [f64]) -> Option<Self> {
        values.sort_by(f64::total_cmp);
        let (first, last) = (*values.first()?, *values.last()?);
        Some(Self {
            min: first,
            p50: percentile(values, 0.5),
            p95: percentile(values, 0.95),
            max: last,
        })
    }
}

/// The `q` quantile of sorted, non-empty `values`.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let below = h.floor() as usize;
    let above = (below + 1).min(sorted.len() - 1);
    let fraction = h - below as f64;
    if fraction == 0.0 {
        sorted[below]
    } else {
        sorted[below] + fraction * (sorted[above] - sorted[below])
    }
}

/// The sample worst on one metric, as a configuration that reproduces it alone. Its metrics'
/// `sim_seconds_per_wall_second` is NaN (null in JSON): the report holds no wall-clock time.
#[derive(Debug, Clone, Serialize)]
pub struct Worst {
    pub metric: &'static str,
    pub sample: usize,
    pub value: f64,
    pub config: Config,
    pub metrics: Metrics,
}

/// A sample whose run diverged.
#[derive(Debug, Clone, Serialize)]
pub struct Diverged {
    pub sample: usize,
    pub values: Vec<f64>,
    pub time: f64,
    pub reason: String,
}

/// What `fuzzyarm robust --json` writes.
#[derive(Debug, Clone, Serialize)]
pub struct RobustReport {
    pub controller: ControllerKind,
    pub samples: usize,
    pub seed: u64,
    pub uncertainty: Uncertainty,
    /// Each measured metric's spread, by key.
    pub metrics: BTreeMap<&'static str, Spread>,
    /// The worst sample of each metric, in the metrics table's order.
    pub worst: Vec<Worst>,
    pub diverged: Vec<Diverged>,
}

/// Sums up `runs` (every sample of `uncertainty`, in any order) of `kind` over `base`.
pub fn report(
    base: &Config,
    uncertainty: &Uncertainty,
    kind: ControllerKind,
    runs: &[SampleRun],
) -> RobustReport {
    let mut runs: Vec<&SampleRun> = runs.iter().collect();
    runs.sort_by_key(|run| run.index);
    let finished: Vec<&SampleRun> = runs
        .iter()
        .copied()
        .filter(|run| run.divergence.is_none())
        .collect();
    let mut spreads = BTreeMap::new();
    let mut worst = Vec::new();
    for metric in METRICS.iter().filter(|metric| (metric.measured_by)(kind)) {
        let values: Vec<(usize, f64)> = finished
            .iter()
            .filter_map(|run| Some((run.index, metric.worst(&run.metrics)?)))
            .filter(|(_, value)| !value.is_nan())
            .collect();
        let mut sorted: Vec<f64> = values.iter().map(|&(_, value)| value).collect();
        let Some(spread) = Spread::of(&mut sorted) else {
            continue;
        };
        spreads.insert(metric.key, spread);
        // The first sample with the worst value, so the choice does not depend on the order.
        let extreme = match metric.better {
            Better::Lower => spread.max,
            Better::Higher => spread.min,
        };
        if let Some(&(sample, value)) = values.iter().find(|&&(_, value)| value == extreme)
            && let Some(run) = finished.iter().find(|run| run.index == sample)
        {
            // No wall-clock figure: a run and its merged shards give the same report.
            let metrics = Metrics {
                sim_seconds_per_wall_second: f64::NAN,
                ..run.metrics.clone()
            };
            worst.push(Worst {
                metric: metric.key,
                sample,
                value,
                config: base.sampled_plant(uncertainty, sample),
                metrics,
            });
        }
    }
    let diverged = runs
        .iter()
        .filter_map(|run| {
            let divergence = run.divergence.as_ref()?;
            Some(Diverged {
                sample: run.index,
                values: run.values.clone(),
                time: divergence.time,
                reason: divergence.reason.clone(),
            })
        })
        .collect();
    RobustReport {
        controller: kind,
        samples: runs.len(),
        seed: uncertainty.seed,
        uncertainty: uncertainty.clone(),
        metrics: spreads,
        worst,
        diverged,
    }
}

/// Points of a [`Trace`] over the horizon: enough for a plot's envelope, small to send.
pub const TRACE_POINTS: usize = 201;

/// A run's position error and torque per joint at [`TRACE_POINTS`] evenly spaced times from 0
/// to the horizon (the recorded sample at or after each, the last one at the horizon): NaN
/// after a divergence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// `[joint][point]`, rad.
    pub error: Vec<Vec<f64>>,
    /// `[joint][point]`, N m.
    pub torque: Vec<Vec<f64>>,
}

impl Trace {
    fn of(recorder: &Recorder, horizon: f64, diverged_at: Option<f64>) -> Self {
        let joints = recorder.joints();
        let times = trace_times(horizon);
        let column = |signal: JointSignal, joint: usize| -> Vec<f64> {
            times
                .iter()
                .map(|&t| {
                    // The recorder's last sample is a step before the horizon: the end of a
                    // run that did not diverge is that sample.
                    let i = recorder
                        .first_at_or_after(t)
                        .min(recorder.len().saturating_sub(1));
                    let late = diverged_at.is_some_and(|at| t > at);
                    if late || recorder.is_empty() {
                        f64::NAN
                    } else {
                        recorder.value(Signal::Joint(signal, joint), i)
                    }
                })
                .collect()
        };
        Self {
            error: (0..joints).map(|j| column(JointSignal::Error, j)).collect(),
            torque: (0..joints)
                .map(|j| column(JointSignal::Torque, j))
                .collect(),
        }
    }
}

/// Every run of a robustness view, in order: for each controller its nominal plant (None),
/// then each sample.
pub fn traced_runs(
    controllers: &[ControllerKind],
    samples: usize,
) -> Vec<(ControllerKind, Option<usize>)> {
    controllers
        .iter()
        .flat_map(|&kind| {
            std::iter::once(None)
                .chain((0..samples).map(Some))
                .map(move |index| (kind, index))
        })
        .collect()
}

/// A sample's run with its trace, or the nominal plant's (`index` None).
// Alike in shape to `SampleRun` only: any law's run, the nominal plant's too, with no values.
#[derive(Debug, Clone, PartialEq)]
pub struct TracedRun {
    pub controller: ControllerKind,
    pub index: Option<usize>,
    pub metrics: Metrics,
    pub divergence: Option<Divergence>,
    pub trace: Trace,
}

/// Runs `kind` on sample `index` of `uncertainty` over `base` (the nominal plant for None),
/// recording its trace.
pub fn run_traced(
    base: &Config,
    uncertainty: &Uncertainty,
    kind: ControllerKind,
    index: Option<usize>,
) -> Result<TracedRun, String> {
    let config = match index {
        Some(index) => base.sampled_plant(uncertainty, index),
        None => Config {
            uncertainty: None,
            ..base.clone()
        },
    };
    let run = sim::run(&config, kind).map_err(|error| match index {
        Some(index) => format!("plant {index}: {error}"),
        None => format!("the nominal plant: {error}"),
    })?;
    let trace = Trace::of(
        &run.recorder,
        config.simulation.horizon,
        run.divergence.as_ref().map(|d| d.time),
    );
    Ok(TracedRun {
        controller: kind,
        index,
        metrics: run.metrics,
        divergence: run.divergence,
        trace,
    })
}

/// A signal's spread over the samples at each point: the min-max and 5-95% bands.
// Four plain columns: alike in shape to other plain structs, nothing shared.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Band {
    pub min: Vec<f64>,
    pub p5: Vec<f64>,
    pub p95: Vec<f64>,
    pub max: Vec<f64>,
}

impl Band {
    /// Over `columns` (one per sample, each of [`TRACE_POINTS`]); a point no sample reached
    /// (every value NaN) is NaN.
    pub fn over<'a>(columns: impl Iterator<Item = &'a [f64]> + Clone) -> Self {
        let mut band = Band::default();
        let mut values = Vec::new();
        for point in 0..TRACE_POINTS {
            values.clear();
            values.extend(
                columns
                    .clone()
                    .filter_map(|column| column.get(point).copied())
                    .filter(|value| !value.is_nan()),
            );
            let spread = Spread::of(&mut values);
            let [min, p5, p95, max] = match spread {
                Some(spread) => [
                    spread.min,
                    percentile(&values, 0.05),
                    spread.p95,
                    spread.max,
                ],
                None => [f64::NAN; 4],
            };
            band.min.push(min);
            band.p5.push(p5);
            band.p95.push(p95);
            band.max.push(max);
        }
        band
    }
}

/// The times of a trace's points over `horizon`.
pub fn trace_times(horizon: f64) -> Vec<f64> {
    (0..TRACE_POINTS)
        .map(|k| horizon * k as f64 / (TRACE_POINTS - 1) as f64)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let sorted = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&sorted, 0.5), 3.0);
        // h = 4 * 0.95 = 3.8: 4 + 0.8 * (5 - 4).
        assert!((percentile(&sorted, 0.95) - 4.8).abs() < 1e-12);
        assert_eq!(percentile(&[7.0], 0.95), 7.0);
        let mut values = vec![3.0, 1.0, 2.0];
        let spread = Spread::of(&mut values).expect("some");
        assert_eq!((spread.min, spread.p50, spread.max), (1.0, 2.0, 3.0));
        assert_eq!(Spread::of(&mut []), None);
    }

    #[test]
    fn a_band_spans_the_samples_at_each_point_and_skips_the_diverged() {
        let low = vec![1.0; TRACE_POINTS];
        let high = vec![3.0; TRACE_POINTS];
        let mut diverged = vec![100.0; TRACE_POINTS];
        diverged[TRACE_POINTS / 2..].fill(f64::NAN);
        let band = Band::over([&low[..], &high[..], &diverged[..]].into_iter());
        let last = TRACE_POINTS - 1;
        assert_eq!((band.min[last], band.max[last]), (1.0, 3.0));
        assert_eq!(band.max[0], 100.0);
        // Linear between 1 and 3 over two samples: 5% is 1.1, 95% is 2.9.
        assert!((band.p5[last] - 1.1).abs() < 1e-12 && (band.p95[last] - 2.9).abs() < 1e-12);
        let none = vec![f64::NAN; TRACE_POINTS];
        assert!(Band::over([&none[..]].into_iter()).min[0].is_nan());
    }
}
