//! `fuzzyarm merge`: joins the partial results of a sharded `sweep` or `robust` into the
//! outputs the unsharded run writes, to the byte.

use super::{robust, sweep};
use anyhow::{Context, Result, anyhow, bail};
use fuzzyarm::config::Config;
use fuzzyarm_tune::shard::{self, Job, Partial};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Every shard's `--partial` file, in any order.
    #[arg(required = true)]
    partials: Vec<PathBuf>,
    /// A sweep's outputs, as `fuzzyarm sweep` takes them.
    #[command(flatten)]
    sweep: sweep::Output,
    /// A robust run's report, as `fuzzyarm robust --json` writes it.
    #[arg(long)]
    json: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<()> {
    let partials = args
        .partials
        .iter()
        .map(|path| {
            let bytes =
                std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
            let file = path.display().to_string();
            let partial = Partial::decode(&bytes, &file)?;
            // The URDF the configuration names, as the shard read it.
            if let Some((name, text)) = &partial.urdf {
                fuzzyarm::robots::register(name, text.clone());
            }
            Ok((file, partial))
        })
        .collect::<Result<Vec<_>>>()?;
    let (job, results) = shard::merge(partials)?;
    let base = |document: &str| {
        Config::from_json(document).map_err(|e| anyhow!("the partials' configuration: {e}"))
    };
    match job {
        Job::Sweep {
            base: document,
            controller,
            axes,
        } => {
            if args.json.is_some() {
                bail!("--json is a robust run's output; a sweep's are --csv and --png");
            }
            if args.sweep.csv.is_none() && args.sweep.png.is_none() {
                bail!("give --csv OUT (and --png MAP.png) for the sweep's outputs");
            }
            sweep::write_merged(&base(&document)?, controller, &axes, results, &args.sweep)
        }
        Job::Robust {
            base: document,
            controller,
            uncertainty,
        } => {
            if args.sweep.csv.is_some() || args.sweep.png.is_some() {
                bail!("--csv and --png are a sweep's outputs; a robust run's is --json");
            }
            let config = base(&document)?;
            let uncertainty = serde_json::from_str(&uncertainty)
                .map_err(|e| anyhow!("the partials' uncertainty: {e}"))?;
            robust::write_merged(
                &config,
                &uncertainty,
                controller,
                results,
                args.json.as_deref(),
            )
        }
    }
}
