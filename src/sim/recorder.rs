//! Decimated signals in bounded memory: a ring buffer of fixed-width samples.

use crate::linalg::JointVector;

/// Per-joint signal groups, in column order.
pub const JOINT_SIGNALS: [(&str, &str); 8] = [
    ("q", "joint position, rad"),
    ("qd", "desired position, rad"),
    ("e", "position error q - qd, rad"),
    ("de", "velocity error e', rad/s"),
    ("s", "sliding variable e' + c e, rad/s"),
    ("tau", "applied torque, N m"),
    (
        "d",
        "true total disturbance relative to the nominal model, N m",
    ),
    ("dhat", "observer estimate d_hat, N m"),
];

/// Scalar signals after the joint groups.
pub const SCALAR_SIGNALS: [(&str, &str); 3] = [
    ("weight_norm", "Euclidean norm of all observer weights"),
    ("v_tracking", "1/2 s' M(q) s with the true plant's M"),
    (
        "lyapunov",
        "1/2 s' M s + |W|^2 / (2 beta): V with the unknown ideal weights W* taken as 0",
    ),
];

/// One recorded instant.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub t: f64,
    /// In the order of [`JOINT_SIGNALS`].
    pub joint: [JointVector; 8],
    /// In the order of [`SCALAR_SIGNALS`].
    pub scalar: [f64; 3],
}

/// Which column of a recorder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    Time,
    /// Group index into [`JOINT_SIGNALS`] and joint.
    Joint(usize, usize),
    Scalar(usize),
}

/// A ring buffer of samples; the oldest are overwritten once `capacity` is reached.
#[derive(Debug, Clone)]
pub struct Recorder {
    joints: usize,
    width: usize,
    capacity: usize,
    /// `capacity * width` numbers, row-major.
    rows: Vec<f64>,
    start: usize,
    len: usize,
}

impl Recorder {
    pub fn new(joints: usize, capacity: usize) -> Self {
        let width = 1 + JOINT_SIGNALS.len() * joints + SCALAR_SIGNALS.len();
        let capacity = capacity.max(1);
        Self {
            joints,
            width,
            capacity,
            rows: vec![0.0; capacity * width],
            start: 0,
            len: 0,
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn joints(&self) -> usize {
        self.joints
    }

    pub fn clear(&mut self) {
        self.start = 0;
        self.len = 0;
    }

    /// Appends a sample without allocating.
    pub fn push(&mut self, sample: &Sample) {
        let slot = if self.len < self.capacity {
            self.len += 1;
            (self.start + self.len - 1) % self.capacity
        } else {
            let slot = self.start;
            self.start = (self.start + 1) % self.capacity;
            slot
        };
        let row = &mut self.rows[slot * self.width..(slot + 1) * self.width];
        row[0] = sample.t;
        let mut column = 1;
        for group in &sample.joint {
            row[column..column + self.joints].copy_from_slice(&group[..self.joints]);
            column += self.joints;
        }
        row[column..].copy_from_slice(&sample.scalar);
    }

    fn column(&self, signal: Signal) -> usize {
        match signal {
            Signal::Time => 0,
            Signal::Joint(group, joint) => 1 + group * self.joints + joint,
            Signal::Scalar(k) => 1 + JOINT_SIGNALS.len() * self.joints + k,
        }
    }

    /// One signal, oldest sample first.
    pub fn values(&self, signal: Signal) -> impl Iterator<Item = f64> + '_ {
        let column = self.column(signal);
        (0..self.len).map(move |i| {
            let slot = (self.start + i) % self.capacity;
            self.rows[slot * self.width + column]
        })
    }

    /// The i-th sample (oldest first) as a row of all columns.
    pub fn row(&self, i: usize) -> &[f64] {
        let slot = (self.start + i) % self.capacity;
        &self.rows[slot * self.width..(slot + 1) * self.width]
    }

    /// Column names: `t`, then `q1 q2 ...`, `qd1 ...`, ..., then the scalars.
    pub fn header(&self) -> Vec<String> {
        let mut names = vec!["t".to_string()];
        for (group, _) in JOINT_SIGNALS {
            names.extend((1..=self.joints).map(|j| format!("{group}{j}")));
        }
        names.extend(SCALAR_SIGNALS.iter().map(|(name, _)| name.to_string()));
        names
    }

    /// Writes all samples as CSV with a header row.
    pub fn write_csv(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        writeln!(out, "{}", self.header().join(","))?;
        let mut line = String::new();
        for i in 0..self.len {
            line.clear();
            for (k, value) in self.row(i).iter().enumerate() {
                if k > 0 {
                    line.push(',');
                }
                line.push_str(&value.to_string());
            }
            writeln!(out, "{line}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::ZERO_VECTOR;

    fn sample(t: f64) -> Sample {
        Sample {
            t,
            joint: [[t; 6]; 8],
            scalar: [t, 0.0, 0.0],
        }
    }

    #[test]
    fn ring_keeps_the_newest_samples_in_order() {
        let mut recorder = Recorder::new(2, 3);
        for k in 0..5 {
            recorder.push(&sample(k as f64));
        }
        assert_eq!(recorder.len(), 3);
        let times: Vec<f64> = recorder.values(Signal::Time).collect();
        assert_eq!(times, vec![2.0, 3.0, 4.0]);
        let e2: Vec<f64> = recorder.values(Signal::Joint(2, 1)).collect();
        assert_eq!(e2, vec![2.0, 3.0, 4.0]);
        let _ = ZERO_VECTOR;
    }

    #[test]
    fn csv_has_a_header_and_one_line_per_sample() {
        let mut recorder = Recorder::new(2, 10);
        recorder.push(&sample(0.5));
        let mut out = Vec::new();
        recorder.write_csv(&mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 2);
        assert!(lines[0].starts_with("t,q1,q2,qd1,qd2,e1"));
        assert!(lines[0].ends_with("weight_norm,v_tracking,lyapunov"));
        assert_eq!(lines[1].split(',').count(), lines[0].split(',').count());
    }
}
