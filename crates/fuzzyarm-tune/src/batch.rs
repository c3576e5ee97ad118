//! Batch work for another thread that shares no memory with the caller: a page's Web Workers.
//! A [`Task`] is self-contained (the configuration travels with it), and a worker answers it
//! with [`Reply`]s. [`serve`] is the whole worker: bytes in, bytes out.
//!
//! The encoding is postcard (serde, binary): a float crosses as its eight bytes, so a worker's
//! metrics are the bits a run on the page's thread gives, infinities and NaN included, which
//! JSON cannot carry. The configuration inside a task is its JSON document, as a file holds
//! it (postcard cannot skip the document's optional fields), read back with serde_json's
//! exact float parsing.

use crate::robust::{self, Trace, TracedRun};
use crate::sweep::{self, Cell, CellOutcome, SweepSpec};
use crate::{Evaluation, Progress, RobustEvaluation, TuneSpec, Tuner, configure};
use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::{L2Bound, Metrics};
use fuzzyarm_core::sim::Divergence;
use fuzzyarm_core::uncertainty::Uncertainty;
use serde::{Deserialize, Serialize};

/// The protocol's version: a worker script of another build says so in its first reply, and
/// the page does not use it.
pub const PROTOCOL: u32 = 3;

/// One piece of work.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Task {
    /// Cell `index` of the map `spec` over the configuration `base` (a JSON document).
    Cell {
        base: String,
        spec: SweepSpec,
        index: usize,
    },
    /// A whole tuning of `base` (a JSON document) by `spec` (a JSON document too: a robust
    /// one holds tagged distributions, which postcard cannot read back): Nelder-Mead's
    /// iterations depend on each other, so one worker runs it and reports after each one.
    Tune { base: String, spec: String },
    /// The point `values` of a tuning `spec` (a JSON document) over `base`, evaluated: a
    /// robust tuning's start or best on its fresh plants ([`TuneSpec::fresh`]).
    Evaluate {
        base: String,
        spec: String,
        values: Vec<f64>,
    },
    /// Sample `index` of the uncertainty (a JSON document: postcard cannot read its tagged
    /// distributions back) over `base`, or the nominal plant for None, with its trace.
    Trace {
        base: String,
        uncertainty: String,
        controller: ControllerKind,
        index: Option<usize>,
    },
}

impl Task {
    /// Cell `index` of a map.
    pub fn cell(base: &Config, spec: &SweepSpec, index: usize) -> Result<Self, String> {
        Ok(Task::Cell {
            base: document(base)?,
            spec: spec.clone(),
            index,
        })
    }

    /// Every cell of a map, in order (the document written once).
    pub fn cells(base: &Config, spec: &SweepSpec) -> Result<Vec<Self>, String> {
        let base = document(base)?;
        Ok((0..spec.cell_count())
            .map(|index| Task::Cell {
                base: base.clone(),
                spec: spec.clone(),
                index,
            })
            .collect())
    }

    /// Every run of a robustness view: for each controller, the nominal plant and each sample.
    pub fn traces(
        base: &Config,
        uncertainty: &Uncertainty,
        controllers: &[ControllerKind],
    ) -> Result<Vec<Self>, String> {
        let (base, uncertainty_document) = (
            document(base)?,
            serde_json::to_string(uncertainty)
                .map_err(|error| format!("the uncertainty: {error}"))?,
        );
        Ok(robust::traced_runs(controllers, uncertainty.samples)
            .into_iter()
            .map(|(controller, index)| Task::Trace {
                base: base.clone(),
                uncertainty: uncertainty_document.clone(),
                controller,
                index,
            })
            .collect())
    }

    pub fn tune(base: &Config, spec: &TuneSpec) -> Result<Self, String> {
        Ok(Task::Tune {
            base: document(base)?,
            spec: spec_document(spec)?,
        })
    }

    /// Evaluations of the points `values` by `spec`, one task each.
    pub fn evaluations(
        base: &Config,
        spec: &TuneSpec,
        points: &[Vec<f64>],
    ) -> Result<Vec<Self>, String> {
        let (base, spec) = (document(base)?, spec_document(spec)?);
        Ok(points
            .iter()
            .map(|values| Task::Evaluate {
                base: base.clone(),
                spec: spec.clone(),
                values: values.clone(),
            })
            .collect())
    }
}

fn spec_document(spec: &TuneSpec) -> Result<String, String> {
    serde_json::to_string(spec).map_err(|error| format!("the tuning: {error}"))
}

fn read_spec(text: &str) -> Result<TuneSpec, String> {
    serde_json::from_str(text).map_err(|error| format!("the tuning: {error}"))
}

fn document(config: &Config) -> Result<String, String> {
    serde_json::to_string(config).map_err(|error| format!("the configuration: {error}"))
}

fn read_document(text: &str) -> Result<Config, String> {
    serde_json::from_str(text).map_err(|error| format!("the configuration: {error}"))
}

/// What a worker says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Reply {
    /// The first message of a worker that has started, with its [`PROTOCOL`].
    Ready { protocol: u32 },
    /// A map's cell: the task's only reply.
    Cell { index: usize, cell: CellReply },
    /// The tuning's start, evaluated.
    TuneStarted(EvaluationReply),
    /// An iteration's progress and the best so far; the last one is `finished`.
    TuneStepped {
        progress: Progress,
        best: Option<EvaluationReply>,
    },
    /// A robustness view's run: the task's only reply.
    Trace(TraceReply),
    /// A point evaluated: the task's only reply.
    Evaluated(EvaluationReply),
    /// The task could not be done: it could not be read, or the tuning could not start.
    Failed(String),
}

/// A [`TracedRun`] as a worker sends it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceReply {
    controller: ControllerKind,
    index: Option<usize>,
    metrics: MetricsReply,
    divergence: Option<Divergence>,
    trace: Trace,
}

impl From<TracedRun> for TraceReply {
    fn from(run: TracedRun) -> Self {
        Self {
            controller: run.controller,
            index: run.index,
            metrics: MetricsReply(run.metrics),
            divergence: run.divergence,
            trace: run.trace,
        }
    }
}

impl From<TraceReply> for TracedRun {
    fn from(reply: TraceReply) -> Self {
        Self {
            controller: reply.controller,
            index: reply.index,
            metrics: reply.metrics.0,
            divergence: reply.divergence,
            trace: reply.trace,
        }
    }
}

impl Reply {
    /// The task's last reply.
    pub fn ends_task(&self) -> bool {
        match self {
            Reply::Ready { .. } | Reply::TuneStarted(_) => false,
            Reply::TuneStepped { progress, .. } => progress.finished,
            Reply::Cell { .. } | Reply::Trace(_) | Reply::Evaluated(_) | Reply::Failed(_) => true,
        }
    }
}

/// Encodes a task or a reply.
pub fn encode<T: Serialize>(message: &T) -> Vec<u8> {
    // A Vec's writer cannot fail, and every field of these types encodes.
    postcard::to_stdvec(message).unwrap_or_default()
}

pub fn decode_task(bytes: &[u8]) -> Result<Task, String> {
    postcard::from_bytes(bytes).map_err(|error| format!("a task that does not decode: {error}"))
}

pub fn decode_reply(bytes: &[u8]) -> Result<Reply, String> {
    postcard::from_bytes(bytes).map_err(|error| format!("a reply that does not decode: {error}"))
}

/// The worker: does the task `bytes` encode, handing each reply's bytes to `send` as it goes.
pub fn serve(bytes: &[u8], send: &mut dyn FnMut(Vec<u8>)) {
    let mut reply = |reply: Reply| send(encode(&reply));
    let task = match decode_task(bytes) {
        Ok(task) => task,
        Err(error) => return reply(Reply::Failed(error)),
    };
    match task {
        Task::Cell { base, spec, index } => match read_document(&base) {
            Ok(base) => {
                let cell = sweep::evaluate_cell(&base, &spec, index);
                reply(Reply::Cell {
                    index,
                    cell: CellReply::from(&cell),
                });
            }
            Err(error) => reply(Reply::Failed(error)),
        },
        Task::Trace {
            base,
            uncertainty,
            controller,
            index,
        } => {
            let run = read_document(&base).and_then(|base| {
                let uncertainty: Uncertainty = serde_json::from_str(&uncertainty)
                    .map_err(|error| format!("the uncertainty: {error}"))?;
                robust::run_traced(&base, &uncertainty, controller, index)
            });
            match run {
                Ok(run) => reply(Reply::Trace(TraceReply::from(run))),
                Err(error) => reply(Reply::Failed(error)),
            }
        }
        Task::Evaluate { base, spec, values } => {
            let evaluation = read_document(&base)
                .and_then(|base| crate::evaluate(&base, &read_spec(&spec)?, &values));
            match evaluation {
                Ok(evaluation) => reply(Reply::Evaluated(EvaluationReply::from(&evaluation))),
                Err(error) => reply(Reply::Failed(error)),
            }
        }
        Task::Tune { base, spec } => {
            let tuner = read_document(&base).and_then(|base| {
                Tuner::new(&base, read_spec(&spec)?).map_err(|error| error.to_string())
            });
            let mut tuner = match tuner {
                Ok(tuner) => tuner,
                Err(error) => return reply(Reply::Failed(error)),
            };
            reply(Reply::TuneStarted(EvaluationReply::from(tuner.start())));
            loop {
                let progress = tuner.step();
                let best = tuner.best().as_ref().map(EvaluationReply::from);
                reply(Reply::TuneStepped { progress, best });
                if progress.finished {
                    break;
                }
            }
        }
    }
}

/// [`Metrics`] field by field (serde's remote derive): its own serde form is the CLI's JSON
/// map, which postcard (not self-describing) cannot read back. A field added to `Metrics` does
/// not compile here until it is carried.
#[derive(Serialize, Deserialize)]
#[serde(remote = "Metrics")]
struct MetricsFields {
    max_abs_e: Vec<f64>,
    max_abs_de_after_settle: Vec<f64>,
    rms_e: Vec<f64>,
    max_abs_e_after_2s: Vec<f64>,
    peak_abs_tau: Vec<f64>,
    tau_pp_after_2s: Vec<f64>,
    chattering_index: Vec<f64>,
    max_abs_tau_rate: Vec<f64>,
    rms_dhat_error_after_1s: Option<Vec<f64>>,
    l2_bound: Option<L2Bound>,
    simulated_seconds: f64,
    sim_seconds_per_wall_second: f64,
}

/// [`Metrics`] as a worker sends them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetricsReply(#[serde(with = "MetricsFields")] Metrics);

impl MetricsReply {
    pub fn new(metrics: Metrics) -> Self {
        Self(metrics)
    }

    pub fn metrics(&self) -> &Metrics {
        &self.0
    }

    pub fn into_metrics(self) -> Metrics {
        self.0
    }
}

/// A [`Cell`] as a worker sends it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellReply {
    x: f64,
    y: f64,
    outcome: CellOutcome,
    rejected: bool,
    metrics: Option<MetricsReply>,
}

impl From<&Cell> for CellReply {
    fn from(cell: &Cell) -> Self {
        Self {
            x: cell.x,
            y: cell.y,
            outcome: cell.outcome.clone(),
            rejected: cell.rejected,
            metrics: cell.metrics.as_deref().cloned().map(MetricsReply),
        }
    }
}

impl From<CellReply> for Cell {
    fn from(reply: CellReply) -> Self {
        Self {
            x: reply.x,
            y: reply.y,
            outcome: reply.outcome,
            rejected: reply.rejected,
            metrics: reply.metrics.map(|MetricsReply(m)| Box::new(m)),
        }
    }
}

/// An [`Evaluation`] as a worker sends it: without its configuration, which the page makes
/// again from the values ([`EvaluationReply::evaluation`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvaluationReply {
    cost: f64,
    feasible: bool,
    metrics: MetricsReply,
    divergence: Option<Divergence>,
    violated: Vec<String>,
    violation: f64,
    robust: Option<RobustEvaluation>,
    values: Vec<f64>,
}

impl From<&Evaluation> for EvaluationReply {
    fn from(evaluation: &Evaluation) -> Self {
        Self {
            cost: evaluation.cost,
            feasible: evaluation.feasible,
            metrics: MetricsReply(evaluation.metrics.clone()),
            divergence: evaluation.divergence.clone(),
            violated: evaluation.violated.clone(),
            violation: evaluation.violation,
            robust: evaluation.robust.clone(),
            values: evaluation.values.clone(),
        }
    }
}

impl EvaluationReply {
    /// The evaluation, its configuration made from `base` as the worker made it.
    pub fn evaluation(self, base: &Config, spec: &TuneSpec) -> Result<Evaluation, String> {
        let config = configure(base, &spec.parameters, &self.values)?;
        Ok(Evaluation {
            cost: self.cost,
            feasible: self.feasible,
            metrics: self.metrics.0,
            divergence: self.divergence,
            violated: self.violated,
            violation: self.violation,
            robust: self.robust,
            config,
            values: self.values,
        })
    }
}
