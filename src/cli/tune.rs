//! `fuzzyarm tune`: minimise a metric of one controller's run over chosen parameters
//! (Nelder-Mead), subject to limits; writes the start and the best with their metrics.

use super::common::{ScenarioController, write_file};
use anyhow::{Result, anyhow, bail};
use fuzzyarm::config::Config;
use fuzzyarm_tune::{
    Evaluation, Limit, Parameter, RobustObjective, Statistic, TuneSpec, Tuner, cost_metric,
};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioController,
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
    /// Points to evaluate at most (each a run per plant when robust).
    #[arg(long, default_value_t = 400)]
    evaluations: usize,
    /// Tune over uncertain plants: every point runs on the same plants.
    #[command(flatten)]
    plants: super::robust::UncertainArgs,
    /// Robust, the default (as in the app's Auto-tune): the plants start with the box's corners,
    /// each uniform field at its low or high end, a normal one at its mean (2^k plants for k
    /// uniform fields, counted in `--samples`), where an effect that grows with a field is at its
    /// worst; random plants fill the rest. More corners than `--samples` is refused with an
    /// error giving their count (no corner is dropped).
    #[arg(long, overrides_with = "no_corners")]
    corners: bool,
    /// Robust: random plants only, no corners (the fresh check's plants are random either way).
    #[arg(long, overrides_with = "corners")]
    no_corners: bool,
    /// Robust: the cost is this statistic of the plants' costs, `max` (the default), `p95` or
    /// `mean`.
    #[arg(long, value_parser = parse_statistic)]
    statistic: Option<Statistic>,
    /// `{"start": {cost, metrics, config}, "best": {...}, "at_edge", "evaluations", "seconds"}`,
    /// and when robust `"robust": {statistic, samples, seed, corners, corner_plants,
    /// uncertainty, "fresh": {samples, seed, start, best}}`. A best that fails the fresh check
    /// says so on the output's first line.
    #[arg(long)]
    json: PathBuf,
}

fn parse_statistic(text: &str) -> std::result::Result<Statistic, String> {
    text.parse()
}

pub fn run(args: &Args) -> Result<()> {
    let config = &args.scenario.load()?;
    let spec = spec(config, args)?;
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
    let at_edge = fuzzyarm_tune::at_edge(&spec, &best.values);
    // Checked before anything is printed: a best that fails it says so on the first line.
    let fresh = FreshCheck::run(config, &spec, start, &best)?;
    if let Some(failure) = fresh.as_ref().and_then(FreshCheck::failure) {
        println!("{failure}");
    }
    print_result(config, &spec, start, &best, finished.evaluations, seconds);
    if !at_edge.is_empty() {
        println!(
            "at the edge of its range: {} (a wider --range may find better)",
            at_edge.join(", ")
        );
    }
    let mut document = json!({
        "start": side(start),
        "best": side(&best),
        "at_edge": at_edge,
        "evaluations": finished.evaluations,
        "seconds": seconds,
    });
    if let (Some(robust), Some(fresh)) = (&spec.robust, &fresh) {
        fresh.print(&spec, robust);
        document["robust"] = json!({
            "statistic": robust.statistic,
            "samples": robust.uncertainty.samples,
            "seed": robust.uncertainty.seed,
            "corners": robust.corners,
            "corner_plants": corner_plants(robust),
            "uncertainty": robust.uncertainty,
            "fresh": fresh.json(),
        });
    }
    write_file(&args.json, |out| writeln!(out, "{document:#}"))?;
    Ok(())
}

/// How many of the plants tuned on are the box's corners (0 without them).
fn corner_plants(robust: &RobustObjective) -> usize {
    if robust.corners {
        robust.uncertainty.corners().len()
    } else {
        0
    }
}

fn side(evaluation: &Evaluation) -> serde_json::Value {
    json!({
        "cost": evaluation.cost,
        "feasible": evaluation.feasible,
        "violated": evaluation.violated,
        "robust": evaluation.robust,
        "metrics": evaluation.metrics,
        "config": evaluation.config,
    })
}

/// The start and the best on plants neither was tuned on (random ones of the next seed, four
/// times as many: [`RobustObjective::fresh`]).
struct FreshCheck {
    samples: usize,
    seed: u64,
    seconds: f64,
    start: Evaluation,
    best: Evaluation,
}

impl FreshCheck {
    /// None when the tuning is not robust.
    fn run(
        config: &Config,
        spec: &TuneSpec,
        start: &Evaluation,
        best: &Evaluation,
    ) -> Result<Option<Self>> {
        let (Some(fresh), Some(robust)) = (spec.fresh(), &spec.robust) else {
            return Ok(None);
        };
        let uncertainty = &robust.fresh().uncertainty;
        let started = std::time::Instant::now();
        let [start, best] =
            [start, best].map(|e| fuzzyarm_tune::evaluate(config, &fresh, &e.values));
        Ok(Some(Self {
            samples: uncertainty.samples,
            seed: uncertainty.seed,
            start: start.map_err(|e| anyhow!(e))?,
            best: best.map_err(|e| anyhow!(e))?,
            seconds: started.elapsed().as_secs_f64(),
        }))
    }

    /// The line that says the best failed on the fresh plants, and how; None if it held.
    fn failure(&self) -> Option<String> {
        (!self.best.feasible).then(|| {
            format!(
                "the fresh check failed: on {} fresh plants (seed {}) the best is infeasible, {}; \
                 its gains hold only on the plants they were tuned on",
                self.samples,
                self.seed,
                broken(&self.best)
            )
        })
    }

    fn print(&self, spec: &TuneSpec, robust: &RobustObjective) {
        println!(
            "checked on {} fresh plants (seed {}) in {:.1} s:",
            self.samples, self.seed, self.seconds
        );
        for (name, evaluation) in [("start", &self.start), ("best", &self.best)] {
            let spread = evaluation.robust.as_ref().and_then(|r| r.cost_spread);
            println!(
                "  {name:<5} {} of {} = {:.4e} (worst plant {}){}",
                robust.statistic,
                spec.cost.key,
                evaluation.cost,
                spread.map_or("-".to_string(), |s| format!("{:.4e}", s.max)),
                if evaluation.feasible {
                    ", every limit held on every plant".to_string()
                } else {
                    format!(", {}", broken(evaluation))
                }
            );
        }
    }

    fn json(&self) -> serde_json::Value {
        json!({
            "samples": self.samples,
            "seed": self.seed,
            "start": side(&self.start),
            "best": side(&self.best),
        })
    }
}

/// What an infeasible evaluation did: the limits it broke, else the divergence, else why its
/// cost is not finite.
fn broken(evaluation: &Evaluation) -> String {
    if !evaluation.violated.is_empty() {
        format!("breaking {}", evaluation.violated.join(", "))
    } else if let Some(divergence) = &evaluation.divergence {
        format!("diverging ({})", divergence.reason)
    } else {
        "without a finite cost on every plant".to_string()
    }
}

/// What to tune, from the arguments; each bad one named.
fn spec(config: &Config, args: &Args) -> Result<TuneSpec> {
    let controller = args.scenario.kind()?;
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
    let robust = super::robust::uncertainty_of(config, &args.plants, 16)?.map(|uncertainty| {
        RobustObjective {
            uncertainty,
            statistic: args.statistic.unwrap_or(Statistic::Max),
            corners: !args.no_corners,
        }
    });
    let plants = &args.plants;
    let robust_only = args.statistic.is_some()
        || args.corners
        || args.no_corners
        || plants.samples.is_some()
        || plants.seed.is_some();
    if robust.is_none() && robust_only {
        bail!(
            "--statistic, --corners, --no-corners, --samples and --seed tune over uncertain \
             plants: give --uncertain PATH=LOW..HIGH too"
        );
    }
    Ok(TuneSpec {
        controller,
        parameters,
        cost: cost_metric(&args.cost)?,
        limits,
        max_evaluations: args.evaluations,
        robust,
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
        "{} on {}: {}{} = {:.4e} at the start{}, {:.4e} at the best ({:.2}x lower), {} points in {seconds:.1} s",
        spec.controller.label(),
        config.shown_name(),
        spec.robust.as_ref().map_or(String::new(), |r| format!(
            "{} over {} plants{} of ",
            r.statistic,
            r.uncertainty.samples,
            match corner_plants(r) {
                0 => String::new(),
                1 => " (the plant at the means among them)".to_string(),
                n => format!(" (the box's {n} corners among them)"),
            }
        )),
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
