//! `fuzzyarm robust`: one controller on every sampled plant of an uncertainty, in parallel; the
//! spread of each metric, the worst sample of each, and the samples that diverged.

use super::common::{ScenarioController, urdf_file, write_file, write_partial};
use anyhow::{Result, anyhow};
use fuzzyarm::config::Config;
use fuzzyarm::control::ControllerKind;
use fuzzyarm::format::significant;
use fuzzyarm::metrics;
use fuzzyarm::uncertainty::{UncertainParameter, Uncertainty};
use fuzzyarm_tune::robust::{self, RobustReport, SampleRun};
use fuzzyarm_tune::shard::{ItemResult, Job, Partial, Shard};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioController,
    #[command(flatten)]
    plants: UncertainArgs,
    /// `{"controller", "samples", "seed", "uncertainty", "metrics": {KEY: {"min", "p50", "p95",
    /// "max"}}, "worst": [{"metric", "sample", "value", "config", "metrics"}], "diverged"}`.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Run only shard K of N (the samples i with i % N == K, K from 0) and write their results
    /// to `--partial`; `fuzzyarm merge` joins the shards into the whole run's `--json`.
    #[arg(long, requires = "partial", conflicts_with = "json")]
    shard: Option<Shard>,
    #[arg(long, requires = "shard")]
    partial: Option<PathBuf>,
}

/// The uncertain plants, as `robust` and `tune` take them.
#[derive(clap::Args)]
pub struct UncertainArgs {
    /// An uncertain plant field, uniform `plant.mass_scale=0.7..1.5` or normal (mean ~ standard
    /// deviation, truncated to the field's range) `plant.friction.coulomb=30~10`; repeat for
    /// more. Replaces the configuration's `uncertainty.parameters` (`tune` uses them, if there
    /// are any, when none is given here).
    #[arg(long = "uncertain")]
    pub uncertain: Vec<String>,
    /// Plants to draw (default: the configuration's, else 64 for `robust`, 16 for `tune`).
    #[arg(long)]
    pub samples: Option<usize>,
    /// The generator's seed (default: the configuration's, else 0). `tune` checks its result
    /// on seed + 1.
    #[arg(long)]
    pub seed: Option<u64>,
}

/// The uncertainty the arguments give over `config`, validated, each bad argument named:
/// `--uncertain` replaces the configuration's parameters, `--samples` and `--seed` its counts
/// (else the configuration's, else `default_samples` and 0). None if nothing is uncertain.
pub fn uncertainty_of(
    config: &Config,
    plants: &UncertainArgs,
    default_samples: usize,
) -> Result<Option<Uncertainty>> {
    let (arguments, samples, seed) = (&plants.uncertain, plants.samples, plants.seed);
    let parameters = arguments
        .iter()
        .map(|text| {
            text.parse::<UncertainParameter>()
                .map_err(|e| anyhow!("--uncertain {e}"))
        })
        .collect::<Result<Vec<_>>>()?;
    let from_document = config.uncertainty.as_ref();
    let parameters = match (parameters.is_empty(), from_document) {
        (false, _) => parameters,
        (true, Some(document)) => document.parameters.clone(),
        (true, None) => return Ok(None),
    };
    let uncertainty = Uncertainty {
        parameters,
        samples: samples
            .or(from_document.map(|u| u.samples))
            .unwrap_or(default_samples),
        seed: seed.or(from_document.map(|u| u.seed)).unwrap_or(0),
    };
    check_uncertainty(config, &uncertainty, arguments)?;
    Ok(Some(uncertainty))
}

/// Checks `uncertainty` over `config` as a document's would be, naming the `--uncertain`
/// argument (in `arguments`' order) a problem came from.
pub fn check_uncertainty(
    config: &Config,
    uncertainty: &Uncertainty,
    arguments: &[String],
) -> Result<()> {
    config.check_uncertainty(uncertainty).map_err(|error| {
        let lines: Vec<String> = error
            .errors()
            .iter()
            .map(|e| {
                let argument = e
                    .path
                    .strip_prefix("uncertainty.parameters[")
                    .and_then(|rest| rest.split_once(']'))
                    .and_then(|(index, _)| index.parse::<usize>().ok())
                    .and_then(|index| arguments.get(index));
                match argument {
                    Some(argument) => format!("--uncertain {argument}: {e}"),
                    None => e.to_string(),
                }
            })
            .collect();
        anyhow!("{}", lines.join("\n"))
    })
}

pub fn run(args: &Args) -> Result<()> {
    let kind = args.scenario.kind()?;
    let config = args.scenario.load()?;
    let uncertainty = uncertainty_of(&config, &args.plants, 64)?
        .ok_or_else(|| {
            anyhow!(
                "nothing is uncertain: give --uncertain PATH=LOW..HIGH, or a configuration with `uncertainty`"
            )
        })?;
    let started = std::time::Instant::now();
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let indices: Vec<usize> = shard.items(uncertainty.samples).collect();
    let style =
        ProgressStyle::with_template("{bar:40} {pos}/{len} plants, {elapsed} elapsed, ETA {eta}")?;
    let progress = ProgressBar::new(indices.len() as u64).with_style(style);
    let runs: Vec<SampleRun> = indices
        .into_par_iter()
        .map(|index| {
            let run = robust::run_sample(&config, &uncertainty, kind, index);
            progress.inc(1);
            run
        })
        .collect::<Result<_, _>>()
        .map_err(|e| anyhow!(e))?;
    progress.finish_and_clear();
    if let (Some(shard), Some(path)) = (args.shard, &args.partial) {
        let partial = Partial {
            job: Job::Robust {
                base: serde_json::to_string(&config)?,
                controller: kind,
                uncertainty: serde_json::to_string(&uncertainty)?,
            },
            urdf: urdf_file(&config),
            shard,
            total: uncertainty.samples,
            results: runs
                .into_iter()
                .map(|run| {
                    (
                        run.index,
                        ItemResult::new(run.metrics, run.divergence, false),
                    )
                })
                .collect(),
        };
        return write_partial(path, &partial, &format!("plants of {}", kind.name()));
    }
    write_report(
        &config,
        &uncertainty,
        kind,
        &runs,
        args.json.as_deref(),
        started,
    )
}

/// Prints the whole run's report (a run's, or its merged shards'), and writes it as JSON.
pub fn write_report(
    config: &Config,
    uncertainty: &Uncertainty,
    kind: ControllerKind,
    runs: &[SampleRun],
    json: Option<&Path>,
    started: std::time::Instant,
) -> Result<()> {
    let report = robust::report(config, uncertainty, kind, runs);
    print_report(config, &report, started.elapsed().as_secs_f64());
    if let Some(path) = json {
        let document = serde_json::to_value(&report)?;
        write_file(path, |out| writeln!(out, "{document:#}"))?;
        println!("written to {}", path.display());
    }
    Ok(())
}

/// A merged run's samples: their values drawn again from the uncertainty.
pub fn write_merged(
    config: &Config,
    uncertainty: &Uncertainty,
    kind: ControllerKind,
    results: Vec<ItemResult>,
    json: Option<&Path>,
) -> Result<()> {
    let runs: Vec<SampleRun> = results
        .into_iter()
        .enumerate()
        .map(|(index, result)| SampleRun {
            index,
            values: uncertainty.sample(index),
            metrics: result.metrics.into_metrics(),
            divergence: result.divergence,
        })
        .collect();
    write_report(
        config,
        uncertainty,
        kind,
        &runs,
        json,
        std::time::Instant::now(),
    )
}

fn print_report(config: &Config, report: &RobustReport, seconds: f64) {
    let parameters: Vec<String> = report
        .uncertainty
        .parameters
        .iter()
        .map(|p| format!("{}={}", p.path, p.distribution))
        .collect();
    println!(
        "{} on {} over {} plants ({}; seed {}), {seconds:.1} s",
        report.controller.label(),
        config.shown_name(),
        report.samples,
        parameters.join(", "),
        report.seed
    );
    println!(
        "{:<28} {:>11} {:>11} {:>11} {:>11}  worst sample",
        "metric (worst joint)", "min", "p50", "p95", "max"
    );
    // In the metrics table's order, as `compare` prints them.
    for metric in metrics::METRICS {
        let Some(spread) = report.metrics.get(metric.key) else {
            continue;
        };
        let label = metric.row_label();
        let worst = report
            .worst
            .iter()
            .find(|w| w.metric == metric.key)
            .map_or(String::new(), |w| w.sample.to_string());
        println!(
            "{label:<28} {:>11} {:>11} {:>11} {:>11}  {worst}",
            significant(spread.min, 4),
            significant(spread.p50, 4),
            significant(spread.p95, 4),
            significant(spread.max, 4),
        );
    }
    if report.diverged.is_empty() {
        println!("no sample diverged");
    }
    for diverged in &report.diverged {
        println!(
            "sample {} ({:?}) diverged at t = {:.4} s: {}",
            diverged.sample, diverged.values, diverged.time, diverged.reason
        );
    }
}
