//! A log as read: its samples, the file's names for its columns, and its checks.

use crate::check::{ANGLE, Range, SPEED};
use crate::format::{short_number, significant};

/// Which format a log was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LogFormat {
    Csv,
    Rtde,
    /// ROS 2's `sensor_msgs/JointState` in an MCAP file.
    Mcap,
}

impl LogFormat {
    pub fn name(self) -> &'static str {
        match self {
            LogFormat::Csv => "CSV",
            LogFormat::Rtde => "UR RTDE",
            LogFormat::Mcap => "MCAP",
        }
    }
}

/// A time step this many times the median step is a gap in the log.
pub const GAP_FACTOR: f64 = 5.0;
/// Joint torques beyond this, N m (N for a prismatic joint), are not an arm's.
pub const MAX_TORQUE: f64 = 1e4;
/// Fewer samples than this are no log to fit or replay.
pub const MIN_SAMPLES: usize = 10;

/// One recorded log of one arm: per joint, its samples at the times `t`.
#[derive(Debug, Clone, PartialEq)]
pub struct JointLog {
    pub format: LogFormat,
    /// The joints' names as the log gives them (a plain CSV's `q1` is `joint1`; RTDE's
    /// `actual_q_0` is UR's `shoulder_pan_joint`).
    pub joints: Vec<String>,
    /// Seconds, as recorded.
    pub t: Vec<f64>,
    /// Positions, rad (m for a prismatic joint): `q[joint][sample]`.
    pub q: Vec<Vec<f64>>,
    /// Velocities, rad/s, when the log has them.
    pub dq: Option<Vec<Vec<f64>>>,
    /// Torques, N m: the effort the controller commanded or the drive measured.
    pub tau: Vec<Vec<f64>>,
    /// Columns the log has and the reader does not use, by name (warnings, not errors).
    pub ignored: Vec<String>,
    /// The file's own names of the columns read, for the errors.
    pub columns: LogColumns,
}

/// The columns a log's signals were read from, as the file names them.
#[derive(Debug, Clone, PartialEq)]
pub struct LogColumns {
    pub t: String,
    pub q: Vec<String>,
    pub dq: Option<Vec<String>>,
    pub tau: Vec<String>,
}

/// Why a log was refused: where (a line of the file, counted from 1, and a column) and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}{}{message}", line.map_or(String::new(), |l| format!("line {l}: ")), column.as_ref().map_or(String::new(), |c| format!("{c}: ")))]
pub struct LogError {
    pub line: Option<usize>,
    pub column: Option<String>,
    pub message: String,
}

impl LogError {
    pub fn new(line: Option<usize>, column: Option<&str>, message: impl Into<String>) -> Self {
        Self {
            line,
            column: column.map(str::to_string),
            message: message.into(),
        }
    }
}

/// What a good log holds: its joints, samples, rate and span.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LogSummary {
    pub format: LogFormat,
    pub joints: Vec<String>,
    pub samples: usize,
    /// 1 / the median time step, Hz.
    pub rate: f64,
    /// From the first time to the last, s.
    pub span: f64,
    pub velocities: bool,
    pub ignored: Vec<String>,
}

impl std::fmt::Display for LogSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let joints = self.joints.join(", ");
        let (rate, span) = (significant(self.rate, 6), significant(self.span, 6));
        write!(
            f,
            "{} log: {} joints ({joints}), {} samples at {rate} Hz over {span} s",
            self.format.name(),
            self.joints.len(),
            self.samples,
        )?;
        if !self.velocities {
            f.write_str("; no velocities")?;
        }
        Ok(())
    }
}

impl JointLog {
    /// The median time step, s.
    pub fn median_step(&self) -> f64 {
        median_step(&self.t)
    }

    pub fn summary(&self) -> LogSummary {
        let span = match (self.t.first(), self.t.last()) {
            (Some(first), Some(last)) => last - first,
            _ => 0.0,
        };
        LogSummary {
            format: self.format,
            joints: self.joints.clone(),
            samples: self.t.len(),
            rate: 1.0 / self.median_step(),
            span,
            velocities: self.dq.is_some(),
            ignored: self.ignored.clone(),
        }
    }

    /// Every sample finite and in its plausible range, times increasing without a gap. `lines`
    /// gives each sample's line in the file, for the errors.
    pub fn check(&self, lines: &[usize]) -> Result<(), LogError> {
        let line = |k: usize| lines.get(k).copied();
        if self.t.len() < MIN_SAMPLES {
            let message = format!(
                "{} samples; a log needs at least {MIN_SAMPLES}",
                self.t.len()
            );
            return Err(LogError::new(None, None, message));
        }
        if let Some(k) = self.t.iter().position(|t| !t.is_finite()) {
            let message = format!("{} is not a finite time", self.t[k]);
            return Err(LogError::new(line(k), Some(&self.columns.t), message));
        }
        for (k, pair) in self.t.windows(2).enumerate() {
            let (before, after) = (pair[0], pair[1]);
            let time = Some(self.columns.t.as_str());
            if after == before {
                let message = format!("time {after} repeats the line before's");
                return Err(LogError::new(line(k + 1), time, message));
            }
            if after < before {
                let message = format!(
                    "time {after} comes before the line before's {before}: the rows are not in time order"
                );
                return Err(LogError::new(line(k + 1), time, message));
            }
        }
        let median = self.median_step();
        for (k, pair) in self.t.windows(2).enumerate() {
            let step = pair[1] - pair[0];
            if step > GAP_FACTOR * median {
                let message = format!(
                    "a gap of {} s after t = {}: more than {GAP_FACTOR} times the median step {} s",
                    short_number(step),
                    short_number(pair[0]),
                    short_number(median)
                );
                return Err(LogError::new(line(k + 1), Some(&self.columns.t), message));
            }
        }
        let columns = &self.columns;
        let signals = [
            (
                Some(&self.q),
                Some(&columns.q),
                ANGLE,
                "rad: degrees or encoder counts?",
            ),
            (
                self.dq.as_ref(),
                columns.dq.as_ref(),
                SPEED,
                "rad/s: degrees per second or counts?",
            ),
            (
                Some(&self.tau),
                Some(&columns.tau),
                Range::symmetric(MAX_TORQUE),
                "N m: milli-newton metres or raw currents?",
            ),
        ];
        for (values, names, range, units) in signals {
            let (Some(values), Some(names)) = (values, names) else {
                continue;
            };
            for (joint, column) in values.iter().zip(names) {
                for (k, &value) in joint.iter().enumerate() {
                    let message = if !value.is_finite() {
                        format!("{value} is not a finite number")
                    } else if !range.contains(value) {
                        format!("{value} is outside {range} {units}")
                    } else {
                        continue;
                    };
                    return Err(LogError::new(line(k), Some(column), message));
                }
            }
        }
        Ok(())
    }
}

/// The median step of the times `t`, s (NaN for fewer than two).
pub(crate) fn median_step(t: &[f64]) -> f64 {
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    steps.get(steps.len() / 2).copied().unwrap_or(f64::NAN)
}
