//! The workbench's long jobs, a sweep map and an auto-tune, done away from the frame: natively
//! on threads (the map on a rayon pool), in the browser a slice of each frame (a page has one
//! thread). Either way the frame only collects what is done, so the page stays responsive.

use crate::config::Config;
#[cfg(target_arch = "wasm32")]
use fuzzyarm_tune::sweep::SweepJob;
use fuzzyarm_tune::sweep::{SweepMap, SweepSpec};
use fuzzyarm_tune::{Evaluation, Progress, TuneSpec, Tuner};
use web_time::Instant;

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    Arc,
    atomic::{AtomicBool, Ordering},
    mpsc,
};

/// A sweep map being computed.
pub struct SweepTask {
    pub map: SweepMap,
    /// The configuration the map was computed on.
    pub base: Config,
    started: Instant,
    /// Wall seconds the map took, once complete.
    pub seconds: Option<f64>,
    pub cancelled: bool,
    /// Why the map stopped short, if it did.
    pub failure: Option<String>,
    engine: SweepEngine,
}

enum SweepEngine {
    #[cfg(not(target_arch = "wasm32"))]
    Threads {
        cells: mpsc::Receiver<(usize, fuzzyarm_tune::sweep::Cell)>,
        cancel: Arc<AtomicBool>,
    },
    #[cfg(target_arch = "wasm32")]
    Frames(Box<SweepJob>),
    /// Finished or cancelled.
    Idle,
}

/// Threads a sweep runs on natively: all cores but one, which the live runs and the frame keep.
#[cfg(not(target_arch = "wasm32"))]
pub fn sweep_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().saturating_sub(1).max(1))
}

impl SweepTask {
    pub fn start(base: &Config, spec: SweepSpec) -> Self {
        let map = SweepMap::new(spec.clone());
        #[cfg(not(target_arch = "wasm32"))]
        let engine = {
            let (sender, cells) = mpsc::channel();
            let cancel = Arc::new(AtomicBool::new(false));
            let (stop, base) = (cancel.clone(), base.clone());
            std::thread::spawn(move || {
                use rayon::prelude::*;
                let Ok(pool) = rayon::ThreadPoolBuilder::new()
                    .num_threads(sweep_threads())
                    .build()
                else {
                    return;
                };
                pool.install(|| {
                    (0..spec.cell_count()).into_par_iter().for_each_with(
                        sender,
                        |sender, index| {
                            if stop.load(Ordering::Relaxed) {
                                return;
                            }
                            let cell = fuzzyarm_tune::sweep::evaluate_cell(&base, &spec, index);
                            // The task is gone: nobody wants the rest.
                            if sender.send((index, cell)).is_err() {
                                stop.store(true, Ordering::Relaxed);
                            }
                        },
                    );
                });
            });
            SweepEngine::Threads { cells, cancel }
        };
        #[cfg(target_arch = "wasm32")]
        let engine = SweepEngine::Frames(Box::new(SweepJob::new(base, spec)));
        Self {
            map,
            base: base.clone(),
            started: Instant::now(),
            seconds: None,
            cancelled: false,
            failure: None,
            engine,
        }
    }

    pub fn running(&self) -> bool {
        !matches!(self.engine, SweepEngine::Idle)
    }

    /// Wall seconds since the start, or what the map took.
    pub fn elapsed(&self) -> f64 {
        self.seconds
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Collects finished cells; in the browser, works for about `budget` seconds first.
    pub fn poll(&mut self, budget: f64) {
        match &mut self.engine {
            #[cfg(not(target_arch = "wasm32"))]
            SweepEngine::Threads { cells, .. } => loop {
                match cells.try_recv() {
                    Ok((index, cell)) => {
                        if let Some(slot) = self.map.cells.get_mut(index) {
                            *slot = Some(cell);
                        }
                    }
                    Err(mpsc::TryRecvError::Empty) => break,
                    // Every thread is gone: the map is complete, or they stopped short of it.
                    Err(mpsc::TryRecvError::Disconnected) => {
                        if !self.map.complete() {
                            self.failure = Some(
                                "the sweep's threads stopped before the map was complete".into(),
                            );
                            self.engine = SweepEngine::Idle;
                        }
                        break;
                    }
                }
            },
            #[cfg(target_arch = "wasm32")]
            SweepEngine::Frames(job) => {
                job.advance(&mut self.map, budget);
            }
            SweepEngine::Idle => {}
        }
        let _ = budget;
        if self.running() && self.map.complete() {
            self.seconds = Some(self.started.elapsed().as_secs_f64());
            self.engine = SweepEngine::Idle;
        }
    }

    /// Stops after the cells under way; the finished ones stay on the map.
    pub fn cancel(&mut self) {
        self.poll(0.0);
        #[cfg(not(target_arch = "wasm32"))]
        if let SweepEngine::Threads { cancel, .. } = &self.engine {
            cancel.store(true, Ordering::Relaxed);
        }
        if self.running() {
            self.cancelled = true;
            self.engine = SweepEngine::Idle;
        }
    }
}

impl Drop for SweepTask {
    fn drop(&mut self) {
        self.cancel();
    }
}

/// What a tuning has reported so far.
pub struct TuneTask {
    pub spec: TuneSpec,
    pub base: Config,
    pub start: Option<Evaluation>,
    pub best: Option<Evaluation>,
    pub progress: Option<Progress>,
    /// Why the tuning could not start.
    pub error: Option<String>,
    started: Instant,
    pub seconds: Option<f64>,
    pub cancelled: bool,
    engine: TuneEngine,
}

/// One report of a tuning thread.
#[cfg(not(target_arch = "wasm32"))]
enum TuneReport {
    Started(Box<Evaluation>),
    Stepped(Progress, Option<Box<Evaluation>>),
    Failed(String),
}

enum TuneEngine {
    #[cfg(not(target_arch = "wasm32"))]
    Thread {
        reports: mpsc::Receiver<TuneReport>,
        cancel: Arc<AtomicBool>,
    },
    #[cfg(target_arch = "wasm32")]
    Frames(Box<Tuner>),
    Idle,
}

impl TuneTask {
    pub fn start(base: &Config, spec: TuneSpec) -> Self {
        let mut task = Self {
            spec: spec.clone(),
            base: base.clone(),
            start: None,
            best: None,
            progress: None,
            error: None,
            started: Instant::now(),
            seconds: None,
            cancelled: false,
            engine: TuneEngine::Idle,
        };
        #[cfg(not(target_arch = "wasm32"))]
        {
            let (sender, reports) = mpsc::channel();
            let cancel = Arc::new(AtomicBool::new(false));
            let (stop, base) = (cancel.clone(), base.clone());
            std::thread::spawn(move || {
                let mut tuner = match Tuner::new(&base, spec) {
                    Ok(tuner) => tuner,
                    Err(error) => {
                        let _ = sender.send(TuneReport::Failed(error.to_string()));
                        return;
                    }
                };
                let _ = sender.send(TuneReport::Started(Box::new(tuner.start().clone())));
                loop {
                    let progress = tuner.step();
                    let best = tuner.best().map(Box::new);
                    let gone = sender.send(TuneReport::Stepped(progress, best)).is_err();
                    if gone || progress.finished || stop.load(Ordering::Relaxed) {
                        return;
                    }
                }
            });
            task.engine = TuneEngine::Thread { reports, cancel };
        }
        #[cfg(target_arch = "wasm32")]
        match Tuner::new(base, spec) {
            Ok(tuner) => {
                task.start = Some(tuner.start().clone());
                task.best = tuner.best();
                task.progress = Some(tuner.progress());
                task.engine = TuneEngine::Frames(Box::new(tuner));
            }
            Err(error) => task.error = Some(error.to_string()),
        }
        task
    }

    pub fn running(&self) -> bool {
        !matches!(self.engine, TuneEngine::Idle)
    }

    pub fn elapsed(&self) -> f64 {
        self.seconds
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Collects the thread's reports; in the browser, steps the search for about `budget`
    /// seconds (at least one iteration, a few runs).
    pub fn poll(&mut self, budget: f64) {
        let mut finished = false;
        match &mut self.engine {
            #[cfg(not(target_arch = "wasm32"))]
            TuneEngine::Thread { reports, .. } => {
                loop {
                    let report = match reports.try_recv() {
                        Ok(report) => report,
                        Err(mpsc::TryRecvError::Empty) => break,
                        // The thread is gone without saying it finished.
                        Err(mpsc::TryRecvError::Disconnected) => {
                            if !finished {
                                self.error = Some("the tuning stopped unexpectedly".into());
                                finished = true;
                            }
                            break;
                        }
                    };
                    match report {
                        TuneReport::Started(start) => self.start = Some(*start),
                        TuneReport::Stepped(progress, best) => {
                            finished |= progress.finished;
                            self.progress = Some(progress);
                            self.best = best.map(|b| *b);
                        }
                        TuneReport::Failed(error) => {
                            self.error = Some(error);
                            finished = true;
                        }
                    }
                }
                let _ = budget;
            }
            #[cfg(target_arch = "wasm32")]
            TuneEngine::Frames(tuner) => {
                let started = Instant::now();
                loop {
                    let progress = tuner.step();
                    self.progress = Some(progress);
                    if progress.finished {
                        finished = true;
                        break;
                    }
                    if started.elapsed().as_secs_f64() >= budget {
                        break;
                    }
                }
                self.best = tuner.best();
            }
            TuneEngine::Idle => {}
        }
        if finished {
            self.seconds = Some(self.started.elapsed().as_secs_f64());
            self.engine = TuneEngine::Idle;
        }
    }

    /// Stops after the iteration under way; the best so far stays.
    pub fn cancel(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        self.poll(0.0);
        #[cfg(not(target_arch = "wasm32"))]
        if let TuneEngine::Thread { cancel, .. } = &self.engine {
            cancel.store(true, Ordering::Relaxed);
        }
        if self.running() {
            self.cancelled = true;
            self.seconds = Some(self.started.elapsed().as_secs_f64());
            self.engine = TuneEngine::Idle;
        }
    }
}

impl Drop for TuneTask {
    fn drop(&mut self) {
        self.cancel();
    }
}
