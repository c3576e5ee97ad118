//! The command-line front end: parse, call the library, print. Thin on purpose.

use anyhow::{Context, Result, anyhow, bail};
use clap::{Args, Parser, Subcommand};
use fuzzyarm::claims::{self, ClaimResult, Verdict};
use fuzzyarm::config::Config;
use fuzzyarm::control::ControllerKind;
use fuzzyarm::lesson;
use fuzzyarm::linalg::{ZERO_VECTOR, vector_from_slice};
use fuzzyarm::model::arm::{self, ArmData, ArmModel};
use fuzzyarm::presets;
use fuzzyarm::sim::{self, RunOutput};
use fuzzyarm_tune::sweep::{self, SweepMetric};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::{Path, PathBuf};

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
    Simulate {
        #[command(flatten)]
        scenario: Scenario,
        /// pd, smc, l2, proposed or conventional (default: the first of the config's controllers).
        #[arg(long)]
        controller: Option<String>,
        /// Recorded signals, one column per signal and joint.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Metrics, with the same keys as `compare`.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Run every controller on one scenario; print metrics and the paper's claims beside them.
    Compare {
        #[command(flatten)]
        scenario: Scenario,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Print M(q), C(q, q') and G(q) of a preset's arm at one state.
    Dynamics {
        #[command(flatten)]
        scenario: Scenario,
        /// Joint positions, comma-separated, rad.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        q: Vec<f64>,
        /// Joint velocities, comma-separated, rad/s (default zeros).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        dq: Vec<f64>,
        /// Use the true plant (with mismatch) instead of the nominal arm.
        #[arg(long)]
        plant: bool,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// List or show the shipped presets.
    Preset {
        #[command(subcommand)]
        action: PresetAction,
    },
    /// List, show or check lessons, or print their JSON Schema.
    Lesson {
        #[command(subcommand)]
        action: LessonAction,
    },
    /// Print the configuration's JSON Schema.
    Schema,
    /// Check a configuration file; prints every problem with its field path.
    Validate { file: PathBuf },
    /// Run one controller over a grid of parameter values, in parallel, into a CSV.
    Sweep {
        #[command(flatten)]
        scenario: Scenario,
        #[arg(long)]
        controller: String,
        /// A field and its values, `control.c=10,20,40`, or a range and a cell count,
        /// `control.c=5..200:20` (logarithmic where the field's default range is, see `tune`);
        /// repeat for more axes.
        #[arg(long = "grid", required = true)]
        grids: Vec<String>,
        #[arg(long)]
        csv: PathBuf,
        /// Also draw the map of two grids as a PNG.
        #[arg(long)]
        png: Option<PathBuf>,
        /// The map's metric: max_abs_e, max_abs_e_after_2s, rms_e, peak_abs_tau,
        /// chattering_index, rms_dhat_error_after_1s or l2_margin.
        #[arg(long, default_value = "max_abs_e_after_2s")]
        metric: String,
    },
    /// Write the paper's figure set for a scenario as SVG and PNG: position and velocity error,
    /// torque, the observers' estimate against the disturbance, the L2 bound.
    Figures {
        #[command(flatten)]
        scenario: Scenario,
        /// The directory to write into (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Write one self-contained HTML page for a handout: the figures, the metrics table and the
    /// paper's claims with their verdicts.
    Report {
        #[command(flatten)]
        scenario: Scenario,
        #[arg(long)]
        out: PathBuf,
    },
    /// Minimise a metric of one controller's run over chosen parameters (Nelder-Mead), subject
    /// to limits; writes the start and the best configuration with their metrics.
    Tune {
        #[command(flatten)]
        scenario: Scenario,
        #[arg(long)]
        controller: String,
        /// Configuration paths, comma-separated, e.g. `control.c,control.observer.beta`.
        #[arg(long, value_delimiter = ',', required = true)]
        params: Vec<String>,
        /// A per-joint metric of `simulate --json`; the cost is its largest value over the joints.
        #[arg(long)]
        cost: String,
        /// A limit holding for every joint, e.g. `peak_abs_tau<=850`; repeat for more.
        #[arg(long = "limit")]
        limits: Vec<String>,
        /// A parameter's search range, `control.c=5..200`, instead of its default.
        #[arg(long = "range")]
        ranges: Vec<String>,
        /// Runs to spend at most.
        #[arg(long, default_value_t = 400)]
        evaluations: usize,
        /// `{"start": {cost, metrics, config}, "best": {...}, "evaluations", "seconds"}`.
        #[arg(long)]
        json: PathBuf,
    },
}

#[derive(Subcommand)]
pub enum PresetAction {
    List,
    Show { name: String },
}

#[derive(Subcommand)]
pub enum LessonAction {
    /// The shipped lessons, each with its steps and goals.
    List,
    /// A shipped lesson's JSON.
    Show { name: String },
    /// Check a lesson file: every problem with its field path; on success, each step's
    /// title and goal.
    Check { file: PathBuf },
    /// The lesson document's JSON Schema (assets/lesson.schema.json).
    Schema,
}

/// Where a scenario comes from, and command-line overrides.
#[derive(Args)]
pub struct Scenario {
    /// A configuration file (JSON).
    #[arg(long, conflicts_with = "preset")]
    config: Option<PathBuf>,
    /// A shipped preset (see `fuzzyarm preset list`).
    #[arg(long)]
    preset: Option<String>,
    /// Override a field: `--set control.c=30 --set simulation.dt=5e-4`.
    #[arg(long = "set")]
    overrides: Vec<String>,
}

impl Scenario {
    fn load(&self) -> Result<Config> {
        let mut config = match (&self.config, &self.preset) {
            (Some(path), _) => read_config(path)?,
            (None, Some(name)) => presets::load(name)?,
            (None, None) => bail!("give --config FILE or --preset NAME"),
        };
        for assignment in &self.overrides {
            config = config
                .with_override(assignment)
                .map_err(|e| anyhow!("--set {assignment}: {e}"))?;
        }
        Ok(config)
    }
}

fn lesson(action: LessonAction) -> Result<()> {
    let outline = |lesson: &fuzzyarm::lesson::Lesson| {
        for (k, step) in lesson.steps.iter().enumerate() {
            println!("  {}. {}", k + 1, step.title);
            if let Some(goal) = &step.goal {
                println!("     goal: {}", goal.all.join(" and "));
            }
        }
    };
    match action {
        LessonAction::List => {
            for name in lesson::names() {
                let shipped = lesson::load(name)?;
                println!("{name:16} {}", shipped.title);
                outline(&shipped);
            }
        }
        LessonAction::Show { name } => {
            lesson::load(&name)?;
            let (_, text) = lesson::SHIPPED
                .iter()
                .find(|(n, _)| *n == name)
                .ok_or_else(|| anyhow!("no lesson named '{name}'"))?;
            print!("{text}");
        }
        LessonAction::Check { file } => {
            let text = std::fs::read_to_string(&file)
                .with_context(|| format!("cannot read {}", file.display()))?;
            let checked = fuzzyarm::lesson::Lesson::from_json(&text)
                .map_err(|e| anyhow!("{}:\n{e}", file.display()))?;
            println!(
                "{}: valid, \"{}\", {} steps",
                file.display(),
                checked.title,
                checked.steps.len()
            );
            outline(&checked);
        }
        LessonAction::Schema => print!("{}", lesson::json_schema()),
    }
    Ok(())
}

fn read_config(path: &Path) -> Result<Config> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Config::from_json(&text).map_err(|e| anyhow!("{}:\n{e}", path.display()))
}

fn controller_kind(name: &str) -> Result<ControllerKind> {
    ControllerKind::from_name(name).ok_or_else(|| {
        anyhow!("unknown controller '{name}'; use one of pd, smc, l2, proposed, conventional")
    })
}

/// Runs a CLI command.
pub fn run(command: Command) -> Result<()> {
    match command {
        Command::Simulate {
            scenario,
            controller,
            csv,
            json,
        } => simulate(&scenario.load()?, controller.as_deref(), csv, json),
        Command::Compare { scenario, json } => compare(&scenario.load()?, json),
        Command::Dynamics {
            scenario,
            q,
            dq,
            plant,
            json,
        } => dynamics(&scenario.load()?, &q, &dq, plant, json),
        Command::Preset { action } => {
            match action {
                PresetAction::List => {
                    for name in presets::names() {
                        let config = presets::load(name)?;
                        println!("{name:16} {}", config.description);
                    }
                }
                PresetAction::Show { name } => print!("{}", presets::load(&name)?.to_json()),
            }
            Ok(())
        }
        Command::Lesson { action } => lesson(action),
        Command::Schema => {
            print!("{}", Config::json_schema());
            Ok(())
        }
        Command::Validate { file } => {
            let config = read_config(&file)?;
            println!(
                "{}: valid ({} joints, controllers: {})",
                file.display(),
                config.dof(),
                config.controller_names()
            );
            Ok(())
        }
        Command::Sweep {
            scenario,
            controller,
            grids,
            csv,
            png,
            metric,
        } => {
            let map = png.as_deref().map(|png| (png, metric.as_str()));
            sweep(&scenario.load()?, &controller, &grids, &csv, map)
        }
        Command::Figures { scenario, out } => figures(&scenario.load()?, &out),
        Command::Report { scenario, out } => report(&scenario.load()?, &out),
        Command::Tune {
            scenario,
            controller,
            params,
            cost,
            limits,
            ranges,
            evaluations,
            json,
        } => {
            let request = TuneRequest {
                controller: &controller,
                params: &params,
                cost,
                limits: &limits,
                ranges: &ranges,
                evaluations,
            };
            tune(&scenario.load()?, &request, &json)
        }
    }
}

fn write_file(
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

fn run_json(run: &RunOutput) -> serde_json::Value {
    json!({
        "controller": run.kind.name(),
        "metrics": run.metrics,
        "divergence": run.divergence,
        "stability": run.stability,
    })
}

fn print_run_notes(run: &RunOutput) {
    if let Some(warning) = &run.stability.warning {
        eprintln!("warning ({}): {warning}", run.kind);
    }
    if let Some(divergence) = &run.divergence {
        eprintln!(
            "{}: {divergence}; the figures cover the time before it",
            run.kind
        );
    }
}

fn simulate(
    config: &Config,
    controller: Option<&str>,
    csv: Option<PathBuf>,
    json_path: Option<PathBuf>,
) -> Result<()> {
    let kind = match controller {
        Some(name) => controller_kind(name)?,
        None => config.controllers[0],
    };
    let run = sim::run(config, kind)?;
    print_run_notes(&run);
    let m = &run.metrics;
    println!(
        "{} on {}: {:.3} s simulated, max|e| = {}, max|e'| after {} s = {}, peak|tau| = {}, {:.0}x real time",
        kind.label(),
        scenario_name(config),
        m.simulated_seconds,
        joints(&m.max_abs_e),
        config.simulation.settle_time,
        joints(&m.max_abs_de_after_settle),
        joints(&m.peak_abs_tau),
        m.sim_seconds_per_wall_second
    );
    if let Some(path) = csv {
        write_file(&path, |out| run.recorder.write_csv(out))?;
    }
    if let Some(path) = json_path {
        let document = json!({"scenario": scenario_name(config), "runs": [run_json(&run)]});
        write_file(&path, |out| writeln!(out, "{document:#}"))?;
    }
    if run.divergence.is_some() {
        bail!("the run diverged (see above)");
    }
    Ok(())
}

fn scenario_name(config: &Config) -> &str {
    if config.name.is_empty() {
        "(unnamed)"
    } else {
        &config.name
    }
}

/// Per-joint values as `1.234e-2 / 4.567e-3`.
fn joints(values: &[f64]) -> String {
    fuzzyarm::metrics::per_joint_text(values, 3)
}

/// Whether `config` is the shipped preset of the same name, unchanged.
fn is_unchanged_preset(config: &Config) -> bool {
    presets::load(&config.name).is_ok_and(|preset| preset == *config)
}

/// Formats one metric of a run for the comparison table.
type MetricCell = fn(&fuzzyarm::Metrics) -> String;

fn compare(config: &Config, json_path: Option<PathBuf>) -> Result<()> {
    let runs = run_all(config)?;
    println!(
        "scenario: {}  ({})",
        scenario_name(config),
        config.description
    );
    println!(
        "dt = {} s, {:?} control, period {} s, horizon {} s; per-joint values as joint 1 / joint 2 / ...\n",
        config.simulation.dt,
        config.simulation.evaluation,
        config.simulation.control_period(),
        config.simulation.horizon
    );
    for run in &runs {
        print_run_notes(run);
    }
    let rows = metric_rows();
    let width = 22;
    print!("{:32}", "");
    for run in &runs {
        print!("{:>width$}", run.kind.name());
    }
    println!();
    for (label, cell) in rows {
        print!("{label:32}");
        for run in &runs {
            let text = if run.divergence.is_some() && label.starts_with("max |e|") {
                format!("{} (diverged)", cell(&run.metrics))
            } else {
                cell(&run.metrics)
            };
            print!("{text:>width$}");
        }
        println!();
    }

    print_l2_bounds(config, &runs);
    let results = claims_for_runs(config, &runs);
    if results.is_empty() {
        println!("\nThe paper reports no figures for this scenario.");
    } else {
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
        for r in &results {
            let measured = r.measured.map_or("-".to_string(), |m| format!("{m:.3e}"));
            println!(
                "{:5} {:70} {:>12} {:>12}  {}",
                r.section, r.claim, r.expected, measured, r.verdict
            );
        }
        for gains in claims::assumed_baselines(&results) {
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
            "\n{held} of {claims} claims held under the consistent model (README, Faithfulness); the others differ from the paper as measured here."
        );
    }
    if let Some(path) = json_path {
        let document = json!({
            "scenario": scenario_name(config),
            "runs": runs.iter().map(run_json).collect::<Vec<_>>(),
            "claims": results,
        });
        write_file(&path, |out| writeln!(out, "{document:#}"))?;
    }
    Ok(())
}

/// The comparison table's rows: a label and how a run's metrics fill the cell.
fn metric_rows() -> [(&'static str, MetricCell); 12] {
    [
        ("max |e| (rad)", |m| joints(&m.max_abs_e)),
        ("max |e'| after settle (rad/s)", |m| {
            joints(&m.max_abs_de_after_settle)
        }),
        ("RMS e (rad)", |m| joints(&m.rms_e)),
        ("max |e| after 2 s (rad)", |m| joints(&m.max_abs_e_after_2s)),
        ("peak |tau| (N m)", |m| joints(&m.peak_abs_tau)),
        ("tau p-p after 2 s (N m)", |m| joints(&m.tau_pp_after_2s)),
        ("chattering (N m/s)", |m| joints(&m.chattering_index)),
        ("RMS d_hat - d after 1 s (N m)", |m| {
            m.rms_dhat_error_after_1s
                .as_deref()
                .map_or("-".into(), joints)
        }),
        ("L2: J_s = int |s|^2 dt", |m| {
            m.l2_bound
                .map_or("-".into(), |b| format!("{:.3e}", b.sliding_energy))
        }),
        ("L2: bound B", |m| {
            m.l2_bound
                .map_or("-".into(), |b| format!("{:.3e}", b.bound))
        }),
        ("L2: margin B / J_s", |m| {
            m.l2_bound
                .map_or("-".into(), |b| format!("{:.3e}", b.margin))
        }),
        ("sim s / wall s", |m| {
            format!("{:.0}", m.sim_seconds_per_wall_second)
        }),
    ]
}

/// Every controller on `config`, in parallel.
fn run_all(config: &Config) -> Result<Vec<RunOutput>> {
    Ok(ControllerKind::ALL
        .par_iter()
        .map(|&kind| sim::run(config, kind))
        .collect::<Result<_, _>>()?)
}

fn figures(config: &Config, out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let runs = run_all(config)?;
    for figure in crate::figures::paper_figures(config, &runs) {
        let [svg, png] = crate::figures::write_figure(out, &figure)?;
        println!("{}  {}  {}", figure.name, svg.display(), png.display());
    }
    Ok(())
}

/// `text` safe inside HTML.
fn html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn report(config: &Config, out: &Path) -> Result<()> {
    let runs = run_all(config)?;
    let name = scenario_name(config);
    let mut page = String::new();
    page.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>fuzzyarm report: {}</title>\n<style>\n{}\n</style>\n</head>\n<body>\n",
        html(name),
        REPORT_STYLE
    ));
    page.push_str(&format!(
        "<h1>fuzzyarm: {}</h1>\n<p>{}</p>\n<p>dt = {} s, {:?} control, period {} s, horizon {} s. Per-joint values as joint 1 / joint 2 / ... The model is the consistent one of the README (section Faithfulness), not the printed equations where they differ.</p>\n",
        html(name),
        html(&config.description),
        config.simulation.dt,
        config.simulation.evaluation,
        config.simulation.control_period(),
        config.simulation.horizon
    ));
    page.push_str("<h2>Metrics</h2>\n<table>\n<tr><th></th>");
    for run in &runs {
        page.push_str(&format!("<th>{}</th>", html(run.kind.label())));
    }
    page.push_str("</tr>\n");
    for (label, cell) in metric_rows() {
        page.push_str(&format!("<tr><td>{}</td>", html(label)));
        for run in &runs {
            page.push_str(&format!("<td>{}</td>", html(&cell(&run.metrics))));
        }
        page.push_str("</tr>\n");
    }
    page.push_str("</table>\n");
    for run in &runs {
        if let Some(divergence) = &run.divergence {
            page.push_str(&format!(
                "<p class=\"warn\">{} diverged at t = {:.4} s: {}; its figures stop there.</p>\n",
                html(run.kind.label()),
                divergence.time,
                html(&divergence.reason)
            ));
        }
    }
    let results = claims_for_runs(config, &runs);
    page.push_str("<h2>The paper's claims</h2>\n");
    if results.is_empty() {
        page.push_str("<p>The paper reports no figures for this scenario.</p>\n");
    } else {
        if !is_unchanged_preset(config) {
            page.push_str("<p class=\"warn\">This configuration differs from the shipped preset; the paper's figures refer to the preset.</p>\n");
        }
        page.push_str(&format!(
            "<p>Held: a figure or ratio read off the paper's plots (~x) within a factor {} of it either way; a bound of the paper's (&lt;= x) as stated.</p>\n<table>\n<tr><th>section</th><th>claim</th><th>expected</th><th>measured</th><th>verdict</th></tr>\n",
            claims::SLACK
        ));
        for r in &results {
            let measured = r.measured.map_or("-".to_string(), |m| format!("{m:.3e}"));
            let class = match r.verdict {
                Verdict::Held => "held",
                Verdict::Reference => "reference",
                _ => "not-held",
            };
            page.push_str(&format!(
                "<tr class=\"{class}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                html(r.section),
                html(r.claim),
                html(&r.expected),
                html(&measured),
                html(&r.verdict.to_string())
            ));
        }
        page.push_str("</table>\n");
        for gains in claims::assumed_baselines(&results) {
            page.push_str(&format!(
                "<p>Comparisons with a baseline assume {}.</p>\n",
                html(gains)
            ));
        }
    }
    page.push_str("<h2>Figures</h2>\n");
    for figure in crate::figures::paper_figures(config, &runs) {
        page.push_str(&format!(
            "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
            crate::figures::figure_svg(&figure)?,
            html(&figure.title)
        ));
    }
    page.push_str(
        "<p class=\"foot\">Written by <code>fuzzyarm report</code>.</p>\n</body>\n</html>\n",
    );
    write_file(out, |file| file.write_all(page.as_bytes()))?;
    println!("{} written ({} bytes)", out.display(), page.len());
    Ok(())
}

/// The report's look: plain, printable.
const REPORT_STYLE: &str =
    "body { font-family: system-ui, sans-serif; max-width: 1140px; margin: 2em auto; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 14px; }
td, th { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
td { font-family: ui-monospace, monospace; }
tr.held td:last-child { color: #17803d; } tr.not-held td:last-child { color: #c0392b; }
.warn { color: #b35900; } figure { margin: 1.5em 0; } figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 14px; color: #555; } .foot { color: #777; font-size: 13px; }";

fn claims_for_runs(config: &Config, runs: &[RunOutput]) -> Vec<ClaimResult> {
    let measured: Vec<(ControllerKind, Option<&fuzzyarm::Metrics>)> = runs
        .iter()
        .map(|run| (run.kind, run.divergence.is_none().then_some(&run.metrics)))
        .collect();
    claims::evaluate(claims::claims_for(&config.name), &measured, &config.control)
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
        let verdict = if bound.held { "held" } else { "not held" };
        let stopped = if run.divergence.is_some() {
            " (diverged: up to the divergence)"
        } else {
            ""
        };
        println!(
            "  {:13} J_s = {:.4e}  B = {:.4e} ({:.4e} from d, {:.4e} from s(0))  B / J_s = {:.3e}  bound {verdict}{stopped}",
            run.kind.name(),
            bound.sliding_energy,
            bound.bound,
            bound.disturbance_term,
            bound.start_term,
            bound.margin
        );
    }
}

fn dynamics(config: &Config, q: &[f64], dq: &[f64], plant: bool, as_json: bool) -> Result<()> {
    let n = config.dof();
    if q.len() != n {
        bail!(
            "--q: needs {n} comma-separated values (one per joint), got {}",
            q.len()
        );
    }
    if !dq.is_empty() && dq.len() != n {
        bail!(
            "--dq: needs {n} comma-separated values (one per joint), got {}",
            dq.len()
        );
    }
    if let Some(v) = q.iter().chain(dq).find(|v| !v.is_finite()) {
        bail!("--q/--dq: values must be finite, got {v}");
    }
    let model = if plant {
        fuzzyarm::model::Plant::new(&config.arm.links, config.arm.gravity, &config.plant)?.arm
    } else {
        ArmModel::new(&config.arm.links, config.arm.gravity)?
    };
    let (q, dq) = (
        vector_from_slice(q),
        if dq.is_empty() {
            ZERO_VECTOR
        } else {
            vector_from_slice(dq)
        },
    );
    let mut data = ArmData::new(&model);
    arm::compute_angles(&model, &mut data, &q);
    arm::mass_matrix(&model, &mut data);
    arm::coriolis_matrix(&model, &mut data, &dq);
    arm::gravity_torque(&model, &mut data);
    let matrix = |m: &fuzzyarm::linalg::JointMatrix| -> Vec<Vec<f64>> {
        (0..n).map(|j| m[j][..n].to_vec()).collect()
    };
    let (mass, coriolis, gravity) = (
        matrix(&data.mass),
        matrix(&data.coriolis),
        data.gravity[..n].to_vec(),
    );
    if as_json {
        println!(
            "{:#}",
            json!({"q": &q[..n], "dq": &dq[..n], "M": mass, "C": coriolis, "G": gravity})
        );
    } else {
        let print_matrix = |name: &str, rows: &[Vec<f64>]| {
            println!("{name} =");
            for row in rows {
                println!(
                    "  [{}]",
                    row.iter()
                        .map(|v| format!("{v:>20.15}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        };
        print_matrix("M(q)", &mass);
        print_matrix("C(q, q')", &coriolis);
        println!(
            "G(q) =\n  [{}]",
            gravity
                .iter()
                .map(|v| format!("{v:>20.15}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}

/// Splits `a,b,[c,d]` on the commas outside brackets.
fn split_values(text: &str) -> Vec<String> {
    let mut values = Vec::new();
    let (mut depth, mut current) = (0i32, String::new());
    for ch in text.chars() {
        match ch {
            '[' | '{' => depth += 1,
            ']' | '}' => depth -= 1,
            ',' if depth == 0 => {
                values.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        current.push(ch);
    }
    values.push(current);
    values
        .into_iter()
        .map(|v| v.trim().to_string())
        .filter(|v| !v.is_empty())
        .collect()
}

/// A grid's values: a list, or `low..high:cells` spread on the field's scale.
fn grid_values(config: &Config, grid: &str) -> Result<(String, Vec<String>)> {
    use fuzzyarm_tune::Parameter;
    use fuzzyarm_tune::sweep::Axis;
    let (path, text) = grid.split_once('=').ok_or_else(|| {
        anyhow!("--grid {grid}: expected field=v1,v2,... or field=low..high:cells")
    })?;
    let path = path.trim().to_string();
    if let Some((range, cells)) = text.split_once(':').filter(|(r, _)| r.contains("..")) {
        let cells: usize = cells
            .trim()
            .parse()
            .map_err(|_| anyhow!("--grid {grid}: '{cells}' is not a cell count"))?;
        let parameter =
            Parameter::new(&path, Some(range)).map_err(|e| anyhow!("--grid {grid}: {e}"))?;
        let axis = Axis::new(parameter, cells).map_err(|e| anyhow!("--grid {grid}: {e}"))?;
        let dt = config.simulation.dt;
        // Four significant digits: the labels are the values run, and stay short.
        let values = (0..cells)
            .map(|i| fuzzyarm::config::significant(axis.value(i, dt), 4))
            .collect();
        return Ok((path, values));
    }
    let values = split_values(text);
    if values.is_empty() {
        bail!("--grid {grid}: no values");
    }
    Ok((path, values))
}

fn sweep(
    config: &Config,
    controller: &str,
    grids: &[String],
    csv: &Path,
    map: Option<(&Path, &str)>,
) -> Result<()> {
    let kind = controller_kind(controller)?;
    let axes: Vec<(String, Vec<String>)> = grids
        .iter()
        .map(|grid| grid_values(config, grid))
        .collect::<Result<_>>()?;
    let map = match map {
        Some((png, metric)) => {
            let metric = SweepMetric::from_key(metric).ok_or_else(|| {
                anyhow!(
                    "--metric {metric}: use one of {}",
                    SweepMetric::ALL.map(SweepMetric::key).join(", ")
                )
            })?;
            if axes.len() != 2 {
                bail!("--png draws a map of two grids, {} given", axes.len());
            }
            Some((png, metric))
        }
        None => None,
    };
    // Every point of the grid, validated before anything runs.
    let mut points: Vec<(Vec<String>, Config)> = vec![(Vec::new(), config.clone())];
    for (path, values) in &axes {
        let mut next = Vec::with_capacity(points.len() * values.len());
        for (labels, base) in &points {
            for value in values {
                let changed = base
                    .with_override(&format!("{path}={value}"))
                    .map_err(|e| anyhow!("--grid {path}={value}: {e}"))?;
                let mut labels = labels.clone();
                labels.push(value.clone());
                next.push((labels, changed));
            }
        }
        points = next;
    }
    let style =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}")?;
    let progress = ProgressBar::new(points.len() as u64).with_style(style);
    let runs: Vec<(Vec<String>, RunOutput)> = points
        .into_par_iter()
        .map(|(labels, point)| {
            let run = sim::run(&point, kind);
            progress.inc(1);
            run.map(|run| (labels, run))
        })
        .collect::<Result<_, _>>()?;
    progress.finish_and_clear();

    let n = config.dof();
    let diverged = runs
        .iter()
        .filter(|(_, run)| run.divergence.is_some())
        .count();
    write_file(csv, |out| {
        let mut header: Vec<String> = axes.iter().map(|(path, _)| path.clone()).collect();
        header.push("diverged_at".into());
        // Any run's metrics give the column names; every run lists the same fields.
        if let Some((_, run)) = runs.first() {
            for (name, _) in run.metrics.per_joint_fields() {
                header.extend((1..=n).map(|j| format!("{name}_{j}")));
            }
        }
        writeln!(out, "{}", header.join(","))?;
        for (labels, run) in &runs {
            let m = &run.metrics;
            let mut row: Vec<String> = labels
                .iter()
                .map(|l| format!("\"{}\"", l.replace('"', "'")))
                .collect();
            row.push(
                run.divergence
                    .as_ref()
                    .map_or(String::new(), |d| d.time.to_string()),
            );
            for (_, values) in m.per_joint_fields() {
                match values {
                    Some(values) => row.extend(values.iter().map(|v| v.to_string())),
                    None => row.extend(std::iter::repeat_n(String::new(), n)),
                }
            }
            writeln!(out, "{}", row.join(","))?;
        }
        Ok(())
    })?;
    println!(
        "{} runs of {} written to {} ({diverged} diverged)",
        runs.len(),
        kind.name(),
        csv.display()
    );
    if let Some((png, metric)) = map {
        sweep_png(config, kind, &axes, &runs, png, metric)?;
        println!("the map of {} drawn in {}", metric.key(), png.display());
    }
    Ok(())
}

/// Draws a two-grid sweep's runs as a heat map (rows: the second grid).
fn sweep_png(
    config: &Config,
    kind: ControllerKind,
    axes: &[(String, Vec<String>)],
    runs: &[(Vec<String>, RunOutput)],
    png: &Path,
    metric: SweepMetric,
) -> Result<()> {
    use crate::figures::{HeatCell, HeatMap, heat_map_png};
    let (columns, rows) = (axes[0].1.len(), axes[1].1.len());
    // The runs come first grid outermost; a map's cells go row by row of the second.
    let mut cells = vec![(HeatCell::Missing, false); columns * rows];
    for (index, (_, run)) in runs.iter().enumerate() {
        let (column, row) = (index / rows, index % rows);
        let cell = match (&run.divergence, metric.value(&run.metrics)) {
            (Some(_), _) => HeatCell::Diverged,
            (None, Some(value)) => HeatCell::Value(value),
            (None, None) => HeatCell::Missing,
        };
        cells[row * columns + column] = (cell, sweep::rejected(&run.stability));
    }
    let title = format!(
        "{} of {} on {}, {} x {} runs",
        metric.label(),
        kind.name(),
        config.name,
        columns,
        rows
    );
    heat_map_png(
        png,
        &HeatMap {
            title: &title,
            x_label: &axes[0].0,
            y_label: &axes[1].0,
            x_ticks: &axes[0].1,
            y_ticks: &axes[1].1,
            cells: &cells,
            colour_label: metric.label(),
        },
    )
}

/// The `tune` command's arguments.
struct TuneRequest<'a> {
    controller: &'a str,
    params: &'a [String],
    cost: String,
    limits: &'a [String],
    ranges: &'a [String],
    evaluations: usize,
}

fn tune(config: &Config, request: &TuneRequest<'_>, json_path: &Path) -> Result<()> {
    use fuzzyarm_tune::{Limit, Parameter, TuneSpec, Tuner};
    let controller = controller_kind(request.controller)?;
    let mut ranges = std::collections::HashMap::new();
    for range in request.ranges {
        let (path, text) = range
            .split_once('=')
            .ok_or_else(|| anyhow!("--range {range}: expected field=low..high"))?;
        if !request.params.iter().any(|p| p == path.trim()) {
            bail!("--range {range}: {} is not among --params", path.trim());
        }
        ranges.insert(path.trim().to_string(), text.trim().to_string());
    }
    let parameters = request
        .params
        .iter()
        .map(|path| Parameter::new(path.trim(), ranges.get(path.trim()).map(String::as_str)))
        .collect::<Result<Vec<_>, _>>()?;
    let limits = request
        .limits
        .iter()
        .map(|text| text.parse::<Limit>())
        .collect::<Result<Vec<_>, _>>()?;
    if request.evaluations == 0 {
        bail!("--evaluations must be at least 1");
    }
    let spec = TuneSpec {
        controller,
        parameters,
        cost: request.cost.clone(),
        limits,
        max_evaluations: request.evaluations,
    };
    let started = std::time::Instant::now();
    let mut tuner = Tuner::new(config, spec.clone())?;
    let style =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, best {msg}, {elapsed} elapsed")?;
    let progress = ProgressBar::new(spec.max_evaluations as u64).with_style(style);
    let finished = tuner.run(|p| {
        progress.set_position(p.evaluations as u64);
        progress.set_message(format!("{:.4e}", p.best_cost));
        true
    });
    progress.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let start = tuner.start();
    let Some(best) = tuner.best() else {
        bail!(
            "no run of {} evaluations met the limits ({}); the start broke {}",
            finished.evaluations,
            spec.limits
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", "),
            start.violated.join(", ")
        );
    };
    let side = |evaluation: &fuzzyarm_tune::Evaluation| {
        json!({
            "cost": evaluation.cost,
            "metrics": evaluation.metrics,
            "config": evaluation.config,
        })
    };
    let document = json!({
        "start": side(start),
        "best": side(&best),
        "evaluations": finished.evaluations,
        "seconds": seconds,
    });
    write_file(json_path, |out| writeln!(out, "{document:#}"))?;
    println!(
        "{} on {}: {} = {:.4e} at the start{}, {:.4e} at the best ({:.2}x lower), {} runs in {seconds:.1} s",
        controller.label(),
        scenario_name(config),
        spec.cost,
        start.cost,
        if start.feasible {
            String::new()
        } else {
            format!(" (breaking {})", start.violated.join(", "))
        },
        best.cost,
        start.cost / best.cost,
        finished.evaluations,
    );
    for ((parameter, from), to) in spec.parameters.iter().zip(&start.values).zip(&best.values) {
        println!(
            "  {:<28} {from:>12.6e} -> {to:>12.6e}   (searched {}..{}{})",
            parameter.path,
            parameter.low,
            parameter.high,
            if parameter.log { ", log" } else { "" }
        );
    }
    Ok(())
}
