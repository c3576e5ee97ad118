//! The per-run figures (the paper's section 4 quantities), accumulated online so a long run
//! needs no stored history. Per-step figures use every integration step; figures that need the
//! true disturbance `d` (which takes an extra nominal-model evaluation) use the recorded samples.

use crate::linalg::{JointVector, ZERO_VECTOR};
use serde::{Deserialize, Serialize};

/// Time after which the steady-state figures start, s (the "after 2 s").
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
    /// ||s||_2 / ||d - d_hat||_2 over the horizon (vector norms); null when there is nothing to
    /// attenuate (RMS of d - d_hat below 1e-9 N m: round-off, e.g. no disturbance and no estimate).
    pub l2_gain: Option<f64>,
    /// The attenuation level lambda the L2 laws are designed for; null for the baselines.
    pub l2_gain_target: Option<f64>,
    /// Simulated time the figures cover, s.
    pub simulated_seconds: f64,
    /// Simulated seconds per wall-clock second of stepping (0 if not measured).
    pub sim_seconds_per_wall_second: f64,
}

impl Metrics {
    /// The per-joint figures with their JSON keys, in a fixed order (None: not measured for this
    /// controller, e.g. the observer error of a law without observer).
    pub fn per_joint_fields(&self) -> [(&'static str, Option<&[f64]>); 8] {
        fn all(values: &[f64]) -> Option<&[f64]> {
            Some(values)
        }
        [
            ("max_abs_e", all(&self.max_abs_e)),
            (
                "max_abs_de_after_settle",
                all(&self.max_abs_de_after_settle),
            ),
            ("rms_e", all(&self.rms_e)),
            ("max_abs_e_after_2s", all(&self.max_abs_e_after_2s)),
            ("peak_abs_tau", all(&self.peak_abs_tau)),
            ("tau_pp_after_2s", all(&self.tau_pp_after_2s)),
            ("chattering_index", all(&self.chattering_index)),
            (
                "rms_dhat_error_after_1s",
                self.rms_dhat_error_after_1s.as_deref(),
            ),
        ]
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
    l2_target: Option<f64>,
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
    sliding2: f64,
    residual2: f64,
    sample_count: u64,
}

/// Below this RMS of `d - d_hat` (N m) the L2-gain ratio is round-off over round-off.
const MIN_RESIDUAL_RMS: f64 = 1e-9;

impl MetricsAccumulator {
    pub fn new(
        joints: usize,
        dt: f64,
        horizon_steps: u64,
        settle_time: f64,
        has_observer: bool,
        l2_target: Option<f64>,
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
            l2_target,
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
            sliding2: 0.0,
            residual2: 0.0,
            sample_count: 0,
        }
    }

    /// The L2 target follows a live change of lambda.
    pub fn set_l2_target(&mut self, target: Option<f64>) {
        self.l2_target = target;
    }

    /// Whether step `step` lies inside the metrics window `[0, horizon)`.
    #[inline]
    pub fn covers(&self, step: u64) -> bool {
        step < self.horizon_steps
    }

    /// Accumulates the state at the start of integration step `step`.
    #[inline]
    pub fn step(&mut self, step: u64, e: &JointVector, de: &JointVector, tau: &JointVector) {
        if !self.covers(step) {
            return;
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

    /// Accumulates a recorded sample's disturbance figures.
    pub fn sample(&mut self, step: u64, s: &JointVector, d: &JointVector, dhat: &JointVector) {
        if !self.covers(step) {
            return;
        }
        self.sample_count += 1;
        let observed = step >= self.observer_step;
        if observed {
            self.dhat_samples += 1;
        }
        for j in 0..self.joints {
            let residual = dhat[j] - d[j];
            self.sliding2 += s[j] * s[j];
            self.residual2 += residual * residual;
            if observed {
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
            l2_gain: (self.sample_count > 0
                && self.residual2 / self.sample_count as f64 > MIN_RESIDUAL_RMS * MIN_RESIDUAL_RMS)
                .then(|| (self.sliding2 / self.residual2).sqrt()),
            l2_gain_target: self.l2_target,
            simulated_seconds: simulated,
            sim_seconds_per_wall_second: if wall_seconds > 0.0 {
                simulated / wall_seconds
            } else {
                0.0
            },
        }
    }
}
