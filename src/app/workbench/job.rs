//! A long piece of work done away from the frame, with progress, cancel and its end: natively
//! on threads; in the browser on the page's batch workers ([`super::pool`]), or in a slice of
//! each frame where there are none. Either way the frame only collects what the work reports,
//! so the app stays responsive. The sweep map and the auto-tune are both one.

use crate::app::lang::tr;
use web_time::Instant;

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    Arc,
    atomic::{AtomicBool, Ordering},
    mpsc,
};

/// How work reports an update natively; false: nobody listens any more.
#[cfg(not(target_arch = "wasm32"))]
pub type Report<'a, U> = &'a (dyn Fn(U) -> bool + Sync);

/// Work a [`Job`] runs. It reports what it has done as updates, which the job hands on.
pub trait Work: Send + 'static {
    type Update: Send + 'static;

    /// All of the work, on a thread of its own, reporting as it goes; stops early when `cancel`
    /// is set or `report` returns false (nobody listens). Returns whether it finished.
    #[cfg(not(target_arch = "wasm32"))]
    fn run(self, report: Report<'_, Self::Update>, cancel: &AtomicBool) -> bool;

    /// Collects what the page's workers did, or does about `budget` seconds of the work in
    /// this frame where they cannot; returns whether it has finished.
    #[cfg(target_arch = "wasm32")]
    fn advance(&mut self, budget: f64, report: &mut dyn FnMut(Self::Update)) -> bool;

    /// Where the work runs now.
    #[cfg(target_arch = "wasm32")]
    fn runner(&self) -> Runner;
}

/// Where a job's work runs.
#[derive(Debug, Clone, PartialEq)]
pub enum Runner {
    /// Natively: threads of its own.
    Threads,
    /// The page's batch workers, so many.
    Workers(usize),
    /// The page's frames, and why not the workers.
    Frames(String),
}

impl Runner {
    /// Whether the frame must come round at once to get on: a frame slice does the work, and a
    /// native frame (on a GPU) is cheap. The page's workers wake the frame when they reply, so
    /// a paused page does not draw frames that take the workers' cores.
    pub fn needs_every_frame(&self) -> bool {
        !matches!(self, Runner::Workers(_))
    }

    /// In a word or two, for the window and the status.
    pub fn describe(&self) -> String {
        match self {
            Runner::Threads => "threads".into(),
            Runner::Workers(1) => "1 worker".into(),
            Runner::Workers(n) => format!("{n} workers"),
            Runner::Frames(_) => "this page's frames".into(),
        }
    }

    /// [`Runner::describe`] in the UI's language, for the window (the status keeps English).
    pub fn shown(&self) -> String {
        match self {
            Runner::Threads => tr!("workbench-runner-threads"),
            Runner::Workers(n) => tr!("workbench-runner-workers", count = *n),
            Runner::Frames(_) => tr!("workbench-runner-frames"),
        }
    }
}

/// How a job stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Running,
    Finished,
    Cancelled,
    /// The work ended without finishing (its thread stopped).
    Stopped,
}

/// What a thread tells the job.
#[cfg(not(target_arch = "wasm32"))]
enum Message<U> {
    Update(U),
    Finished,
}

enum Engine<W: Work> {
    #[cfg(not(target_arch = "wasm32"))]
    Thread {
        messages: mpsc::Receiver<Message<W::Update>>,
        cancel: Arc<AtomicBool>,
    },
    #[cfg(target_arch = "wasm32")]
    Page(Box<W>),
    Idle,
}

/// A running or ended piece of work.
pub struct Job<W: Work> {
    engine: Engine<W>,
    runner: Runner,
    state: State,
    started: Instant,
    /// Wall seconds the work took, once it ended.
    seconds: Option<f64>,
}

impl<W: Work> Job<W> {
    pub fn start(work: W) -> Self {
        #[cfg(not(target_arch = "wasm32"))]
        let engine = {
            let (sender, messages) = mpsc::channel();
            let cancel = Arc::new(AtomicBool::new(false));
            let stop = cancel.clone();
            std::thread::spawn(move || {
                let report = |update| sender.send(Message::Update(update)).is_ok();
                if work.run(&report, &stop) {
                    // The job is gone if this fails: nobody wants to know.
                    let _ = sender.send(Message::Finished);
                }
            });
            Engine::Thread { messages, cancel }
        };
        #[cfg(not(target_arch = "wasm32"))]
        let runner = Runner::Threads;
        #[cfg(target_arch = "wasm32")]
        let (runner, engine) = (work.runner(), Engine::Page(Box::new(work)));
        Self {
            engine,
            runner,
            state: State::Running,
            started: Instant::now(),
            seconds: None,
        }
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn running(&self) -> bool {
        self.state == State::Running
    }

    /// Where the work runs (ran, once it ended).
    pub fn runner(&self) -> &Runner {
        &self.runner
    }

    /// Wall seconds since the start, or what the work took.
    pub fn elapsed(&self) -> f64 {
        self.seconds
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Hands on what the work reported since the last poll; in the browser, works for about
    /// `budget` seconds first.
    pub fn poll(&mut self, budget: f64, mut apply: impl FnMut(W::Update)) {
        let ended = match &mut self.engine {
            #[cfg(not(target_arch = "wasm32"))]
            Engine::Thread { messages, .. } => {
                let _ = budget;
                loop {
                    match messages.try_recv() {
                        Ok(Message::Update(update)) => apply(update),
                        Ok(Message::Finished) => break Some(State::Finished),
                        Err(mpsc::TryRecvError::Empty) => break None,
                        // The thread is gone without saying it finished.
                        Err(mpsc::TryRecvError::Disconnected) => break Some(State::Stopped),
                    }
                }
            }
            #[cfg(target_arch = "wasm32")]
            Engine::Page(work) => {
                let finished = work.advance(budget, &mut apply);
                self.runner = work.runner();
                finished.then_some(State::Finished)
            }
            Engine::Idle => None,
        };
        if let Some(state) = ended {
            self.end(state);
        }
    }

    /// Stops after what is under way; what was reported stays with the caller. In the
    /// browser nothing runs meanwhile, so there is nothing to collect and no work is done.
    pub fn cancel(&mut self, apply: impl FnMut(W::Update)) {
        #[cfg(not(target_arch = "wasm32"))]
        self.poll(0.0, apply);
        #[cfg(target_arch = "wasm32")]
        let _ = apply;
        if self.running() {
            #[cfg(not(target_arch = "wasm32"))]
            if let Engine::Thread { cancel, .. } = &self.engine {
                cancel.store(true, Ordering::Relaxed);
            }
            self.end(State::Cancelled);
        }
    }

    fn end(&mut self, state: State) {
        self.state = state;
        self.seconds = Some(self.started.elapsed().as_secs_f64());
        self.engine = Engine::Idle;
    }
}

impl<W: Work> Drop for Job<W> {
    fn drop(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Engine::Thread { cancel, .. } = &self.engine {
            cancel.store(true, Ordering::Relaxed);
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    /// Counts to `to`, reporting each number; `give_up` stops at that number unfinished.
    struct Count {
        to: u32,
        give_up: Option<u32>,
    }

    impl Work for Count {
        type Update = u32;

        fn run(self, report: &(dyn Fn(u32) -> bool + Sync), cancel: &AtomicBool) -> bool {
            for k in 1..=self.to {
                if self.give_up == Some(k) {
                    return false;
                }
                if cancel.load(Ordering::Relaxed) || !report(k) {
                    return false;
                }
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            true
        }
    }

    fn wait(job: &mut Job<Count>, seen: &mut Vec<u32>) {
        for _ in 0..5000 {
            job.poll(0.0, |k| seen.push(k));
            if !job.running() {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        panic!("the job did not end");
    }

    #[test]
    fn a_job_hands_on_every_update_then_says_how_it_ended() {
        let mut seen = Vec::new();
        let mut job = Job::start(Count {
            to: 20,
            give_up: None,
        });
        wait(&mut job, &mut seen);
        assert_eq!(job.state(), State::Finished);
        assert_eq!(seen, (1..=20).collect::<Vec<_>>());
        assert!(job.elapsed() > 0.0);

        let mut seen = Vec::new();
        let mut job = Job::start(Count {
            to: 20,
            give_up: Some(5),
        });
        wait(&mut job, &mut seen);
        assert_eq!(job.state(), State::Stopped, "ended without finishing");
        assert_eq!(seen, (1..5).collect::<Vec<_>>());

        let mut seen = Vec::new();
        let mut job = Job::start(Count {
            to: 100_000,
            give_up: None,
        });
        job.cancel(|k| seen.push(k));
        assert_eq!(job.state(), State::Cancelled);
        let elapsed = job.elapsed();
        std::thread::sleep(std::time::Duration::from_millis(20));
        assert_eq!(job.elapsed(), elapsed, "a cancelled job's time stops");
        job.poll(0.0, |k| seen.push(k));
        assert!(seen.len() < 100_000);
    }
}

/// Runs `count` items (`item(index)` each) on a pool of `threads`, reporting each as it
/// finishes; no item starts once `cancel` is set or `report` says its receiver is gone. Whether
/// every item ran: the native `Work::run` of the jobs that are a batch of independent runs.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_parallel<U: Send>(
    (count, threads): (usize, usize),
    cancel: &std::sync::atomic::AtomicBool,
    report: &(dyn Fn(U) -> bool + Sync),
    item: impl Fn(usize) -> U + Sync,
) -> bool {
    use rayon::prelude::*;
    use std::sync::atomic::Ordering;
    let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(threads).build() else {
        return false;
    };
    let gone = std::sync::atomic::AtomicBool::new(false);
    let stopped = || cancel.load(Ordering::Relaxed) || gone.load(Ordering::Relaxed);
    pool.install(|| {
        (0..count).into_par_iter().for_each(|index| {
            if stopped() {
                return;
            }
            if !report(item(index)) {
                gone.store(true, Ordering::Relaxed);
            }
        });
    });
    !stopped()
}

/// Where a job runs, in the page status: its description, its workers, and why it runs in the
/// frames where it does.
#[derive(serde::Serialize)]
pub struct RunnerStatus<'a> {
    pub runner: String,
    pub workers: usize,
    pub fallback: Option<&'a str>,
}

impl Runner {
    pub fn status(&self) -> RunnerStatus<'_> {
        RunnerStatus {
            runner: self.describe(),
            workers: match self {
                Runner::Workers(n) => *n,
                _ => 0,
            },
            fallback: match self {
                Runner::Frames(why) => Some(why.as_str()),
                _ => None,
            },
        }
    }
}

/// A window's background task: a [`Job`] and what its updates fill in (a sweep's map, a
/// tuning's best, the robustness runs). The window's state and the app's polling read it
/// through these.
pub trait Task {
    type Work: Work;
    fn job(&self) -> &Job<Self::Work>;
    fn job_mut(&mut self) -> &mut Job<Self::Work>;
    /// Takes in what the work reported; `runner` ran it before (in the page, the job may have
    /// moved on by then).
    fn arrived(&mut self, updates: Vec<<Self::Work as Work>::Update>, runner: &Runner);

    /// Takes what arrived; in the browser without workers, works for about `budget` seconds
    /// first.
    fn poll(&mut self, budget: f64)
    where
        Self: Sized,
    {
        collect(self, |job, report| job.poll(budget, report));
    }
    /// Stops after what is under way; what finished stays.
    fn cancel(&mut self)
    where
        Self: Sized,
    {
        collect(self, |job, report| job.cancel(report));
    }

    fn running(&self) -> bool {
        self.job().running()
    }
    fn state(&self) -> State {
        self.job().state()
    }
    fn elapsed(&self) -> f64 {
        self.job().elapsed()
    }
    fn runner(&self) -> &Runner {
        self.job().runner()
    }
}

/// A [`Task`]'s `Work` and its job's accessors, for a task that keeps its job in `job`.
macro_rules! job_in_field {
    ($work:ty) => {
        type Work = $work;
        fn job(&self) -> &Job<$work> {
            &self.job
        }
        fn job_mut(&mut self) -> &mut Job<$work> {
            &mut self.job
        }
    };
}
pub(crate) use job_in_field;

/// Hands `task` what `with` has its job report.
fn collect<T: Task>(
    task: &mut T,
    with: impl FnOnce(&mut Job<T::Work>, &mut dyn FnMut(<T::Work as Work>::Update)),
) {
    let runner = task.job().runner().clone();
    let mut updates = Vec::new();
    with(task.job_mut(), &mut |update| updates.push(update));
    task.arrived(updates, &runner);
}
