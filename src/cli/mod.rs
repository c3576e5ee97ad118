//! The command-line front end: one file per subcommand, each thin over the core and the tuner.
//! Parse, call the library, print.

mod common;
mod compare;
mod dynamics;
mod figures;
mod law;
mod lesson;
mod log;
mod merge;
mod parameters;
mod preset;
mod report;
mod robust;
mod schema;
mod scorm;
mod simulate;
mod sweep;
mod tune;
mod validate;
mod video;

use anyhow::Result;
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "fuzzyarm",
    version,
    about = "Robust tracking control of multi-joint arms with an adaptive fuzzy disturbance observer",
    long_about = "Without a subcommand the interactive app opens; with one, fuzzyarm is this batch CLI."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand)]
pub enum Command {
    /// Run one controller and write its signals (CSV) and metrics (JSON).
    Simulate(simulate::Args),
    /// Run every controller on one scenario; print metrics and the paper's claims beside them.
    Compare(compare::Args),
    /// Print M(q), C(q, q') and G(q) of a preset's arm at one state.
    Dynamics(dynamics::Args),
    /// List or show the shipped presets.
    Preset {
        #[command(subcommand)]
        action: preset::Action,
    },
    /// Check a control law written in Rhai, or print a template to start one from.
    Law {
        #[command(subcommand)]
        action: law::Action,
    },
    /// List, show or check lessons, or print their JSON Schema.
    Lesson {
        #[command(subcommand)]
        action: lesson::Action,
    },
    /// Read and check a log a real arm recorded (a plain CSV, or UR's RTDE recording).
    Log {
        #[command(subcommand)]
        action: log::Action,
    },
    /// Print the configuration's JSON Schema.
    Schema,
    /// Check a configuration file; prints every problem with its field path.
    Validate(validate::Args),
    /// Run one controller over a grid of parameter values, in parallel, into a CSV.
    Sweep(sweep::Args),
    /// Write a scenario's figures as SVG and PNG, one per plot of the app: position and velocity
    /// error, torque, the observers' estimate against the disturbance, the L2 bound, and more.
    Figures(figures::Args),
    /// Write one self-contained HTML page for a handout: the figures, the metrics table and the
    /// paper's claims with their verdicts.
    Report(report::Args),
    /// Minimise a metric of one controller's run over chosen parameters (Nelder-Mead), subject
    /// to limits; writes the start and the best configuration with their metrics.
    Tune(tune::Args),
    /// Run one controller on every sampled plant of an uncertainty (Monte-Carlo), in parallel;
    /// prints each metric's spread and writes the worst samples as configurations.
    Robust(robust::Args),
    /// Join the `--partial` files of a sharded `sweep` or `robust` into the outputs of the
    /// unsharded run.
    Merge(merge::Args),
    /// The fields `tune` and `sweep` know a default range of, as a Markdown table.
    Parameters,
    /// Write a lesson as a SCORM 1.2 package for an LMS: the page, a launcher that records the
    /// score and `passed` once the lesson's goals are met, and `imsmanifest.xml`.
    Scorm(scorm::Args),
    /// Record a run as an animated GIF, frame-exact (frame k at t0 + k / fps), drawn offscreen
    /// by the app's own views: the arm and the plots named.
    Video(video::Args),
}

/// Runs a CLI command.
pub fn run(command: Command) -> Result<()> {
    match command {
        Command::Simulate(args) => simulate::run(&args),
        Command::Compare(args) => compare::run(&args),
        Command::Dynamics(args) => dynamics::run(&args),
        Command::Preset { action } => preset::run(action),
        Command::Law { action } => law::run(action),
        Command::Lesson { action } => lesson::run(action),
        Command::Log { action } => log::run(action),
        Command::Schema => schema::run(),
        Command::Validate(args) => validate::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::Figures(args) => figures::run(&args),
        Command::Report(args) => report::run(&args),
        Command::Tune(args) => tune::run(&args),
        Command::Robust(args) => robust::run(&args),
        Command::Merge(args) => merge::run(&args),
        Command::Parameters => parameters::run(),
        Command::Scorm(args) => scorm::run(&args),
        Command::Video(args) => video::run(&args),
    }
}
