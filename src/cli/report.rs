//! `fuzzyarm report`: one self-contained HTML page for a handout (`crate::report` writes it).

pub use super::common::ScenarioOut as Args;
use super::common::{claims_for_runs, is_unchanged_preset, run_all, write_file};
use anyhow::Result;

pub fn run(args: &Args) -> Result<()> {
    let config = args.scenario.load()?;
    let runs = run_all(&config)?;
    let claims = claims_for_runs(&config, &runs);
    let figures = crate::figures::paper_figures(&config, &runs);
    let page = crate::report::page(&crate::report::Report {
        config: &config,
        runs: &runs,
        claims: &claims,
        unchanged_preset: is_unchanged_preset(&config),
        figures: &figures,
    })?;
    write_file(&args.out, |file| file.write_all(page.as_bytes()))?;
    println!("{} written ({} bytes)", args.out.display(), page.len());
    Ok(())
}
