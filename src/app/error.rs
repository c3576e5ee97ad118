//! What can go wrong in the app, and what the top bar says. Each error is reported once, by
//! `FuzzyArmApp::report`, as a [`Notice`]; a rejected import's problems are also listed under
//! the JSON box. The `Display` text stays English (the log, the page's status, the course page,
//! the command line); [`AppError::message`] is what the top bar shows, in the UI's language.

use crate::app::lang::{messages, names, tr};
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
    /// `#lang=` named a language the app does not ship.
    #[error(transparent)]
    Lang(#[from] crate::app::lang::UnknownLang),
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
        range: ClipLimit,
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

/// What a clip's field must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ClipLimit {
    /// seconds in (0, the longest clip's], which it holds.
    Seconds(f64),
    /// fps one of the rates.
    Rates,
    /// seconds at least one frame of `0` s.
    OneFrame(f64),
}

impl std::fmt::Display for ClipLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ClipLimit::Seconds(longest) => write!(f, "(0, {longest}]"),
            ClipLimit::Rates => f.write_str(
                "one of 5, 10, 20, 25, 50 (a GIF's frame lasts whole hundredths of a second)",
            ),
            ClipLimit::OneFrame(frame) => {
                write!(f, "at least one frame long (1 / fps = {frame} s)")
            }
        }
    }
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

impl AppError {
    /// What the top bar says of it, in the UI's language, the core's details through
    /// `lang::messages` (what the core holds only as words stays English inside).
    pub fn message(&self) -> String {
        match self {
            AppError::Rejected { origin, errors } => {
                let (origin, problems) = (origin_text(origin), problems_text(errors));
                tr!("lab-error-rejected", origin = origin, problems = problems)
            }
            AppError::Restore { origin, error } if origin == URL_ORIGIN => {
                tr!(
                    "lab-error-restore-url",
                    error = messages::config_error(error)
                )
            }
            AppError::Restore { origin, error } => {
                let error = messages::config_error(error);
                tr!("lab-error-restore", origin = origin.as_str(), error = error)
            }
            AppError::Read { origin, reason } => {
                let (origin, reason) = (origin.as_str(), reason.as_str());
                tr!("lab-error-read", origin = origin, reason = reason)
            }
            AppError::Build(error) => tr!("lab-error-build", error = messages::build_error(error)),
            AppError::Preset(error) => preset_message(error),
            AppError::Fork(error) => fork_message(error),
            AppError::Embed(error) => error.message(),
            AppError::Lang(crate::app::lang::UnknownLang(tag, lang)) => {
                tr!("lab-error-lang", tag = tag.as_str(), lang = *lang)
            }
            AppError::Sweep(reason) => tr!("lab-error-sweep", reason = reason.as_str()),
            AppError::Start { window, reason } => {
                let (window, reason) = (names::window_title(window), reason.as_str());
                tr!("lab-error-start", window = window, reason = reason)
            }
            AppError::Lesson(error) => error.message(),
            AppError::Export(error) => error.message(),
            AppError::AwaitingPrediction => tr!("lab-error-awaiting-prediction"),
            AppError::Course(text) => text.clone(),
            AppError::Video(error) => error.message(),
            AppError::Download(error) => error.message(),
        }
    }
}

/// The origin of the configuration a link carries (`Lab::restored`).
pub const URL_ORIGIN: &str = "configuration in the URL";

/// An import's origin as the top bar names it: the app's own origins (kept English in the
/// error, which the page's status and the tests read) translated, a file's name as it is.
pub fn origin_text(origin: &str) -> String {
    match origin {
        PASTED_ORIGIN => tr!("lab-origin-pasted"),
        COURSE_ORIGIN => tr!("lab-origin-course"),
        other => other.to_string(),
    }
}

/// The origin of a configuration pasted in the panel's box, in English (errors keep it so; the
/// panel and the top bar show [`origin_text`]).
pub const PASTED_ORIGIN: &str = "the pasted text";

/// Where a configuration the course page sent comes from, in English (errors keep it so; the
/// top bar shows [`origin_text`]).
pub const COURSE_ORIGIN: &str = "the course page's configuration";

/// "1 problem", "3 problems", in the UI's language.
fn problems_text(errors: &[FieldError]) -> String {
    tr!("lab-problems", count = errors.len())
}

/// A reason the runs restart from t = 0, in the UI's language.
fn restart_reason(reason: &crate::sim::RestartReason) -> String {
    use crate::sim::RestartReason;
    match reason {
        RestartReason::SchemaVersion => tr!("lab-restart-schema-version"),
        RestartReason::Controllers => tr!("lab-restart-controllers"),
        RestartReason::Script => tr!("lab-restart-script"),
        RestartReason::Arm => tr!("lab-restart-arm"),
        RestartReason::Memberships => tr!("lab-restart-memberships"),
        RestartReason::ObserverInputs => tr!("lab-restart-observer-inputs"),
        RestartReason::PlantMismatch => tr!("lab-restart-plant-mismatch"),
        RestartReason::ExternalTorque => tr!("lab-restart-external-torque"),
        RestartReason::Trajectory => tr!("lab-restart-trajectory"),
        RestartReason::InitialState => tr!("lab-restart-initial-state"),
        RestartReason::Simulation => tr!("lab-restart-simulation"),
    }
}

/// Restart reasons as a list, in the UI's language.
pub fn restart_reasons(reasons: &[crate::sim::RestartReason]) -> String {
    let reasons: Vec<String> = reasons.iter().map(restart_reason).collect();
    reasons.join(&tr!("lab-list-separator"))
}

fn preset_message(error: &PresetError) -> String {
    match error {
        PresetError::Unknown { name } => {
            let (s, p) = (name.as_str(), crate::presets::names().collect::<Vec<_>>());
            tr!("lab-error-preset-unknown", name = s, presets = p.join(", "))
        }
        PresetError::Invalid { name, error } => {
            let (name, error) = (name.as_str(), messages::config_error(error));
            tr!("lab-error-preset-invalid", name = name, error = error)
        }
    }
}

fn fork_message(error: &ForkError) -> String {
    match error {
        ForkError::Build(error) => tr!("lab-error-fork", error = messages::build_error(error)),
        ForkError::NeedsRestart(reasons) => {
            tr!("lab-error-fork-restart", reasons = restart_reasons(reasons))
        }
        ForkError::OutsideHistory {
            time,
            oldest,
            newest,
        } => {
            let [t, a, b] = [time, oldest, newest].map(f64::to_string);
            tr!("lab-error-fork-history", time = t, from = a, to = b)
        }
    }
}

impl LessonOpenError {
    /// What the top bar (and the lesson panel) says of it, in the UI's language, a lesson's
    /// field errors through `lang::messages`.
    pub fn message(&self) -> String {
        match self {
            LessonOpenError::Load(LessonError::Unknown { name }) => {
                let (s, l) = (name.as_str(), crate::lesson::names().collect::<Vec<_>>());
                tr!("lab-error-lesson-unknown", name = s, lessons = l.join(", "))
            }
            LessonOpenError::Load(LessonError::Invalid(errors)) => {
                let errors: Vec<String> = errors.iter().map(messages::field_error).collect();
                tr!("lab-error-lesson-invalid", errors = errors.join("\n"))
            }
            LessonOpenError::Step { name, steps, step } => {
                let (s, n, k) = (name.as_str(), steps.to_string(), step.to_string());
                tr!("lab-error-lesson-step", name = s, steps = n, step = k)
            }
            LessonOpenError::BadStep(step) => {
                tr!("lab-error-lesson-bad-step", step = step.as_str())
            }
            LessonOpenError::Rejected { origin, errors } => {
                let (o, p) = (origin.as_str(), problems_text(errors));
                tr!("lab-error-lesson-rejected", origin = o, problems = p)
            }
            LessonOpenError::Fetch { url, reason } => {
                let (url, reason) = (url.as_str(), reason.as_str());
                tr!("lab-error-lesson-fetch", url = url, reason = reason)
            }
            LessonOpenError::Enter {
                name,
                step,
                message,
            } => {
                let (s, k, m) = (name.as_str(), step.to_string(), message.as_str());
                tr!("lab-error-lesson-enter", name = s, step = k, text = m)
            }
        }
    }
}

impl ExportError {
    /// What the top bar says of it, in the UI's language.
    pub fn message(&self) -> String {
        match self {
            ExportError::NotShown(name) => {
                tr!("lab-error-picture-not-shown", target = picture_target(name))
            }
            ExportError::Encode(error) => {
                tr!("lab-error-picture-encode", error = error.as_str())
            }
            ExportError::NoPicture(name) => {
                tr!("lab-error-picture-none", target = picture_target(name))
            }
        }
    }
}

/// What a picture was of, by its file name's part (`window`, `arm`, a plot's label with `'`
/// as `-dot`), in the UI's language.
fn picture_target(name: &str) -> String {
    match name {
        "window" => tr!("lab-picture-of-window"),
        "views" => tr!("lab-picture-of-views"),
        "arm" => tr!("lab-picture-of-arm"),
        _ => {
            let dotted = |label: &str| label.replace('\'', "-dot");
            match crate::plots::PLOTS.iter().find(|p| dotted(p.label) == name) {
                Some(plot) => {
                    let plot = dotted(&crate::app::lang::names::plot_label(plot));
                    tr!("lab-picture-of-plot", plot = plot)
                }
                None => name.to_string(),
            }
        }
    }
}

impl VideoError {
    /// What the top bar says of it, in the UI's language.
    pub fn message(&self) -> String {
        match self {
            VideoError::Field { range, got, .. } => match range {
                ClipLimit::Seconds(longest) => {
                    let (l, g) = (longest.to_string(), got);
                    tr!("lab-error-clip-seconds", longest = l, got = g.as_str())
                }
                ClipLimit::Rates => tr!("lab-error-clip-fps", got = got.as_str()),
                ClipLimit::OneFrame(frame) => {
                    let (f, g) = (frame.to_string(), got.as_str());
                    tr!("lab-error-clip-one-frame", frame = f, got = g)
                }
            },
            VideoError::NothingShown => tr!("lab-error-clip-nothing-shown"),
            VideoError::Recording => tr!("lab-error-clip-recording"),
            VideoError::PictureUnderWay => tr!("lab-error-clip-picture"),
            VideoError::Stopped(time) => {
                tr!("lab-error-clip-stopped", time = format!("{time:.3}"))
            }
            VideoError::Moved => tr!("lab-error-clip-moved"),
            VideoError::NoPicture(frame) => {
                tr!("lab-error-clip-no-picture", frame = frame.to_string())
            }
            VideoError::TooLarge { width, height } => {
                let (w, h) = (width.to_string(), height.to_string());
                tr!("lab-error-clip-too-large", width = w, height = h)
            }
            VideoError::Encode(error) => tr!("lab-error-clip-encode", error = error.as_str()),
        }
    }
}

impl DownloadError {
    /// What the top bar says of it, in the UI's language (the browser's step stays as named).
    pub fn message(&self) -> String {
        tr!("lab-error-download", step = self.0)
    }
}

impl EmbedError {
    /// What the top bar says of it (with "the whole app is shown"), in the UI's language.
    pub fn message(&self) -> String {
        match self {
            EmbedError::Unknown(name) => {
                let (name, views) = (name.as_str(), View::names());
                tr!("lab-error-embed-unknown", name = name, views = views)
            }
            EmbedError::Empty => tr!("lab-error-embed-empty", views = View::names()),
        }
    }
}
