//! `fuzzyarm figures`: the paper's figure set of a scenario as SVG and PNG.

pub use super::common::ScenarioOut as Args;
use super::common::run_all;
use anyhow::{Context, Result};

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
