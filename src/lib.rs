//! fuzzyarm: the interactive lab (`app`, `render`, behind the default `app` feature) over the
//! simulation core, [`fuzzyarm_core`], which it re-exports so `fuzzyarm::config` and the rest
//! name the same modules.

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "app")]
pub mod render;

pub use fuzzyarm_core::*;
