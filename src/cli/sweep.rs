//! `fuzzyarm sweep`: one controller over a grid of parameter values, in parallel, into a CSV,
//! and the map of two grids as a PNG.

use super::common::{ScenarioController, urdf_file, write_file, write_partial};
use crate::figures::{HeatCell, HeatMap, heat_map_png};
use anyhow::{Result, anyhow, bail};
use fuzzyarm::config::Config;
use fuzzyarm::control::ControllerKind;
use fuzzyarm::format::significant;
use fuzzyarm::metrics::{self, METRICS, Metric, Metrics, Shape};
use fuzzyarm::sim::{self, BatchOutput, Divergence};
use fuzzyarm_tune::Parameter;
use fuzzyarm_tune::shard::{ItemResult, Job, Partial, Shard};
use fuzzyarm_tune::sweep::{self, Axis};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioController,
    /// A field and its values, `control.c=10,20,40`, or a range and a cell count,
    /// `control.c=5..200:20` (logarithmic where the field's default range is, see
    /// `fuzzyarm parameters`); repeat for more axes.
    #[arg(long = "grid", required = true)]
    grids: Vec<String>,
    #[command(flatten)]
    output: Output,
    /// Run only shard K of N (the points i with i % N == K, K from 0) and write their results
    /// to `--partial`; `fuzzyarm merge` joins the shards into the outputs of the whole run.
    #[arg(long, requires = "partial", conflicts_with_all = ["csv", "png"])]
    shard: Option<Shard>,
    #[arg(long, requires = "shard")]
    partial: Option<PathBuf>,
}

/// What a whole sweep writes (and `fuzzyarm merge` of its shards).
#[derive(clap::Args)]
pub struct Output {
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Also draw the map of two grids as a PNG.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// The map's metric, a key of `simulate --json` (its worst joint's value).
    #[arg(long, default_value = "max_abs_e_after_2s")]
    pub metric: String,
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
            .map(|i| significant(axis.value(i, dt), 4))
            .collect();
        return Ok((path, values));
    }
    let values = split_values(text);
    if values.is_empty() {
        bail!("--grid {grid}: no values");
    }
    Ok((path, values))
}

/// What the outputs read of a point's run.
pub struct PointRun {
    pub metrics: Metrics,
    pub divergence: Option<Divergence>,
    /// The stability predictor put the step beyond its limit (the map marks the cell).
    pub rejected: bool,
}

impl From<BatchOutput> for PointRun {
    fn from(run: BatchOutput) -> Self {
        Self {
            rejected: sweep::rejected(&run.stability),
            metrics: run.metrics,
            divergence: run.divergence,
        }
    }
}

/// A grid's runs: each point's labels (one per axis) and its run.
pub type Runs = Vec<(Vec<String>, PointRun)>;

pub fn run(args: &Args) -> Result<()> {
    let config = &args.scenario.load()?;
    let kind = args.scenario.kind()?;
    let axes: Vec<(String, Vec<String>)> = args
        .grids
        .iter()
        .map(|grid| grid_values(config, grid))
        .collect::<Result<_>>()?;
    if args.shard.is_none() && args.output.csv.is_none() {
        bail!("give --csv OUT (or --shard K/N --partial OUT to run one shard)");
    }
    let map = map_metric(&args.output, &axes)?;
    let points = grid_points(config, &axes)?;
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let points: Vec<(usize, (Vec<String>, Config))> = points
        .into_iter()
        .enumerate()
        .filter(|(index, _)| shard.takes(*index))
        .collect();
    let style =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}")?;
    let progress = ProgressBar::new(points.len() as u64).with_style(style);
    let runs: Vec<(usize, Vec<String>, PointRun)> = points
        .into_par_iter()
        .map(|(index, (labels, point))| {
            let run = sim::run_metrics(&point, kind);
            progress.inc(1);
            run.map(|run| (index, labels, PointRun::from(run)))
        })
        .collect::<Result<_, _>>()?;
    progress.finish_and_clear();
    if let (Some(shard), Some(path)) = (args.shard, &args.partial) {
        let total = axes.iter().map(|(_, values)| values.len()).product();
        let partial = Partial {
            job: Job::Sweep {
                base: serde_json::to_string(config)?,
                controller: kind,
                axes,
            },
            urdf: urdf_file(config),
            shard,
            total,
            results: runs
                .into_iter()
                .map(|(index, _, run)| {
                    (
                        index,
                        ItemResult::new(run.metrics, run.divergence, run.rejected),
                    )
                })
                .collect(),
        };
        return write_partial(path, &partial, &format!("runs of {}", kind.name()));
    }
    let runs: Runs = runs
        .into_iter()
        .map(|(_, labels, run)| (labels, run))
        .collect();
    write_outputs(config, kind, &axes, &runs, &args.output, map)
}

/// The map's metric when a PNG is asked for, checked before anything runs.
fn map_metric(output: &Output, axes: &[(String, Vec<String>)]) -> Result<Option<&'static Metric>> {
    if output.png.is_none() {
        return Ok(None);
    }
    let metric = metrics::metric(&output.metric)
        .ok_or_else(|| anyhow!("--metric {}: use one of {}", output.metric, metrics::keys()))?;
    if axes.len() != 2 {
        bail!("--png draws a map of two grids, {} given", axes.len());
    }
    Ok(Some(metric))
}

/// The CSV and the map of a whole sweep's runs (a run's, or its merged shards').
pub fn write_outputs(
    config: &Config,
    kind: ControllerKind,
    axes: &[(String, Vec<String>)],
    runs: &Runs,
    output: &Output,
    map: Option<&'static Metric>,
) -> Result<()> {
    let diverged = runs
        .iter()
        .filter(|(_, run)| run.divergence.is_some())
        .count();
    if let Some(csv) = &output.csv {
        write_file(csv, |out| write_csv(out, config.dof(), axes, runs))?;
        println!(
            "{} runs of {} written to {} ({diverged} diverged)",
            runs.len(),
            kind.name(),
            csv.display()
        );
    }
    if let (Some(png), Some(metric)) = (&output.png, map) {
        sweep_png(config, kind, axes, runs, png, metric)?;
        println!("the map of {} drawn in {}", metric.key, png.display());
    }
    Ok(())
}

/// A merged sweep's outputs: the points' labels made again from the axes, first outermost.
pub fn write_merged(
    config: &Config,
    kind: ControllerKind,
    axes: &[(String, Vec<String>)],
    results: Vec<ItemResult>,
    output: &Output,
) -> Result<()> {
    let map = map_metric(output, axes)?;
    let runs: Runs = results
        .into_iter()
        .enumerate()
        .map(|(index, result)| {
            let mut rest = index;
            let mut labels = vec![String::new(); axes.len()];
            for (slot, (_, values)) in labels.iter_mut().zip(axes).rev() {
                *slot = values[rest % values.len()].clone();
                rest /= values.len();
            }
            let run = PointRun {
                metrics: result.metrics.into_metrics(),
                divergence: result.divergence,
                rejected: result.rejected,
            };
            (labels, run)
        })
        .collect();
    write_outputs(config, kind, axes, &runs, output, map)
}

/// Every point of the grid, first axis outermost, validated before anything runs.
fn grid_points(
    config: &Config,
    axes: &[(String, Vec<String>)],
) -> Result<Vec<(Vec<String>, Config)>> {
    let mut points: Vec<(Vec<String>, Config)> = vec![(Vec::new(), config.clone())];
    for (path, values) in axes {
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
    Ok(points)
}

/// One row per run: the axes' values, the divergence time, and every metric of [`METRICS`]
/// (a column per joint, or one).
fn write_csv(
    out: &mut dyn Write,
    joints: usize,
    axes: &[(String, Vec<String>)],
    runs: &Runs,
) -> std::io::Result<()> {
    let width = |shape| match shape {
        Shape::PerJoint => joints,
        Shape::Scalar => 1,
    };
    let mut header: Vec<String> = axes.iter().map(|(path, _)| path.clone()).collect();
    header.push("diverged_at".into());
    for metric in METRICS {
        match metric.shape {
            Shape::PerJoint => header.extend((1..=joints).map(|j| format!("{}_{j}", metric.key))),
            Shape::Scalar => header.push(metric.key.to_string()),
        }
    }
    writeln!(out, "{}", header.join(","))?;
    for (labels, run) in runs {
        let mut row: Vec<String> = labels
            .iter()
            .map(|l| format!("\"{}\"", l.replace('"', "'")))
            .collect();
        row.push(
            run.divergence
                .as_ref()
                .map_or(String::new(), |d| d.time.to_string()),
        );
        for metric in METRICS {
            match (metric.values)(&run.metrics) {
                Some(values) => row.extend(values.iter().map(|v| v.to_string())),
                None => row.extend(std::iter::repeat_n(String::new(), width(metric.shape))),
            }
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

/// Draws a two-grid sweep's runs as a heat map (rows: the second grid).
fn sweep_png(
    config: &Config,
    kind: ControllerKind,
    axes: &[(String, Vec<String>)],
    runs: &Runs,
    png: &Path,
    metric: &'static Metric,
) -> Result<()> {
    let (columns, rows) = (axes[0].1.len(), axes[1].1.len());
    // The runs come first grid outermost; a map's cells go row by row of the second.
    let mut cells = vec![(HeatCell::Missing, false); columns * rows];
    for (index, (_, run)) in runs.iter().enumerate() {
        let (column, row) = (index / rows, index % rows);
        let cell = match (&run.divergence, metric.worst(&run.metrics)) {
            (Some(_), _) => HeatCell::Diverged,
            (None, Some(value)) => HeatCell::Value(value),
            (None, None) => HeatCell::Missing,
        };
        cells[row * columns + column] = (cell, run.rejected);
    }
    let title = format!(
        "{} of {} on {}, {} x {} runs",
        metric.label,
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
            colour_label: &metric.label_with_unit(),
        },
    )
}
