//! The paper's quantitative claims (section 4, as listed in NOTES.md), checked against measured
//! metrics. The simulator never tunes toward these; it puts them beside what it measures.
//!
//! Rule for "held": figures read off the paper's plots are approximate, so a claimed value
//! holds when the measurement is within a factor of [`SLACK`] of it (for "about x"), at most
//! [`SLACK`] times it (for the proposed law's errors, where smaller is better), or when a claimed
//! ratio "r times better" is measured to be at least r / [`SLACK`]. An explicit bound ("within
//! 10 N m") must hold as stated.

use crate::control::ControllerKind;
use crate::metrics::Metrics;
use serde::Serialize;

/// Factor by which a measured figure may differ from the paper's and still count as agreeing.
pub const SLACK: f64 = 2.0;

/// A per-joint figure taken from [`Metrics`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Figure {
    MaxAbsE,
    MaxAbsDeAfterSettle,
    MaxAbsEAfter2s,
    /// Half of tau's peak-to-peak after 2 s.
    TorqueAmplitudeAfter2s,
    PeakAbsTau,
    RmsDhatError,
    Chattering,
}

impl Figure {
    fn value(self, metrics: &Metrics, joint: Option<usize>) -> Option<f64> {
        let values: Vec<f64> = match self {
            Figure::MaxAbsE => metrics.max_abs_e.clone(),
            Figure::MaxAbsDeAfterSettle => metrics.max_abs_de_after_settle.clone(),
            Figure::MaxAbsEAfter2s => metrics.max_abs_e_after_2s.clone(),
            Figure::TorqueAmplitudeAfter2s => {
                metrics.tau_pp_after_2s.iter().map(|pp| pp / 2.0).collect()
            }
            Figure::PeakAbsTau => metrics.peak_abs_tau.clone(),
            Figure::RmsDhatError => metrics.rms_dhat_error_after_1s.clone()?,
            Figure::Chattering => metrics.chattering_index.clone(),
        };
        match joint {
            Some(j) => values.get(j).copied(),
            None => values.into_iter().reduce(f64::max),
        }
    }
}

/// What the paper says about a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expectation {
    /// "about x": within a factor of SLACK either way.
    About(f64),
    /// "x" for an error of the proposed law: at most SLACK times x.
    AtMost(f64),
    /// An explicit bound, to hold as stated.
    Bound(f64),
    /// "r times better": measured ratio (baseline / proposed) at least r / SLACK.
    RatioAtLeast(f64),
}

/// What is measured for a claim.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Measure {
    Single(ControllerKind, Figure),
    /// numerator's figure / denominator's figure.
    Ratio(ControllerKind, ControllerKind, Figure),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Claim {
    pub section: &'static str,
    pub text: &'static str,
    pub measure: Measure,
    /// None: the largest over joints.
    pub joint: Option<usize>,
    pub expectation: Expectation,
}

/// The verdict on one claim.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimResult {
    pub section: &'static str,
    pub claim: &'static str,
    /// The paper's figure as text, e.g. "0.125 rad" or ">= 20x".
    pub paper: String,
    /// The measured figure (None if a controller it needs did not run or diverged).
    pub measured: Option<f64>,
    /// "held", "not held" or "not measured".
    pub verdict: &'static str,
}

const fn claim(
    section: &'static str,
    text: &'static str,
    measure: Measure,
    joint: Option<usize>,
    expectation: Expectation,
) -> Claim {
    Claim {
        section,
        text,
        measure,
        joint,
        expectation,
    }
}

use ControllerKind::{Conventional, Pd, Proposed, Smc};
use Expectation::{About, AtMost, Bound, RatioAtLeast};
use Figure::*;
use Measure::{Ratio, Single};

/// Section 4.1: no disturbance.
pub const NOMINAL_CLAIMS: &[Claim] = &[
    claim(
        "4.1",
        "PD overshoot about 0.1 rad (max |e|)",
        Single(Pd, MaxAbsE),
        None,
        About(0.1),
    ),
    claim(
        "4.1",
        "SMC overshoot about 0.03 rad (max |e|)",
        Single(Smc, MaxAbsE),
        None,
        About(0.03),
    ),
    claim(
        "4.1",
        "proposed overshoot about 0.01 rad (max |e|)",
        Single(Proposed, MaxAbsE),
        None,
        AtMost(0.01),
    ),
    claim(
        "4.1",
        "proposed 10x more accurate than PD (max |e|)",
        Ratio(Pd, Proposed, MaxAbsE),
        None,
        RatioAtLeast(10.0),
    ),
    claim(
        "4.1",
        "proposed 3.3x more accurate than SMC (max |e|)",
        Ratio(Smc, Proposed, MaxAbsE),
        None,
        RatioAtLeast(3.3),
    ),
    claim(
        "4.1",
        "proposed steady precision 5e-5 rad (max |e| after 2 s)",
        Single(Proposed, MaxAbsEAfter2s),
        None,
        AtMost(5e-5),
    ),
    claim(
        "4.1",
        "proposed steady torque amplitude within 10 N m",
        Single(Proposed, TorqueAmplitudeAfter2s),
        None,
        Bound(10.0),
    ),
    claim(
        "4.1",
        "proposed steady torque amplitude 1/5 of PD's",
        Ratio(Pd, Proposed, TorqueAmplitudeAfter2s),
        None,
        RatioAtLeast(5.0),
    ),
    claim(
        "4.1",
        "proposed steady torque amplitude 1/40 of SMC's",
        Ratio(Smc, Proposed, TorqueAmplitudeAfter2s),
        None,
        RatioAtLeast(40.0),
    ),
];

/// Section 4.2: Coulomb friction 30 sgn(q').
pub const FRICTION_CLAIMS: &[Claim] = &[
    claim(
        "4.2",
        "SMC max position error joint 1: 0.125 rad",
        Single(Smc, MaxAbsE),
        Some(0),
        About(0.125),
    ),
    claim(
        "4.2",
        "SMC max position error joint 2: 0.1155 rad",
        Single(Smc, MaxAbsE),
        Some(1),
        About(0.1155),
    ),
    claim(
        "4.2",
        "proposed max position error joint 1: 6e-3 rad",
        Single(Proposed, MaxAbsE),
        Some(0),
        AtMost(6e-3),
    ),
    claim(
        "4.2",
        "proposed max position error joint 2: 9.5e-3 rad",
        Single(Proposed, MaxAbsE),
        Some(1),
        AtMost(9.5e-3),
    ),
    claim(
        "4.2",
        "position error 1/20 of SMC's, joint 1",
        Ratio(Smc, Proposed, MaxAbsE),
        Some(0),
        RatioAtLeast(20.0),
    ),
    claim(
        "4.2",
        "position error 1/11 of SMC's, joint 2",
        Ratio(Smc, Proposed, MaxAbsE),
        Some(1),
        RatioAtLeast(11.0),
    ),
    claim(
        "4.2",
        "SMC velocity error after 0.15 s, joint 1: 0.6 rad/s",
        Single(Smc, MaxAbsDeAfterSettle),
        Some(0),
        About(0.6),
    ),
    claim(
        "4.2",
        "SMC velocity error after 0.15 s, joint 2: 0.65 rad/s",
        Single(Smc, MaxAbsDeAfterSettle),
        Some(1),
        About(0.65),
    ),
    claim(
        "4.2",
        "proposed velocity error after 0.15 s: 0.07 rad/s",
        Single(Proposed, MaxAbsDeAfterSettle),
        None,
        AtMost(0.07),
    ),
    claim(
        "4.2",
        "velocity error 8.57x smaller than SMC's, joint 1",
        Ratio(Smc, Proposed, MaxAbsDeAfterSettle),
        Some(0),
        RatioAtLeast(8.57),
    ),
    claim(
        "4.2",
        "velocity error 9.57x smaller than SMC's, joint 2",
        Ratio(Smc, Proposed, MaxAbsDeAfterSettle),
        Some(1),
        RatioAtLeast(9.57),
    ),
    claim(
        "4.2",
        "adaptive observer 4x more accurate than conventional (RMS d_hat - d)",
        Ratio(Conventional, Proposed, RmsDhatError),
        None,
        RatioAtLeast(4.0),
    ),
    claim(
        "4.2",
        "peak torque 6x lower than SMC's",
        Ratio(Smc, Proposed, PeakAbsTau),
        None,
        RatioAtLeast(6.0),
    ),
    claim(
        "4.2",
        "smooth control: chattering index 10x below SMC's",
        Ratio(Smc, Proposed, Chattering),
        None,
        RatioAtLeast(10.0),
    ),
];

/// The claims that belong to a shipped scenario, by preset name.
pub fn claims_for(scenario: &str) -> &'static [Claim] {
    match scenario {
        "paper-nominal" => NOMINAL_CLAIMS,
        "paper-friction" => FRICTION_CLAIMS,
        _ => &[],
    }
}

/// Checks `claims` against the runs (controller, metrics; a diverged run counts as not measured).
pub fn evaluate(claims: &[Claim], runs: &[(ControllerKind, Option<&Metrics>)]) -> Vec<ClaimResult> {
    let metrics_of = |kind: ControllerKind| {
        runs.iter()
            .find(|(k, _)| *k == kind)
            .and_then(|(_, metrics)| *metrics)
    };
    claims
        .iter()
        .map(|claim| {
            let measured = match claim.measure {
                Single(kind, figure) => metrics_of(kind).and_then(|m| figure.value(m, claim.joint)),
                Ratio(numerator, denominator, figure) => {
                    let top = metrics_of(numerator).and_then(|m| figure.value(m, claim.joint));
                    let bottom = metrics_of(denominator).and_then(|m| figure.value(m, claim.joint));
                    match (top, bottom) {
                        (Some(top), Some(bottom)) if bottom > 0.0 => Some(top / bottom),
                        (Some(_), Some(_)) => Some(f64::INFINITY),
                        _ => None,
                    }
                }
            };
            let (paper, holds): (String, Box<dyn Fn(f64) -> bool>) = match claim.expectation {
                About(x) => (
                    format!("about {x}"),
                    Box::new(move |m| m >= x / SLACK && m <= x * SLACK),
                ),
                AtMost(x) => (format!("{x}"), Box::new(move |m| m <= x * SLACK)),
                Bound(x) => (format!("<= {x}"), Box::new(move |m| m <= x)),
                RatioAtLeast(r) => (format!("{r}x"), Box::new(move |m| m >= r / SLACK)),
            };
            let verdict = match measured {
                Some(m) if m.is_finite() || matches!(claim.expectation, RatioAtLeast(_)) => {
                    if holds(m) { "held" } else { "not held" }
                }
                _ => "not measured",
            };
            ClaimResult {
                section: claim.section,
                claim: claim.text,
                paper,
                measured,
                verdict,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn metrics(max_e: f64) -> Metrics {
        Metrics {
            max_abs_e: vec![max_e, max_e],
            max_abs_de_after_settle: vec![0.0; 2],
            rms_e: vec![0.0; 2],
            max_abs_e_after_2s: vec![0.0; 2],
            peak_abs_tau: vec![1.0; 2],
            tau_pp_after_2s: vec![0.0; 2],
            chattering_index: vec![0.0; 2],
            rms_dhat_error_after_1s: None,
            l2_gain: None,
            l2_gain_target: None,
            simulated_seconds: 10.0,
            sim_seconds_per_wall_second: 1.0,
        }
    }

    #[test]
    fn verdicts_follow_the_slack_rule() {
        let smc = metrics(0.2);
        let proposed = metrics(0.02);
        let runs = [(Smc, Some(&smc)), (Proposed, Some(&proposed))];
        let results = evaluate(FRICTION_CLAIMS, &runs);
        let by_text = |text: &str| results.iter().find(|r| r.claim.contains(text)).unwrap();
        // 0.2 is within a factor 2 of 0.125.
        assert_eq!(by_text("SMC max position error joint 1").verdict, "held");
        // 0.02 > 2 x 6e-3.
        assert_eq!(
            by_text("proposed max position error joint 1").verdict,
            "not held"
        );
        // ratio 10 >= 20 / 2.
        assert_eq!(by_text("1/20").verdict, "held");
        assert_eq!(by_text("1/11").verdict, "held");
        // The conventional observer did not run.
        assert_eq!(by_text("4x more accurate").verdict, "not measured");
    }
}
