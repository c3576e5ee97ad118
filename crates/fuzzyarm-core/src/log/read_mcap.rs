//! A log recorded as MCAP: the `sensor_msgs/msg/JointState` messages of one topic, ROS 2's CDR
//! encoding, read with the Foxglove team's `mcap` reader. Chunks compressed with zstd or lz4 are
//! refused by name (their decoders are C libraries this build leaves out).

use super::data::{JointLog, LogColumns, LogError, LogFormat};

/// The first bytes of every MCAP file.
pub const MCAP_MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// ROS 2's JointState as CDR lays it out.
#[derive(serde::Deserialize)]
struct JointState {
    header: Header,
    name: Vec<String>,
    position: Vec<f64>,
    velocity: Vec<f64>,
    effort: Vec<f64>,
}

#[derive(serde::Deserialize)]
struct Header {
    stamp: Stamp,
    #[expect(dead_code, reason = "read to step over it: CDR has no field names")]
    frame_id: String,
}

#[derive(serde::Deserialize)]
struct Stamp {
    sec: i32,
    nanosec: u32,
}

fn is_joint_state(channel: &mcap::Channel<'_>) -> bool {
    let schema = channel.schema.as_ref().map(|s| s.name.as_str());
    channel.message_encoding == "cdr"
        && matches!(
            schema,
            Some("sensor_msgs/msg/JointState" | "sensor_msgs/JointState")
        )
}

/// The joint states gathered so far, per joint.
#[derive(Default)]
struct Gathered {
    topic: Option<String>,
    ignored: Vec<String>,
    names: Vec<String>,
    stamps: Vec<f64>,
    log_times: Vec<f64>,
    q: Vec<Vec<f64>>,
    dq: Vec<Vec<f64>>,
    tau: Vec<Vec<f64>>,
}

impl Gathered {
    /// Message `index` of the file, on `topic`.
    fn add(
        &mut self,
        index: usize,
        topic: &str,
        data: &[u8],
        log_time: u64,
    ) -> Result<(), LogError> {
        let at = |what: String| {
            LogError::new(None, Some(topic), format!("message {}: {what}", index + 1))
        };
        let state: JointState = cdr::deserialize(data)
            .map_err(|e| at(format!("not a sensor_msgs/JointState in CDR: {e}")))?;
        if self.topic.is_none() {
            self.topic = Some(topic.to_string());
            self.names = state.name.clone();
            let joints = vec![Vec::new(); self.names.len()];
            (self.q, self.dq, self.tau) = (joints.clone(), joints.clone(), joints);
        }
        let n = self.names.len();
        if state.name != self.names {
            return Err(at(format!(
                "joints {:?}, where the first message has {:?}",
                state.name, self.names
            )));
        }
        if state.position.len() != n || state.effort.len() != n {
            let (p, e) = (state.position.len(), state.effort.len());
            return Err(at(format!("{p} positions and {e} efforts for {n} joints")));
        }
        if !(state.velocity.is_empty() || state.velocity.len() == n) {
            return Err(at(format!(
                "{} velocities for {n} joints",
                state.velocity.len()
            )));
        }
        let stamp = state.header.stamp;
        self.stamps
            .push(f64::from(stamp.sec) + f64::from(stamp.nanosec) * 1e-9);
        self.log_times.push(log_time as f64 * 1e-9);
        for j in 0..n {
            self.q[j].push(state.position[j]);
            self.dq[j].push(state.velocity.get(j).copied().unwrap_or(f64::NAN));
            self.tau[j].push(state.effort[j]);
        }
        Ok(())
    }

    fn finish(self) -> Result<JointLog, LogError> {
        let Some(topic) = self.topic else {
            let found = match self.ignored.is_empty() {
                true => "no messages".to_string(),
                false => self.ignored.join(", "),
            };
            let message =
                format!("no topic of sensor_msgs/JointState in CDR (the file has {found})");
            return Err(LogError::new(None, None, message));
        };
        let t = match self.stamps.iter().all(|&s| s == 0.0) {
            true => self.log_times,
            false => self.stamps,
        };
        // A velocity missing from any message leaves the log without velocities.
        let velocities = self
            .dq
            .iter()
            .all(|joint| joint.iter().all(|v| !v.is_nan()));
        let column = |field: &str| -> Vec<String> {
            (self.names.iter())
                .map(|name| format!("{topic}.{field}[{name}]"))
                .collect()
        };
        let columns = LogColumns {
            t: format!("{topic}.header.stamp"),
            q: column("position"),
            dq: velocities.then(|| column("velocity")),
            tau: column("effort"),
        };
        let log = JointLog {
            format: LogFormat::Mcap,
            joints: self.names,
            t,
            q: self.q,
            dq: velocities.then_some(self.dq),
            tau: self.tau,
            ignored: self.ignored,
            columns,
        };
        log.check(&[])?;
        Ok(log)
    }
}

/// The joint states of the first topic that carries them (in the file's order); the others'
/// topics are listed as ignored. Times are the headers' stamps, or the messages' log times
/// where every stamp is zero.
pub fn read_mcap(bytes: &[u8]) -> Result<JointLog, LogError> {
    let refuse = |message: String| LogError::new(None, None, message);
    let stream = mcap::MessageStream::new(bytes).map_err(|e| refuse(mcap_error(&e)))?;
    let mut gathered = Gathered::default();
    for (index, message) in stream.enumerate() {
        let message = message.map_err(|e| refuse(mcap_error(&e)))?;
        let topic = message.channel.topic.as_str();
        let ours = gathered.topic.as_deref().is_none_or(|t| t == topic);
        if !(is_joint_state(&message.channel) && ours) {
            if !gathered.ignored.iter().any(|t| t == topic)
                && gathered.topic.as_deref() != Some(topic)
            {
                gathered.ignored.push(topic.to_string());
            }
            continue;
        }
        gathered.add(index, topic, &message.data, message.log_time)?;
    }
    gathered.finish()
}

/// The reader's error in words, a compressed chunk named as such.
fn mcap_error(error: &mcap::McapError) -> String {
    match error {
        mcap::McapError::UnsupportedCompression(kind) => format!(
            "a chunk is compressed with {kind}, which this build does not read: write the file uncompressed (`mcap convert --compression none`)"
        ),
        other => format!("not a readable MCAP file: {other}"),
    }
}
