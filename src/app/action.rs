//! What a view asks of the app. Views read what they are given and change the session only by
//! returning actions; `FuzzyArmApp::apply` carries each out, in one place, and reports what
//! fails. The keys and the course page's commands are actions too, so one guard sees them all.

use crate::app::error::AppError;
use crate::app::io::export::Target;
use crate::config::Config;

/// A window of the workbench (`workbench::WINDOWS` describes each, in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    Sweep,
    Tune,
    Robustness,
    Observer,
    /// Writing a control law.
    Law,
    /// A log a real arm recorded, and what it says about the plant.
    Log,
    /// Writing a lesson.
    Record,
    /// The sheet of keys (`?`).
    Keys,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    // The transport.
    TogglePlay,
    /// Plays (true) or pauses, as the course page asks.
    SetPlaying(bool),
    /// One control period forward, paused.
    Step,
    /// Back to t = 0.
    Reset,
    SetSpeed(f64),
    /// Twice the speed, or half of it, within the transport's speeds.
    Faster,
    Slower,
    /// Simulate to the end of the horizon as fast as the frame allows.
    RunToEnd,

    // The configuration.
    /// Live, or a restart that says why.
    Apply(Box<Config>),
    /// Like [`Action::Apply`], then says `note` unless that failed.
    ApplyAndSay {
        config: Box<Config>,
        note: String,
    },
    LoadPreset(&'static str),
    /// A JSON text to replace the configuration, from a file or pasted.
    Import {
        origin: String,
        text: String,
    },
    /// A configuration's JSON text alone (the course page's), checked like an import.
    LoadConfig {
        origin: String,
        text: String,
    },
    /// Open a file picker for a configuration.
    PickFile,
    /// Open a file picker for a recorded log.
    PickLog,
    ExportConfig,
    ExportCsv,

    /// Something of the pinned designs.
    Design(DesignAction),

    // Time.
    /// Scrub to a time of the kept history (pauses), or back to the live time (None).
    Scrub(Option<f64>),
    /// Every run back to this time, going on from there with the current gains.
    Fork(f64),
    /// What the pointer asks of the arm: a push on a link.
    Push(crate::render::gesture::PushGesture),
    /// Follow mode: the tool leads where a hand puts its target.
    Follow(FollowAction),

    // Lessons.
    /// A lesson of the menu by name, at `step` (from 0): shipped, or listed by the site.
    OpenLesson {
        name: String,
        step: usize,
    },
    /// Open a file picker for a lesson.
    PickLesson,
    /// Closes the list of a rejected lesson's problems.
    DismissLessonProblems,
    /// Saves a recorded lesson's JSON.
    ExportLesson(String),
    /// The student's answer to the step's prediction: the runs start.
    Predict(crate::lesson::Choice),
    /// Step `step` (from 0) of the open lesson; with `solved`, its goal's solution on top.
    GoToStep {
        step: usize,
        solved: bool,
    },
    CloseLesson,

    // The workbench.
    SetWindow(Window, bool),
    /// Starts the window's job from its form on the live configuration.
    StartJob(Window),
    CancelJob(Window),

    // The look.
    /// Opens a narrow screen's sheet over the views, or closes it (None).
    SetSheet(Option<crate::app::layout::Sheet>),
    SetSmooth(bool),
    /// The high-contrast theme, or the system's.
    SetHighContrast(bool),
    /// The language of the app's words.
    SetLang(crate::app::lang::Lang),
    /// The UI's scale (egui's zoom factor, 1 = 100%).
    SetScale(f32),
    /// Hearing the tracking error: on or off, the volume, the run heard.
    SetSound(crate::app::io::sound::SoundSettings),
    /// A key's ask of the arm view: turn, zoom, push.
    ArmView(crate::render::arm_view::ArmKey),
    /// Draws the robot's own shape (its URDF's meshes), or capsules.
    ShowShape(bool),
    SavePicture(Target),
    /// The Record menu's duration and rate, kept for the next clip.
    SetClip(crate::app::io::video::Clip),
    /// Records a clip of the shown views from the current time (the live view pauses).
    Record(crate::app::io::video::Clip),
    CancelRecording,
    /// Escape outside a text field: cancels a clip being recorded, else closes the window
    /// opened last.
    Escape,
    /// Clears the top bar's message.
    Dismiss,
    /// Reports what a view met that failed.
    Fail(AppError),
}

/// The part of the app that carries an action out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The transport, the configuration, the designs, time, the message (`lab::Lab::apply`).
    Lab,
    /// The lesson flow (`teaching::Teaching::apply`).
    Teaching,
    /// The windows and their jobs (`workbench::Workbench::apply`).
    Workbench,
    /// Files, the look, pictures and clips: the root's own.
    App,
}

impl Action {
    /// Where the action is carried out.
    pub fn part(&self) -> Part {
        match self {
            Action::TogglePlay
            | Action::SetPlaying(_)
            | Action::Step
            | Action::Reset
            | Action::SetSpeed(_)
            | Action::Faster
            | Action::Slower
            | Action::RunToEnd
            | Action::Apply(_)
            | Action::ApplyAndSay { .. }
            | Action::LoadPreset(_)
            | Action::LoadConfig { .. }
            | Action::ExportConfig
            | Action::ExportCsv
            | Action::Design(_)
            | Action::Scrub(_)
            | Action::Fork(_)
            | Action::Dismiss
            | Action::Push(_)
            | Action::Follow(_)
            | Action::Fail(_) => Part::Lab,
            Action::OpenLesson { .. }
            | Action::DismissLessonProblems
            | Action::Predict(_)
            | Action::GoToStep { .. }
            | Action::CloseLesson => Part::Teaching,
            Action::SetWindow(..)
            | Action::StartJob(_)
            | Action::CancelJob(_)
            | Action::ExportLesson(_) => Part::Workbench,
            Action::Import { .. }
            | Action::PickFile
            | Action::PickLog
            | Action::PickLesson
            | Action::SetSheet(_)
            | Action::SetSmooth(_)
            | Action::SetHighContrast(_)
            | Action::SetScale(_)
            | Action::SetLang(_)
            | Action::SetSound(_)
            | Action::ShowShape(_)
            | Action::ArmView(_)
            | Action::SavePicture(_)
            | Action::SetClip(_)
            | Action::Record(_)
            | Action::CancelRecording
            | Action::Escape => Part::App,
        }
    }

    /// Whether it would run the simulations (what a step waiting for its prediction holds).
    pub fn runs(&self) -> bool {
        matches!(
            self,
            Action::TogglePlay
                | Action::SetPlaying(true)
                | Action::Step
                | Action::RunToEnd
                | Action::Record(_)
        )
    }
}

/// What the designs panel and the auto-tune ask of the pinned designs.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignAction {
    /// Pin the live configuration.
    Pin,
    /// Pin the tuner's start and its result, and run the result live, compared with the start.
    PinTuned {
        start: Box<Config>,
        best: Box<Config>,
        note: String,
    },
    Remove(usize),
    Rename(usize, String),
    Show(usize, bool),
    /// The design the metrics table compares with (None: none).
    Compare(Option<usize>),
    Export(usize),
    CopyLink,
}

/// What a hand does to the followed target.
#[derive(Debug, Clone, PartialEq)]
pub enum FollowAction {
    /// Follow mode on (the runs restart on a target where the tool starts) or off (back to
    /// the reference before).
    Set(bool),
    /// The disc dragged by `offset` (world frame, m) since the drag began; `released` ends it.
    Drag { offset: [f64; 3], released: bool },
    /// A key held: the target moves along `direction` at the path's speed for `seconds`. A
    /// key gives it in the view's axes (right, up, away) and no time; the app turns it into
    /// the world's, for the frame.
    Nudge { direction: [f64; 3], seconds: f64 },
}
