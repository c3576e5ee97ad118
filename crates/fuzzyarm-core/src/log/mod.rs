//! Logs a real arm recorded: joint positions, velocities and torques over time, read from the
//! formats robotics tools write ([`read`]: a plain CSV, Universal Robots' RTDE recorder), then
//! checked as one log of one arm ([`JointLog::check`]). A log that reads and checks has every
//! joint's samples at every time, finite, in time order, without a gap, in plausible units.
//! Against a configuration's nominal arm it gives the model residual ([`residual`], with a
//! zero-phase [`smooth`]ing for q' and q''), and the friction and payload fitted to it
//! ([`fit_friction`]), which make a plant ([`FrictionFit::plant`]). The lab's own runs are
//! logged with a real arm's sensor noise by [`JointLog::recorded`].
//!
//! The thresholds (`docs/logs.md` states them too):
//! - a gap: a time step beyond [`GAP_FACTOR`] times the log's median step;
//! - a position beyond [`ANGLE`](crate::check::ANGLE) (100 rad: degrees or encoder counts), a
//!   velocity beyond [`SPEED`](crate::check::SPEED) (1e4 rad/s), a torque beyond
//!   [`MAX_TORQUE`] (1e4 N m: milli-newton metres or raw motor currents);
//! - at least [`MIN_SAMPLES`] samples (a filtered derivative needs a window).

mod data;
mod friction;
mod mcap_file;
mod read;
mod read_mcap;
mod record;
mod replay;
mod residual;
mod smooth;

pub use data::{
    GAP_FACTOR, JointLog, LogColumns, LogError, LogFormat, LogSummary, MAX_TORQUE, MIN_SAMPLES,
};
pub use friction::{
    Clamped, ClampedTerm, DEFAULT_MIN_SPEED, FitOptions, FrictionFit, JointFrictionFit, PayloadFit,
    fit_friction,
};
pub use mcap_file::{McapError, McapRun, write_mcap};
pub use read::read;
pub use read_mcap::{MCAP_MAGIC, read_mcap};
pub use record::SensorNoise;
pub use replay::{ObserverReplay, replay_observer};
pub use residual::{JointMatch, Residual, ResidualOptions, match_joints, residual};
pub use smooth::{Smoothed, smooth};

#[cfg(test)]
mod fit_tests;
#[cfg(test)]
mod tests;

/// A log file's bytes: MCAP (by its magic) or a text format [`read`] knows.
pub fn read_bytes(bytes: &[u8]) -> Result<JointLog, LogError> {
    if bytes.starts_with(MCAP_MAGIC) {
        return read_mcap(bytes);
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let message = format!(
            "neither MCAP nor UTF-8 text (byte {} is not)",
            e.valid_up_to()
        );
        LogError::new(None, None, message)
    })?;
    read(text)
}
