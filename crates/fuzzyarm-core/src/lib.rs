//! fuzzyarm's simulation core: robust tracking control of multi-joint arms with an adaptive
//! fuzzy disturbance observer, after N. Wang et al., JESTR 13(4), 2020, with the printed
//! equations corrected as docs/model.md says.
//!
//! Data flows one way: [`config`] -> [`model`] and [`control`] -> [`sim`] -> [`metrics`] and
//! [`claims`]; [`session`] drives the runs an app shows. The core knows nothing of a GUI or a
//! command line, and builds for `wasm32-unknown-unknown`.

pub mod check;
pub mod claims;
pub mod config;
pub mod control;
pub mod defaults;
pub mod format;
pub mod fuzzy;
pub mod language;
pub mod lesson;
pub mod linalg;
pub mod log;
pub mod metrics;
pub mod model;
pub mod plots;
pub mod presets;
pub mod robots;
pub mod script;
pub mod session;
pub mod sim;
pub mod trajectory;
pub mod trig;
pub mod tunable;
pub mod uncertainty;
pub mod view;

pub use config::{Config, ConfigError, FieldError};
pub use control::ControllerKind;
pub use metrics::Metrics;
pub use sim::{RunOutput, Simulation, run};
