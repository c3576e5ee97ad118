//! What the subcommands share: where a scenario comes from, reading and writing files, the
//! runs of every controller, and how a run is printed.

use anyhow::{Context, Result, anyhow, bail};
use clap::Args;
use fuzzyarm::claims::{self, ClaimResult};
use fuzzyarm::config::Config;
use fuzzyarm::control::{ControllerKind, ScriptedLawParameters};
use fuzzyarm::script::{Entry, Script, ScriptError};
use fuzzyarm::sim::{self, RunOutput};
use fuzzyarm::{defaults, presets};
use fuzzyarm_tune::shard::Partial;
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Where a scenario comes from, and command-line overrides.
#[derive(Args)]
pub struct Scenario {
    /// A configuration file (JSON).
    #[arg(long, conflicts_with_all = ["preset", "urdf"])]
    config: Option<std::path::PathBuf>,
    /// A shipped preset (see `fuzzyarm preset list`).
    #[arg(long, conflicts_with = "urdf")]
    preset: Option<String>,
    #[command(flatten)]
    robot: UrdfSource,
    /// Override a field: `--set control.c=30 --set simulation.dt=5e-4`.
    #[arg(long = "set")]
    overrides: Vec<String>,
    /// A control law in Rhai (`fn control(x)`): run as the controller `script`, first.
    #[arg(long)]
    law: Option<PathBuf>,
    /// With `--law`: run the per-joint observer beside it, its estimate in `x.dhat`.
    #[arg(long, requires = "law")]
    law_observer: bool,
}

/// A scenario and the one controller run on it: `sweep`, `tune` and `robust`.
#[derive(Args)]
pub struct ScenarioController {
    #[command(flatten)]
    scenario: Scenario,
    #[arg(long)]
    controller: String,
}

impl ScenarioController {
    pub fn load(&self) -> Result<Config> {
        self.scenario.load()
    }

    pub fn kind(&self) -> Result<ControllerKind> {
        controller_kind(&self.controller)
    }
}

/// A scenario and where to write what is drawn of it: `figures` and `report`.
#[derive(Args)]
pub struct ScenarioOut {
    #[command(flatten)]
    pub scenario: Scenario,
    /// `figures`: the directory to write into (created if missing); `report`: the HTML file.
    #[arg(long)]
    pub out: PathBuf,
}

/// A URDF file, and the joints to hold: a new configuration with defaults argued from the arm.
#[derive(Args)]
pub struct UrdfSource {
    /// A URDF file: a serial arm in 3-D with default gains and reference (`fuzzyarm preset urdf --urdf FILE`
    /// prints them).
    #[arg(long)]
    pub urdf: Option<std::path::PathBuf>,
    /// Hold a URDF joint at a value, rad or m: `--locked panda_finger_joint1=0.02`.
    #[arg(long = "locked", requires = "urdf", value_parser = parse_locked)]
    pub locked: Vec<(String, f64)>,
}

fn parse_locked(text: &str) -> std::result::Result<(String, f64), String> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("expected NAME=VALUE, got '{text}'"))?;
    let value: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("'{value}' is not a number (the value to hold joint '{name}' at)"))?;
    if !value.is_finite() {
        return Err(format!("the value of '{name}' must be finite"));
    }
    Ok((name.trim().to_string(), value))
}

impl UrdfSource {
    /// The default configuration for the URDF, read and registered under its file name (so
    /// the configuration names the file rather than holding its text).
    pub fn load(&self) -> Result<Option<Config>> {
        let Some(path) = &self.urdf else {
            return Ok(None);
        };
        let (name, text) = register_urdf(path)?;
        let stem = path
            .file_stem()
            .map_or("urdf".into(), |s| s.to_string_lossy().into_owned());
        // The user's locks, then the joints a dropped file would have locked besides them.
        let given = self.locked.iter().cloned().collect();
        let (config, locked) = defaults::for_urdf_document(&stem, &text, name, &given)
            .map_err(|e| anyhow!("{}:\n{e}", path.display()))?;
        let automatic: Vec<String> = (locked.keys())
            .filter(|name| !given.contains_key(*name))
            .map(|name| format!("{name}={}", locked[name]))
            .collect();
        if !automatic.is_empty() {
            eprintln!(
                "{}: locked {} (as a dropped file would be; --locked NAME=VALUE holds a joint elsewhere)",
                path.display(),
                automatic.join(", ")
            );
        }
        Ok(Some(config))
    }
}

/// Reads a URDF file and registers its text under the name a configuration gives it; returns
/// the name and the text.
fn register_urdf(path: &Path) -> Result<(String, String)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let name = path.to_string_lossy().into_owned();
    fuzzyarm::robots::register(&name, text.clone());
    Ok((name, text))
}

impl Scenario {
    pub fn load(&self) -> Result<Config> {
        let mut config = match (&self.config, &self.preset, self.robot.load()?) {
            (_, _, Some(config)) => config,
            (Some(path), _, None) => read_config(path)?,
            (None, Some(name), None) => presets::load(name)?,
            (None, None, None) => bail!("give --config FILE, --preset NAME or --urdf FILE"),
        };
        for assignment in &self.overrides {
            config = config
                .with_override(assignment)
                .map_err(|e| anyhow!("--set {assignment}: {e}"))?;
        }
        if let Some(path) = &self.law {
            let source = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            if let Err(error) = Script::compile(&source, Entry::Control) {
                bail!("{}", script_error_line(path, &error));
            }
            config.control.script = Some(ScriptedLawParameters {
                source,
                observer: self.law_observer,
            });
            config
                .controllers
                .retain(|kind| *kind != ControllerKind::Script);
            config.controllers.insert(0, ControllerKind::Script);
        }
        Ok(config)
    }
}

/// A script's fault as compilers print theirs: `FILE:LINE:COLUMN: message`.
pub fn script_error_line(path: &Path, error: &ScriptError) -> String {
    let place = match (error.line, error.column) {
        (Some(line), Some(column)) => format!(":{line}:{column}"),
        (Some(line), None) => format!(":{line}"),
        _ => String::new(),
    };
    format!("{}{place}: {}", path.display(), error.message)
}

/// Reads a configuration; a URDF it names by a file name that is not shipped is read beside it.
pub fn read_config(path: &Path) -> Result<Config> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let urdf = serde_json::from_str::<serde_json::Value>(&text)
        .ok()
        .and_then(|document| document["arm"]["urdf"].as_str().map(str::to_string));
    if let Some(name) = urdf
        && !fuzzyarm::robots::is_inline(&name)
        && fuzzyarm::robots::text(&name).is_none()
    {
        // Beside the configuration, else as written (relative to the working directory, as
        // `preset urdf --urdf FILE` writes it).
        let beside = path.parent().unwrap_or(Path::new(".")).join(&name);
        if let Some(urdf_text) = [beside, Path::new(&name).to_path_buf()]
            .iter()
            .find_map(|candidate| std::fs::read_to_string(candidate).ok())
        {
            fuzzyarm::robots::register(&name, urdf_text);
        }
    }
    Config::from_json(&text).map_err(|e| anyhow!("{}:\n{e}", path.display()))
}

/// One row of `preset list` and `lesson list`: a shipped name, its column as wide in both, and
/// its one line.
pub fn print_listed(name: &str, line: &str) {
    println!("{name:16} {line}");
}

pub fn controller_kind(name: &str) -> Result<ControllerKind> {
    ControllerKind::from_name(name).ok_or_else(|| {
        anyhow!(
            "unknown controller '{name}'; use one of pd, smc, l2, proposed, conventional, script"
        )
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

/// The URDF file `config` names, with its text, for a partial result: a merge on another
/// machine reads it from there.
pub fn urdf_file(config: &Config) -> Option<(String, String)> {
    let name = config.arm.urdf.as_ref()?;
    if fuzzyarm::robots::is_inline(name) {
        return None;
    }
    Some((name.clone(), fuzzyarm::robots::text(name)?))
}

/// Writes a shard's partial results and says so: "shard 1/4: 100 runs of proposed ...".
pub fn write_partial(path: &Path, partial: &Partial, what: &str) -> Result<()> {
    write_file(path, |out| out.write_all(&partial.encode()))?;
    println!(
        "shard {}: {} {what} written to {}",
        partial.shard,
        partial.results.len(),
        path.display()
    );
    Ok(())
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
        "limit_warnings": run.limit_warnings,
        "path_warnings": run.path_warnings,
    })
}

/// What resolving the tool path warned of, once for all the runs (every run resolves it alike).
pub fn print_path_warnings(run: Option<&RunOutput>) {
    for warning in run.map_or(&[][..], |run| &run.path_warnings) {
        eprintln!("warning (path): {warning}");
    }
}

pub fn print_run_notes(run: &RunOutput) {
    if let Some(warning) = &run.stability.warning {
        eprintln!("warning ({}): {warning}", run.kind);
    }
    for warning in &run.limit_warnings {
        eprintln!("warning ({}): {warning}", run.kind);
    }
    if let Some(divergence) = &run.divergence {
        eprintln!(
            "{}: {divergence}; the figures cover the time before it",
            run.kind
        );
    }
}

/// Every controller on `config`, in parallel (the script's where it has one); the
/// conventional observer only where its `m^(2n)` rules fit the limit (else it says why on
/// stderr).
pub fn run_all(config: &Config) -> Result<Vec<RunOutput>> {
    let mut check = fuzzyarm::check::Checker::at("control.observer");
    config
        .control
        .observer
        .check_conventional_rules(config.dof(), &mut check);
    let refused = check.finish().err();
    if let Some(errors) = &refused {
        for error in errors {
            eprintln!("conventional: not run: {error}");
        }
    }
    let scripted = config.control.script.is_some();
    let kinds: Vec<ControllerKind> = ControllerKind::EVERY
        .into_iter()
        .filter(|kind| *kind != ControllerKind::Conventional || refused.is_none())
        .filter(|kind| *kind != ControllerKind::Script || scripted)
        .collect();
    Ok(kinds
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

/// Writes `runs` of `config` as MCAP (`log::write_mcap`): each run's joint states and signals
/// under `/CONTROLLER/`, the configuration as metadata.
pub fn write_runs_mcap(
    path: &Path,
    config: &Config,
    runs: &[&fuzzyarm::sim::RunOutput],
) -> Result<()> {
    let joints = config.arm.model()?.joint_names();
    let runs: Vec<fuzzyarm::log::McapRun<'_>> = (runs.iter())
        .map(|run| fuzzyarm::log::McapRun {
            topic: run.kind.name(),
            recorder: &run.recorder,
        })
        .collect();
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    fuzzyarm::log::write_mcap(
        std::io::BufWriter::new(file),
        &runs,
        &joints,
        &config.to_json(),
    )
    .with_context(|| format!("cannot write {}", path.display()))
}
