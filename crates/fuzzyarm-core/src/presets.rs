//! The shipped presets (`assets/presets/*.json`, embedded at build time).

use crate::config::{Config, ConfigError};

/// Name and JSON text of every shipped preset, the default first.
pub const PRESETS: &[(&str, &str)] = &[
    (
        "paper-friction",
        include_str!("../../../assets/presets/paper-friction.json"),
    ),
    (
        "paper-nominal",
        include_str!("../../../assets/presets/paper-nominal.json"),
    ),
    (
        "paper-mismatch",
        include_str!("../../../assets/presets/paper-mismatch.json"),
    ),
    (
        "three-link",
        include_str!("../../../assets/presets/three-link.json"),
    ),
    ("ur5", include_str!("../../../assets/presets/ur5.json")),
    (
        "ur5-circle",
        include_str!("../../../assets/presets/ur5-circle.json"),
    ),
    ("panda", include_str!("../../../assets/presets/panda.json")),
];

/// The preset the app opens on.
pub const DEFAULT_PRESET: &str = "paper-friction";

/// Why a preset could not be had.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PresetError {
    #[error("no preset named '{name}'; the presets are: {}", names().collect::<Vec<_>>().join(", "))]
    Unknown { name: String },
    #[error("preset '{name}' is invalid (a build defect): {error}")]
    Invalid { name: String, error: ConfigError },
}

pub fn names() -> impl Iterator<Item = &'static str> {
    PRESETS.iter().map(|(name, _)| *name)
}

/// The JSON text of a preset.
pub fn text(name: &str) -> Result<&'static str, PresetError> {
    PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
        .ok_or_else(|| PresetError::Unknown { name: name.into() })
}

/// A preset, parsed and validated.
pub fn load(name: &str) -> Result<Config, PresetError> {
    Config::from_json(text(name)?).map_err(|error| PresetError::Invalid {
        name: name.into(),
        error,
    })
}

/// The paper's friction scenario, where the unit tests start.
#[cfg(test)]
pub(crate) fn paper_friction() -> Config {
    load("paper-friction").unwrap()
}
