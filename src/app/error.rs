//! What can go wrong in the app, and what the top bar says. Each error is reported once, by
//! `FuzzyArmApp::report`, as a [`Notice`]; a rejected import's problems are also listed under
//! the JSON box.

use crate::config::{ConfigError, FieldError};
use crate::lesson::LessonError;
use crate::presets::PresetError;
use crate::session::ForkError;
use crate::sim::BuildError;
use crate::view::View;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AppError {
    /// An imported document failed to parse or validate; the configuration is unchanged.
    #[error(
        "{origin} was not imported ({}); the configuration is unchanged",
        problems(errors)
    )]
    Rejected {
        origin: String,
        errors: Vec<FieldError>,
    },
    /// A stored or linked configuration could not be restored at start-up.
    #[error("could not restore the {origin}: {error}")]
    Restore { origin: String, error: ConfigError },
    /// A file could not be read.
    #[error("could not read {origin}: {reason}")]
    Read { origin: String, reason: String },
    /// The runs could not be built from an accepted configuration.
    #[error(transparent)]
    Build(#[from] BuildError),
    #[error(transparent)]
    Preset(#[from] PresetError),
    /// A fork was refused (a structural change, or a time outside the kept history); the
    /// runs are unchanged.
    #[error("no fork: {0}")]
    Fork(#[from] ForkError),
    /// An `#embed=` list named an unknown view; the whole app is shown.
    #[error("{0}; the whole app is shown")]
    Embed(#[from] EmbedError),
    /// A sweep map's cell could not be loaded; the runs are unchanged.
    #[error("the map's setting was not loaded: {0}")]
    Sweep(String),
    /// A workbench window's job could not start (its form does not check); nothing started.
    #[error("{window} did not start: {reason}")]
    Start {
        window: &'static str,
        reason: String,
    },
    /// A lesson or its step could not be opened; the configuration is unchanged.
    #[error(transparent)]
    Lesson(#[from] LessonOpenError),
    /// A picture could not be made; nothing was saved.
    #[error(transparent)]
    Export(#[from] ExportError),
    /// The transport was asked to run while a lesson's step waits for a prediction.
    #[error("answer the lesson's question first: the runs wait for your prediction")]
    AwaitingPrediction,
    /// `#lms-origin=` named no origin, or the page cannot hear its messages.
    #[error("{0}")]
    Course(String),
    /// A clip could not be recorded; nothing was saved.
    #[error(transparent)]
    Video(#[from] VideoError),
    /// The browser refused a step of a download.
    #[error(transparent)]
    Download(#[from] DownloadError),
}

/// "1 problem", "3 problems".
fn problems(errors: &[FieldError]) -> String {
    match errors.len() {
        1 => "1 problem".into(),
        count => format!("{count} problems"),
    }
}

/// A message shown in the top bar until dismissed or replaced.
#[derive(Debug, Clone, PartialEq)]
pub enum Notice {
    Info(String),
    Error(AppError),
}

/// Why a lesson could not be opened.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LessonOpenError {
    #[error("{0}")]
    Load(#[from] LessonError),
    #[error("lesson '{name}' has steps 1 to {steps}; there is no step {step}")]
    Step {
        name: String,
        steps: usize,
        step: usize,
    },
    #[error("#lesson: step '{0}' is not a step number (1, 2, ...)")]
    BadStep(String),
    /// A lesson from outside (the site, a URL, a file) that does not check; nothing changed.
    #[error(
        "the lesson {origin} was not opened ({}); nothing changed",
        problems(errors)
    )]
    Rejected {
        origin: String,
        errors: Vec<FieldError>,
    },
    #[error("could not fetch the lesson {url}: {reason}")]
    Fetch { url: String, reason: String },
    #[error("lesson '{name}', step {step}: {message}")]
    Enter {
        name: String,
        step: usize,
        message: String,
    },
}

/// Why a picture was not made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExportError {
    #[error("no picture of the {0}: it is not shown")]
    NotShown(String),
    #[error("the picture could not be encoded as PNG: {0}")]
    Encode(String),
    #[error("no picture of the {0}: the renderer gave none; try again")]
    NoPicture(String),
}

/// Why a clip was not recorded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VideoError {
    #[error("no clip: {field} must be {range}, got {got}")]
    Field {
        field: &'static str,
        range: String,
        got: String,
    },
    #[error("no clip: neither the arm view nor a plot is shown")]
    NothingShown,
    #[error("a clip is being recorded: the runs wait until it is saved or cancelled")]
    Recording,
    #[error("no clip: a picture is being taken; record once it is saved")]
    PictureUnderWay,
    #[error("no clip: every run stopped at t = {0:.3} s (see the metrics table); reset first")]
    Stopped(f64),
    #[error("the clip was stopped: the runs moved on outside the recording; nothing was saved")]
    Moved,
    #[error(
        "the clip was stopped: the renderer gave no picture of frame {0}, asked for 6 times; \
         nothing was saved"
    )]
    NoPicture(usize),
    #[error("no clip: {width} x {height} pixels is more than a GIF holds (65535 a side)")]
    TooLarge { width: usize, height: usize },
    #[error("the clip could not be encoded as GIF: {0}")]
    Encode(String),
}

/// Why the browser refused a download.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("download failed: {0}")]
pub struct DownloadError(pub &'static str);

/// Why an `#embed=` list was not taken.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EmbedError {
    #[error("#embed: unknown view '{0}'; the views are {known}", known = View::names())]
    Unknown(String),
    #[error("#embed: no view named; the views are {known}", known = View::names())]
    Empty,
}
