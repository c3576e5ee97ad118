//! `fuzzyarm figures`: the paper's figure set of a scenario as SVG and PNG.

use super::common::{Scenario, run_all};
use anyhow::{Context, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    /// The directory to write into (created if missing).
    #[arg(long)]
    out: PathBuf,
}

pub fn run(args: &Args) -> Result<()> {
    let config = args.scenario.load()?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let runs = run_all(&config)?;
    for figure in crate::figures::paper_figures(&config, &runs) {
        let [svg, png] = crate::figures::write_figure(&args.out, &figure)?;
        println!("{}  {}  {}", figure.name, svg.display(), png.display());
    }
    Ok(())
}
