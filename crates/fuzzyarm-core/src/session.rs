//! The simulations the app runs: one per selected controller, on the same scenario, stepped in
//! lockstep within a wall-clock budget per frame. Knows nothing of egui.

use crate::config::Config;
use crate::control::ControllerKind;
use crate::sim::{
    BuildError, RestartReason, Signal, Simulation, SimulationOptions, Snapshot, Status,
    restart_reasons,
};
use crate::trajectory::follow_path;
use web_time::Instant;

/// Seconds of history each run keeps for the plots (at least the horizon): the plots scroll on
/// past it with bounded memory.
pub const HISTORY_SECONDS: f64 = 10.0;

/// Steps taken between checks of the clock; small enough to keep runs in lockstep.
const CHUNK: u64 = 64;
/// The chunk when a script runs: at most this many of its calls between two looks at the clock.
const SCRIPT_CHUNK: u64 = 16;

/// Simulated seconds between a run's snapshots: a fork re-simulates at most this much.
pub const SNAPSHOT_SECONDS: f64 = 0.25;

/// One controller's simulation.
pub struct Run {
    pub kind: ControllerKind,
    pub simulation: Simulation,
    /// Snapshots in time order, the first at t = 0 (or the oldest kept): where a fork starts.
    snapshots: Vec<Snapshot>,
    /// Wall-clock seconds spent stepping this run, and the steps taken, since it (re)started.
    wall_seconds: f64,
    steps_taken: u64,
}

impl Run {
    pub fn diverged(&self) -> Option<&crate::sim::Divergence> {
        match self.simulation.status() {
            Status::Diverged(d) => Some(d),
            Status::Running => None,
        }
    }

    /// Its divergence, if it had stopped by time `at` (by now with no time given): a view
    /// scrubbed back before the stop shows the run as it was.
    pub fn stopped_by(&self, at: Option<f64>) -> Option<&crate::sim::Divergence> {
        self.diverged().filter(|d| at.is_none_or(|t| t >= d.time))
    }

    /// The controller at the last snapshot at or before simulated time `time`, with that
    /// snapshot's time: a scrubbed time's observer weights, to within [`SNAPSHOT_SECONDS`].
    pub fn controller_at(&self, time: f64) -> Option<(f64, &dyn crate::control::Controller)> {
        let dt = self.simulation.config().simulation.dt;
        let step = (time / dt + 1e-9).floor() as u64;
        self.snapshots
            .iter()
            .rev()
            .find(|s| s.step() <= step)
            .map(|s| (s.step() as f64 * dt, s.controller()))
    }

    fn new(kind: ControllerKind, simulation: Simulation) -> Self {
        let snapshots = vec![simulation.snapshot()];
        Self {
            kind,
            simulation,
            snapshots,
            wall_seconds: 0.0,
            steps_taken: 0,
        }
    }

    /// What this run costs to simulate here: wall-clock milliseconds per simulated second,
    /// measured while the session steps it (None before a step since it started).
    pub fn wall_ms_per_simulated_second(&self) -> Option<f64> {
        let simulated = self.steps_taken as f64 * self.simulation.config().simulation.dt;
        (self.steps_taken > 0).then(|| 1e3 * self.wall_seconds / simulated)
    }

    /// Takes a snapshot when the last one is `SNAPSHOT_SECONDS` old, and forgets those older
    /// than the recorder's history (no fork can reach before it).
    fn keep_snapshots(&mut self) {
        let dt = self.simulation.config().simulation.dt;
        let interval = (SNAPSHOT_SECONDS / dt).round().max(1.0) as u64;
        let step = self.simulation.state().step;
        if self
            .snapshots
            .last()
            .is_none_or(|last| step >= last.step() + interval)
        {
            self.snapshots.push(self.simulation.snapshot());
        }
        let oldest = self
            .simulation
            .recorder()
            .values(crate::sim::Signal::Time)
            .next()
            .unwrap_or(0.0);
        let oldest_step = (oldest / dt).floor() as u64;
        // Keep the last snapshot at or before the oldest sample.
        let keep_from = self
            .snapshots
            .iter()
            .rposition(|s| s.step() <= oldest_step)
            .unwrap_or(0);
        self.snapshots.drain(..keep_from);
    }
}

/// Why a fork could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ForkError {
    #[error(transparent)]
    Build(#[from] BuildError),
    #[error(
        "a fork keeps the runs' structure; {} need a restart from t = 0",
        .0.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
    )]
    NeedsRestart(Vec<RestartReason>),
    #[error("t = {time} s is outside the kept history ({oldest} to {newest} s)")]
    OutsideHistory { time: f64, oldest: f64, newest: f64 },
}

/// What applying a configuration did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Applied {
    /// Gains or friction changed on the running simulations.
    Live,
    /// The runs were rebuilt from t = 0, for these reasons.
    Restarted(Vec<RestartReason>),
    /// Nothing changed.
    Unchanged,
}

pub struct Session {
    config: Config,
    runs: Vec<Run>,
}

fn build_runs(config: &Config) -> Result<Vec<Run>, BuildError> {
    let sim = &config.simulation;
    let capacity = (sim.horizon.max(HISTORY_SECONDS) * sim.record_rate).ceil() as usize + 1;
    let options = SimulationOptions {
        record_capacity: Some(capacity),
        ..Default::default()
    };
    config
        .controllers
        .iter()
        .map(|&kind| {
            Ok(Run::new(
                kind,
                Simulation::with_options(config, kind, options)?,
            ))
        })
        .collect()
}

impl Session {
    pub fn new(config: Config) -> Result<Self, BuildError> {
        let runs = build_runs(&config)?;
        Ok(Self { config, runs })
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The recorded signals of every run side by side as CSV: `t`, then each run's columns
    /// prefixed with its controller's name, rows matched by time. A run that stopped early
    /// leaves its cells empty.
    pub fn signals_csv(&self) -> String {
        let Some(longest) = self
            .runs
            .iter()
            .map(|r| r.simulation.recorder())
            .max_by_key(|r| r.len())
        else {
            return String::new();
        };
        let mut header = vec!["t".to_string()];
        let mut widths = Vec::with_capacity(self.runs.len());
        for run in &self.runs {
            let names = run.simulation.recorder().header();
            widths.push(names.len());
            header.extend(
                names
                    .iter()
                    .skip(1)
                    .map(|n| format!("{}.{n}", run.kind.name())),
            );
        }
        let mut out = header.join(",");
        out.push('\n');
        let tolerance = 0.5 * self.config().simulation.dt;
        let mut cursors = vec![0usize; self.runs.len()];
        for i in 0..longest.len() {
            let t = longest.value(Signal::Time, i);
            out.push_str(&t.to_string());
            for ((run, cursor), &width) in self.runs.iter().zip(&mut cursors).zip(&widths) {
                let recorder = run.simulation.recorder();
                let time = |i: usize| recorder.value(Signal::Time, i);
                while *cursor < recorder.len() && time(*cursor) < t - tolerance {
                    *cursor += 1;
                }
                let row = (*cursor < recorder.len() && (time(*cursor) - t).abs() <= tolerance)
                    .then(|| recorder.row(*cursor));
                for k in 1..width {
                    out.push(',');
                    if let Some(row) = &row {
                        out.push_str(&row[k].to_string());
                    }
                }
            }
            out.push('\n');
        }
        out
    }

    pub fn runs(&self) -> &[Run] {
        &self.runs
    }

    /// Simulated time of the runs still going (they move in lockstep), else of the furthest.
    pub fn time(&self) -> f64 {
        let running = self.runs.iter().filter(|r| r.diverged().is_none());
        running
            .map(|r| r.simulation.time())
            .reduce(f64::max)
            .or_else(|| {
                self.runs
                    .iter()
                    .map(|r| r.simulation.time())
                    .reduce(f64::max)
            })
            .unwrap_or(0.0)
    }

    /// Whether every run has stopped (diverged), so stepping does nothing.
    pub fn all_stopped(&self) -> bool {
        self.runs.iter().all(|r| r.diverged().is_some())
    }

    pub fn horizon_reached(&self) -> bool {
        self.runs
            .iter()
            .all(|r| r.diverged().is_some() || r.simulation.horizon_reached())
    }

    /// Applies a configuration: live where possible, else a rebuild from t = 0. On error the
    /// session is unchanged.
    pub fn apply(&mut self, config: Config) -> Result<Applied, BuildError> {
        config.validate()?;
        if config == self.config {
            return Ok(Applied::Unchanged);
        }
        let mut reasons = restart_reasons(&self.config, &config);
        // Samples added to a followed target at times the runs have passed: from t = 0.
        let (old, new) = (&self.config.path, &config.path);
        if reasons.is_empty() && follow_path::adds_to_the_past(old, new, self.time()) {
            reasons.push(RestartReason::Trajectory);
        }
        if reasons.is_empty() {
            for run in &mut self.runs {
                run.simulation.update_config(&config)?;
            }
            self.config = config;
            Ok(Applied::Live)
        } else {
            self.runs = build_runs(&config)?;
            self.config = config;
            Ok(Applied::Restarted(reasons))
        }
    }

    pub fn reset(&mut self) {
        for run in &mut self.runs {
            run.simulation.reset();
            run.snapshots = vec![run.simulation.snapshot()];
            (run.wall_seconds, run.steps_taken) = (0.0, 0);
        }
    }

    /// The span of simulated time every run can fork at: from the newest of the runs' oldest
    /// snapshots to the current time.
    pub fn forkable(&self) -> (f64, f64) {
        let oldest = self
            .runs
            .iter()
            .filter_map(|r| r.snapshots.first())
            .map(|s| s.step() as f64 * self.config.simulation.dt)
            .fold(0.0, f64::max);
        (oldest, self.time())
    }

    /// Goes back to simulated time `time` in every run (from the nearest snapshot before it,
    /// re-simulated to the exact step), keeps the history before it, and applies `config` from
    /// there on. With an unchanged configuration the runs then continue bit for bit as they
    /// would have. A change that needs a restart is refused; on error nothing changes.
    pub fn fork_at(&mut self, time: f64, config: Config) -> Result<(), ForkError> {
        config.validate().map_err(BuildError::from)?;
        let reasons = restart_reasons(&self.config, &config);
        if !reasons.is_empty() {
            return Err(ForkError::NeedsRestart(reasons));
        }
        let (oldest, newest) = self.forkable();
        let dt = self.config.simulation.dt;
        if !(time >= oldest - 0.5 * dt && time <= newest + 0.5 * dt) {
            return Err(ForkError::OutsideHistory {
                time,
                oldest,
                newest,
            });
        }
        let target = (time / dt).round() as u64;
        for run in &mut self.runs {
            let Some(index) = run.snapshots.iter().rposition(|s| s.step() <= target) else {
                continue;
            };
            run.snapshots.truncate(index + 1);
            run.simulation.restore(&run.snapshots[index]);
            let behind = target - run.snapshots[index].step();
            // A run that diverged before `time` stops again where it did.
            let _ = run.simulation.step(behind);
        }
        for run in &mut self.runs {
            run.simulation.update_config(&config)?;
        }
        self.config = config;
        Ok(())
    }

    /// Advances every run by up to `steps` integration steps, round-robin in chunks so they
    /// stay in lockstep, stopping when `budget` seconds of wall time are spent. Returns the steps
    /// taken by the runs still going. A run that diverges stops; the others go on.
    pub fn step_for(&mut self, steps: u64, budget: f64) -> u64 {
        let started = Instant::now();
        let mut taken = 0;
        // A script's call may take up to its time limit: the clock is read more often.
        let scripted = self.runs.iter().any(|run| run.simulation.is_scripted());
        let most = if scripted { SCRIPT_CHUNK } else { CHUNK };
        while taken < steps && !self.all_stopped() {
            let chunk = (steps - taken).min(most);
            for run in &mut self.runs {
                // A divergence stops only its run: it is kept in the run's status, which the
                // UI shows, and the loop skips the run from then on.
                if run.diverged().is_none() {
                    let before = Instant::now();
                    if let Err(divergence) = run.simulation.step(chunk) {
                        debug_assert_eq!(run.diverged(), Some(&divergence));
                    }
                    run.wall_seconds += before.elapsed().as_secs_f64();
                    run.steps_taken += chunk;
                }
                run.keep_snapshots();
            }
            taken += chunk;
            if started.elapsed().as_secs_f64() >= budget {
                break;
            }
        }
        taken
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::paper_friction;

    #[test]
    fn the_signals_csv_matches_rows_by_time_and_leaves_a_stopped_run_empty() {
        // A control period of 1 ms is beyond the L2 laws' hold limit: they diverge early,
        // PD goes on.
        let config = paper_friction()
            .with_override("simulation.control_period=1e-3")
            .unwrap();
        let mut session = Session::new(config).unwrap();
        session.step_for(3000, f64::INFINITY);
        let csv = session.signals_csv();
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header[0], "t");
        assert!(header.contains(&"pd.q1") && header.contains(&"proposed.dhat2"));
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        let pd = session
            .runs()
            .iter()
            .find(|r| r.kind == ControllerKind::Pd)
            .unwrap();
        assert_eq!(rows.len(), pd.simulation.recorder().len());
        assert!(rows.iter().all(|row| row.len() == header.len()));
        let l2 = header.iter().position(|h| *h == "l2.e1").unwrap();
        let l2_run = session
            .runs()
            .iter()
            .find(|r| r.kind == ControllerKind::L2)
            .unwrap();
        assert!(l2_run.diverged().is_some());
        let filled = rows.iter().filter(|row| !row[l2].is_empty()).count();
        assert_eq!(filled, l2_run.simulation.recorder().len());
        assert!(
            rows.last().unwrap()[l2].is_empty(),
            "the stopped run's cells stay empty"
        );
        let e1 = header.iter().position(|h| *h == "pd.e1").unwrap();
        let last = pd.simulation.recorder().len() - 1;
        let value = pd
            .simulation
            .recorder()
            .value(Signal::Joint(crate::sim::JointSignal::Error, 0), last);
        assert_eq!(rows[last][e1], value.to_string());
    }

    #[test]
    fn runs_stay_in_lockstep_and_gain_changes_apply_live() {
        let mut session = Session::new(paper_friction()).unwrap();
        assert_eq!(session.runs().len(), 5);
        session.step_for(1000, 10.0);
        assert!(
            session
                .runs()
                .iter()
                .all(|r| r.simulation.time() == session.time())
        );
        let changed = session.config().with_override("control.c=30").unwrap();
        assert_eq!(session.apply(changed).unwrap(), Applied::Live);
        assert!((session.time() - 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_run_s_cost_is_measured_while_stepped_and_starts_over_on_reset() {
        let mut session = Session::new(paper_friction()).unwrap();
        assert!(
            session
                .runs()
                .iter()
                .all(|r| r.wall_ms_per_simulated_second().is_none())
        );
        session.step_for(1000, 10.0);
        for run in session.runs() {
            let cost = run.wall_ms_per_simulated_second().unwrap();
            assert!(cost.is_finite() && cost >= 0.0, "{cost}");
        }
        session.reset();
        assert!(
            session
                .runs()
                .iter()
                .all(|r| r.wall_ms_per_simulated_second().is_none())
        );
    }

    #[test]
    fn structural_changes_restart_with_a_reason_and_errors_change_nothing() {
        let mut session = Session::new(paper_friction()).unwrap();
        session.step_for(100, 10.0);
        let more = session
            .config()
            .with_override("control.observer.memberships=7")
            .unwrap();
        assert_eq!(
            session.apply(more.clone()).unwrap(),
            Applied::Restarted(vec![RestartReason::Memberships])
        );
        assert_eq!(session.time(), 0.0);
        let mut bad = more.clone();
        bad.simulation.dt = -1.0;
        assert!(session.apply(bad).is_err());
        assert_eq!(session.config(), &more);
    }

    #[test]
    fn a_diverging_run_stops_and_the_others_go_on() {
        let mut config = paper_friction();
        config.controllers = vec![ControllerKind::Pd, ControllerKind::L2];
        config.simulation.control_period = Some(1e-3);
        let mut session = Session::new(config).unwrap();
        session.step_for(20_000, 10.0);
        let l2 = &session.runs()[1];
        assert!(
            l2.diverged().is_some(),
            "L2 at Ts = 1e-3 s is beyond its limit"
        );
        assert!(session.runs()[0].diverged().is_none());
        assert!(
            (session.time() - 2.0).abs() < 1e-9,
            "PD went on to {}",
            session.time()
        );
    }

    #[test]
    fn the_budget_stops_an_unbounded_request() {
        let mut session = Session::new(paper_friction()).unwrap();
        let taken = session.step_for(u64::MAX, 0.005);
        assert!(
            taken > 0 && taken < u64::MAX,
            "stepping must end on the budget"
        );
        assert_eq!(taken % CHUNK, 0);
    }
}
