//! The workbench: ONE list of windows (the sweep map, the auto-tune, the robustness runs, the
//! observer's inside, writing a law, a recorded log, writing a lesson, the keys). Each is an [`Entry`] of [`Window::ALL`], described by
//! one row of [`WINDOWS`] (title, toggle, size); the list is wired here alone: the bar's
//! toggles, drawing, the jobs' polling, starting and cancelling, closing them for a phone's sheet.
//! A window changes the app only through the actions it returns; its job starts and stops
//! through [`Action::StartJob`] and [`Action::CancelJob`], which the app's one guard sees.

pub mod job;
pub mod keys_sheet;
pub mod law;
pub mod observer;
pub mod parameter;
#[cfg(target_arch = "wasm32")]
pub mod pool;
pub mod recorded_log;
pub mod robustness;
pub mod start;
pub mod sweep;
pub mod sweep_map;
pub mod tune;
pub mod tuning;

use crate::app::action::{Action, Window};
use crate::app::error::AppError;
use crate::app::lang::{names, tr};
use crate::app::style;
use crate::app::teaching::record::{RecordInputs, RecordView};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::session::Session;
use crate::view::View;
use eframe::egui;
use keys_sheet::KeysSheet;
use law::LawView;
use observer::ObserverView;
use recorded_log::LogView;
use robustness::{ROBUST_BUDGET_SECONDS, RobustnessView};
use start::StartButton;
use sweep::{SWEEP_BUDGET_SECONDS, SweepView};
use tune::TuneView;
use tuning::TUNE_BUDGET_SECONDS;

/// One window of the list: how it is named and placed.
pub struct WindowRow {
    pub window: Window,
    pub title: &'static str,
    /// The top bar's toggle, its rect's name for the browser test, and its hover text; None: the
    /// window opens from a menu (Record a lesson).
    pub toggle: Option<(&'static str, &'static str, &'static str)>,
    /// A job window's Start button; None: the window runs no job.
    pub start: Option<StartButton>,
    /// Default width and position, points.
    pub width: f32,
    pub position: [f32; 2],
}

/// The windows, in the bar's order.
pub const WINDOWS: [WindowRow; 8] = [
    WindowRow {
        window: Window::Sweep,
        title: "Sweep map",
        toggle: Some((
            "Sweep map",
            "sweep.open",
            "a metric over a grid of two parameters, computed in the background",
        )),
        start: Some((
            "Compute map",
            "sweep.start",
            "one run per cell over the horizon, in the background: natively on threads, in \
             the browser on Web Workers (every core while paused), or in a slice of every frame \
             where there are none",
        )),
        width: 460.0,
        position: [340.0, 90.0],
    },
    WindowRow {
        window: Window::Tune,
        title: "Auto-tune",
        toggle: Some((
            "Auto-tune",
            "tune.open",
            "minimise a metric over chosen gains, under limits on others",
        )),
        start: Some((
            "Tune",
            "tune.start",
            "Nelder-Mead from the live configuration; a run that diverges or breaks a limit \
             is infeasible and pushed back from",
        )),
        width: 440.0,
        position: [360.0, 110.0],
    },
    WindowRow {
        window: Window::Robustness,
        title: "Robustness",
        toggle: Some((
            "Robustness",
            "robust.open",
            "every controller on sampled plants: the envelopes of e and tau, a metric's spread, \
             the worst plant",
        )),
        start: Some((
            "Run the plants",
            "robust.start",
            "every ticked controller on the nominal plant and on each sampled one, over the \
             horizon, in the background: natively on threads, in the browser on Web Workers, or \
             in a slice of every frame where there are none",
        )),
        width: 560.0,
        position: [380.0, 70.0],
    },
    WindowRow {
        window: Window::Observer,
        title: "Inside the observer",
        toggle: Some((
            "Inside the observer",
            "observer.open",
            "inside the fuzzy observer: memberships, weights, d_hat's strongest rules, V(t); \
             follows the scrubbed time",
        )),
        start: None,
        width: 620.0,
        position: [380.0, 70.0],
    },
    WindowRow {
        window: Window::Law,
        title: "Your law",
        toggle: Some((
            "Your law",
            "law.open",
            "write a control law in Rhai and run it beside the others, as 'your script'",
        )),
        start: None,
        width: 560.0,
        position: [360.0, 80.0],
    },
    WindowRow {
        window: Window::Log,
        title: "Recorded log",
        toggle: None,
        start: None,
        width: 600.0,
        position: [360.0, 70.0],
    },
    WindowRow {
        window: Window::Record,
        title: "Record a lesson",
        toggle: None,
        start: None,
        width: 440.0,
        position: [360.0, 120.0],
    },
    WindowRow {
        window: Window::Keys,
        title: "Keys",
        toggle: None,
        start: None,
        width: 520.0,
        position: [380.0, 70.0],
    },
];

impl WindowRow {
    /// The title as the window and the top bar show it; `title` stays its English name (errors,
    /// tests).
    pub fn shown_title(&self) -> String {
        names::window_title(self.title)
    }

    /// The top bar's toggle's hover text as shown (`toggle`'s third part in English).
    pub fn toggle_hover(&self) -> String {
        match self.window {
            Window::Sweep => tr!("workbench-window-sweep-map-hover"),
            Window::Tune => tr!("workbench-window-auto-tune-hover"),
            Window::Robustness => tr!("workbench-window-robustness-hover"),
            Window::Observer => tr!("workbench-window-inside-the-observer-hover"),
            Window::Law => tr!(
                "workbench-window-your-law-hover",
                script = names::controller(ControllerKind::Script)
            ),
            Window::Log | Window::Record | Window::Keys => String::new(),
        }
    }

    /// The Start button's label and hover text as shown (`start`'s first and third parts in
    /// English).
    pub fn start_shown(&self) -> (String, String) {
        match self.window {
            Window::Sweep => (
                tr!("workbench-sweep-start"),
                tr!("workbench-sweep-start-hover"),
            ),
            Window::Tune => (
                tr!("workbench-tune-start"),
                tr!("workbench-tune-start-hover"),
            ),
            Window::Robustness => (
                tr!("workbench-robust-start"),
                tr!("workbench-robust-start-hover"),
            ),
            _ => (String::new(), String::new()),
        }
    }
}

impl Window {
    pub const ALL: [Window; 8] = [
        Window::Sweep,
        Window::Tune,
        Window::Robustness,
        Window::Observer,
        Window::Law,
        Window::Log,
        Window::Record,
        Window::Keys,
    ];

    pub fn row(self) -> &'static WindowRow {
        &WINDOWS[self as usize]
    }
}

/// What a window reads.
pub struct EntryInputs<'a> {
    pub session: &'a Session,
    pub scrub: Option<f64>,
    /// The views the app shows now (a recorded lesson step's `show`).
    pub shown: Vec<View>,
}

/// A window of the list: its contents, and its job if it has one.
pub trait Entry {
    fn is_open(&self) -> bool;
    fn set_open(&mut self, open: bool);
    /// The window's contents; what it asks of the app.
    fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action>;
    /// Starts the window's job on `config`; a window without one has nothing to start.
    fn start(&mut self, _config: &Config) -> Result<(), String> {
        Err("it has no job".into())
    }
    fn cancel(&mut self) {}
    /// Takes what the job did since the last frame (working on it a while in this frame where
    /// it runs in the frames).
    fn poll(&mut self) {}
    fn running(&self) -> bool {
        false
    }
    /// Running on the frames' time (`Runner::needs_every_frame`).
    fn needs_every_frame(&self) -> bool {
        false
    }
    /// Its job started, and is no longer running (finished, cancelled or stopped).
    fn ended(&self) -> bool {
        false
    }
}

/// How the workbench wants the next frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Repaint {
    /// A job runs in the frames.
    EveryFrame,
    /// A job runs elsewhere (threads, workers): a look now and then finds a worker that died.
    Poll,
    Idle,
}

/// The windows' own state, one field per entry of the list.
#[derive(Default)]
pub struct Workbench {
    pub sweep: SweepView,
    pub tune: TuneView,
    pub robustness: RobustnessView,
    pub observer: ObserverView,
    pub law: LawView,
    pub log: LogView,
    pub record: RecordView,
    pub keys: KeysSheet,
    /// The windows in the order they were opened, the last on top: what Escape closes.
    opened: Vec<Window>,
}

impl Workbench {
    pub fn entry(&self, window: Window) -> &dyn Entry {
        match window {
            Window::Sweep => &self.sweep,
            Window::Tune => &self.tune,
            Window::Robustness => &self.robustness,
            Window::Observer => &self.observer,
            Window::Law => &self.law,
            Window::Log => &self.log,
            Window::Record => &self.record,
            Window::Keys => &self.keys,
        }
    }

    pub fn entry_mut(&mut self, window: Window) -> &mut dyn Entry {
        match window {
            Window::Sweep => &mut self.sweep,
            Window::Tune => &mut self.tune,
            Window::Robustness => &mut self.robustness,
            Window::Observer => &mut self.observer,
            Window::Law => &mut self.law,
            Window::Log => &mut self.log,
            Window::Record => &mut self.record,
            Window::Keys => &mut self.keys,
        }
    }

    /// The top bar's toggles: each window that has one, and whether it is open.
    pub fn toggles(&self) -> Vec<(&'static WindowRow, bool)> {
        WINDOWS
            .iter()
            .filter(|row| row.toggle.is_some())
            .map(|row| (row, self.entry(row.window).is_open()))
            .collect()
    }

    /// Closes the window opened last that is still open (one opened otherwise than by an
    /// action, such as a lesson's, counts as opened first).
    pub fn close_last(&mut self) {
        while let Some(window) = self.opened.pop() {
            if self.entry(window).is_open() {
                self.entry_mut(window).set_open(false);
                return;
            }
        }
        if let Some(window) = Window::ALL
            .into_iter()
            .rev()
            .find(|w| self.entry(*w).is_open())
        {
            self.entry_mut(window).set_open(false);
        }
    }

    /// Closes every window (a phone's sheet takes their place; their jobs go on).
    pub fn close_all(&mut self) {
        for window in Window::ALL {
            self.entry_mut(window).set_open(false);
        }
    }

    /// The open windows over `ctx`; a window closed by its own button asks to be closed.
    pub fn windows_ui(
        &mut self,
        ctx: &egui::Context,
        smooth: bool,
        inputs: &EntryInputs<'_>,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        for row in &WINDOWS {
            let entry = self.entry_mut(row.window);
            let was_open = entry.is_open();
            let mut open = was_open;
            // Drawn closed too, so egui fades a closed window out.
            let shown = style::window(
                ctx,
                (row.title, &row.shown_title()),
                (smooth, &mut open),
                (row.width, row.position),
                |ui| entry.contents(ui, inputs),
            );
            actions.extend(shown.unwrap_or_default());
            if was_open && !open {
                actions.push(Action::SetWindow(row.window, false));
            }
        }
        actions
    }

    /// Carries out one of the workbench's actions (the root routes only these here): a
    /// window opened or closed, its job started on `config` or cancelled, a written lesson
    /// saved.
    pub fn apply(&mut self, action: Action, config: &Config) -> Result<(), AppError> {
        match action {
            Action::SetWindow(window, open) => {
                self.opened.retain(|w| *w != window);
                if open {
                    self.opened.push(window);
                }
                self.entry_mut(window).set_open(open);
            }
            Action::StartJob(window) => self.start(window, config)?,
            Action::CancelJob(window) => self.entry_mut(window).cancel(),
            Action::ExportLesson(text) => self.record.export(text)?,
            _ => {}
        }
        Ok(())
    }

    /// Starts `window`'s job on `config`.
    fn start(&mut self, window: Window, config: &Config) -> Result<(), AppError> {
        self.entry_mut(window)
            .start(config)
            .map_err(|reason| AppError::Start {
                window: window.row().title,
                reason,
            })
    }

    /// Takes what every job did; how the next frame is wanted.
    pub fn poll(&mut self) -> Repaint {
        let mut repaint = Repaint::Idle;
        for window in Window::ALL {
            let entry = self.entry_mut(window);
            entry.poll();
            if entry.needs_every_frame() {
                repaint = Repaint::EveryFrame;
            } else if entry.running() && repaint == Repaint::Idle {
                repaint = Repaint::Poll;
            }
        }
        repaint
    }
}

/// The open state every entry keeps in its `open` field.
macro_rules! open_state {
    () => {
        fn is_open(&self) -> bool {
            self.open
        }
        fn set_open(&mut self, open: bool) {
            self.open = open;
        }
    };
}

/// An entry whose job is the [`Task`](job::Task) in its `task` field, polled with `$budget`
/// seconds of a frame where it runs in the frames.
macro_rules! job_entry {
    ($view:ty, $budget:expr) => {
        impl Entry for $view {
            open_state!();
            fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action> {
                self.show(ui, inputs.session.config())
            }
            fn start(&mut self, config: &Config) -> Result<(), String> {
                <$view>::start(self, config)
            }
            fn cancel(&mut self) {
                if let Some(task) = &mut self.task {
                    job::Task::cancel(task);
                }
            }
            fn poll(&mut self) {
                if let Some(task) = &mut self.task {
                    job::Task::poll(task, $budget);
                }
            }
            fn running(&self) -> bool {
                self.task.as_ref().is_some_and(job::Task::running)
            }
            fn ended(&self) -> bool {
                (self.task.as_ref()).is_some_and(|task| !job::Task::running(task))
            }
            fn needs_every_frame(&self) -> bool {
                use job::Task;
                (self.task.as_ref()).is_some_and(|t| t.running() && t.runner().needs_every_frame())
            }
        }
    };
}

job_entry!(SweepView, SWEEP_BUDGET_SECONDS);
job_entry!(TuneView, TUNE_BUDGET_SECONDS);
job_entry!(RobustnessView, ROBUST_BUDGET_SECONDS);

impl Entry for ObserverView {
    open_state!();
    fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action> {
        self.show(ui, inputs.session, inputs.scrub);
        Vec::new()
    }
}

impl Entry for LawView {
    open_state!();
    fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action> {
        self.show(ui, inputs.session.config())
    }
}

impl Entry for LogView {
    open_state!();
    fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action> {
        self.show(ui, inputs.session.config())
    }
}

impl Entry for KeysSheet {
    open_state!();
    fn contents(&mut self, ui: &mut egui::Ui, _inputs: &EntryInputs<'_>) -> Vec<Action> {
        self.show(ui)
    }
}

impl Entry for RecordView {
    open_state!();
    fn contents(&mut self, ui: &mut egui::Ui, inputs: &EntryInputs<'_>) -> Vec<Action> {
        let inputs = RecordInputs {
            config: inputs.session.config(),
            shown: inputs.shown.clone(),
        };
        self.show(ui, &inputs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A window starts its job by its Start button: every window with a job has one, and no
    /// other window has.
    #[test]
    fn the_windows_with_a_job_and_only_they_have_a_start_button() {
        let mut workbench = Workbench::default();
        let config = crate::presets::load("paper-friction").unwrap();
        for row in &WINDOWS {
            let entry = workbench.entry_mut(row.window);
            let has_job = entry.start(&config).is_ok();
            entry.cancel();
            assert_eq!(row.start.is_some(), has_job, "{}", row.title);
        }
    }
}
