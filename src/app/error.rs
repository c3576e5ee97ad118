//! What can go wrong in the app. Each error is handled once: shown in the top bar as a
//! [`super::Notice`], the rejected import's problems also listed under the JSON box.

use crate::config::{ConfigError, FieldError};
use crate::presets::PresetError;
use crate::sim::BuildError;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AppError {
    /// An imported document failed to parse or validate; the configuration is unchanged.
    #[error(
        "{origin} was not imported ({count} problem{plural}); the configuration is unchanged",
        count = errors.len(),
        plural = if errors.len() == 1 { "" } else { "s" }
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
    Fork(crate::session::ForkError),
    /// An `#embed=` list named an unknown view; the whole app is shown.
    #[error("{0}; the whole app is shown")]
    Embed(super::embed::EmbedError),
    /// A sweep map's cell could not be loaded; the runs are unchanged.
    #[error("the map's setting was not loaded: {0}")]
    Sweep(String),
    /// A lesson or its step could not be opened; the configuration is unchanged.
    #[error("{0}")]
    Lesson(super::lesson_ui::LessonOpenError),
    /// A picture could not be made; nothing was saved.
    #[error("{0}")]
    Export(super::export::ExportError),
    /// The browser refused a step of a download.
    #[error("download failed: {0}")]
    Download(&'static str),
}
