//! The per-run figures (the paper's section 4 quantities), accumulated online so a long run
//! needs no stored history. Per-step figures use every integration step; figures that need the
//! true disturbance `d` (which takes an extra nominal-model evaluation) use the recorded samples.

use crate::control::{ControllerKind, TrackingErrors};
use crate::linalg::{JointVector, ZERO_VECTOR};
use serde::{Deserialize, Serialize};

/// Time after which the steady-state figures start, s (the issue's "after 2 s").
pub const STEADY_AFTER: f64 = 2.0;
/// Time after which the observer's error is measured, s (its adaptation transient excluded).
pub const OBSERVER_AFTER: f64 = 1.0;

/// Measured figures of one run, per joint unless said otherwise; [`METRICS`] reads them.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    /// max |e| over the horizon, rad.
    pub max_abs_e: Vec<f64>,
    /// max |e'| after the settle time, rad/s.
    pub max_abs_de_after_settle: Vec<f64>,
    /// RMS of e over the horizon, rad.
    pub rms_e: Vec<f64>,
    /// max |e| after 2 s (steady precision), rad.
    pub max_abs_e_after_2s: Vec<f64>,
    /// max |tau| over the horizon, N m.
    pub peak_abs_tau: Vec<f64>,
    /// max tau - min tau after 2 s, N m.
    pub tau_pp_after_2s: Vec<f64>,
    /// Total variation of tau per second of simulated time, N m/s (large = chattering).
    pub chattering_index: Vec<f64>,
    /// max |tau'| over the horizon: the largest change of tau from one integration step to the
    /// next, divided by dt, N m/s (a torque held over a control period jumps in one step).
    pub max_abs_tau_rate: Vec<f64>,
    /// RMS of d_hat - d after 1 s, N m; null for laws without an observer.
    pub rms_dhat_error_after_1s: Option<Vec<f64>>,
    /// The L2 bound of the law of Eq. 12 over the horizon; null for PD and SMC.
    pub l2_bound: Option<L2Bound>,
    /// Simulated time the figures cover, s.
    pub simulated_seconds: f64,
    /// Simulated seconds per wall-clock second of stepping (0 if not measured).
    pub sim_seconds_per_wall_second: f64,
}

/// Whether a figure is better low (an error) or high (a margin).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Better {
    Lower,
    Higher,
}

impl Better {
    /// The worst of several values (one per joint): the largest where lower is better, the
    /// smallest where higher is.
    pub fn worst(self, values: &[f64]) -> f64 {
        match self {
            Better::Lower => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Better::Higher => values.iter().copied().fold(f64::INFINITY, f64::min),
        }
    }
}

/// One value per joint, or one for the whole run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    PerJoint,
    Scalar,
}

/// One measured figure: everything the CLI, the sweeps, the tuner, the lessons, the app's table
/// and the report need to show it, compare it and read it off a run. [`METRICS`] lists them all.
#[derive(Debug)]
pub struct Metric {
    /// The JSON key (`simulate --json`), and the name a goal, a cost or a limit uses.
    pub key: &'static str,
    /// A row's or a picker's label.
    pub label: &'static str,
    /// A narrow column's title (the app's table).
    pub column: &'static str,
    /// Empty for a ratio.
    pub unit: &'static str,
    /// What it measures, in a sentence (a column's hover text).
    pub about: &'static str,
    pub shape: Shape,
    pub better: Better,
    /// Which laws measure it.
    pub measured_by: fn(ControllerKind) -> bool,
    /// Its values on a run: one per joint, or one; None where the law does not measure it.
    pub values: fn(&Metrics) -> Option<&[f64]>,
    /// A table's cell where the number alone says too little (the L2 bound's verdict).
    pub cell: Option<fn(&Metrics) -> Option<String>>,
}

impl Metric {
    /// The value that decides a comparison on every joint: the largest where lower is better,
    /// else the smallest. None where the law does not measure it.
    pub fn worst(&self, metrics: &Metrics) -> Option<f64> {
        Some(self.better.worst((self.values)(metrics)?))
    }

    /// `label (unit)` (or the label alone for a ratio): a table row's label.
    pub fn row_label(&self) -> String {
        self.row_label_of(self.label)
    }

    /// [`Metric::row_label`] with another `label` (a translation of it).
    pub fn row_label_of(&self, label: &str) -> String {
        if self.unit.is_empty() {
            label.to_string()
        } else {
            format!("{label} ({})", self.unit)
        }
    }

    /// Its values on a run as text, `1.234e-2 / 4.567e-3` per joint (joint 1 first), or `-`
    /// where the law does not measure it.
    pub fn text(&self, metrics: &Metrics) -> String {
        match (self.values)(metrics) {
            None => "-".into(),
            Some(values) => crate::format::per_joint_text(values, 3),
        }
    }

    /// `label, unit` (or the label alone for a ratio): a colour bar's or an axis's text.
    pub fn label_with_unit(&self) -> String {
        self.label_with_unit_of(self.label)
    }

    /// [`Metric::label_with_unit`] with another `label` (a translation of it).
    pub fn label_with_unit_of(&self, label: &str) -> String {
        if self.unit.is_empty() {
            label.to_string()
        } else {
            format!("{label}, {}", self.unit)
        }
    }
}

impl PartialEq for Metric {
    fn eq(&self, other: &Self) -> bool {
        self.key == other.key
    }
}

impl Eq for Metric {}

impl Serialize for &'static Metric {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.key)
    }
}

fn every_law(_: ControllerKind) -> bool {
    true
}

/// The L2 bound as a table shows it: J_s against B, and whether it held with its margin.
fn l2_cell(metrics: &Metrics) -> Option<String> {
    metrics.l2_bound.map(|b| {
        let verdict = if b.held {
            format!("held, B/J_s {}", b.margin_text())
        } else {
            "NOT held".to_string()
        };
        b.cell(&verdict)
    })
}

/// What the L2 bound's figures mean, in the theorem's terms.
pub const L2_BOUND_ABOUT: &str = "The L2 law of Eq. 12 guarantees J_s(t) = int_0^t |s|^2 dt <= B(t) = \
lambda^2 int_0^t |eps|^2 dt + 2 V(0), with V = 1/2 s'M0 s + |W - W*|^2 / (2 beta). The ideal weights \
W* are unknown: W* = 0 is always admissible, so eps = d (the true total disturbance against the \
nominal model) and, with W(0) = 0, 2 V(0) = s(0)' M0(q(0)) s(0). B/J_s says how conservative the \
bound is. The proof covers the continuous-time law; sampled control can break it at a large \
control period, and then this says NOT held. (The printed Eqs. 15-16 write beta^2 where lambda^2 \
completes the square.)";

/// Every metric, in the order tables show them. A new metric is one entry here (and its
/// accumulation in [`MetricsAccumulator`]); every consumer iterates this list.
pub const METRICS: &[Metric] = &[
    Metric {
        key: "max_abs_e",
        label: "max |e|",
        column: "max |e|",
        unit: "rad",
        about: "the largest position error over [0, horizon]",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.max_abs_e),
        cell: None,
    },
    Metric {
        key: "max_abs_de_after_settle",
        label: "max |e'| after settle",
        column: "max |e'| settled",
        unit: "rad/s",
        about: "the largest velocity error after the settle time",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.max_abs_de_after_settle),
        cell: None,
    },
    Metric {
        key: "rms_e",
        label: "RMS e",
        column: "RMS e",
        unit: "rad",
        about: "the root mean square of the position error over [0, horizon]",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.rms_e),
        cell: None,
    },
    Metric {
        key: "max_abs_e_after_2s",
        label: "max |e| after 2 s",
        column: "max |e| > 2 s",
        unit: "rad",
        about: "steady precision: the largest position error after 2 s",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.max_abs_e_after_2s),
        cell: None,
    },
    Metric {
        key: "peak_abs_tau",
        label: "peak |tau|",
        column: "peak |tau|",
        unit: "N m",
        about: "the largest applied torque over [0, horizon]",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.peak_abs_tau),
        cell: None,
    },
    Metric {
        key: "tau_pp_after_2s",
        label: "tau p-p after 2 s",
        column: "tau p-p > 2 s",
        unit: "N m",
        about: "the torque's peak-to-peak range after 2 s",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.tau_pp_after_2s),
        cell: None,
    },
    Metric {
        key: "chattering_index",
        label: "chattering",
        column: "chattering",
        unit: "N m/s",
        about: "the total variation of the torque per second of simulated time",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.chattering_index),
        cell: None,
    },
    Metric {
        key: "max_abs_tau_rate",
        label: "max |tau'|",
        column: "max |tau'|",
        unit: "N m/s",
        about: "the torque's largest change from one integration step to the next, per second",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: every_law,
        values: |m| Some(&m.max_abs_tau_rate),
        cell: None,
    },
    Metric {
        key: "rms_dhat_error_after_1s",
        label: "RMS d_hat - d after 1 s",
        column: "RMS d_hat - d",
        unit: "N m",
        about: "how far the observer's estimate is from the true disturbance, RMS after 1 s",
        shape: Shape::PerJoint,
        better: Better::Lower,
        measured_by: ControllerKind::has_observer,
        values: |m| m.rms_dhat_error_after_1s.as_deref(),
        cell: None,
    },
    Metric {
        key: "l2_margin",
        label: "L2 margin B / J_s",
        column: "L2 bound J_s <= B",
        unit: "",
        about: L2_BOUND_ABOUT,
        shape: Shape::Scalar,
        better: Better::Higher,
        measured_by: ControllerKind::is_l2_family,
        values: |m| m.l2_bound.as_ref().map(|b| std::slice::from_ref(&b.margin)),
        cell: Some(l2_cell),
    },
];

/// The metric of `key`.
pub fn metric(key: &str) -> Option<&'static Metric> {
    METRICS.iter().find(|m| m.key == key)
}

/// Every metric's key, for an error message.
pub fn keys() -> String {
    METRICS.iter().map(|m| m.key).collect::<Vec<_>>().join(", ")
}

/// A metric by key, or an error that lists the known ones.
pub fn parse_metric(key: &str) -> Result<&'static Metric, String> {
    metric(key).ok_or_else(|| format!("unknown metric '{key}'; use one of {}", keys()))
}

impl Serialize for Metrics {
    /// Every metric of [`METRICS`] by its key (an array per joint, a number, or null where the
    /// law does not measure it), then the L2 account and the time the figures cover.
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(METRICS.len() + 3))?;
        for metric in METRICS {
            match ((metric.values)(self), metric.shape) {
                (None, _) => map.serialize_entry(metric.key, &())?,
                (Some(values), Shape::PerJoint) => map.serialize_entry(metric.key, values)?,
                (Some(values), Shape::Scalar) => {
                    map.serialize_entry(metric.key, &values.first().copied())?
                }
            }
        }
        map.serialize_entry("l2_bound", &self.l2_bound)?;
        map.serialize_entry("simulated_seconds", &self.simulated_seconds)?;
        map.serialize_entry(
            "sim_seconds_per_wall_second",
            &self.sim_seconds_per_wall_second,
        )?;
        map.end()
    }
}

/// How a limit or a goal compares a value with a bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Comparison {
    #[serde(rename = "<=")]
    AtMost,
    #[serde(rename = "<")]
    Below,
    #[serde(rename = ">=")]
    AtLeast,
    #[serde(rename = ">")]
    Above,
}

impl Comparison {
    /// Symbols, the two-character ones first so that `<=` is not read as `<`.
    pub const ALL: [(&'static str, Comparison); 4] = [
        ("<=", Comparison::AtMost),
        (">=", Comparison::AtLeast),
        ("<", Comparison::Below),
        (">", Comparison::Above),
    ];

    pub fn holds(self, value: f64, bound: f64) -> bool {
        match self {
            Comparison::AtMost => value <= bound,
            Comparison::Below => value < bound,
            Comparison::AtLeast => value >= bound,
            Comparison::Above => value > bound,
        }
    }

    pub fn symbol(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, c)| *c == self)
            .map_or("?", |(s, _)| s)
    }

    /// Splits `left <= right` at its first comparison symbol.
    pub fn split(text: &str) -> Option<(&str, Comparison, &str)> {
        Self::ALL.iter().find_map(|&(symbol, comparison)| {
            text.find(symbol)
                .map(|at| (&text[..at], comparison, &text[at + symbol.len()..]))
        })
    }

    /// Of several values (one per joint), the one that decides whether the comparison holds
    /// for all: the largest against an upper bound, the smallest against a lower one.
    pub fn deciding(self, values: &[f64]) -> f64 {
        match self {
            Comparison::AtMost | Comparison::Below => Better::Lower.worst(values),
            Comparison::AtLeast | Comparison::Above => Better::Higher.worst(values),
        }
    }
}

/// A trapezoidal integral of samples a fixed interval apart.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Trapezoid {
    interval: f64,
    sum: f64,
    last: Option<f64>,
}

impl Trapezoid {
    fn new(interval: f64) -> Self {
        Self {
            interval,
            sum: 0.0,
            last: None,
        }
    }

    #[inline]
    fn push(&mut self, value: f64) {
        if let Some(last) = self.last {
            self.sum += 0.5 * self.interval * (last + value);
        }
        self.last = Some(value);
    }
}

/// The inequality the robust law of Eq. 12 guarantees, as a running account.
///
/// With V = 1/2 s'M0 s + |W - W*|^2 / (2 beta) and the law of Eq. 12 (the adaptive law
/// w' = -beta s phi cancels the cross term), V' <= -1/2 |s|^2 + lambda^2/2 |eps|^2 with
/// eps = d - W*'phi, so
///
/// ```text
/// J_s(t) = int_0^t |s|^2 dt  <=  B(t) = int_0^t lambda^2 |eps|^2 dt + 2 V(0).
/// ```
///
/// The ideal weights W* are unknown; W* = 0 is always admissible, giving eps = d (the true total
/// disturbance against the nominal model) and, with W(0) = 0, 2 V(0) = s(0)' M0(q(0)) s(0).
/// lambda is taken at each sample, so a live change of lambda is accounted for exactly; a live
/// change of c or beta changes V at that instant, and the jump is added to the start term.
/// The proof covers the continuous-time law: with sampled control the inequality may fail, and
/// then it is reported as not held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct L2Account {
    sliding: Trapezoid,
    disturbance: Trapezoid,
    start_term: f64,
}

impl L2Account {
    /// `step` is the integration step, `sample` the interval between recorded samples, s.
    pub fn new(step: f64, sample: f64) -> Self {
        Self {
            sliding: Trapezoid::new(step),
            disturbance: Trapezoid::new(sample),
            start_term: 0.0,
        }
    }

    /// 2 V(0) = s(0)' M0(q(0)) s(0) (W(0) = 0).
    pub fn set_start(&mut self, start_term: f64) {
        self.start_term = start_term;
    }

    /// A jump of 2 V at a live parameter change (positive or negative).
    pub fn add_jump(&mut self, jump: f64) {
        self.start_term += jump;
    }

    /// |s|^2 at an integration step, for the simulation's compile-time joint count `N`.
    #[inline(always)]
    pub fn add_sliding<const N: usize>(&mut self, s: &JointVector) {
        // The sum in the order and from the -0.0 of `Iterator::sum`, unrolled.
        let mut norm2 = -0.0;
        for x in &s[..N] {
            norm2 += x * x;
        }
        self.sliding.push(norm2);
    }

    /// lambda^2 |d|^2 at a recorded sample.
    #[inline]
    pub fn add_disturbance(&mut self, joints: usize, lambda: f64, d: &JointVector) {
        let norm2: f64 = d[..joints].iter().map(|x| x * x).sum();
        self.disturbance.push(lambda * lambda * norm2);
    }

    /// J_s so far.
    pub fn sliding_energy(&self) -> f64 {
        self.sliding.sum
    }

    /// B so far.
    pub fn bound(&self) -> f64 {
        self.disturbance.sum + self.start_term
    }

    pub fn summary(&self) -> L2Bound {
        let sliding_energy = self.sliding_energy();
        let bound = self.bound();
        L2Bound {
            sliding_energy,
            disturbance_term: self.disturbance.sum,
            start_term: self.start_term,
            bound,
            held: sliding_energy <= bound,
            margin: if sliding_energy > 0.0 {
                bound / sliding_energy
            } else {
                f64::INFINITY
            },
        }
    }
}

/// The L2 bound of a run: J_s <= B (see [`L2Account`]). Keys are the CLI's JSON keys.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct L2Bound {
    /// J_s = int |s|^2 dt over the horizon (trapezoid at every integration step).
    pub sliding_energy: f64,
    /// lambda^2 int |d|^2 dt (trapezoid over the recorded samples).
    pub disturbance_term: f64,
    /// s(0)' M0(q(0)) s(0), plus the jumps of 2V at live changes of c or beta.
    pub start_term: f64,
    /// B = disturbance_term + start_term.
    pub bound: f64,
    /// J_s <= B.
    pub held: bool,
    /// B / J_s: how conservative the bound is (below 1: violated).
    pub margin: f64,
}

impl L2Bound {
    /// The bound's table cell: J_s against B, then `verdict` (whether it held, in words).
    pub fn cell(&self, verdict: &str) -> String {
        let relation = if self.held { "<=" } else { ">" };
        let (energy, bound) = (self.sliding_energy, self.bound);
        format!("{energy:.2e} {relation} {bound:.2e}\n{verdict}")
    }

    /// B / J_s as its cell writes it, `6.3e2`.
    pub fn margin_text(&self) -> String {
        format!("{:.1e}", self.margin)
    }

    /// `J_s = ...  B = ... (... from d, ... from s(0))  B / J_s = ...  bound held`.
    pub fn describe(&self) -> String {
        format!(
            "J_s = {:.4e}  B = {:.4e} ({:.4e} from d, {:.4e} from s(0))  B / J_s = {:.3e}  bound {}",
            self.sliding_energy,
            self.bound,
            self.disturbance_term,
            self.start_term,
            self.margin,
            if self.held { "held" } else { "not held" }
        )
    }
}

/// Online accumulator for [`Metrics`]: the running figures of each family (the tracking
/// error, the torque, the observer's estimate, the L2 account) over their windows.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    joints: usize,
    dt: f64,
    has_observer: bool,
    windows: Windows,
    /// The L2 account over the horizon, for the laws of Eq. 12.
    l2: Option<L2Account>,
    /// Integration steps accumulated (those inside the horizon).
    steps: u64,
    error: ErrorFigures,
    torque: TorqueFigures,
    dhat: EstimateFigures,
}

/// Where the figures' windows start and end, as integration steps.
#[derive(Debug, Clone)]
struct Windows {
    /// The metrics window is `[0, horizon_steps)`.
    horizon_steps: u64,
    /// The settle time: the velocity error's window starts.
    settle_step: u64,
    /// [`STEADY_AFTER`]: the steady-state figures start.
    steady_step: u64,
    /// [`OBSERVER_AFTER`]: the estimate's error starts.
    observer_step: u64,
}

/// The tracking error's running figures, per joint.
#[derive(Debug, Clone)]
struct ErrorFigures {
    max_abs_e: JointVector,
    max_abs_de_after_settle: JointVector,
    sum_e2: JointVector,
    max_abs_e_steady: JointVector,
}

/// The torque's running figures, per joint.
#[derive(Debug, Clone)]
struct TorqueFigures {
    peak_abs_tau: JointVector,
    tau_min_steady: JointVector,
    tau_max_steady: JointVector,
    total_variation: JointVector,
    /// The largest |tau change| over one step; the rate is it over dt, the same to the bit as
    /// the largest of the per-step rates (a division by a positive dt is monotonic).
    max_tau_change: JointVector,
    previous_tau: Option<JointVector>,
}

/// The observer's estimate against the true disturbance at the recorded samples, per joint.
#[derive(Debug, Clone)]
struct EstimateFigures {
    /// The sum of (d_hat - d)^2.
    error2: JointVector,
    samples: u64,
}

impl MetricsAccumulator {
    pub fn new(
        joints: usize,
        dt: f64,
        horizon_steps: u64,
        settle_time: f64,
        has_observer: bool,
        l2: Option<L2Account>,
    ) -> Self {
        let step_of = |t: f64| (t / dt).round() as u64;
        Self {
            joints,
            dt,
            has_observer,
            windows: Windows {
                horizon_steps,
                settle_step: step_of(settle_time),
                steady_step: step_of(STEADY_AFTER),
                observer_step: step_of(OBSERVER_AFTER),
            },
            l2,
            steps: 0,
            error: ErrorFigures {
                max_abs_e: ZERO_VECTOR,
                max_abs_de_after_settle: ZERO_VECTOR,
                sum_e2: ZERO_VECTOR,
                max_abs_e_steady: ZERO_VECTOR,
            },
            torque: TorqueFigures {
                peak_abs_tau: ZERO_VECTOR,
                tau_min_steady: [f64::INFINITY; crate::linalg::MAX_JOINTS],
                tau_max_steady: [f64::NEG_INFINITY; crate::linalg::MAX_JOINTS],
                total_variation: ZERO_VECTOR,
                max_tau_change: ZERO_VECTOR,
                previous_tau: None,
            },
            dhat: EstimateFigures {
                error2: ZERO_VECTOR,
                samples: 0,
            },
        }
    }

    /// The L2 account over the horizon (None for PD and SMC).
    pub fn l2_account(&mut self) -> Option<&mut L2Account> {
        self.l2.as_mut()
    }

    /// Whether step `step` lies inside the metrics window `[0, horizon)`.
    #[inline]
    pub fn covers(&self, step: u64) -> bool {
        step < self.windows.horizon_steps
    }

    /// Accumulates the state at the start of integration step `step`, for the simulation's
    /// compile-time joint count `N`.
    #[inline(always)]
    pub fn step_n<const N: usize>(
        &mut self,
        step: u64,
        errors: &TrackingErrors,
        tau: &JointVector,
    ) {
        debug_assert_eq!(N, self.joints);
        if !self.covers(step) {
            return;
        }
        let (e, de) = (&errors.e, &errors.de);
        if let Some(l2) = &mut self.l2 {
            l2.add_sliding::<N>(&errors.s);
        }
        self.steps += 1;
        let after_settle = step >= self.windows.settle_step;
        let steady = step >= self.windows.steady_step;
        let (error, torque) = (&mut self.error, &mut self.torque);
        for j in 0..N {
            let abs_e = e[j].abs();
            error.max_abs_e[j] = larger(error.max_abs_e[j], abs_e);
            error.sum_e2[j] += e[j] * e[j];
            torque.peak_abs_tau[j] = larger(torque.peak_abs_tau[j], tau[j].abs());
        }
        if after_settle {
            for j in 0..N {
                error.max_abs_de_after_settle[j] =
                    larger(error.max_abs_de_after_settle[j], de[j].abs());
            }
        }
        if steady {
            for j in 0..N {
                error.max_abs_e_steady[j] = larger(error.max_abs_e_steady[j], e[j].abs());
                torque.tau_min_steady[j] = smaller(torque.tau_min_steady[j], tau[j]);
                torque.tau_max_steady[j] = larger(torque.tau_max_steady[j], tau[j]);
            }
        }
        if let Some(previous) = &torque.previous_tau {
            for j in 0..N {
                let change = (tau[j] - previous[j]).abs();
                torque.total_variation[j] += change;
                torque.max_tau_change[j] = larger(torque.max_tau_change[j], change);
            }
        }
        torque.previous_tau = Some(*tau);
    }

    /// Accumulates a recorded sample's disturbance figures; `lambda` is the L2 level in force.
    pub fn sample(&mut self, step: u64, lambda: f64, d: &JointVector, dhat: &JointVector) {
        if !self.covers(step) {
            return;
        }
        if let Some(l2) = &mut self.l2 {
            l2.add_disturbance(self.joints, lambda, d);
        }
        if step >= self.windows.observer_step {
            self.dhat.samples += 1;
            for j in 0..self.joints {
                let residual = dhat[j] - d[j];
                self.dhat.error2[j] += residual * residual;
            }
        }
    }

    /// The figures so far; `wall_seconds` is the time spent stepping.
    pub fn metrics(&self, wall_seconds: f64) -> Metrics {
        let n = self.joints;
        let per_joint = |v: &JointVector| v[..n].to_vec();
        let simulated = self.steps as f64 * self.dt;
        let steps = self.steps.max(1) as f64;
        let finite_or_zero = |x: f64| if x.is_finite() { x } else { 0.0 };
        let (error, torque, dhat) = (&self.error, &self.torque, &self.dhat);
        Metrics {
            max_abs_e: per_joint(&error.max_abs_e),
            max_abs_de_after_settle: per_joint(&error.max_abs_de_after_settle),
            rms_e: error.sum_e2[..n]
                .iter()
                .map(|s| (s / steps).sqrt())
                .collect(),
            max_abs_e_after_2s: per_joint(&error.max_abs_e_steady),
            peak_abs_tau: per_joint(&torque.peak_abs_tau),
            tau_pp_after_2s: (0..n)
                .map(|j| finite_or_zero(torque.tau_max_steady[j] - torque.tau_min_steady[j]))
                .collect(),
            chattering_index: torque.total_variation[..n]
                .iter()
                .map(|tv| if simulated > 0.0 { tv / simulated } else { 0.0 })
                .collect(),
            max_abs_tau_rate: torque.max_tau_change[..n]
                .iter()
                .map(|change| change / self.dt)
                .collect(),
            rms_dhat_error_after_1s: (self.has_observer && dhat.samples > 0).then(|| {
                dhat.error2[..n]
                    .iter()
                    .map(|s| (s / dhat.samples as f64).sqrt())
                    .collect()
            }),
            l2_bound: self.l2.as_ref().map(L2Account::summary),
            simulated_seconds: simulated,
            sim_seconds_per_wall_second: if wall_seconds > 0.0 {
                simulated / wall_seconds
            } else {
                0.0
            },
        }
    }
}

/// The larger of a running maximum `a` (never NaN) and `b`: `f64::max` for them, a NaN `b`
/// leaving `a`. A comparison, where `f64::max` is a library call in wasm32 (its NaN rule has
/// no instruction there), fourteen a step for two joints. Between +0.0 and -0.0 it keeps `a`,
/// in wasm32 as natively (wasm32's library `fmin` and `fmax` need not).
#[inline(always)]
fn larger(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

/// The smaller of a running minimum `a` (never NaN) and `b`, as [`larger`].
#[inline(always)]
fn smaller(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}
