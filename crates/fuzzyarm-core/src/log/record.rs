//! A log made by the lab: a run's positions, velocities and torques as a real arm's sensors
//! would have given them, and any log written back as a plain CSV.

use super::data::{JointLog, LogColumns, LogFormat};
use crate::sim::{JointSignal, Recorder, Signal};
use crate::uncertainty::standard_normal;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;

/// What a real arm's sensors add to the truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorNoise {
    /// An absolute encoder's bits per turn: positions are rounded to `2 pi / 2^bits` (a
    /// prismatic joint's to that many metres) and velocities differenced from them; 0 logs
    /// both exact, as the simulator had them.
    pub encoder_bits: u32,
    /// The torque's white noise, standard deviation, N m (N).
    pub torque: f64,
}

impl SensorNoise {
    /// A 17-bit encoder (UR's and Franka's joints have 17 to 20 bits) and a current-based
    /// torque to 0.5 N m (about 1% of a 50 N m joint).
    pub const TYPICAL: SensorNoise = SensorNoise {
        encoder_bits: 17,
        torque: 0.5,
    };

    /// The encoder's step, rad (0: exact).
    pub fn encoder_step(&self) -> f64 {
        if self.encoder_bits == 0 {
            0.0
        } else {
            std::f64::consts::TAU / 2f64.powi(self.encoder_bits.min(60) as i32)
        }
    }
}

impl JointLog {
    /// A run's record as its arm's sensors would log it, under `names`: positions rounded to the
    /// encoder's step, velocities as a drive takes them (the difference of rounded positions
    /// over the sample period, the first sample's repeated from the second's; exact without an
    /// encoder), the applied torque with white noise drawn from `seed`.
    pub fn recorded(recorder: &Recorder, names: &[String], noise: SensorNoise, seed: u64) -> Self {
        let joints = recorder.joints().min(names.len());
        let t: Vec<f64> = recorder.values(Signal::Time).collect();
        let step = noise.encoder_step();
        let round = |x: f64| {
            if step > 0.0 {
                (x / step).round() * step
            } else {
                x
            }
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (mut q, mut dq, mut tau) = (vec![], vec![], vec![]);
        for j in 0..joints {
            let signal = |kind| recorder.values(Signal::Joint(kind, j));
            let position: Vec<f64> = signal(JointSignal::Position).map(round).collect();
            let velocity = if step > 0.0 {
                let mut differenced: Vec<f64> = (1..position.len())
                    .map(|k| (position[k] - position[k - 1]) / (t[k] - t[k - 1]))
                    .collect();
                if let Some(&first) = differenced.first() {
                    differenced.insert(0, first);
                }
                differenced
            } else {
                signal(JointSignal::Velocity).collect()
            };
            let torque = signal(JointSignal::Torque)
                .map(|tau| tau + noise.torque * standard_normal(&mut rng))
                .collect();
            q.push(position);
            dq.push(velocity);
            tau.push(torque);
        }
        let numbered = |prefix: &str| (1..=joints).map(|j| format!("{prefix}{j}")).collect();
        Self {
            format: LogFormat::Csv,
            joints: names[..joints].to_vec(),
            t,
            q,
            dq: Some(dq),
            tau,
            ignored: Vec::new(),
            columns: LogColumns {
                t: "t".into(),
                q: numbered("q"),
                dq: Some(numbered("dq")),
                tau: numbered("tau"),
            },
        }
    }

    /// The log as a plain CSV (`t, q1.., dq1.., tau1..`), which [`read`](super::read) reads
    /// back to the same numbers (each written in the shortest form that parses back exactly).
    pub fn write_csv(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        let groups = [
            ("q", Some(&self.q)),
            ("dq", self.dq.as_ref()),
            ("tau", Some(&self.tau)),
        ];
        let mut header = vec!["t".to_string()];
        let mut signals: Vec<&Vec<f64>> = Vec::new();
        for (prefix, values) in groups {
            for (j, joint) in values.into_iter().flatten().enumerate() {
                header.push(format!("{prefix}{}", j + 1));
                signals.push(joint);
            }
        }
        writeln!(out, "{}", header.join(","))?;
        let mut line = String::new();
        for (k, t) in self.t.iter().enumerate() {
            line.clear();
            line.push_str(&t.to_string());
            for signal in &signals {
                line.push(',');
                line.push_str(&signal.get(k).copied().unwrap_or(f64::NAN).to_string());
            }
            writeln!(out, "{line}")?;
        }
        Ok(())
    }
}
