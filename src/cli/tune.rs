//! `fuzzyarm tune`: minimise a metric of one controller's run over chosen parameters
//! (Nelder-Mead), subject to limits; writes the start and the best with their metrics.

use super::common::{Scenario, controller_kind, write_file};
use anyhow::{Result, anyhow, bail};
use fuzzyarm::config::Config;
use fuzzyarm_tune::{Evaluation, Limit, Parameter, TuneSpec, Tuner, cost_metric};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    #[arg(long)]
    controller: String,
    /// Configuration paths, comma-separated, e.g. `control.c,control.observer.beta`.
    #[arg(long, value_delimiter = ',', required = true)]
    params: Vec<String>,
    /// A metric of `simulate --json` where lower is better; the cost is its worst joint's value.
    #[arg(long)]
    cost: String,
    /// A limit holding for every joint, e.g. `peak_abs_tau<=850`; repeat for more.
    #[arg(long = "limit")]
    limits: Vec<String>,
    /// A parameter's search range, `control.c=5..200`, instead of its default.
    #[arg(long = "range")]
    ranges: Vec<String>,
    /// Runs to spend at most.
    #[arg(long, default_value_t = 400)]
    evaluations: usize,
    /// `{"start": {cost, metrics, config}, "best": {...}, "evaluations", "seconds"}`.
    #[arg(long)]
    json: PathBuf,
}

pub fn run(args: &Args) -> Result<()> {
    let config = &args.scenario.load()?;
    let spec = spec(args)?;
    let started = std::time::Instant::now();
    let mut tuner = Tuner::new(config, spec.clone())?;
    let style =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, best {msg}, {elapsed} elapsed")?;
    let progress = ProgressBar::new(spec.max_evaluations as u64).with_style(style);
    let finished = tuner.run(|p| {
        progress.set_position(p.evaluations as u64);
        progress.set_message(format!("{:.4e}", p.best_cost));
        true
    });
    progress.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let start = tuner.start();
    let Some(best) = tuner.best() else {
        bail!(
            "no run of {} evaluations met the limits ({}); the start broke {}",
            finished.evaluations,
            spec.limits
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", "),
            start.violated.join(", ")
        );
    };
    let side = |evaluation: &Evaluation| {
        json!({
            "cost": evaluation.cost,
            "metrics": evaluation.metrics,
            "config": evaluation.config,
        })
    };
    let document = json!({
        "start": side(start),
        "best": side(&best),
        "evaluations": finished.evaluations,
        "seconds": seconds,
    });
    write_file(&args.json, |out| writeln!(out, "{document:#}"))?;
    print_result(config, &spec, start, &best, finished.evaluations, seconds);
    Ok(())
}

/// What to tune, from the arguments; each bad one named.
fn spec(args: &Args) -> Result<TuneSpec> {
    let controller = controller_kind(&args.controller)?;
    let mut ranges = std::collections::HashMap::new();
    for range in &args.ranges {
        let (path, text) = range
            .split_once('=')
            .ok_or_else(|| anyhow!("--range {range}: expected field=low..high"))?;
        if !args.params.iter().any(|p| p == path.trim()) {
            bail!("--range {range}: {} is not among --params", path.trim());
        }
        ranges.insert(path.trim().to_string(), text.trim().to_string());
    }
    let parameters = args
        .params
        .iter()
        .map(|path| Parameter::new(path.trim(), ranges.get(path.trim()).map(String::as_str)))
        .collect::<Result<Vec<_>, _>>()?;
    let limits = args
        .limits
        .iter()
        .map(|text| text.parse::<Limit>())
        .collect::<Result<Vec<_>, _>>()?;
    if args.evaluations == 0 {
        bail!("--evaluations must be at least 1");
    }
    Ok(TuneSpec {
        controller,
        parameters,
        cost: cost_metric(&args.cost)?,
        limits,
        max_evaluations: args.evaluations,
    })
}

/// The result in words: the cost at the start and at the best, and each parameter's move.
fn print_result(
    config: &Config,
    spec: &TuneSpec,
    start: &Evaluation,
    best: &Evaluation,
    evaluations: usize,
    seconds: f64,
) {
    println!(
        "{} on {}: {} = {:.4e} at the start{}, {:.4e} at the best ({:.2}x lower), {} runs in {seconds:.1} s",
        spec.controller.label(),
        config.shown_name(),
        spec.cost.key,
        start.cost,
        if start.feasible {
            String::new()
        } else {
            format!(" (breaking {})", start.violated.join(", "))
        },
        best.cost,
        start.cost / best.cost,
        evaluations,
    );
    for ((parameter, from), to) in spec.parameters.iter().zip(&start.values).zip(&best.values) {
        println!(
            "  {:<28} {from:>12.6e} -> {to:>12.6e}   (searched {}..{}{})",
            parameter.path,
            parameter.low,
            parameter.high,
            if parameter.log { ", log" } else { "" }
        );
    }
}
