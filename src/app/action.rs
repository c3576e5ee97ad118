//! What a view asks of the app. Views read what they are given and change the session only by
//! returning actions; `FuzzyArmApp::apply` carries each out, in one place, and reports what
//! fails.

use super::error::AppError;
use super::export::Target;
use crate::config::Config;

/// A window of the whole app, opened from the top bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    Sweep,
    Tune,
    Robustness,
    Observer,
    /// Writing a lesson.
    Record,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    // The transport.
    TogglePlay,
    /// One control period forward, paused.
    Step,
    /// Back to t = 0.
    Reset,
    SetSpeed(f64),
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
    /// Open a file picker for a configuration.
    PickFile,
    ExportConfig,
    ExportCsv,

    /// Something of the pinned designs.
    Design(DesignAction),

    // Time.
    /// Scrub to a time of the kept history (pauses), or back to the live time (None).
    Scrub(Option<f64>),
    /// Every run back to this time, going on from there with the current gains.
    Fork(f64),

    // Lessons.
    /// A lesson of the menu by name: shipped, or listed by the site.
    OpenLesson(String),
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

    // The look.
    SetWindow(Window, bool),
    /// Opens a narrow screen's sheet over the views, or closes it (None).
    SetSheet(Option<super::layout::Sheet>),
    SetSmooth(bool),
    SavePicture(Target),
    /// The Record menu's duration and rate, kept for the next clip.
    SetClip(super::video::Clip),
    /// Records a clip of the shown views from the current time (the live view pauses).
    Record(super::video::Clip),
    CancelRecording,
    /// Clears the top bar's message.
    Dismiss,
    /// Reports what a view met that failed.
    Fail(AppError),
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
