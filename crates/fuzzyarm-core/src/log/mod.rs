//! Logs a real arm recorded: joint positions, velocities and torques over time, read from the
//! formats robotics tools write ([`read`]: a plain CSV, Universal Robots' RTDE recorder), then
//! checked as one log of one arm ([`JointLog::check`]). A log that reads and checks has every
//! joint's samples at every time, finite, in time order, without a gap, in plausible units.
//!
//! The thresholds (`docs/logs.md` states them too):
//! - a gap: a time step beyond [`GAP_FACTOR`] times the log's median step;
//! - a position beyond [`ANGLE`](crate::check::ANGLE) (100 rad: degrees or encoder counts), a
//!   velocity beyond [`SPEED`](crate::check::SPEED) (1e4 rad/s), a torque beyond
//!   [`MAX_TORQUE`] (1e4 N m: milli-newton metres or raw motor currents);
//! - at least [`MIN_SAMPLES`] samples (a filtered derivative needs a window).

mod data;
mod read;

pub use data::{
    GAP_FACTOR, JointLog, LogColumns, LogError, LogFormat, LogSummary, MAX_TORQUE, MIN_SAMPLES,
};
pub use read::read;

#[cfg(test)]
mod tests;
