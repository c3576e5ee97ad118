//! The step-size predictor: the closed loop's fastest rate against RK4's and the zero-order hold's limits.
//!
//! Near the reference, Eq. 12 gives `M s' = -k s + ...` with `k = 1/(2 lambda^2) + 1/2`, so the
//! fastest closed-loop rate is about `k / lambda_min(M)`: 556 / 0.150 = 3.7e3 1/s for the paper's
//! gains. Fixed-step RK4 is stable for `dt * rate < 2.785` (its real-axis limit); a controller
//! held over a control period `Ts` behaves like forward Euler on that mode, stable for
//! `Ts * rate < 2`. The predictor evaluates this before a run so the user is warned instead of
//! surprised by a divergence.

use crate::config::{Config, Evaluation};
use crate::control::ControllerKind;
use crate::linalg::{JointMatrix, ZERO_MATRIX, largest_eigenvalue};
use crate::model::arm::InertiaBounds;
use serde::Serialize;

/// RK4's stability limit on the negative real axis.
pub const RK4_REAL_AXIS_LIMIT: f64 = 2.785;
/// Forward Euler's (a zero-order-held linear feedback).
pub const HOLD_LIMIT: f64 = 2.0;

/// What the predictor found for one controller on one scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityReport {
    /// Smallest eigenvalue of the true plant's M(q) over all configurations, kg m^2.
    pub smallest_inertia: f64,
    /// Fastest closed-loop rate, 1/s (None: the law has no linear rate, e.g. exact sgn).
    pub fastest_rate: Option<f64>,
    /// Largest stable step for the step that matters (dt continuous, control period sampled), s.
    pub step_limit: Option<f64>,
    /// The step compared with the limit, s.
    pub step: f64,
    /// Which step that is: "dt" or "control period".
    pub step_name: &'static str,
    /// The step is beyond (or within 20% of) the limit.
    pub warning: Option<StepWarning>,
    /// Other facts worth showing (chattering of an exact sgn law).
    pub note: Option<ChatterNote>,
}

/// A step beyond, or near, its stability limit; written (and serialised) as its English.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepWarning {
    /// Beyond the limit (else within 20% of it).
    pub beyond: bool,
    /// "dt" or "control period".
    pub step_name: &'static str,
    pub step: f64,
    pub limit: f64,
    /// The fastest closed-loop rate, 1/s.
    pub rate: f64,
    /// The smallest inertia, kg m^2.
    pub inertia: f64,
}

impl std::fmt::Display for StepWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (name, step, limit, rate) = (self.step_name, self.step, self.limit, self.rate);
        if self.beyond {
            let inertia = self.inertia;
            write!(
                f,
                "{name} = {step:.3e} s exceeds the stability limit {limit:.2e} s for the fastest closed-loop rate {rate:.3e} 1/s (smallest inertia {inertia:.3} kg m^2): expect the run to diverge"
            )
        } else {
            write!(
                f,
                "{name} = {step:.3e} s is within 20% of the stability limit {limit:.2e} s (fastest rate {rate:.3e} 1/s)"
            )
        }
    }
}

/// An exact sgn law, sampled: its chattering amplitude in s, rad/s; written (and serialised)
/// as its English.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChatterNote {
    pub amplitude: f64,
}

impl std::fmt::Display for ChatterNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "exact sgn(s) has no linear rate; sampled, it chatters with an amplitude in s of about K Ts / lambda_min(M) = {:.2e} rad/s",
            self.amplitude
        )
    }
}

/// Both serialise as their sentence, as the reports always wrote them.
macro_rules! serialize_as_text {
    ($($kind:ty),*) => {$(
        impl Serialize for $kind {
            fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.collect_str(self)
            }
        }
    )*};
}
serialize_as_text!(StepWarning, ChatterNote);

/// The fastest rate of the diagonal PD loop `M x'' + Kd x' + Kp x = 0` over the sampled
/// configurations: the fastest root of `r^2 + a r + b` with `a` and `b` the largest eigenvalues
/// of `M^-1 Kd` and `M^-1 Kp` (each that of the symmetric `K^1/2 M^-1 K^1/2`). Exact for one
/// joint; for several, where `Kp` and `Kd` are not proportional, an estimate that takes the
/// stiffest damping and the stiffest spring together.
fn pd_rate(joints: usize, bounds: &InertiaBounds, kd: &[f64], kp: &[f64]) -> f64 {
    let largest = |inverse: &JointMatrix, gains: &[f64]| {
        let root = |j: usize| gains.get(j).copied().unwrap_or(0.0).max(0.0).sqrt();
        let mut scaled = ZERO_MATRIX;
        for i in 0..joints {
            for j in 0..joints {
                scaled[i][j] = root(i) * inverse[i][j] * root(j);
            }
        }
        largest_eigenvalue(joints, &scaled)
    };
    bounds
        .inverse_samples
        .iter()
        .map(|inverse| fastest_root(1.0, largest(inverse, kd), largest(inverse, kp)))
        .fold(0.0, f64::max)
}

/// Largest root magnitude of `a r^2 + b r + c = 0` (the fastest mode of a second-order loop).
fn fastest_root(a: f64, b: f64, c: f64) -> f64 {
    let discriminant = b * b - 4.0 * a * c;
    if discriminant >= 0.0 {
        (b + discriminant.sqrt()) / (2.0 * a)
    } else {
        (c / a).sqrt()
    }
}

/// Predicts the step limit for `kind` on `config`, whose true plant's arm is as light as
/// `bounds` ([`inertia_bounds`](crate::model::arm::inertia_bounds) of it) says.
pub fn predict(config: &Config, bounds: &InertiaBounds, kind: ControllerKind) -> StabilityReport {
    let control = &config.control;
    let inertia = bounds.smallest;
    let fastest_rate = match kind {
        ControllerKind::Pd => Some(pd_rate(
            config.dof(),
            bounds,
            &control.pd.kd,
            &control.pd.kp,
        )),
        ControllerKind::Smc => (control.smc.boundary_layer > 0.0)
            .then(|| (control.smc.k / control.smc.boundary_layer / inertia).max(control.c)),
        ControllerKind::L2 | ControllerKind::Proposed | ControllerKind::Conventional => {
            // With an observer, the weights add a spring of stiffness <= beta (|phi|^2 <= 1).
            let beta = if kind.has_observer() {
                control.observer.beta
            } else {
                0.0
            };
            Some(fastest_root(inertia, control.l2.sliding_gain(), beta).max(control.c))
        }
        // A script's rate is its own: nothing to predict.
        ControllerKind::Script => None,
    };
    let sim = &config.simulation;
    let (step, step_name, factor) = match sim.evaluation {
        Evaluation::Continuous => (sim.dt, "dt", RK4_REAL_AXIS_LIMIT),
        Evaluation::Sampled => (sim.control_period(), "control period", HOLD_LIMIT),
    };
    let step_limit = fastest_rate.map(|rate| factor / rate);
    let warning = match (fastest_rate, step_limit) {
        (Some(rate), Some(limit)) if step > 0.8 * limit => Some(StepWarning {
            beyond: step > limit,
            step_name,
            step,
            limit,
            rate,
            inertia,
        }),
        _ => None,
    };
    let note =
        (fastest_rate.is_none() && sim.evaluation == Evaluation::Sampled).then(|| ChatterNote {
            amplitude: control.smc.k * sim.control_period() / inertia,
        });
    StabilityReport {
        smallest_inertia: inertia,
        fastest_rate,
        step_limit,
        step,
        step_name,
        warning,
        note,
    }
}
