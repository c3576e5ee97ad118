//! The page's batch workers: Web Workers, each its own wasm instance of `fuzzyarm-worker` (the
//! core alone), started when a batch first needs them. A batch is a list of tasks
//! (`fuzzyarm_tune::batch`); each goes to the next free worker, and its replies come back to
//! the batch that sent it. No memory is shared (no SharedArrayBuffer), so the page needs no
//! cross-origin isolation headers and works on any static host, from any subpath.
//!
//! While the live runs play, the frame and they keep a core: `navigator.hardwareConcurrency -
//! 1` workers work (at least one), each holding one task and resting after it as long as it
//! took (at most a second), since a page drawn without a GPU needs more than its one core for
//! its frame rate. A paused page draws a frame only when something changes, so then every core
//! works, without rest, each worker holding its next 0.6 s of tasks too (never behind a
//! tuning): a frame that keeps the page from handing out more does not leave it idle.
//!
//! A worker that fails to load or start, or reports an error, breaks the pool for the page's
//! life: every batch then hears why ([`Batch::poll`]) and does its work in frame slices.

use fuzzyarm_tune::batch::{self, PROTOCOL, Reply, Task};
use std::cell::RefCell;
use std::collections::{HashMap, VecDeque};
use std::rc::Rc;
use wasm_bindgen::{JsCast, closure::Closure};
use web_sys::{ErrorEvent, MessageEvent, Worker};
use web_time::Instant;

/// The worker's loader, beside the page (Trunk's loader shim for `data-bin="fuzzyarm-worker"`).
const WORKER_SCRIPT: &str = "./fuzzyarm-worker_loader.js";
/// A worker that has not said it is ready by then is taken as unable to start.
const START_SECONDS: f64 = 20.0;

thread_local! {
    static KEEP_A_CORE: std::cell::Cell<bool> = const { std::cell::Cell::new(true) };
    static WAKER: RefCell<Option<eframe::egui::Context>> = const { RefCell::new(None) };
}

/// A frame after a worker's reply, at most this long after it: the map fills every two
/// seconds, and a paused page draws no frame for nothing (a frame on a software renderer costs
/// 0.1-0.4 s of a core the workers could use).
const REPLY_FRAME_DELAY: std::time::Duration = std::time::Duration::from_millis(2000);

/// The context whose frame takes in the workers' replies.
pub fn wake_on_replies(ctx: &eframe::egui::Context) {
    WAKER.with(|waker| *waker.borrow_mut() = Some(ctx.clone()));
}

/// A worker wrote: the pool takes it in and hands that worker its next task at once (not at
/// the next frame, which may be half a second away), and a frame is asked for.
fn arrived() {
    POOL.with(|pool| {
        // Busy only if the page's own code is in the pool, which calls no script that could
        // deliver a message: the frame's poll takes it in then.
        if let Ok(mut pool) = pool.try_borrow_mut() {
            pool.pump();
        }
    });
    WAKER.with(|waker| {
        if let Some(ctx) = &*waker.borrow() {
            ctx.request_repaint_after(REPLY_FRAME_DELAY);
        }
    });
}

/// Whether the live runs play (the app says so every frame): they and the frame then keep a
/// core.
pub fn keep_a_core(keep: bool) {
    KEEP_A_CORE.with(|cell| cell.set(keep));
}

/// The workers that work now: all cores, or all but the one the live runs keep.
pub fn pool_size() -> usize {
    let cores = web_sys::window().map_or(1.0, |w| w.navigator().hardware_concurrency());
    let cores = (cores as usize).max(1);
    if KEEP_A_CORE.with(std::cell::Cell::get) {
        cores.saturating_sub(1).max(1)
    } else {
        cores
    }
}

/// What arrived from a worker, by the worker's id.
enum Incoming {
    Message(Vec<u8>),
    Error(String),
}

type Inbox = Rc<RefCell<Vec<(u64, Incoming)>>>;

/// While the page is paused, a worker holds the task it works on and enough after it to last
/// this long, so it goes on at once when it finishes, though the page may be drawing a frame
/// (0.1-0.4 s on a software renderer) before it can hand out another. While the live runs
/// play, one task (it rests between).
const WORK_IN_HAND_PAUSED: std::time::Duration = std::time::Duration::from_millis(600);
/// The fewest and the most tasks a worker holds while the page is paused.
const TASKS_IN_HAND_PAUSED: std::ops::RangeInclusive<usize> = 2..=16;
/// The longest rest after a task while the live runs play.
const MAX_REST: std::time::Duration = std::time::Duration::from_secs(1);

struct Slot {
    id: u64,
    worker: Worker,
    /// Said it is ready.
    ready: bool,
    /// The tasks handed to it, in order: it replies to the first.
    tasks: VecDeque<Queued>,
    /// When the worker was started, then when its first task began.
    started: Instant,
    /// Resting after a task until then (while the live runs play).
    rest_until: Option<Instant>,
    /// Since when it has held tasks without a break, and how many it finished since: their
    /// mean time. Replies are taken in when the page is free, so those that waited out a frame
    /// arrive together, and one reply's time alone would be the frame's or nothing.
    busy_since: Option<Instant>,
    finished_while_busy: u32,
    /// That mean when it last ran out of work, in seconds.
    mean_task_seconds: Option<f64>,
    _on_message: Closure<dyn FnMut(MessageEvent)>,
    _on_error: Closure<dyn FnMut(ErrorEvent)>,
}

impl Slot {
    fn start(id: u64, inbox: &Inbox) -> Result<Self, String> {
        let worker = Worker::new(WORKER_SCRIPT).map_err(|error| {
            let why = error
                .dyn_ref::<js_sys::Error>()
                .map_or_else(|| format!("{error:?}"), |e| String::from(e.message()));
            format!("this browser could not start a worker: {why}")
        })?;
        let on_message = {
            let inbox = inbox.clone();
            Closure::<dyn FnMut(MessageEvent)>::new(move |event: MessageEvent| {
                let bytes = js_sys::Uint8Array::new(&event.data()).to_vec();
                inbox.borrow_mut().push((id, Incoming::Message(bytes)));
                arrived();
            })
        };
        let on_error = {
            let inbox = inbox.clone();
            Closure::<dyn FnMut(ErrorEvent)>::new(move |event: ErrorEvent| {
                let message = event.message();
                let message = if message.is_empty() {
                    format!("{WORKER_SCRIPT} did not load")
                } else {
                    message
                };
                inbox.borrow_mut().push((id, Incoming::Error(message)));
                arrived();
            })
        };
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        Ok(Self {
            id,
            worker,
            ready: false,
            tasks: VecDeque::new(),
            started: Instant::now(),
            rest_until: None,
            busy_since: None,
            finished_while_busy: 0,
            mean_task_seconds: None,
            _on_message: on_message,
            _on_error: on_error,
        })
    }

    /// The mean time of the tasks it finished since it last ran out of work, or before.
    fn mean_task_seconds(&self) -> Option<f64> {
        match (self.busy_since, self.finished_while_busy) {
            (Some(since), finished) if finished > 0 => {
                Some(since.elapsed().as_secs_f64() / f64::from(finished))
            }
            _ => self.mean_task_seconds,
        }
    }

    /// The tasks to hold while the page is paused: [`WORK_IN_HAND_PAUSED`] of them at
    /// [`Self::mean_task_seconds`].
    fn tasks_in_hand_paused(&self) -> usize {
        let (fewest, most) = (*TASKS_IN_HAND_PAUSED.start(), *TASKS_IN_HAND_PAUSED.end());
        self.mean_task_seconds().map_or(fewest, |mean| {
            let tasks = WORK_IN_HAND_PAUSED.as_secs_f64() / mean.max(1e-3);
            // One works, the others wait behind it.
            (tasks.ceil() as usize + 1).clamp(fewest, most)
        })
    }

    fn stop(&self) {
        self.worker.set_onmessage(None);
        self.worker.set_onerror(None);
        self.worker.terminate();
    }
}

struct Queued {
    batch: u64,
    task: usize,
    bytes: Vec<u8>,
    /// A tuning, which runs for minutes, or a tuning's point on its fresh plants (four times
    /// its plants, seconds to minutes): nothing is queued in a worker behind it.
    long: bool,
}

#[derive(Default)]
struct Pool {
    slots: Vec<Slot>,
    inbox: Inbox,
    queue: VecDeque<Queued>,
    /// Replies not yet collected, by batch.
    replies: HashMap<u64, Vec<(usize, Reply)>>,
    /// Why the pool cannot be used.
    broken: Option<String>,
    next_id: u64,
}

thread_local! {
    static POOL: RefCell<Pool> = RefCell::new(Pool::default());
}

impl Pool {
    fn fail(&mut self, reason: String) {
        for slot in self.slots.drain(..) {
            slot.stop();
        }
        self.queue.clear();
        self.broken.get_or_insert(reason);
    }

    fn submit(&mut self, tasks: Vec<(Vec<u8>, bool)>) -> Result<u64, String> {
        if let Some(reason) = &self.broken {
            return Err(reason.clone());
        }
        self.next_id += 1;
        let batch = self.next_id;
        self.replies.insert(batch, Vec::new());
        self.queue.extend(
            tasks
                .into_iter()
                .enumerate()
                .map(|(task, (bytes, long))| Queued {
                    batch,
                    task,
                    bytes,
                    long,
                }),
        );
        self.pump();
        Ok(batch)
    }

    /// Takes in what the workers said, and hands queued tasks to idle workers.
    fn pump(&mut self) {
        match self.take_in() {
            Ok(()) => self.dispatch(),
            Err(reason) => self.fail(reason),
        }
    }

    /// Takes in what the workers said; an error says why the pool cannot go on.
    fn take_in(&mut self) -> Result<(), String> {
        let arrived = std::mem::take(&mut *self.inbox.borrow_mut());
        for (id, incoming) in arrived {
            // A worker stopped since it wrote: not listened to.
            let Some(slot) = self.slots.iter_mut().find(|slot| slot.id == id) else {
                continue;
            };
            let front = slot.tasks.front().map(|t| (t.batch, t.task));
            match incoming {
                Incoming::Error(message) => {
                    return Err(format!("a batch worker failed: {message}"));
                }
                Incoming::Message(bytes) => match (batch::decode_reply(&bytes), front) {
                    (Ok(Reply::Ready { .. }), _) if slot.ready => {
                        return Err("a batch worker started twice".into());
                    }
                    (Ok(Reply::Ready { protocol }), _) if protocol == PROTOCOL => {
                        slot.ready = true;
                    }
                    (Ok(Reply::Ready { protocol }), _) => {
                        return Err(format!(
                            "the batch worker speaks protocol {protocol}, this page {PROTOCOL} \
                             (a stale copy of the site?)"
                        ));
                    }
                    (Ok(reply), Some((batch, task))) => {
                        if reply.ends_task() {
                            slot.tasks.pop_front();
                            let now = Instant::now();
                            slot.finished_while_busy += 1;
                            if slot.tasks.is_empty() {
                                slot.mean_task_seconds = slot.mean_task_seconds();
                                slot.busy_since = None;
                                slot.finished_while_busy = 0;
                            }
                            // As long as the task took, at most a second (a tuning takes
                            // minutes, and the frame is not what it waited for).
                            let rest = (now - slot.started).min(MAX_REST);
                            slot.rest_until =
                                KEEP_A_CORE.with(std::cell::Cell::get).then(|| now + rest);
                            slot.started = now;
                        }
                        if let Some(replies) = self.replies.get_mut(&batch) {
                            replies.push((task, reply));
                        }
                    }
                    (Ok(_), _) => {
                        return Err("a batch worker replied to no task".into());
                    }
                    (Err(error), _) => {
                        return Err(format!("a batch worker sent {error}"));
                    }
                },
            }
        }
        if self
            .slots
            .iter()
            .any(|s| !s.ready && s.started.elapsed().as_secs_f64() > START_SECONDS)
        {
            return Err(format!(
                "the batch workers did not start within {START_SECONDS} s"
            ));
        }
        Ok(())
    }

    /// Starts workers up to the pool's size while tasks wait, and hands them out.
    fn dispatch(&mut self) {
        let size = pool_size();
        while !self.queue.is_empty() && self.slots.len() < size {
            self.next_id += 1;
            match Slot::start(self.next_id, &self.inbox) {
                Ok(slot) => self.slots.push(slot),
                Err(reason) => return self.fail(reason),
            }
        }
        let keep_a_core = KEEP_A_CORE.with(std::cell::Cell::get);
        let now = Instant::now();
        // The first `size` workers work; the others finish what they hold.
        for slot in self.slots.iter_mut().take(size).filter(|s| s.ready) {
            let in_hand = if keep_a_core {
                1
            } else {
                slot.tasks_in_hand_paused()
            };
            let resting = keep_a_core && slot.rest_until.is_some_and(|t| t > now);
            let behind_a_long_one = |slot: &Slot| slot.tasks.iter().any(|t| t.long);
            while !resting && slot.tasks.len() < in_hand && !behind_a_long_one(slot) {
                let Some(queued) = self.queue.pop_front() else {
                    return;
                };
                let message = js_sys::Uint8Array::from(queued.bytes.as_slice());
                if let Err(error) = slot.worker.post_message(&message) {
                    let reason = format!("a task could not be sent to a worker: {error:?}");
                    return self.fail(reason);
                }
                if slot.tasks.is_empty() {
                    slot.started = now;
                    slot.busy_since = Some(now);
                }
                slot.tasks.push_back(queued);
            }
        }
    }

    /// Forgets batch `batch`: its queued tasks go, and the workers holding one of its tasks are
    /// stopped (a tuning runs for minutes), the other batches' tasks they held queued again
    /// first. New workers start when next needed.
    fn drop_batch(&mut self, batch: u64) {
        // What the workers about to stop already sent counts for the other batches.
        if let Err(reason) = self.take_in() {
            self.fail(reason);
        }
        self.replies.remove(&batch);
        self.queue.retain(|queued| queued.batch != batch);
        let mut requeued = Vec::new();
        self.slots.retain_mut(|slot| {
            let on_it = slot.tasks.iter().any(|t| t.batch == batch);
            if on_it {
                slot.stop();
                requeued.extend(slot.tasks.drain(..).filter(|t| t.batch != batch));
            }
            !on_it
        });
        for queued in requeued.into_iter().rev() {
            self.queue.push_front(queued);
        }
        self.pump();
    }
}

/// Tasks handed to the pool; dropping it stops them.
pub struct Batch {
    id: u64,
}

impl Batch {
    /// Queues `tasks`; an error says why the pool cannot take them.
    pub fn submit(tasks: &[Task]) -> Result<Self, String> {
        let encoded = tasks
            .iter()
            .map(|task| {
                (
                    batch::encode(task),
                    matches!(task, Task::Tune { .. } | Task::Evaluate { .. }),
                )
            })
            .collect();
        let id = POOL.with(|pool| pool.borrow_mut().submit(encoded))?;
        Ok(Self { id })
    }

    /// How many workers work now.
    pub fn workers(&self) -> usize {
        pool_size()
    }

    /// The replies since the last poll, each with its task's index; once the pool broke, the
    /// replies that came before it, then an error.
    pub fn poll(&mut self) -> Result<Vec<(usize, Reply)>, String> {
        POOL.with(|pool| {
            let mut pool = pool.borrow_mut();
            pool.pump();
            let replies = pool
                .replies
                .get_mut(&self.id)
                .map(std::mem::take)
                .unwrap_or_default();
            match &pool.broken {
                Some(reason) if replies.is_empty() => Err(reason.clone()),
                _ => Ok(replies),
            }
        })
    }
}

impl Drop for Batch {
    fn drop(&mut self) {
        POOL.with(|pool| pool.borrow_mut().drop_batch(self.id));
    }
}

/// How the page does a job of many items, one task each: on its workers, or, where they cannot
/// (there are none, or one failed), in slices of its frames (`F`: what they work through), from
/// the items the workers had not answered.
pub enum PageEngine<F> {
    Workers {
        batch: Batch,
        /// Per item: no answer yet.
        pending: Vec<bool>,
        left: usize,
    },
    Frames {
        frames: F,
        why: String,
    },
}

impl<F> PageEngine<F> {
    /// Hands the `count` items' `tasks` to the workers, or `frames` all of them where that
    /// fails.
    pub fn start(
        count: usize,
        tasks: Result<Vec<Task>, String>,
        frames: impl FnOnce(Vec<usize>) -> F,
    ) -> Self {
        match tasks.and_then(|tasks| Batch::submit(&tasks)) {
            Ok(batch) => Self::Workers {
                batch,
                pending: vec![true; count],
                left: count,
            },
            Err(why) => Self::Frames {
                frames: frames((0..count).collect()),
                why,
            },
        }
    }

    pub fn runner(&self) -> super::job::Runner {
        use super::job::Runner;
        match self {
            Self::Workers { batch, .. } => Runner::Workers(batch.workers()),
            Self::Frames { why, .. } => Runner::Frames(why.clone()),
        }
    }

    /// Takes in the workers' replies: an item's first answer goes to `take` (which says whether
    /// it was one; `doing` names an item's work in a worker's failure). Returns whether every
    /// item is answered; None where the frames do the work, from now on when a worker failed or
    /// the pool broke (then `frames` gets the items still to do).
    pub fn collect(
        &mut self,
        doing: &str,
        mut take: impl FnMut(usize, Reply) -> bool,
        frames: impl FnOnce(Vec<usize>) -> F,
    ) -> Option<bool> {
        let Self::Workers {
            batch,
            pending,
            left,
        } = self
        else {
            return None;
        };
        let problem = match batch.poll() {
            Ok(replies) => replies.into_iter().find_map(|(item, reply)| match reply {
                Reply::Failed(why) => Some(format!("a worker could not {doing}: {why}")),
                reply if pending.get(item) == Some(&true) => {
                    if take(item, reply) {
                        pending[item] = false;
                        *left -= 1;
                    }
                    None
                }
                _ => None,
            }),
            Err(why) => Some(why),
        };
        let Some(why) = problem else {
            return Some(*left == 0);
        };
        let remaining = (0..pending.len()).filter(|&item| pending[item]).collect();
        *self = Self::Frames {
            frames: frames(remaining),
            why,
        };
        None
    }
}
