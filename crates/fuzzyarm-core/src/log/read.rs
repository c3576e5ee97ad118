//! The formats a log is read from, told apart by their header:
//! - a plain CSV: comma-separated, columns `t`, `q1..qn`, optionally `dq1..dqn`, and
//!   `tau1..taun`;
//! - Universal Robots' RTDE recorder (`record.py`): space-separated, `timestamp`,
//!   `actual_q_0..`, optionally `actual_qd_0..`, and `target_moment_0..`.
//!
//! Other columns are listed as ignored. Parsing is the `csv` crate's (quoting, blank lines);
//! every number, its line and its column are checked here.

use super::data::{JointLog, LogColumns, LogError, LogFormat};

/// The text formats, told apart by their header.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Text {
    Csv,
    Rtde,
}

impl Text {
    fn format(self) -> LogFormat {
        match self {
            Text::Csv => LogFormat::Csv,
            Text::Rtde => LogFormat::Rtde,
        }
    }
}

/// UR's joint names, base to wrist, as its URDF names them.
const UR_JOINTS: [&str; 6] = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
];

/// Where each signal is among a file's columns, and the columns' own names.
struct Layout {
    t: (usize, String),
    q: Vec<(usize, String)>,
    dq: Option<Vec<(usize, String)>>,
    tau: Vec<(usize, String)>,
    joints: Vec<String>,
    ignored: Vec<String>,
}

/// The columns named `prefix` then a joint's number from `first`, in order: `q1, q2, ...`.
fn numbered(headers: &[&str], prefix: &str, first: usize) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for number in first.. {
        let name = format!("{prefix}{number}");
        match headers.iter().position(|h| *h == name) {
            Some(index) => found.push((index, name)),
            None => break,
        }
    }
    found
}

/// Columns that look like `prefix` and a number but are not in the unbroken run from `first`
/// (`q1, q3`: `q3` is out of the run).
fn stray(headers: &[&str], prefix: &str, run: &[(usize, String)]) -> Option<String> {
    headers
        .iter()
        .find(|h| {
            h.strip_prefix(prefix)
                .is_some_and(|rest| !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()))
                && !run.iter().any(|(_, name)| name == *h)
        })
        .map(|h| h.to_string())
}

impl Layout {
    fn of(headers: &[&str], format: Text) -> Result<Self, LogError> {
        let header = |message: String| LogError::new(Some(1), None, message);
        if let Some(repeated) = (headers.iter().enumerate())
            .find(|(k, h)| headers[..*k].contains(h))
            .map(|(_, h)| h)
        {
            return Err(header(format!("the column {repeated} is named twice")));
        }
        let (time, q, dq, tau, first) = match format {
            Text::Csv => ("t", "q", "dq", "tau", 1),
            Text::Rtde => ("timestamp", "actual_q_", "actual_qd_", "target_moment_", 0),
        };
        let t = (headers.iter().position(|h| *h == time))
            .map(|index| (index, time.to_string()))
            .ok_or_else(|| header(format!("no column {time}")))?;
        let (q, dq, tau) = (
            numbered(headers, q, first),
            numbered(headers, dq, first),
            numbered(headers, tau, first),
        );
        let (q_name, dq_name, tau_name) = match format {
            Text::Csv => ("q", "dq", "tau"),
            Text::Rtde => ("actual_q_", "actual_qd_", "target_moment_"),
        };
        for (prefix, run) in [(q_name, &q), (dq_name, &dq), (tau_name, &tau)] {
            if let Some(out) = stray(headers, prefix, run) {
                let from = format!("{prefix}{first}");
                return Err(header(format!(
                    "the column {out} is not in the run from {from} without a break"
                )));
            }
        }
        let n = q.len();
        if n == 0 {
            return Err(header(format!("no joint positions ({q_name}{first}, ...)")));
        }
        if tau.len() != n {
            let message = format!(
                "{n} joints' positions and {} torques ({tau_name}{first}, ...): one each",
                tau.len()
            );
            return Err(header(message));
        }
        let dq = match dq.len() {
            0 => None,
            m if m == n => Some(dq),
            m => {
                let message = format!(
                    "{n} joints' positions and {m} velocities ({dq_name}{first}, ...): none or one each"
                );
                return Err(header(message));
            }
        };
        let joints = match format {
            Text::Rtde if n == UR_JOINTS.len() => UR_JOINTS.map(str::to_string).to_vec(),
            _ => (1..=n).map(|j| format!("joint{j}")).collect(),
        };
        let used: Vec<usize> = std::iter::once(t.0)
            .chain(
                q.iter()
                    .chain(dq.iter().flatten())
                    .chain(&tau)
                    .map(|(index, _)| *index),
            )
            .collect();
        let ignored = (headers.iter().enumerate())
            .filter(|(k, _)| !used.contains(k))
            .map(|(_, h)| h.to_string())
            .collect();
        Ok(Self {
            t,
            q,
            dq,
            tau,
            joints,
            ignored,
        })
    }
}

/// Reads a log, its format told by its header, and checks it ([`JointLog::check`]).
pub fn read(text: &str) -> Result<JointLog, LogError> {
    // A byte-order mark, as spreadsheets write one, is not part of the first column's name.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let first = text
        .lines()
        .find(|line| !line.trim().is_empty())
        .unwrap_or_default();
    let words: Vec<&str> = first.split_whitespace().collect();
    let format = if words.contains(&"timestamp") && words.contains(&"actual_q_0") {
        Text::Rtde
    } else {
        Text::Csv
    };
    let delimiter = match format {
        Text::Csv => b',',
        Text::Rtde => b' ',
    };
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text.as_bytes());
    let failed = |error: csv::Error| {
        let line = error.position().map(|p| p.line() as usize);
        LogError::new(line, None, error.to_string())
    };
    let headers = reader.headers().map_err(failed)?.clone();
    let names: Vec<&str> = headers.iter().collect();
    let layout = Layout::of(&names, format)?;
    let n = layout.q.len();
    let mut log = JointLog {
        format: format.format(),
        joints: layout.joints.clone(),
        t: Vec::new(),
        q: vec![Vec::new(); n],
        dq: layout.dq.as_ref().map(|_| vec![Vec::new(); n]),
        tau: vec![Vec::new(); n],
        ignored: layout.ignored.clone(),
        columns: LogColumns {
            t: layout.t.1.clone(),
            q: layout.q.iter().map(|(_, name)| name.clone()).collect(),
            dq: (layout.dq.as_ref()).map(|dq| dq.iter().map(|(_, name)| name.clone()).collect()),
            tau: layout.tau.iter().map(|(_, name)| name.clone()).collect(),
        },
    };
    let mut lines = Vec::new();
    for record in reader.records() {
        let record = record.map_err(failed)?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        if record.len() != names.len() {
            let message = format!(
                "{} fields, where the header names {}",
                record.len(),
                names.len()
            );
            return Err(LogError::new(Some(line), None, message));
        }
        let number = |(index, name): &(usize, String)| {
            let text = record.get(*index).unwrap_or_default();
            text.parse::<f64>().map_err(|_| {
                LogError::new(Some(line), Some(name), format!("'{text}' is not a number"))
            })
        };
        log.t.push(number(&layout.t)?);
        for j in 0..n {
            log.q[j].push(number(&layout.q[j])?);
            log.tau[j].push(number(&layout.tau[j])?);
            if let (Some(columns), Some(dq)) = (&layout.dq, &mut log.dq) {
                dq[j].push(number(&columns[j])?);
            }
        }
        lines.push(line);
    }
    log.check(&lines)?;
    Ok(log)
}
