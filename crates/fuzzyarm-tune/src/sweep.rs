//! Sweep maps: one metric of one controller's run over a grid of two parameters.
//!
//! A cell is a whole run, its configuration the base with the two parameters set. A cell is
//! evaluated at once ([`evaluate_cell`], for threads) or a slice of wall time at a time
//! ([`SweepJob::advance`], for a frame budget); both give the same cell to the bit. Besides its
//! value a cell says whether the run diverged, and whether the step-size predictor rejected
//! the setting before it ran.

use crate::{Parameter, TuneError, configure};
use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::{Metric, Metrics};
use fuzzyarm_core::sim::{Divergence, Simulation, SimulationOptions, StabilityReport};
use serde::{Deserialize, Serialize};

/// Cells per axis, at least and at most.
pub const AXIS_CELLS: std::ops::RangeInclusive<usize> = 2..=64;

/// One axis of a map: a parameter and how many cells span its range (ends included, evenly on
/// the parameter's scale).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    pub parameter: Parameter,
    pub cells: usize,
}

impl Axis {
    pub fn new(parameter: Parameter, cells: usize) -> Result<Self, TuneError> {
        if !AXIS_CELLS.contains(&cells) {
            return Err(TuneError::Range {
                path: parameter.path.clone(),
                message: format!(
                    "cells must be in {}..={}, got {cells}",
                    AXIS_CELLS.start(),
                    AXIS_CELLS.end()
                ),
            });
        }
        Ok(Self { parameter, cells })
    }

    /// The value at cell `i`, as the configuration holds it (a count whole, a control period
    /// a whole number of steps `dt`).
    pub fn value(&self, i: usize, dt: f64) -> f64 {
        let x = i as f64 / (self.cells - 1) as f64;
        self.parameter.quantised(self.parameter.value(x), dt)
    }
}

/// What became of a cell's run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CellOutcome {
    /// Ran the horizon: the metric's value.
    Measured(f64),
    /// Ran the horizon, but the controller does not measure the metric.
    Unmeasured,
    /// Stopped early.
    Diverged(Divergence),
    /// The setting is no valid configuration (e.g. too many conventional rules).
    Invalid(String),
}

/// One evaluated cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// The two parameters' values.
    pub x: f64,
    pub y: f64,
    pub outcome: CellOutcome,
    /// The step-size predictor put the step beyond its stability limit.
    pub rejected: bool,
    /// The run's metrics (up to the divergence); None if it did not run.
    pub metrics: Option<Box<Metrics>>,
}

impl Cell {
    pub fn value(&self) -> Option<f64> {
        match self.outcome {
            CellOutcome::Measured(value) => Some(value),
            _ => None,
        }
    }
}

/// A map to compute: the controller, the axes and the metric (its worst joint's value).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    pub controller: ControllerKind,
    pub x: Axis,
    pub y: Axis,
    #[serde(deserialize_with = "crate::limit::metric_by_key")]
    pub metric: &'static Metric,
}

impl SweepSpec {
    pub fn cell_count(&self) -> usize {
        self.x.cells * self.y.cells
    }

    /// Cell `index`'s column and row: rows are y, from the low end.
    pub fn position(&self, index: usize) -> (usize, usize) {
        (index % self.x.cells, index / self.x.cells)
    }

    pub fn index(&self, column: usize, row: usize) -> usize {
        row * self.x.cells + column
    }

    /// The two parameters' values at cell `index`.
    pub fn values(&self, base: &Config, index: usize) -> (f64, f64) {
        let (column, row) = self.position(index);
        let dt = base.simulation.dt;
        (self.x.value(column, dt), self.y.value(row, dt))
    }

    /// Cell `index`'s configuration.
    pub fn config(&self, base: &Config, index: usize) -> Result<Config, String> {
        let (x, y) = self.values(base, index);
        let parameters = [self.x.parameter.clone(), self.y.parameter.clone()];
        let config = configure(base, &parameters, &[x, y])?;
        // Checked as the swept controller's document: the base may not list it, and some
        // checks are per controller (the conventional observer's rule count).
        let mut alone = config.clone();
        alone.controllers = vec![self.controller];
        alone.validate().map_err(|error| error.to_string())?;
        Ok(config)
    }
}

/// A cell's run, resumable: stepped in slices of wall time until it is done.
pub struct CellRun {
    x: f64,
    y: f64,
    metric: &'static Metric,
    simulation: Simulation,
}

/// A cell's run is a batch run: its metrics only.
fn cell_options() -> SimulationOptions {
    SimulationOptions {
        metrics_only: true,
        ..SimulationOptions::default()
    }
}

impl CellRun {
    /// Builds cell `index`'s run; a setting that does not build is a finished cell.
    pub fn start(base: &Config, spec: &SweepSpec, index: usize) -> Result<Self, Cell> {
        let (x, y) = spec.values(base, index);
        let invalid = |message: String| Cell {
            x,
            y,
            outcome: CellOutcome::Invalid(message),
            rejected: false,
            metrics: None,
        };
        let config = spec.config(base, index).map_err(invalid)?;
        let simulation = Simulation::with_options(&config, spec.controller, cell_options())
            .map_err(|error| invalid(error.to_string()))?;
        Ok(Self {
            x,
            y,
            metric: spec.metric,
            simulation,
        })
    }

    /// Steps for at most `budget` seconds of wall time; the cell once the run is over.
    pub fn advance(&mut self, budget: f64) -> Option<Cell> {
        let remaining = self
            .simulation
            .config()
            .simulation
            .horizon_steps()
            .saturating_sub(self.simulation.state().step);
        let divergence = match self.simulation.step_for(remaining, budget) {
            Ok(_) if !self.simulation.horizon_reached() => return None,
            Ok(_) => None,
            Err(divergence) => Some(divergence),
        };
        Some(self.finish(divergence))
    }

    fn finish(&self, divergence: Option<Divergence>) -> Cell {
        let metrics = self.simulation.metrics();
        let rejected = rejected(self.simulation.stability());
        let outcome = match divergence {
            Some(divergence) => CellOutcome::Diverged(divergence),
            None => self
                .metric
                .worst(&metrics)
                .map_or(CellOutcome::Unmeasured, CellOutcome::Measured),
        };
        Cell {
            x: self.x,
            y: self.y,
            outcome,
            rejected,
            metrics: Some(Box::new(metrics)),
        }
    }
}

/// The predictor puts the step that matters beyond its stability limit.
pub fn rejected(stability: &StabilityReport) -> bool {
    stability
        .step_limit
        .is_some_and(|limit| stability.step > limit)
}

/// Evaluates cell `index` in one go.
pub fn evaluate_cell(base: &Config, spec: &SweepSpec, index: usize) -> Cell {
    match CellRun::start(base, spec, index) {
        Ok(mut run) => loop {
            if let Some(cell) = run.advance(f64::INFINITY) {
                return cell;
            }
        },
        Err(cell) => cell,
    }
}

/// How values map to colours: over the measured range, logarithmic when it spans more than a
/// decade of positive values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ColourScale {
    pub low: f64,
    pub high: f64,
    pub log: bool,
}

impl ColourScale {
    /// The scale over the finite `values`; None if there is none.
    pub fn over(values: impl Iterator<Item = f64>) -> Option<Self> {
        let (low, high) = values
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
                (low.min(v), high.max(v))
            });
        if low > high {
            return None;
        }
        let log = low > 0.0 && high / low > 10.0;
        let high = if high > low {
            high
        } else {
            low + low.abs().max(1e-12)
        };
        Some(Self { low, high, log })
    }

    /// The position of `value` on the scale, in [0, 1].
    pub fn position(&self, value: f64) -> f64 {
        let t = if self.log {
            (value.max(self.low).ln() - self.low.ln()) / (self.high.ln() - self.low.ln())
        } else {
            (value - self.low) / (self.high - self.low)
        };
        if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// The value at position `t` in [0, 1].
    pub fn value(&self, t: f64) -> f64 {
        if self.log {
            (self.low.ln() + t * (self.high.ln() - self.low.ln())).exp()
        } else {
            self.low + t * (self.high - self.low)
        }
    }
}

/// Viridis (matplotlib's perceptually uniform map) at nine stops, sRGB.
const VIRIDIS: [[f64; 3]; 9] = [
    [68.0, 1.0, 84.0],
    [71.0, 44.0, 122.0],
    [59.0, 81.0, 139.0],
    [44.0, 113.0, 142.0],
    [33.0, 144.0, 141.0],
    [39.0, 173.0, 129.0],
    [92.0, 200.0, 99.0],
    [170.0, 220.0, 50.0],
    [253.0, 231.0, 37.0],
];

/// The colour at position `t` in [0, 1] (dark: low, yellow: high), sRGB bytes.
pub fn colour(t: f64) -> [u8; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let scaled = t * (VIRIDIS.len() - 1) as f64;
    let i = (scaled.floor() as usize).min(VIRIDIS.len() - 2);
    let f = scaled - i as f64;
    let mix = |k: usize| (VIRIDIS[i][k] + f * (VIRIDIS[i + 1][k] - VIRIDIS[i][k])).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// A map being filled: its cells, None until evaluated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepMap {
    pub spec: SweepSpec,
    pub cells: Vec<Option<Cell>>,
}

impl SweepMap {
    pub fn new(spec: SweepSpec) -> Self {
        let cells = vec![None; spec.cell_count()];
        Self { spec, cells }
    }

    pub fn done(&self) -> usize {
        self.cells.iter().filter(|c| c.is_some()).count()
    }

    pub fn complete(&self) -> bool {
        self.cells.iter().all(Option::is_some)
    }

    /// The colour scale over the measured values; None while nothing is measured.
    pub fn scale(&self) -> Option<ColourScale> {
        ColourScale::over(self.cells.iter().flatten().filter_map(Cell::value))
    }

    /// The median wall time of a cell's run so far, s: where it ran, its stepping measured
    /// (simulated seconds over simulated seconds per wall second).
    pub fn median_run_seconds(&self) -> Option<f64> {
        let mut seconds: Vec<f64> = self
            .cells
            .iter()
            .flatten()
            .filter_map(|cell| cell.metrics.as_deref())
            .filter(|m| m.sim_seconds_per_wall_second > 0.0)
            .map(|m| m.simulated_seconds / m.sim_seconds_per_wall_second)
            .collect();
        seconds.sort_by(f64::total_cmp);
        seconds.get(seconds.len() / 2).copied()
    }

    /// The measured cell with the lowest value (for an error or a torque, the best).
    pub fn lowest(&self) -> Option<(usize, &Cell)> {
        self.cells
            .iter()
            .enumerate()
            .filter_map(|(i, c)| c.as_ref().and_then(|c| c.value().map(|v| (i, c, v))))
            .min_by(|a, b| a.2.total_cmp(&b.2))
            .map(|(i, c, _)| (i, c))
    }
}

/// A map computed a slice of wall time at a time, cell after cell (a frame budget).
pub struct SweepJob {
    base: Config,
    spec: SweepSpec,
    /// The cells to evaluate, in order, and how many have been started.
    cells: Vec<usize>,
    next: usize,
    current: Option<(usize, CellRun)>,
}

impl SweepJob {
    pub fn new(base: &Config, spec: SweepSpec) -> Self {
        let cells = (0..spec.cell_count()).collect();
        Self::over(base, spec, cells)
    }

    /// Only the cells `cells` (those that others did not finish).
    pub fn over(base: &Config, spec: SweepSpec, cells: Vec<usize>) -> Self {
        Self {
            base: base.clone(),
            spec,
            cells,
            next: 0,
            current: None,
        }
    }

    /// Evaluates cells for about `budget` seconds of wall time (a cell's run is checked every
    /// 64 steps), handing each finished one to `done` with its index; returns whether every
    /// cell is done.
    pub fn advance(&mut self, budget: f64, mut done: impl FnMut(usize, Cell)) -> bool {
        let started = web_time::Instant::now();
        loop {
            let finished = self.current.is_none() && self.next >= self.cells.len();
            let left = budget - started.elapsed().as_secs_f64();
            if finished || left <= 0.0 {
                return finished;
            }
            let (index, mut run) = match self.current.take() {
                Some(current) => current,
                None => {
                    let index = self.cells[self.next];
                    self.next += 1;
                    match CellRun::start(&self.base, &self.spec, index) {
                        Ok(run) => (index, run),
                        Err(cell) => {
                            done(index, cell);
                            continue;
                        }
                    }
                }
            };
            match run.advance(left) {
                Some(cell) => done(index, cell),
                None => self.current = Some((index, run)),
            }
        }
    }
}
