//! `fuzzyarm log import FILE`: a log a real arm recorded, read and checked;
//! `fuzzyarm log fit FILE`: its friction fitted against a configuration's nominal arm;
//! `fuzzyarm log record`: a run logged as a real arm's sensors would have.

use super::common::{Scenario, controller_kind, write_file};
use anyhow::{Context, Result, anyhow};
use clap::Subcommand;
use fuzzyarm::format::with_error;
use fuzzyarm::log::{FitOptions, FrictionFit, JointLog, ResidualOptions, SensorNoise};
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum Action {
    /// Read and check a recorded log: a plain CSV (t, q1..qn, optional dq1..dqn, tau1..taun),
    /// UR's RTDE recording (timestamp, actual_q_*, actual_qd_*, target_moment_*), or an MCAP
    /// file's sensor_msgs/JointState (ROS 2 CDR, uncompressed chunks). Prints its
    /// joints, samples, rate and span; a bad log names its line and column and exits 2.
    Import {
        file: PathBuf,
        /// Print the summary as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Fit each joint's friction (Coulomb, viscous, offset, with standard errors) and the tip's
    /// payload to the log's residual tau - (M0 q'' + C0 q' + G0) on the configuration's arm.
    /// The joints are matched by name, or by order when the log names none of the arm's.
    Fit(FitArgs),
    /// Run one controller and log it as a real arm's sensors would: positions rounded to an
    /// encoder's step, velocities differenced from them, torques with white noise. Writes a
    /// plain CSV (t, q1.., dq1.., tau1..) that `log import` and `log fit` read.
    Record(RecordArgs),
}

#[derive(clap::Args)]
pub struct FitArgs {
    file: PathBuf,
    #[command(flatten)]
    scenario: Scenario,
    /// Write the fit as JSON: {"joints": [{"name", "coulomb", "viscous", "offset",
    /// "coulomb_se", ...}], "payload": {"mass", "mass_se"}}.
    #[arg(long)]
    json: Option<PathBuf>,
    /// The smoothing's half window, s: q' and q'' are a local quadratic's over it.
    #[arg(long, default_value_t = ResidualOptions::DEFAULT_HALF_WINDOW)]
    half_window: f64,
    /// Leave out samples slower than this, rad/s (m/s), and those within the window of one.
    #[arg(long, default_value_t = fuzzyarm::log::DEFAULT_MIN_SPEED)]
    min_speed: f64,
    /// Fit friction alone, without a payload at the tip.
    #[arg(long)]
    no_payload: bool,
    /// Write the configuration with the plant the log describes: the fitted friction per
    /// joint and the payload, on its nominal arm.
    #[arg(long)]
    use_as_plant: Option<PathBuf>,
}

#[derive(clap::Args)]
pub struct RecordArgs {
    #[command(flatten)]
    scenario: Scenario,
    /// pd, smc, l2, proposed, conventional or script (default: the config's first).
    #[arg(long)]
    controller: Option<String>,
    #[arg(long)]
    out: PathBuf,
    /// The encoder's bits per turn (0: exact positions).
    #[arg(long, default_value_t = SensorNoise::TYPICAL.encoder_bits)]
    encoder_bits: u32,
    /// The torque noise's standard deviation, N m.
    #[arg(long, default_value_t = SensorNoise::TYPICAL.torque)]
    torque_noise: f64,
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

fn read_log(file: &Path) -> Result<JointLog> {
    let bytes = std::fs::read(file).with_context(|| format!("cannot read {}", file.display()))?;
    fuzzyarm::log::read_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", file.display()))
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::Import { file, json } => {
            let summary = read_log(&file)?.summary();
            if json {
                println!("{}", serde_json::to_string_pretty(&summary)?);
            } else {
                println!("{}: {summary}", file.display());
                if !summary.ignored.is_empty() {
                    println!("  ignored columns: {}", summary.ignored.join(", "));
                }
            }
        }
        Action::Fit(args) => fit(args)?,
        Action::Record(args) => record(args)?,
    }
    Ok(())
}

/// `log fit`: the residual, the friction fitted to it, and the plant it describes.
fn fit(args: FitArgs) -> Result<()> {
    let FitArgs {
        file,
        scenario,
        json,
        half_window,
        min_speed,
        no_payload,
        use_as_plant,
    } = args;
    let positive = |value: f64, name: &str, most: f64| {
        if value.is_finite() && value > 0.0 && value <= most {
            Ok(())
        } else {
            Err(anyhow!("--{name} {value}: give a number in (0, {most}]"))
        }
    };
    positive(half_window, "half-window", 10.0)?;
    positive(min_speed, "min-speed", 100.0)?;
    let log = read_log(&file)?;
    let config = scenario.load()?;
    let model = config.arm.model()?;
    let options = ResidualOptions { half_window };
    let at = |e: fuzzyarm::log::LogError| anyhow!("{}: {e}", file.display());
    let residual = fuzzyarm::log::residual(&model, &log, options).map_err(at)?;
    let fit_options = FitOptions {
        min_speed,
        payload: !no_payload,
    };
    let fit = fuzzyarm::log::fit_friction(&residual, fit_options).map_err(at)?;
    let pairing = if residual.matched.by_name {
        "by name"
    } else {
        "by order"
    };
    println!(
        "{}: {}, joints matched {pairing}",
        file.display(),
        log.summary()
    );
    print_fit(&fit);
    if let Some(path) = json {
        write_file(&path, |out| {
            serde_json::to_writer_pretty(&mut *out, &fit)?;
            writeln!(out)
        })?;
    }
    if let Some(path) = use_as_plant {
        let (plant, notes) = fit.plant(&config.plant);
        for note in notes {
            println!("note: {note}");
        }
        let config = fuzzyarm::config::Config { plant, ..config };
        config.validate()?;
        write_file(&path, |out| out.write_all(config.to_json().as_bytes()))?;
    }
    Ok(())
}

/// `log record`: one run, logged with a real arm's sensor noise.
fn record(args: RecordArgs) -> Result<()> {
    let RecordArgs {
        scenario,
        controller,
        out,
        encoder_bits,
        torque_noise,
        seed,
    } = args;
    if !(torque_noise.is_finite() && (0.0..=1e3).contains(&torque_noise)) {
        return Err(anyhow!(
            "--torque-noise {torque_noise}: give N m in [0, 1000]"
        ));
    }
    if encoder_bits > 40 {
        return Err(anyhow!("--encoder-bits {encoder_bits}: give at most 40"));
    }
    let config = scenario.load()?;
    let kind = match &controller {
        Some(name) => controller_kind(name)?,
        None => config.controllers[0],
    };
    let run = fuzzyarm::sim::run(&config, kind)?;
    if let Some(divergence) = &run.divergence {
        return Err(anyhow!("the run {divergence}"));
    }
    let names = config.arm.model()?.joint_names();
    let noise = SensorNoise {
        encoder_bits,
        torque: torque_noise,
    };
    let log = JointLog::recorded(&run.recorder, &names, noise, seed);
    write_file(&out, |file| log.write_csv(file))?;
    println!("{}: {}", out.display(), log.summary());
    Ok(())
}

/// The fit as a table: each joint's three terms with their standard errors and units.
fn print_fit(fit: &FrictionFit) {
    println!(
        "{:<22} {:>22} {:>22} {:>22} {:>8} {:>10}",
        "joint", "Coulomb", "viscous", "offset", "samples", "rms left"
    );
    for joint in &fit.joints {
        let [coulomb, viscous, offset, samples, left] = joint.cells();
        println!(
            "{:<22} {coulomb:>22} {viscous:>22} {offset:>22} {samples:>8} {left:>10}",
            joint.name
        );
    }
    if let Some(payload) = &fit.payload {
        let mass = with_error(payload.mass, payload.mass_se);
        println!("payload at the tip: {mass} kg");
    }
}
