//! `fuzzyarm compare`: every controller on one scenario, the metrics table, the L2 bounds and
//! the paper's claims beside them.

use super::common::{
    Scenario, claims_for_runs, is_unchanged_preset, print_path_warnings, print_run_notes, run_all,
    run_json, speed_text, write_file, write_runs_mcap,
};
use anyhow::Result;
use fuzzyarm::claims::{self, Verdict};
use fuzzyarm::config::Config;
use fuzzyarm::metrics::METRICS;
use fuzzyarm::sim::RunOutput;
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    #[arg(long)]
    json: Option<PathBuf>,
    /// Every run as MCAP, each under `/CONTROLLER/` (as `simulate --mcap`).
    #[arg(long)]
    mcap: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<()> {
    let config = args.scenario.load()?;
    let runs = run_all(&config)?;
    println!(
        "scenario: {}  ({})",
        config.shown_name(),
        config.description
    );
    println!(
        "dt = {} s, {:?} control, period {} s, horizon {} s; per-joint values as joint 1 / joint 2 / ...\n",
        config.simulation.dt,
        config.simulation.evaluation,
        config.simulation.control_period(),
        config.simulation.horizon
    );
    print_path_warnings(runs.first());
    for run in &runs {
        print_run_notes(run);
    }
    print_table(&runs);
    print_l2_bounds(&config, &runs);
    let results = claims_for_runs(&config, &runs);
    print_claims(&config, &results);
    if let Some(path) = &args.mcap {
        write_runs_mcap(path, &config, &runs.iter().collect::<Vec<_>>())?;
    }
    if let Some(path) = &args.json {
        let document = json!({
            "scenario": config.shown_name(),
            "runs": runs.iter().map(run_json).collect::<Vec<_>>(),
            "claims": results,
        });
        write_file(path, |out| writeln!(out, "{document:#}"))?;
    }
    Ok(())
}

/// One row per metric, one column per run; a diverged run says so in its first row.
fn print_table(runs: &[RunOutput]) {
    let width = 22;
    print!("{:32}", "");
    for run in runs {
        print!("{:>width$}", run.kind.name());
    }
    println!();
    for (index, metric) in METRICS.iter().enumerate() {
        print!("{:32}", metric.row_label());
        for run in runs {
            let mut text = metric.text(&run.metrics);
            if index == 0 && run.divergence.is_some() {
                text.push_str(" (diverged)");
            }
            print!("{text:>width$}");
        }
        println!();
    }
    print!("{:32}", "sim s / wall s");
    for run in runs {
        print!("{:>width$}", speed_text(run));
    }
    println!();
}

/// One line per law of Eq. 12: J_s(T) against the theorem's bound B(T), held or not held.
fn print_l2_bounds(config: &Config, runs: &[RunOutput]) {
    println!(
        "\nThe L2 bound of Eq. 12 (J_s = int_0^T |s|^2 dt <= B = lambda^2 int_0^T |d|^2 dt + s(0)' M0 s(0), \
         ideal weights W* = 0, W(0) = 0; lambda = {}; the proof covers the continuous-time law):",
        config.control.l2.lambda
    );
    for run in runs {
        let Some(bound) = run.metrics.l2_bound else {
            continue;
        };
        let stopped = if run.divergence.is_some() {
            " (diverged: up to the divergence)"
        } else {
            ""
        };
        println!("  {:13} {}{stopped}", run.kind.name(), bound.describe());
    }
}

fn print_claims(config: &Config, results: &[claims::ClaimResult]) {
    if results.is_empty() {
        println!("\nThe paper reports no figures for this scenario.");
        return;
    }
    println!(
        "\nThe paper's claims beside the measurement. Held: a figure or ratio read off the paper's plots (~x) within a factor {} of it either way; a bound of the paper's (<= x) as stated; 'ours' marks a threshold of ours where the paper gives no number; the observer's share (> 1: the observer helps, < 1: it costs) is no claim:",
        claims::SLACK
    );
    if !is_unchanged_preset(config) {
        println!(
            "(this configuration differs from the shipped preset; the paper's figures refer to the preset)"
        );
    }
    println!(
        "{:5} {:70} {:>12} {:>12}  verdict",
        "sec.", "claim", "expected", "measured"
    );
    for r in results {
        let measured = r.measured.map_or("-".to_string(), |m| format!("{m:.3e}"));
        println!(
            "{:5} {:70} {:>12} {:>12}  {}",
            r.section, r.claim, r.expected, measured, r.verdict
        );
    }
    for baselines in claims::assumed_baselines(results) {
        let gains = claims::baselines_text(baselines);
        println!("Comparisons with a baseline assume {gains}.");
    }
    let claims = results
        .iter()
        .filter(|r| r.verdict != Verdict::Reference)
        .count();
    let held = results
        .iter()
        .filter(|r| r.verdict == Verdict::Held)
        .count();
    println!(
        "\n{held} of {claims} claims held under the consistent model (docs/model.md); the others differ from the paper as measured here."
    );
}
