//! A tuning in the background (argmin's Nelder-Mead, see `fuzzyarm-tune`), as a [`Job`]: a
//! thread natively, one batch worker or frame slices in the browser. A robust tuning then
//! checks its start and its best on plants it was not tuned on ([`TuneSpec::fresh`]), as the
//! command line does: natively on the same thread, in the browser on the batch workers (a
//! point each) or in the frames.

use super::job::{Job, Runner, State, Task, Work};
use crate::config::Config;
use fuzzyarm_tune::{Evaluation, Progress, TuneSpec, Tuner};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::AtomicBool;

/// Wall time an auto-tune may take of each frame in the browser, s; an iteration (one to a few
/// runs) is never split, so a frame may take longer.
pub const TUNE_BUDGET_SECONDS: f64 = 0.05;

/// The status's error when the tuning's work stopped unexpectedly.
pub const STOPPED: &str = "the tuning stopped unexpectedly";

/// What a tuning reports.
pub enum TuneUpdate {
    /// The start, evaluated.
    Started(Box<Evaluation>),
    /// An iteration's progress, and the best so far.
    Stepped(Progress, Option<Box<Evaluation>>),
    /// A robust tuning's start and best on fresh plants, or why they could not be checked.
    Checked(Result<Box<FreshCheck>, String>),
    /// Why it could not start.
    Failed(String),
}

/// A robust tuning's start and best evaluated on fresh plants.
pub struct FreshCheck {
    /// The tuning's spec over the fresh plants.
    pub spec: TuneSpec,
    pub start: Evaluation,
    pub best: Evaluation,
    /// Wall seconds the check took.
    pub seconds: f64,
}

impl FreshCheck {
    /// Evaluates the start's and the best's values on the fresh plants of `spec`; None if
    /// `cancelled` turns true first.
    #[cfg(not(target_arch = "wasm32"))]
    fn run(
        base: &Config,
        spec: &TuneSpec,
        [start, best]: [&[f64]; 2],
        cancelled: impl Fn() -> bool,
    ) -> Option<Result<Self, String>> {
        let started = web_time::Instant::now();
        let Some(fresh) = spec.fresh() else {
            return Some(Err("the tuning is not over uncertain plants".into()));
        };
        let start = fuzzyarm_tune::evaluate(base, &fresh, start);
        if cancelled() {
            return None;
        }
        let best = fuzzyarm_tune::evaluate(base, &fresh, best);
        Some(start.and_then(|start| {
            Ok(Self {
                start,
                best: best?,
                spec: fresh,
                seconds: started.elapsed().as_secs_f64(),
            })
        }))
    }
}

/// A tuning: the tuner once the start is evaluated.
pub struct TuneWork {
    base: Config,
    spec: TuneSpec,
    #[cfg(target_arch = "wasm32")]
    engine: page::PageTune,
}

/// Evaluates the start; None (reported) if the tuning cannot start.
fn begin(base: &Config, spec: &TuneSpec, report: &mut dyn FnMut(TuneUpdate)) -> Option<Tuner> {
    match Tuner::new(base, spec.clone()) {
        Ok(tuner) => {
            report(TuneUpdate::Started(Box::new(tuner.start().clone())));
            Some(tuner)
        }
        Err(error) => {
            report(TuneUpdate::Failed(error.to_string()));
            None
        }
    }
}

impl TuneWork {
    fn new(base: &Config, spec: &TuneSpec) -> Self {
        Self {
            base: base.clone(),
            spec: spec.clone(),
            #[cfg(target_arch = "wasm32")]
            engine: page::PageTune::new(base, spec),
        }
    }
}

impl Work for TuneWork {
    type Update = TuneUpdate;

    #[cfg(not(target_arch = "wasm32"))]
    fn run(self, report: super::job::Report<'_, Self::Update>, cancel: &AtomicBool) -> bool {
        let Some(mut tuner) = begin(&self.base, &self.spec, &mut |update| {
            report(update);
        }) else {
            return true;
        };
        loop {
            let progress = tuner.step();
            let best = tuner.best().map(Box::new);
            if !report(TuneUpdate::Stepped(progress, best)) {
                return false;
            }
            let cancelled = cancel.load(std::sync::atomic::Ordering::Relaxed);
            if cancelled {
                return false;
            }
            if progress.finished {
                break;
            }
        }
        if let (Some(_), Some(best)) = (&self.spec.robust, tuner.best()) {
            let points = [tuner.start().values.as_slice(), best.values.as_slice()];
            let cancelled = || cancel.load(std::sync::atomic::Ordering::Relaxed);
            return match FreshCheck::run(&self.base, &self.spec, points, cancelled) {
                Some(checked) => report(TuneUpdate::Checked(checked.map(Box::new))),
                None => false,
            };
        }
        true
    }

    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool {
        self.engine.advance(&self.base, &self.spec, budget, report)
    }

    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> Runner {
        self.engine.runner()
    }
}

/// How the page tunes: on one of its workers (Nelder-Mead's iterations depend on each other,
/// so one worker runs them all), or in its frames; then, when robust, the fresh check.
#[cfg(target_arch = "wasm32")]
mod page {
    use super::super::pool::Batch;
    use super::{FreshCheck, TuneUpdate, begin};
    use crate::app::workbench::job::Runner;
    use crate::config::Config;
    use fuzzyarm_tune::batch::{Reply, Task};
    use fuzzyarm_tune::{Evaluation, TuneSpec, Tuner};

    pub struct PageTune {
        phase: Phase,
        /// The start's and the best's values as reported: the points the check evaluates.
        points: [Option<Vec<f64>>; 2],
    }

    enum Phase {
        Worker(Batch),
        Frames {
            tuner: Option<Box<Tuner>>,
            why: String,
        },
        Check(Box<Check>),
    }

    /// The fresh check under way: a task per point on the workers, or a point per frame.
    struct Check {
        fresh: TuneSpec,
        points: [Vec<f64>; 2],
        evaluations: [Option<Evaluation>; 2],
        workers: Option<Batch>,
        why_frames: String,
        started: web_time::Instant,
    }

    impl PageTune {
        pub fn new(base: &Config, spec: &TuneSpec) -> Self {
            let phase = match Task::tune(base, spec).and_then(|task| Batch::submit(&[task])) {
                Ok(batch) => Phase::Worker(batch),
                Err(why) => Phase::Frames { tuner: None, why },
            };
            Self {
                phase,
                points: [None, None],
            }
        }

        pub fn runner(&self) -> Runner {
            match &self.phase {
                Phase::Worker(_) => Runner::Workers(1),
                Phase::Frames { why, .. } => Runner::Frames(why.clone()),
                Phase::Check(check) => match &check.workers {
                    Some(batch) => Runner::Workers(batch.workers().clamp(1, 2)),
                    None => Runner::Frames(check.why_frames.clone()),
                },
            }
        }

        pub fn advance(
            &mut self,
            base: &Config,
            spec: &TuneSpec,
            budget: f64,
            report: &mut dyn FnMut(TuneUpdate),
        ) -> bool {
            if let Phase::Check(check) = &mut self.phase {
                return check.advance(base, report);
            }
            let points = &mut self.points;
            let mut noting = |update: TuneUpdate| {
                match &update {
                    TuneUpdate::Started(start) => points[0] = Some(start.values.clone()),
                    TuneUpdate::Stepped(_, best) => {
                        points[1] = best.as_ref().map(|best| best.values.clone())
                    }
                    _ => {}
                }
                report(update)
            };
            let ended = match self.phase.tune(base, spec, budget, &mut noting) {
                Some(ended) => ended,
                None => return false,
            };
            if !ended {
                return false;
            }
            let (Some(fresh), [Some(start), Some(best)]) = (spec.fresh(), self.points.clone())
            else {
                return true;
            };
            self.phase = Phase::Check(Box::new(Check::start(base, fresh, [start, best])));
            false
        }
    }

    impl Phase {
        /// Tunes on; whether the tuning ended, or None when it moved from the worker to the
        /// frames (it is deterministic, so it ends the same).
        fn tune(
            &mut self,
            base: &Config,
            spec: &TuneSpec,
            budget: f64,
            report: &mut dyn FnMut(TuneUpdate),
        ) -> Option<bool> {
            match self {
                Phase::Worker(batch) => match collect(batch, base, spec, report) {
                    Ok(ended) => Some(ended),
                    Err(why) => {
                        *self = Phase::Frames { tuner: None, why };
                        None
                    }
                },
                Phase::Frames { tuner, .. } => {
                    let Some(tuner) = tuner else {
                        // The start's run is this frame's work.
                        *tuner = begin(base, spec, report).map(Box::new);
                        return Some(tuner.is_none());
                    };
                    let started = web_time::Instant::now();
                    let progress = loop {
                        let progress = tuner.step();
                        if progress.finished || started.elapsed().as_secs_f64() >= budget {
                            break progress;
                        }
                    };
                    report(TuneUpdate::Stepped(progress, tuner.best().map(Box::new)));
                    Some(progress.finished)
                }
                Phase::Check(_) => Some(true),
            }
        }
    }

    /// Takes in the worker's reports: whether the tuning ended, or why the worker failed.
    fn collect(
        batch: &mut Batch,
        base: &Config,
        spec: &TuneSpec,
        report: &mut dyn FnMut(TuneUpdate),
    ) -> Result<bool, String> {
        let mut ended = false;
        for (_, reply) in batch.poll()? {
            match reply {
                Reply::TuneStarted(start) => {
                    report(TuneUpdate::Started(Box::new(start.evaluation(base, spec)?)))
                }
                Reply::TuneStepped { progress, best } => {
                    let best = best.map(|best| best.evaluation(base, spec)).transpose()?;
                    report(TuneUpdate::Stepped(progress, best.map(Box::new)));
                    ended |= progress.finished;
                }
                // The tuning could not start: the same reason the frames would find.
                Reply::Failed(why) => {
                    report(TuneUpdate::Failed(why));
                    ended = true;
                }
                _ => {}
            }
        }
        Ok(ended)
    }

    impl Check {
        fn start(base: &Config, fresh: TuneSpec, points: [Vec<f64>; 2]) -> Self {
            let submitted =
                Task::evaluations(base, &fresh, &points).and_then(|tasks| Batch::submit(&tasks));
            let (workers, why_frames) = match submitted {
                Ok(batch) => (Some(batch), String::new()),
                Err(why) => (None, why),
            };
            Self {
                fresh,
                points,
                evaluations: [None, None],
                workers,
                why_frames,
                started: web_time::Instant::now(),
            }
        }

        /// Collects the workers' evaluations, or evaluates a point in this frame; whether
        /// the check ended (reported).
        fn advance(&mut self, base: &Config, report: &mut dyn FnMut(TuneUpdate)) -> bool {
            if let Err(why) = self.gather(base) {
                report(TuneUpdate::Checked(Err(why)));
                return true;
            }
            let [Some(start), Some(best)] = &self.evaluations else {
                return false;
            };
            report(TuneUpdate::Checked(Ok(Box::new(FreshCheck {
                spec: self.fresh.clone(),
                start: start.clone(),
                best: best.clone(),
                seconds: self.started.elapsed().as_secs_f64(),
            }))));
            true
        }

        fn gather(&mut self, base: &Config) -> Result<(), String> {
            if let Some(batch) = &mut self.workers {
                match batch.poll() {
                    Ok(replies) => {
                        for (index, reply) in replies {
                            match reply {
                                Reply::Evaluated(evaluation) => {
                                    self.evaluations[index] =
                                        Some(evaluation.evaluation(base, &self.fresh)?)
                                }
                                Reply::Failed(why) => return Err(why),
                                _ => {}
                            }
                        }
                        return Ok(());
                    }
                    Err(why) => {
                        self.workers = None;
                        self.why_frames = why;
                    }
                }
            }
            // One point's plants a frame.
            if let Some(index) = self.evaluations.iter().position(Option::is_none) {
                let evaluation = fuzzyarm_tune::evaluate(base, &self.fresh, &self.points[index])?;
                self.evaluations[index] = Some(evaluation);
            }
            Ok(())
        }
    }
}

/// What a tuning has reported so far.
pub struct TuneTask {
    pub spec: TuneSpec,
    pub base: Config,
    pub start: Option<Evaluation>,
    pub best: Option<Evaluation>,
    pub progress: Option<Progress>,
    /// Wall seconds the search took, and where it ran, once it finished (a check may follow
    /// elsewhere).
    pub tuned_seconds: Option<f64>,
    pub tuned_runner: Option<Runner>,
    /// A robust tuning's check on fresh plants, or why it could not be made.
    pub fresh: Option<Result<FreshCheck, String>>,
    /// Why the tuning could not start, or stopped.
    pub error: Option<String>,
    job: Job<TuneWork>,
}

impl Task for TuneTask {
    super::job::job_in_field!(TuneWork);
    /// In the browser, a poll steps the search for about its budget (at least one iteration, a
    /// few runs); a cancel stops after the iteration under way, and the best so far stays.
    fn arrived(&mut self, updates: Vec<TuneUpdate>, runner: &Runner) {
        for update in updates {
            self.take(update, runner);
        }
    }
}

impl TuneTask {
    pub fn start(base: &Config, spec: TuneSpec) -> Self {
        let work = TuneWork::new(base, &spec);
        Self {
            spec,
            base: base.clone(),
            start: None,
            best: None,
            progress: None,
            tuned_seconds: None,
            tuned_runner: None,
            fresh: None,
            error: None,
            job: Job::start(work),
        }
    }

    /// Whether the work stopped without finishing, and without a reason of its own ([`STOPPED`]
    /// in the status; the window says it in the UI's language).
    pub fn stopped(&self) -> bool {
        self.state() == State::Stopped && self.error.is_none()
    }

    /// Whether the search finished and its best is being checked on fresh plants.
    pub fn checking(&self) -> bool {
        self.running()
            && self.tuned_seconds.is_some()
            && self.spec.robust.is_some()
            && self.best.is_some()
            && self.fresh.is_none()
    }

    /// Takes in an update; `runner` ran the work before it came (in the page, the job has
    /// moved on to the check by then).
    fn take(&mut self, update: TuneUpdate, runner: &Runner) {
        match update {
            TuneUpdate::Started(start) => self.start = Some(*start),
            TuneUpdate::Stepped(progress, best) => {
                self.progress = Some(progress);
                self.best = best.map(|b| *b);
                if progress.finished {
                    self.tuned_seconds = Some(self.job.elapsed());
                    self.tuned_runner = Some(runner.clone());
                }
            }
            TuneUpdate::Checked(checked) => self.fresh = Some(checked.map(|c| *c)),
            TuneUpdate::Failed(error) => self.error = Some(error),
        }
    }
}
