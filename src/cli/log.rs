//! `fuzzyarm log import FILE`: a log a real arm recorded, read and checked.

use anyhow::{Context, Result, anyhow};
use clap::Subcommand;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum Action {
    /// Read and check a recorded log: a plain CSV (t, q1..qn, optional dq1..dqn, tau1..taun)
    /// or UR's RTDE recording (timestamp, actual_q_*, actual_qd_*, target_moment_*). Prints its
    /// joints, samples, rate and span; a bad log names its line and column and exits 2.
    Import {
        file: PathBuf,
        /// Print the summary as JSON.
        #[arg(long)]
        json: bool,
    },
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::Import { file, json } => {
            let text = std::fs::read_to_string(&file)
                .with_context(|| format!("cannot read {}", file.display()))?;
            let log = fuzzyarm::log::read(&text).map_err(|e| anyhow!("{}: {e}", file.display()))?;
            let summary = log.summary();
            if json {
                println!("{}", serde_json::to_string_pretty(&summary)?);
            } else {
                println!("{}: {summary}", file.display());
                if !summary.ignored.is_empty() {
                    println!("  ignored columns: {}", summary.ignored.join(", "));
                }
            }
        }
    }
    Ok(())
}
