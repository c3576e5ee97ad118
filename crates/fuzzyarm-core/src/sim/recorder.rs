//! Decimated signals in bounded memory: a ring buffer of fixed-width samples.

use crate::linalg::JointVector;

/// A recorded per-joint quantity. [`JointSignal::ALL`] is the recorder's column order, the CSV's
/// and every view's: add a quantity here (and where [`Sample`] is filled) and it is recorded,
/// exported and plottable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointSignal {
    Position,
    Velocity,
    Desired,
    Error,
    VelocityError,
    Sliding,
    Torque,
    Disturbance,
    Estimate,
}

impl JointSignal {
    pub const ALL: [JointSignal; 9] = [
        JointSignal::Position,
        JointSignal::Velocity,
        JointSignal::Desired,
        JointSignal::Error,
        JointSignal::VelocityError,
        JointSignal::Sliding,
        JointSignal::Torque,
        JointSignal::Disturbance,
        JointSignal::Estimate,
    ];

    /// Position in [`JointSignal::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The CSV column prefix (joint numbers follow: `e1`, `e2`).
    pub const fn name(self) -> &'static str {
        match self {
            JointSignal::Position => "q",
            JointSignal::Velocity => "dq",
            JointSignal::Desired => "qd",
            JointSignal::Error => "e",
            JointSignal::VelocityError => "de",
            JointSignal::Sliding => "s",
            JointSignal::Torque => "tau",
            JointSignal::Disturbance => "d",
            JointSignal::Estimate => "dhat",
        }
    }

    pub const fn description(self) -> &'static str {
        match self {
            JointSignal::Position => "joint position, rad",
            JointSignal::Velocity => "joint velocity q', rad/s",
            JointSignal::Desired => "desired position, rad",
            JointSignal::Error => "position error q - qd, rad",
            JointSignal::VelocityError => "velocity error e', rad/s",
            JointSignal::Sliding => "sliding variable e' + c e, rad/s",
            JointSignal::Torque => "applied torque, N m",
            JointSignal::Disturbance => "true total disturbance relative to the nominal model, N m",
            JointSignal::Estimate => "observer estimate d_hat, N m",
        }
    }
}

/// A recorded scalar of a run. [`ScalarSignal::ALL`] is the column order after the joints'.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScalarSignal {
    WeightNorm,
    TrackingEnergy,
    Lyapunov,
    SlidingEnergy,
    L2Bound,
    NominalTrackingEnergy,
    /// The pushes' total force, world frame.
    PushX,
    PushY,
    PushZ,
    /// The signals a scripted law returns (`signals` in its result), in the order it first
    /// named them; a column is exported once its slot has a name.
    Script1,
    Script2,
    Script3,
    Script4,
}

impl ScalarSignal {
    pub const ALL: [ScalarSignal; 13] = [
        ScalarSignal::WeightNorm,
        ScalarSignal::TrackingEnergy,
        ScalarSignal::Lyapunov,
        ScalarSignal::SlidingEnergy,
        ScalarSignal::L2Bound,
        ScalarSignal::NominalTrackingEnergy,
        ScalarSignal::PushX,
        ScalarSignal::PushY,
        ScalarSignal::PushZ,
        ScalarSignal::Script1,
        ScalarSignal::Script2,
        ScalarSignal::Script3,
        ScalarSignal::Script4,
    ];
    /// A scripted law's signals, slot by slot.
    pub const SCRIPT: [ScalarSignal; crate::control::script::MAX_SIGNALS] = [
        ScalarSignal::Script1,
        ScalarSignal::Script2,
        ScalarSignal::Script3,
        ScalarSignal::Script4,
    ];

    /// Which of a script's signals this is.
    pub fn script_slot(self) -> Option<usize> {
        Self::SCRIPT.iter().position(|&signal| signal == self)
    }

    /// Position in [`ScalarSignal::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The CSV column name.
    pub const fn name(self) -> &'static str {
        match self {
            ScalarSignal::WeightNorm => "weight_norm",
            ScalarSignal::TrackingEnergy => "v_tracking",
            ScalarSignal::Lyapunov => "lyapunov",
            ScalarSignal::SlidingEnergy => "l2_sliding_energy",
            ScalarSignal::L2Bound => "l2_bound",
            ScalarSignal::NominalTrackingEnergy => "v_tracking_nominal",
            ScalarSignal::PushX => "push_fx",
            ScalarSignal::PushY => "push_fy",
            ScalarSignal::PushZ => "push_fz",
            ScalarSignal::Script1 => "script_1",
            ScalarSignal::Script2 => "script_2",
            ScalarSignal::Script3 => "script_3",
            ScalarSignal::Script4 => "script_4",
        }
    }

    pub const fn description(self) -> &'static str {
        match self {
            ScalarSignal::WeightNorm => "Euclidean norm of all observer weights",
            ScalarSignal::TrackingEnergy => "1/2 s' M(q) s with the true plant's M",
            ScalarSignal::Lyapunov => {
                "1/2 s' M s + |W|^2 / (2 beta): V with the unknown ideal weights W* taken as 0"
            }
            ScalarSignal::SlidingEnergy => {
                "J_s = int_0^t |s|^2 dt (L2 laws only; NaN for PD and SMC)"
            }
            ScalarSignal::L2Bound => {
                "B = int_0^t lambda^2 |d|^2 dt + s(0)' M0 s(0), the theorem's bound on J_s (W* = 0, W(0) = 0)"
            }
            ScalarSignal::NominalTrackingEnergy => {
                "1/2 s' M0(q) s with the controller's nominal M0 (the true M's unless the plant is mismatched)"
            }
            ScalarSignal::PushX => "the pushes' total force along x, world frame, N",
            ScalarSignal::PushY => "the pushes' total force along y, world frame, N",
            ScalarSignal::PushZ => "the pushes' total force along z, world frame, N",
            ScalarSignal::Script1
            | ScalarSignal::Script2
            | ScalarSignal::Script3
            | ScalarSignal::Script4 => {
                "a signal the scripted law returns, as it names it (script_NAME in the CSV)"
            }
        }
    }
}

/// One recorded instant; index it by signal: `sample[JointSignal::Error][j]`.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub t: f64,
    joint: [JointVector; JointSignal::ALL.len()],
    scalar: [f64; ScalarSignal::ALL.len()],
}

impl Sample {
    /// Time `t`, every signal zero.
    pub fn at(t: f64) -> Self {
        Self {
            t,
            joint: [[0.0; crate::linalg::MAX_JOINTS]; JointSignal::ALL.len()],
            scalar: [0.0; ScalarSignal::ALL.len()],
        }
    }
}

/// `sample[signal]` for a kind of signal, its value in the sample's array of that kind.
macro_rules! index_by_signal {
    ($signal:ty, $field:ident, $value:ty) => {
        impl std::ops::Index<$signal> for Sample {
            type Output = $value;
            fn index(&self, signal: $signal) -> &$value {
                &self.$field[signal.index()]
            }
        }

        impl std::ops::IndexMut<$signal> for Sample {
            fn index_mut(&mut self, signal: $signal) -> &mut $value {
                &mut self.$field[signal.index()]
            }
        }
    };
}

index_by_signal!(JointSignal, joint, JointVector);
index_by_signal!(ScalarSignal, scalar, f64);

/// Which column of a recorder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    Time,
    /// A per-joint quantity of joint `.1` (0-based).
    Joint(JointSignal, usize),
    Scalar(ScalarSignal),
}

/// A ring buffer of samples, stored by column so that one signal's history is contiguous (the
/// plots read whole series every frame); the oldest samples are overwritten once `capacity` is
/// reached.
#[derive(Debug, Clone)]
pub struct Recorder {
    joints: usize,
    capacity: usize,
    /// One ring per column, each `capacity` long.
    columns: Vec<Vec<f64>>,
    start: usize,
    len: usize,
    /// The names of a scripted law's signals, slot by slot (empty for a built-in law).
    script_names: Vec<String>,
}

impl Recorder {
    pub fn new(joints: usize, capacity: usize) -> Self {
        let width = 1 + JointSignal::ALL.len() * joints + ScalarSignal::ALL.len();
        let capacity = capacity.max(1);
        Self {
            joints,
            capacity,
            columns: vec![vec![0.0; capacity]; width],
            start: 0,
            len: 0,
            script_names: Vec::new(),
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
        self.script_names.clear();
    }

    /// The names of a scripted law's signals, slot by slot (allocates only when they change: a
    /// law names a signal once, and a fork's restored law may know fewer).
    pub fn name_script_signals<'a>(&mut self, names: impl Iterator<Item = &'a str> + Clone) {
        if !names
            .clone()
            .eq(self.script_names.iter().map(String::as_str))
        {
            self.script_names = names.map(str::to_string).collect();
        }
    }

    /// The name of a script signal's column, if its slot has one.
    pub fn script_name(&self, signal: ScalarSignal) -> Option<&str> {
        let slot = signal.script_slot()?;
        self.script_names.get(slot).map(String::as_str)
    }

    /// The signals written out, in order: every one but the script signals' slots that have
    /// no name.
    fn exported(&self) -> impl Iterator<Item = Signal> + '_ {
        let joints = JointSignal::ALL.into_iter().flat_map(move |signal| {
            (0..self.joints).map(move |joint| Signal::Joint(signal, joint))
        });
        let scalars = ScalarSignal::ALL.into_iter().filter(move |&signal| {
            signal.script_slot().is_none() || self.script_name(signal).is_some()
        });
        std::iter::once(Signal::Time)
            .chain(joints)
            .chain(scalars.map(Signal::Scalar))
    }

    /// Drops the samples at or after time `t` (a simulation restored to `t` records them again).
    pub fn truncate_from(&mut self, t: f64) {
        self.len = self.first_at_or_after(t);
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
        let n = self.joints;
        self.columns[0][slot] = sample.t;
        for signal in JointSignal::ALL {
            for (joint, &value) in sample[signal].iter().take(n).enumerate() {
                let column = self.column(Signal::Joint(signal, joint));
                self.columns[column][slot] = value;
            }
        }
        for signal in ScalarSignal::ALL {
            let column = self.column(Signal::Scalar(signal));
            self.columns[column][slot] = sample[signal];
        }
    }

    fn column(&self, signal: Signal) -> usize {
        match signal {
            Signal::Time => 0,
            Signal::Joint(signal, joint) => 1 + signal.index() * self.joints + joint,
            Signal::Scalar(signal) => 1 + JointSignal::ALL.len() * self.joints + signal.index(),
        }
    }

    /// One signal's history as two contiguous slices, oldest first (the second is empty until
    /// the ring wraps).
    pub fn segments(&self, signal: Signal) -> (&[f64], &[f64]) {
        let column = &self.columns[self.column(signal)];
        let end = self.start + self.len;
        if end <= self.capacity {
            (&column[self.start..end], &[])
        } else {
            (&column[self.start..], &column[..end - self.capacity])
        }
    }

    /// One signal, oldest sample first.
    pub fn values(&self, signal: Signal) -> impl Iterator<Item = f64> + '_ {
        let (first, second) = self.segments(signal);
        first.iter().chain(second).copied()
    }

    /// One signal from sample `from` (oldest = 0) on.
    pub fn values_from(&self, signal: Signal, from: usize) -> impl Iterator<Item = f64> + '_ {
        let (first, second) = self.segments(signal);
        let skip_first = from.min(first.len());
        let skip_second = from - skip_first;
        first[skip_first..]
            .iter()
            .chain(&second[skip_second.min(second.len())..])
            .copied()
    }

    /// The value of a signal at sample `i` (oldest = 0).
    pub fn value(&self, signal: Signal, i: usize) -> f64 {
        self.columns[self.column(signal)][(self.start + i) % self.capacity]
    }

    /// The newest value of a signal.
    pub fn last(&self, signal: Signal) -> Option<f64> {
        (!self.is_empty()).then(|| self.value(signal, self.len - 1))
    }

    /// The sample a view shows at time `at`: the first at or after it (or the newest, past
    /// the end), or the newest with no time given (a live view); None while empty.
    pub fn shown_at(&self, at: Option<f64>) -> Option<usize> {
        let newest = self.len.checked_sub(1)?;
        Some(at.map_or(newest, |t| self.first_at_or_after(t).min(newest)))
    }

    /// Index of the first sample at or after time `t` (samples are in time order).
    pub fn first_at_or_after(&self, t: f64) -> usize {
        let (mut low, mut high) = (0, self.len);
        while low < high {
            let middle = (low + high) / 2;
            if self.value(Signal::Time, middle) < t {
                low = middle + 1;
            } else {
                high = middle;
            }
        }
        low
    }

    /// The i-th sample (oldest first), the columns of [`Recorder::header`] (allocates; for
    /// export).
    pub fn row(&self, i: usize) -> Vec<f64> {
        let slot = (self.start + i) % self.capacity;
        self.exported()
            .map(|signal| self.columns[self.column(signal)][slot])
            .collect()
    }

    /// Column names: `t`, then `q1 q2 ...`, `qd1 ...`, ..., then the scalars, and a script's
    /// signals as `script_NAME`.
    pub fn header(&self) -> Vec<String> {
        self.exported()
            .map(|signal| match signal {
                Signal::Time => "t".to_string(),
                Signal::Joint(signal, joint) => format!("{}{}", signal.name(), joint + 1),
                Signal::Scalar(signal) => match self.script_name(signal) {
                    Some(name) => format!("script_{name}"),
                    None => signal.name().to_string(),
                },
            })
            .collect()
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

    fn sample(t: f64) -> Sample {
        let mut sample = Sample::at(t);
        for signal in JointSignal::ALL {
            sample[signal] = [t; crate::linalg::MAX_JOINTS];
        }
        sample[ScalarSignal::WeightNorm] = t;
        sample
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
        let e2: Vec<f64> = recorder
            .values(Signal::Joint(JointSignal::Error, 1))
            .collect();
        assert_eq!(e2, vec![2.0, 3.0, 4.0]);
        assert_eq!(
            recorder.values_from(Signal::Time, 1).collect::<Vec<_>>(),
            vec![3.0, 4.0]
        );
        assert_eq!(recorder.first_at_or_after(2.5), 1);
        // A view at 2.5 s shows the sample at 3 s; live, or past the end, the newest.
        assert_eq!(recorder.shown_at(Some(2.5)), Some(1));
        assert_eq!(recorder.shown_at(None), Some(2));
        assert_eq!(recorder.shown_at(Some(9.0)), Some(2));
        assert_eq!(Recorder::new(2, 4).shown_at(None), None);
        assert_eq!(recorder.last(Signal::Time), Some(4.0));
        assert_eq!(recorder.row(0)[0], 2.0);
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
        assert!(lines[0].starts_with("t,q1,q2,dq1,dq2,qd1,qd2,e1"));
        assert!(lines[0].ends_with(
            "weight_norm,v_tracking,lyapunov,l2_sliding_energy,l2_bound,v_tracking_nominal,push_fx,push_fy,push_fz"
        ));
        assert_eq!(lines[1].split(',').count(), lines[0].split(',').count());
    }
}
