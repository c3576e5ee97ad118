//! The controllers fuzzyarm compares, by name, label and colour.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The controllers fuzzyarm compares; the JSON and CLI names are the lower-case ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// PD plus gravity compensation.
    Pd,
    /// Computed-torque sliding-mode control, `-K sgn(s)`.
    Smc,
    /// The L2-gain robust law of Eq. 12 without an observer (ablation).
    L2,
    /// Eq. 12 with the per-joint adaptive fuzzy observer (m x m rules per joint).
    Proposed,
    /// Eq. 12 with the conventional fuzzy observer over all 2n inputs (m^(2n) rules).
    Conventional,
    /// A law written in Rhai, `control.script` (beyond the paper).
    Script,
}

impl ControllerKind {
    /// The five compiled laws (the paper's comparison), without the script.
    pub const ALL: [ControllerKind; 5] = [
        ControllerKind::Pd,
        ControllerKind::Smc,
        ControllerKind::L2,
        ControllerKind::Proposed,
        ControllerKind::Conventional,
    ];

    /// The compiled laws and the scripted one.
    pub const EVERY: [ControllerKind; 6] = [
        ControllerKind::Pd,
        ControllerKind::Smc,
        ControllerKind::L2,
        ControllerKind::Proposed,
        ControllerKind::Conventional,
        ControllerKind::Script,
    ];

    /// The name used in JSON and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Pd => "pd",
            ControllerKind::Smc => "smc",
            ControllerKind::L2 => "l2",
            ControllerKind::Proposed => "proposed",
            ControllerKind::Conventional => "conventional",
            ControllerKind::Script => "script",
        }
    }

    /// A longer label for tables and legends.
    pub fn label(self) -> &'static str {
        match self {
            ControllerKind::Pd => "PD + gravity",
            ControllerKind::Smc => "sliding mode",
            ControllerKind::L2 => "L2 robust, no observer",
            ControllerKind::Proposed => "L2 + adaptive fuzzy (per joint)",
            ControllerKind::Conventional => "L2 + conventional fuzzy",
            ControllerKind::Script => "your script",
        }
    }

    /// The law's colour in every view and figure, sRGB (the app and the figures share it).
    /// After Okabe and Ito's colour-blind-safe hues (grey, vermillion, reddish purple, bluish
    /// green, blue, orange), the purple and the orange darkened so that every line keeps 3:1
    /// against both the light plots and the dark arm view (the app's tests check it).
    pub fn rgb(self) -> [u8; 3] {
        match self {
            ControllerKind::Pd => [118, 118, 118],
            ControllerKind::Smc => [213, 94, 0],
            ControllerKind::L2 => [170, 80, 140],
            ControllerKind::Proposed => [0, 158, 115],
            ControllerKind::Conventional => [0, 114, 178],
            ControllerKind::Script => [175, 120, 0],
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::EVERY.into_iter().find(|k| k.name() == name)
    }

    /// Whether the law always estimates the disturbance (a script's observer is optional:
    /// [`ControlParameters::observes`](super::ControlParameters::observes)).
    pub fn has_observer(self) -> bool {
        matches!(
            self,
            ControllerKind::Proposed | ControllerKind::Conventional
        )
    }

    /// Whether the law is Eq. 12's robust L2 law (with or without observer).
    pub fn is_l2_family(self) -> bool {
        matches!(
            self,
            ControllerKind::L2 | ControllerKind::Proposed | ControllerKind::Conventional
        )
    }

    /// Whether the run keeps the L2 bound's account: Eq. 12's laws, and a script (measured
    /// against the same bound, to see whether it holds).
    pub fn has_l2_account(self) -> bool {
        self.is_l2_family() || self == ControllerKind::Script
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
