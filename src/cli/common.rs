//! What the subcommands share: where a scenario comes from, reading and writing files, the
//! runs of every controller, and how a run is printed.

use anyhow::{Context, Result, anyhow, bail};
use clap::Args;
use fuzzyarm::claims::{self, ClaimResult};
use fuzzyarm::config::Config;
use fuzzyarm::control::ControllerKind;
use fuzzyarm::presets;
use fuzzyarm::sim::{self, RunOutput};
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// Where a scenario comes from, and command-line overrides.
#[derive(Args)]
pub struct Scenario {
    /// A configuration file (JSON).
    #[arg(long, conflicts_with = "preset")]
    config: Option<std::path::PathBuf>,
    /// A shipped preset (see `fuzzyarm preset list`).
    #[arg(long)]
    preset: Option<String>,
    /// Override a field: `--set control.c=30 --set simulation.dt=5e-4`.
    #[arg(long = "set")]
    overrides: Vec<String>,
}

impl Scenario {
    pub fn load(&self) -> Result<Config> {
        let mut config = match (&self.config, &self.preset) {
            (Some(path), _) => read_config(path)?,
            (None, Some(name)) => presets::load(name)?,
            (None, None) => bail!("give --config FILE or --preset NAME"),
        };
        for assignment in &self.overrides {
            config = config
                .with_override(assignment)
                .map_err(|e| anyhow!("--set {assignment}: {e}"))?;
        }
        Ok(config)
    }
}

pub fn read_config(path: &Path) -> Result<Config> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Config::from_json(&text).map_err(|e| anyhow!("{}:\n{e}", path.display()))
}

pub fn controller_kind(name: &str) -> Result<ControllerKind> {
    ControllerKind::from_name(name).ok_or_else(|| {
        anyhow!("unknown controller '{name}'; use one of pd, smc, l2, proposed, conventional")
    })
}

pub fn write_file(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut out = std::io::BufWriter::new(file);
    write(&mut out)
        .and_then(|_| out.flush())
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Whether `config` is the shipped preset of the same name, unchanged.
pub fn is_unchanged_preset(config: &Config) -> bool {
    presets::load(&config.name).is_ok_and(|preset| preset == *config)
}

pub fn run_json(run: &RunOutput) -> serde_json::Value {
    json!({
        "controller": run.kind.name(),
        "metrics": run.metrics,
        "divergence": run.divergence,
        "stability": run.stability,
    })
}

pub fn print_run_notes(run: &RunOutput) {
    if let Some(warning) = &run.stability.warning {
        eprintln!("warning ({}): {warning}", run.kind);
    }
    if let Some(divergence) = &run.divergence {
        eprintln!(
            "{}: {divergence}; the figures cover the time before it",
            run.kind
        );
    }
}

/// Every controller on `config`, in parallel.
pub fn run_all(config: &Config) -> Result<Vec<RunOutput>> {
    Ok(ControllerKind::ALL
        .par_iter()
        .map(|&kind| sim::run(config, kind))
        .collect::<Result<_, _>>()?)
}

pub fn claims_for_runs(config: &Config, runs: &[RunOutput]) -> Vec<ClaimResult> {
    let measured: Vec<(ControllerKind, Option<&fuzzyarm::Metrics>)> = runs
        .iter()
        .map(|run| (run.kind, run.divergence.is_none().then_some(&run.metrics)))
        .collect();
    claims::evaluate(claims::claims_for(&config.name), &measured, &config.control)
}

/// The run's cost beside the metrics: simulated seconds per wall-clock second.
pub fn speed_text(run: &RunOutput) -> String {
    format!("{:.0}", run.metrics.sim_seconds_per_wall_second)
}
