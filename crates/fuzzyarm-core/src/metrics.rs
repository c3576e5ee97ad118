//! The per-run figures (the paper's section 4 quantities), accumulated online so a long run
//! needs no stored history. Per-step figures use every integration step; figures that need the
//! true disturbance `d` (which takes an extra nominal-model evaluation) use the recorded samples.

use crate::control::TrackingErrors;
use crate::linalg::{JointVector, ZERO_VECTOR};
use serde::{Deserialize, Serialize};

/// Time after which the steady-state figures start, s (the issue's "after 2 s").
pub const STEADY_AFTER: f64 = 2.0;
/// Time after which the observer's error is measured, s (its adaptation transient excluded).
pub const OBSERVER_AFTER: f64 = 1.0;

/// Measured figures of one run, per joint unless said otherwise. Keys are the CLI's JSON keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
    /// RMS of d_hat - d after 1 s, N m; null for laws without an observer.
    pub rms_dhat_error_after_1s: Option<Vec<f64>>,
    /// The L2 bound of the law of Eq. 12 over the horizon; null for PD and SMC.
    pub l2_bound: Option<L2Bound>,
    /// Simulated time the figures cover, s.
    pub simulated_seconds: f64,
    /// Simulated seconds per wall-clock second of stepping (0 if not measured).
    pub sim_seconds_per_wall_second: f64,
}

impl Metrics {
    /// The JSON keys of the per-joint figures, in [`Metrics::per_joint_fields`]' order.
    pub const PER_JOINT_NAMES: [&'static str; 8] = [
        "max_abs_e",
        "max_abs_de_after_settle",
        "rms_e",
        "max_abs_e_after_2s",
        "peak_abs_tau",
        "tau_pp_after_2s",
        "chattering_index",
        "rms_dhat_error_after_1s",
    ];

    /// The per-joint figures with their JSON keys, in a fixed order (None: not measured for this
    /// controller, e.g. the observer error of a law without observer).
    pub fn per_joint_fields(&self) -> [(&'static str, Option<&[f64]>); 8] {
        let values = [
            Some(self.max_abs_e.as_slice()),
            Some(self.max_abs_de_after_settle.as_slice()),
            Some(self.rms_e.as_slice()),
            Some(self.max_abs_e_after_2s.as_slice()),
            Some(self.peak_abs_tau.as_slice()),
            Some(self.tau_pp_after_2s.as_slice()),
            Some(self.chattering_index.as_slice()),
            self.rms_dhat_error_after_1s.as_deref(),
        ];
        let mut k = 0;
        values.map(|v| {
            let name = Self::PER_JOINT_NAMES[k];
            k += 1;
            (name, v)
        })
    }

    /// A per-joint figure by its JSON key; None if unknown or not measured for this law.
    pub fn joint_values(&self, name: &str) -> Option<&[f64]> {
        self.per_joint_fields()
            .into_iter()
            .find(|(key, _)| *key == name)
            .and_then(|(_, values)| values)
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
            Comparison::AtMost | Comparison::Below => {
                values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            }
            Comparison::AtLeast | Comparison::Above => {
                values.iter().copied().fold(f64::INFINITY, f64::min)
            }
        }
    }
}

/// Per-joint values as text, `1.23e-2 / 4.56e-3`, with `digits` after the point.
pub fn per_joint_text(values: &[f64], digits: usize) -> String {
    values
        .iter()
        .map(|v| format!("{v:.digits$e}"))
        .collect::<Vec<_>>()
        .join(" / ")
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

    /// |s|^2 at an integration step.
    #[inline]
    pub fn add_sliding(&mut self, joints: usize, s: &JointVector) {
        self.sliding.push(s[..joints].iter().map(|x| x * x).sum());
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

/// Online accumulator for [`Metrics`].
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    joints: usize,
    dt: f64,
    horizon_steps: u64,
    settle_step: u64,
    steady_step: u64,
    observer_step: u64,
    has_observer: bool,
    /// The L2 account over the horizon, for the laws of Eq. 12.
    l2: Option<L2Account>,
    steps: u64,
    max_abs_e: JointVector,
    max_abs_de_after_settle: JointVector,
    sum_e2: JointVector,
    max_abs_e_steady: JointVector,
    peak_abs_tau: JointVector,
    tau_min_steady: JointVector,
    tau_max_steady: JointVector,
    total_variation: JointVector,
    previous_tau: Option<JointVector>,
    dhat_error2: JointVector,
    dhat_samples: u64,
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
            horizon_steps,
            settle_step: step_of(settle_time),
            steady_step: step_of(STEADY_AFTER),
            observer_step: step_of(OBSERVER_AFTER),
            has_observer,
            l2,
            steps: 0,
            max_abs_e: ZERO_VECTOR,
            max_abs_de_after_settle: ZERO_VECTOR,
            sum_e2: ZERO_VECTOR,
            max_abs_e_steady: ZERO_VECTOR,
            peak_abs_tau: ZERO_VECTOR,
            tau_min_steady: [f64::INFINITY; crate::linalg::MAX_JOINTS],
            tau_max_steady: [f64::NEG_INFINITY; crate::linalg::MAX_JOINTS],
            total_variation: ZERO_VECTOR,
            previous_tau: None,
            dhat_error2: ZERO_VECTOR,
            dhat_samples: 0,
        }
    }

    /// The L2 account over the horizon (None for PD and SMC).
    pub fn l2_account(&mut self) -> Option<&mut L2Account> {
        self.l2.as_mut()
    }

    /// Whether step `step` lies inside the metrics window `[0, horizon)`.
    #[inline]
    pub fn covers(&self, step: u64) -> bool {
        step < self.horizon_steps
    }

    /// Accumulates the state at the start of integration step `step`.
    #[inline]
    pub fn step(&mut self, step: u64, errors: &TrackingErrors, tau: &JointVector) {
        if !self.covers(step) {
            return;
        }
        let (e, de) = (&errors.e, &errors.de);
        if let Some(l2) = &mut self.l2 {
            l2.add_sliding(self.joints, &errors.s);
        }
        self.steps += 1;
        let after_settle = step >= self.settle_step;
        let steady = step >= self.steady_step;
        for j in 0..self.joints {
            let abs_e = e[j].abs();
            self.max_abs_e[j] = self.max_abs_e[j].max(abs_e);
            self.sum_e2[j] += e[j] * e[j];
            self.peak_abs_tau[j] = self.peak_abs_tau[j].max(tau[j].abs());
            if after_settle {
                self.max_abs_de_after_settle[j] = self.max_abs_de_after_settle[j].max(de[j].abs());
            }
            if steady {
                self.max_abs_e_steady[j] = self.max_abs_e_steady[j].max(abs_e);
                self.tau_min_steady[j] = self.tau_min_steady[j].min(tau[j]);
                self.tau_max_steady[j] = self.tau_max_steady[j].max(tau[j]);
            }
            if let Some(previous) = &self.previous_tau {
                self.total_variation[j] += (tau[j] - previous[j]).abs();
            }
        }
        self.previous_tau = Some(*tau);
    }

    /// Accumulates a recorded sample's disturbance figures; `lambda` is the L2 level in force.
    pub fn sample(&mut self, step: u64, lambda: f64, d: &JointVector, dhat: &JointVector) {
        if !self.covers(step) {
            return;
        }
        if let Some(l2) = &mut self.l2 {
            l2.add_disturbance(self.joints, lambda, d);
        }
        if step >= self.observer_step {
            self.dhat_samples += 1;
            for j in 0..self.joints {
                let residual = dhat[j] - d[j];
                self.dhat_error2[j] += residual * residual;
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
        Metrics {
            max_abs_e: per_joint(&self.max_abs_e),
            max_abs_de_after_settle: per_joint(&self.max_abs_de_after_settle),
            rms_e: self.sum_e2[..n]
                .iter()
                .map(|s| (s / steps).sqrt())
                .collect(),
            max_abs_e_after_2s: per_joint(&self.max_abs_e_steady),
            peak_abs_tau: per_joint(&self.peak_abs_tau),
            tau_pp_after_2s: (0..n)
                .map(|j| finite_or_zero(self.tau_max_steady[j] - self.tau_min_steady[j]))
                .collect(),
            chattering_index: self.total_variation[..n]
                .iter()
                .map(|tv| if simulated > 0.0 { tv / simulated } else { 0.0 })
                .collect(),
            rms_dhat_error_after_1s: (self.has_observer && self.dhat_samples > 0).then(|| {
                self.dhat_error2[..n]
                    .iter()
                    .map(|s| (s / self.dhat_samples as f64).sqrt())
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
