//! `fuzzyarm simulate`: one controller's run, its signals as CSV and its metrics as JSON.

use super::common::{
    Scenario, controller_kind, print_path_warnings, print_run_notes, run_json, write_file,
    write_runs_mcap,
};
use anyhow::{Result, bail};
use fuzzyarm::metrics::METRICS;
use fuzzyarm::sim;
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    /// pd, smc, l2, proposed, conventional or script (default: the first of the config's
    /// controllers; with `--law`, the script).
    #[arg(long)]
    controller: Option<String>,
    /// Recorded signals, one column per signal and joint.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Metrics, with the same keys as `compare`.
    #[arg(long)]
    json: Option<PathBuf>,
    /// The run as MCAP (Foxglove, PlotJuggler, ros2 bag): `/CONTROLLER/joint_states` as
    /// sensor_msgs/JointState and `/CONTROLLER/signals`, the configuration as metadata.
    #[arg(long)]
    mcap: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<()> {
    let config = args.scenario.load()?;
    let kind = match &args.controller {
        Some(name) => controller_kind(name)?,
        None => config.controllers[0],
    };
    let run = sim::run(&config, kind)?;
    print_path_warnings(Some(&run));
    print_run_notes(&run);
    let m = &run.metrics;
    println!(
        "{} on {}: {:.3} s simulated, {:.0}x real time; per joint, joint 1 first",
        kind.label(),
        config.shown_name(),
        m.simulated_seconds,
        m.sim_seconds_per_wall_second
    );
    for metric in METRICS {
        println!("  {:34} {}", metric.row_label(), metric.text(m));
    }
    if let Some(path) = &args.csv {
        write_file(path, |out| run.recorder.write_csv(out))?;
    }
    if let Some(path) = &args.mcap {
        write_runs_mcap(path, &config, &[&run])?;
    }
    if let Some(path) = &args.json {
        let document = json!({"scenario": config.shown_name(), "runs": [run_json(&run)]});
        write_file(path, |out| writeln!(out, "{document:#}"))?;
    }
    if run.divergence.is_some() {
        bail!("the run diverged (see above)");
    }
    Ok(())
}
