//! Runs out as MCAP, the file Foxglove, rerun, PlotJuggler and `ros2 bag` read, in ROS 2's
//! encoding: per run, `/CONTROLLER/joint_states` as `sensor_msgs/msg/JointState` (position q,
//! velocity q', effort tau, one message per recorded sample at the CSV's times) and
//! `/CONTROLLER/signals` as `fuzzyarm_msgs/msg/Signals` (e, s, tau, d, d_hat per joint), whose
//! definition travels in the file so the tools plot it without setup; the configuration as the
//! file's metadata `configuration`. Chunks are not compressed (the zstd and lz4 compressors are C).

use crate::sim::{JointSignal, Recorder, Signal};
use std::collections::BTreeMap;
use std::io::{Seek, Write};

/// The definitions a message with a `std_msgs/Header` depends on, as ROS 2's `ros2msg` schema
/// encoding appends them (each after a line of 80 `=` and `MSG: package/Name`).
macro_rules! with_header_dependencies {
    ($fields:literal) => {
        concat!(
            "std_msgs/Header header\n",
            $fields,
            "================================================================================\n",
            "MSG: std_msgs/Header\n",
            "builtin_interfaces/Time stamp\n",
            "string frame_id\n",
            "================================================================================\n",
            "MSG: builtin_interfaces/Time\n",
            "int32 sec\n",
            "uint32 nanosec\n",
        )
    };
}

const JOINT_STATE_SCHEMA: &str = with_header_dependencies!(
    "string[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
);

/// The lab's own signals per joint, in the units of the CSV (rad, rad/s, N m).
const SIGNALS_SCHEMA: &str = with_header_dependencies!(
    "string[] name\nfloat64[] e\nfloat64[] s\nfloat64[] tau\nfloat64[] d\nfloat64[] d_hat\n"
);

/// The CDR layout of `builtin_interfaces/Time` and `std_msgs/Header`.
#[derive(serde::Serialize)]
struct Stamp {
    sec: i32,
    nanosec: u32,
}

#[derive(serde::Serialize)]
struct Header<'a> {
    stamp: Stamp,
    frame_id: &'a str,
}

#[derive(serde::Serialize)]
struct JointState<'a> {
    header: Header<'a>,
    name: &'a [String],
    position: Vec<f64>,
    velocity: Vec<f64>,
    effort: Vec<f64>,
}

#[derive(serde::Serialize)]
struct Signals<'a> {
    header: Header<'a>,
    name: &'a [String],
    e: Vec<f64>,
    s: Vec<f64>,
    tau: Vec<f64>,
    d: Vec<f64>,
    d_hat: Vec<f64>,
}

/// One run to write: its topic prefix (the controller's name) and its record.
pub struct McapRun<'a> {
    pub topic: &'a str,
    pub recorder: &'a Recorder,
}

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum McapError {
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    #[error("CDR: {0}")]
    Cdr(#[from] cdr::Error),
    #[error("time {0} s is not a message time (from 0 to 2^31 s)")]
    Time(f64),
}

/// Writes `runs` of an arm whose joints are `joints` to `out`, with `configuration` (a
/// configuration's JSON) as metadata.
pub fn write_mcap<W: Write + Seek>(
    out: W,
    runs: &[McapRun<'_>],
    joints: &[String],
    configuration: &str,
) -> Result<(), McapError> {
    let options = mcap::WriteOptions::new().compression(None).profile("ros2");
    let mut writer = options.create(out)?;
    let joint_state = writer.add_schema(
        "sensor_msgs/msg/JointState",
        "ros2msg",
        JOINT_STATE_SCHEMA.as_bytes(),
    )?;
    let signals = writer.add_schema(
        "fuzzyarm_msgs/msg/Signals",
        "ros2msg",
        SIGNALS_SCHEMA.as_bytes(),
    )?;
    let none = BTreeMap::new();
    for run in runs {
        let states = writer.add_channel(
            joint_state,
            &format!("/{}/joint_states", run.topic),
            "cdr",
            &none,
        )?;
        let lab = writer.add_channel(signals, &format!("/{}/signals", run.topic), "cdr", &none)?;
        let recorder = run.recorder;
        let n = recorder.joints().min(joints.len());
        let names = &joints[..n];
        let per_joint = |signal: JointSignal, i: usize| -> Vec<f64> {
            (0..n)
                .map(|j| recorder.value(Signal::Joint(signal, j), i))
                .collect()
        };
        for i in 0..recorder.len() {
            let t = recorder.value(Signal::Time, i);
            let stamp = stamp(t)?;
            let header = || Header {
                stamp: Stamp {
                    sec: stamp.0,
                    nanosec: stamp.1,
                },
                frame_id: "",
            };
            let state = JointState {
                header: header(),
                name: names,
                position: per_joint(JointSignal::Position, i),
                velocity: per_joint(JointSignal::Velocity, i),
                effort: per_joint(JointSignal::Torque, i),
            };
            let lab_signals = Signals {
                header: header(),
                name: names,
                e: per_joint(JointSignal::Error, i),
                s: per_joint(JointSignal::Sliding, i),
                tau: per_joint(JointSignal::Torque, i),
                d: per_joint(JointSignal::Disturbance, i),
                d_hat: per_joint(JointSignal::Estimate, i),
            };
            let time = stamp.2;
            for (channel, data) in [
                (
                    states,
                    cdr::serialize::<_, _, cdr::CdrLe>(&state, cdr::Infinite)?,
                ),
                (
                    lab,
                    cdr::serialize::<_, _, cdr::CdrLe>(&lab_signals, cdr::Infinite)?,
                ),
            ] {
                let header = mcap::records::MessageHeader {
                    channel_id: channel,
                    sequence: i as u32,
                    log_time: time,
                    publish_time: time,
                };
                writer.write_to_known_channel(&header, &data)?;
            }
        }
    }
    let metadata = mcap::records::Metadata {
        name: "configuration".into(),
        metadata: BTreeMap::from([("json".to_string(), configuration.to_string())]),
    };
    writer.write_metadata(&metadata)?;
    writer.finish()?;
    Ok(())
}

/// `t` seconds as ROS's (seconds, nanoseconds) and as nanoseconds.
fn stamp(t: f64) -> Result<(i32, u32, u64), McapError> {
    if !(t.is_finite() && (0.0..2_147_483_648.0).contains(&t)) {
        return Err(McapError::Time(t));
    }
    let nanoseconds = (t * 1e9).round() as u64;
    let sec = (nanoseconds / 1_000_000_000) as i32;
    let nanosec = (nanoseconds % 1_000_000_000) as u32;
    Ok((sec, nanosec, nanoseconds))
}
