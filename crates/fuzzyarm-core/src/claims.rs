//! The paper's quantitative claims (section 4, as the paper states them), checked against measured
//! metrics. The simulator never tunes toward these; it puts them beside what it measures.
//!
//! One rule for "held": a figure read off the paper's plots (a value, or a ratio of two) holds
//! when the measurement is within a factor of [`SLACK`] of it, either way. An explicit bound
//! ("within 10 N m") must hold as stated. A threshold the paper does not give (its "smooth
//! control" has no number) is ours and is marked so. Every ratio against PD or SMC rests on
//! baseline gains the paper does not give; each result names the gains it assumes. Rows that
//! compare the proposed law with the L2 law without observer are no claims of the paper: they
//! show what the observer adds or costs where the paper credits it.

use crate::control::{ControlParameters, ControllerKind};
use crate::format::short_number;
use crate::metrics::Metrics;
use serde::Serialize;

/// Factor by which a measured figure may differ from the paper's and still count as agreeing.
pub const SLACK: f64 = 2.0;

/// A figure a claim reads: a metric of [`METRICS`](crate::metrics::METRICS) by key, times a
/// factor (half of tau's peak-to-peak is its amplitude).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Figure {
    pub metric: &'static str,
    pub factor: f64,
}

impl Figure {
    const fn of(metric: &'static str) -> Self {
        Self {
            metric,
            factor: 1.0,
        }
    }

    fn value(self, metrics: &Metrics, joint: Option<usize>) -> Option<f64> {
        let values = (crate::metrics::metric(self.metric)?.values)(metrics)?;
        let value = match joint {
            Some(j) => values.get(j).copied(),
            None => values.iter().copied().reduce(f64::max),
        }?;
        Some(value * self.factor)
    }
}

const MAX_ABS_E: Figure = Figure::of("max_abs_e");
const MAX_ABS_DE_AFTER_SETTLE: Figure = Figure::of("max_abs_de_after_settle");
const MAX_ABS_E_AFTER_2S: Figure = Figure::of("max_abs_e_after_2s");
/// Half of tau's peak-to-peak after 2 s.
const TORQUE_AMPLITUDE_AFTER_2S: Figure = Figure {
    metric: "tau_pp_after_2s",
    factor: 0.5,
};
const PEAK_ABS_TAU: Figure = Figure::of("peak_abs_tau");
const RMS_DHAT_ERROR: Figure = Figure::of("rms_dhat_error_after_1s");
const CHATTERING: Figure = Figure::of("chattering_index");

/// What is expected of a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expectation {
    /// A figure or ratio read off the paper's plots: within a factor of SLACK either way.
    About(f64),
    /// An explicit bound of the paper's, to hold as stated.
    Bound(f64),
    /// A threshold of ours where the paper gives no number: measured at least this.
    OursAtLeast(f64),
    /// No claim: shown for reference (the observer's share).
    Reference,
}

/// The verdict on one claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Held,
    NotHeld,
    /// A controller it needs did not run or diverged.
    NotMeasured,
    /// A reference row, not a claim.
    Reference,
}

impl Verdict {
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Held => "held",
            Verdict::NotHeld => "not held",
            Verdict::NotMeasured => "not measured",
            Verdict::Reference => "for reference",
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.text())
    }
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
    /// A name for it that stays when its words change ("pd-overshoot").
    pub id: &'static str,
    pub text: &'static str,
    pub measure: Measure,
    /// None: the largest over joints.
    pub joint: Option<usize>,
    pub expectation: Expectation,
}

/// A claim checked against the runs.
// Alike in shape to `Claim`, not in kind: the fields a report prints, not the claim checked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimResult {
    pub section: &'static str,
    #[serde(skip)]
    pub id: &'static str,
    pub claim: &'static str,
    /// The expected figure as text: "~0.125" (the paper's, within a factor 2), "<= 10" (the
    /// paper's bound), "ours: >= 10" (our threshold), "-" (reference row).
    pub expected: String,
    /// What `expected` writes, as data.
    #[serde(skip)]
    pub expectation: Expectation,
    /// The measured figure (None if a controller it needs did not run or diverged).
    pub measured: Option<f64>,
    pub verdict: Verdict,
    /// The baseline gains the figure rests on, which the paper does not give (e.g. "SMC K = 50
    /// N m"); empty when it rests on the paper's gains only.
    pub assumes: String,
    /// What `assumes` writes, as data.
    #[serde(skip)]
    pub baselines: Vec<Baseline>,
}

/// The gains of a baseline controller a comparison assumes (the paper gives none); written
/// per joint as one number when the joints agree, else as a list.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum Baseline {
    /// Kp in N m/rad, Kd in N m s/rad.
    Pd { kp: String, kd: String },
    /// K in N m; the boundary layer in rad/s, or `None` for an exact sgn.
    Smc { k: String, layer: Option<String> },
}

impl std::fmt::Display for Baseline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Baseline::Pd { kp, kd } => write!(f, "PD Kp = {kp} N m/rad, Kd = {kd} N m s/rad"),
            Baseline::Smc {
                k,
                layer: Some(layer),
            } => {
                write!(f, "SMC K = {k} N m, boundary layer {layer} rad/s")
            }
            Baseline::Smc { k, layer: None } => write!(f, "SMC K = {k} N m, exact sgn"),
        }
    }
}

/// The words after a claim's baselines.
pub const BASELINES_ARE_OURS: &str = "(ours: the paper gives none)";

/// A list of baselines as `assumes` writes it: "...; ... (ours: the paper gives none)".
pub fn baselines_text(baselines: &[Baseline]) -> String {
    if baselines.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = baselines.iter().map(ToString::to_string).collect();
    format!("{} {BASELINES_ARE_OURS}", parts.join("; "))
}

const fn claim(
    section: &'static str,
    id: &'static str,
    text: &'static str,
    measure: Measure,
    joint: Option<usize>,
    expectation: Expectation,
) -> Claim {
    Claim {
        section,
        id,
        text,
        measure,
        joint,
        expectation,
    }
}

use ControllerKind::{Conventional, L2, Pd, Proposed, Smc};
use Expectation::{About, Bound, OursAtLeast, Reference};
use Measure::{Ratio, Single};

/// Section 4.1: no disturbance.
pub const NOMINAL_CLAIMS: &[Claim] = &[
    claim(
        "4.1",
        "pd-overshoot",
        "PD overshoot about 0.1 rad (max |e|)",
        Single(Pd, MAX_ABS_E),
        None,
        About(0.1),
    ),
    claim(
        "4.1",
        "smc-overshoot",
        "SMC overshoot about 0.03 rad (max |e|)",
        Single(Smc, MAX_ABS_E),
        None,
        About(0.03),
    ),
    claim(
        "4.1",
        "proposed-overshoot",
        "proposed overshoot about 0.01 rad (max |e|)",
        Single(Proposed, MAX_ABS_E),
        None,
        About(0.01),
    ),
    claim(
        "4.1",
        "proposed-vs-pd",
        "proposed 10x more accurate than PD (max |e|)",
        Ratio(Pd, Proposed, MAX_ABS_E),
        None,
        About(10.0),
    ),
    claim(
        "4.1",
        "proposed-vs-smc",
        "proposed 3.3x more accurate than SMC (max |e|)",
        Ratio(Smc, Proposed, MAX_ABS_E),
        None,
        About(3.3),
    ),
    claim(
        "4.1",
        "proposed-precision",
        "proposed steady precision 5e-5 rad (max |e| after 2 s)",
        Single(Proposed, MAX_ABS_E_AFTER_2S),
        None,
        About(5e-5),
    ),
    claim(
        "4.1",
        "share-e-after-2s",
        "observer's share (L2 without observer / proposed): max |e| after 2 s",
        Ratio(L2, Proposed, MAX_ABS_E_AFTER_2S),
        None,
        Reference,
    ),
    claim(
        "4.1",
        "share-e",
        "observer's share (L2 without observer / proposed): max |e|",
        Ratio(L2, Proposed, MAX_ABS_E),
        None,
        Reference,
    ),
    claim(
        "4.1",
        "torque-bound",
        "proposed steady torque amplitude within 10 N m",
        Single(Proposed, TORQUE_AMPLITUDE_AFTER_2S),
        None,
        Bound(10.0),
    ),
    claim(
        "4.1",
        "torque-vs-pd",
        "proposed steady torque amplitude 1/5 of PD's",
        Ratio(Pd, Proposed, TORQUE_AMPLITUDE_AFTER_2S),
        None,
        About(5.0),
    ),
    claim(
        "4.1",
        "torque-vs-smc",
        "proposed steady torque amplitude 1/40 of SMC's",
        Ratio(Smc, Proposed, TORQUE_AMPLITUDE_AFTER_2S),
        None,
        About(40.0),
    ),
];

/// Section 4.2: Coulomb friction 30 sgn(q').
pub const FRICTION_CLAIMS: &[Claim] = &[
    claim(
        "4.2",
        "smc-e-joint-1",
        "SMC max position error joint 1: 0.125 rad",
        Single(Smc, MAX_ABS_E),
        Some(0),
        About(0.125),
    ),
    claim(
        "4.2",
        "smc-e-joint-2",
        "SMC max position error joint 2: 0.1155 rad",
        Single(Smc, MAX_ABS_E),
        Some(1),
        About(0.1155),
    ),
    claim(
        "4.2",
        "proposed-e-joint-1",
        "proposed max position error joint 1: 6e-3 rad",
        Single(Proposed, MAX_ABS_E),
        Some(0),
        About(6e-3),
    ),
    claim(
        "4.2",
        "proposed-e-joint-2",
        "proposed max position error joint 2: 9.5e-3 rad",
        Single(Proposed, MAX_ABS_E),
        Some(1),
        About(9.5e-3),
    ),
    claim(
        "4.2",
        "share-e",
        "observer's share (L2 without observer / proposed): max |e|",
        Ratio(L2, Proposed, MAX_ABS_E),
        None,
        Reference,
    ),
    claim(
        "4.2",
        "e-vs-smc-joint-1",
        "position error 1/20 of SMC's, joint 1",
        Ratio(Smc, Proposed, MAX_ABS_E),
        Some(0),
        About(20.0),
    ),
    claim(
        "4.2",
        "e-vs-smc-joint-2",
        "position error 1/11 of SMC's, joint 2",
        Ratio(Smc, Proposed, MAX_ABS_E),
        Some(1),
        About(11.0),
    ),
    claim(
        "4.2",
        "smc-de-joint-1",
        "SMC velocity error after 0.15 s, joint 1: 0.6 rad/s",
        Single(Smc, MAX_ABS_DE_AFTER_SETTLE),
        Some(0),
        About(0.6),
    ),
    claim(
        "4.2",
        "smc-de-joint-2",
        "SMC velocity error after 0.15 s, joint 2: 0.65 rad/s",
        Single(Smc, MAX_ABS_DE_AFTER_SETTLE),
        Some(1),
        About(0.65),
    ),
    claim(
        "4.2",
        "proposed-de",
        "proposed velocity error after 0.15 s: 0.07 rad/s",
        Single(Proposed, MAX_ABS_DE_AFTER_SETTLE),
        None,
        About(0.07),
    ),
    claim(
        "4.2",
        "share-de",
        "observer's share (L2 without observer / proposed): max |e'| > 0.15 s",
        Ratio(L2, Proposed, MAX_ABS_DE_AFTER_SETTLE),
        None,
        Reference,
    ),
    claim(
        "4.2",
        "de-vs-smc-joint-1",
        "velocity error 8.57x smaller than SMC's, joint 1",
        Ratio(Smc, Proposed, MAX_ABS_DE_AFTER_SETTLE),
        Some(0),
        About(8.57),
    ),
    claim(
        "4.2",
        "de-vs-smc-joint-2",
        "velocity error 9.57x smaller than SMC's, joint 2",
        Ratio(Smc, Proposed, MAX_ABS_DE_AFTER_SETTLE),
        Some(1),
        About(9.57),
    ),
    claim(
        "4.2",
        "observer-vs-conventional",
        "adaptive observer 4x more accurate than conventional (RMS d_hat - d)",
        Ratio(Conventional, Proposed, RMS_DHAT_ERROR),
        None,
        About(4.0),
    ),
    claim(
        "4.2",
        "peak-torque-vs-smc",
        "peak torque 6x lower than SMC's",
        Ratio(Smc, Proposed, PEAK_ABS_TAU),
        None,
        About(6.0),
    ),
    claim(
        "4.2",
        "smooth-control",
        "smooth control: SMC's chattering index / proposed's (no number in the paper)",
        Ratio(Smc, Proposed, CHATTERING),
        None,
        OursAtLeast(10.0),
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

/// The baseline gains a claim rests on (the paper gives none for PD and SMC).
fn assumed_gains(measure: Measure, control: &ControlParameters) -> Vec<Baseline> {
    let kinds: &[ControllerKind] = match &measure {
        Single(kind, _) => std::slice::from_ref(kind),
        Ratio(top, bottom, _) => &[*top, *bottom],
    };
    let mut baselines = Vec::new();
    if kinds.contains(&Pd) {
        baselines.push(Baseline::Pd {
            kp: per_joint(&control.pd.kp),
            kd: per_joint(&control.pd.kd),
        });
    }
    if kinds.contains(&Smc) {
        let layer = control.smc.boundary_layer;
        baselines.push(Baseline::Smc {
            k: control.smc.k.to_string(),
            layer: (layer > 0.0).then(|| layer.to_string()),
        });
    }
    baselines
}

/// Gains of all joints as one number when they agree, else as a list.
fn per_joint(values: &[f64]) -> String {
    match values.first() {
        Some(first) if values.iter().all(|v| v == first) => format!("{first}"),
        _ => format!("{values:?}"),
    }
}

/// Checks `claims` against the runs (controller, metrics; a diverged run counts as not
/// measured); `control` names the baseline gains the comparisons assume.
pub fn evaluate(
    claims: &[Claim],
    runs: &[(ControllerKind, Option<&Metrics>)],
    control: &ControlParameters,
) -> Vec<ClaimResult> {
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
            let expected = match claim.expectation {
                About(x) => format!("~{}", short_number(x)),
                Bound(x) => format!("<= {}", short_number(x)),
                OursAtLeast(x) => format!("ours: >= {}", short_number(x)),
                Reference => "-".to_string(),
            };
            let verdict = match (measured, claim.expectation) {
                (None, _) => Verdict::NotMeasured,
                (Some(_), Reference) => Verdict::Reference,
                (Some(m), About(x)) => held(m >= x / SLACK && m <= x * SLACK),
                (Some(m), Bound(x)) => held(m <= x),
                (Some(m), OursAtLeast(x)) => held(m >= x),
            };
            let baselines = assumed_gains(claim.measure, control);
            ClaimResult {
                section: claim.section,
                id: claim.id,
                claim: claim.text,
                expected,
                expectation: claim.expectation,
                measured,
                verdict,
                assumes: baselines_text(&baselines),
                baselines,
            }
        })
        .collect()
}

/// The distinct baseline gains a set of results assumes, each once, in a stable order.
pub fn assumed_baselines(results: &[ClaimResult]) -> std::collections::BTreeSet<&[Baseline]> {
    results
        .iter()
        .map(|r| r.baselines.as_slice())
        .filter(|b| !b.is_empty())
        .collect()
}

fn held(condition: bool) -> Verdict {
    if condition {
        Verdict::Held
    } else {
        Verdict::NotHeld
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two joints' figures, zero but max|e| (and a unit peak torque and chattering).
    fn metrics(max_e: f64) -> Metrics {
        let mut metrics =
            crate::metrics::MetricsAccumulator::new(2, 1e-4, 0, 0.0, false, None).metrics(0.0);
        metrics.max_abs_e = vec![max_e, max_e];
        metrics.peak_abs_tau = vec![1.0; 2];
        metrics.chattering_index = vec![1.0; 2];
        metrics
    }

    fn control() -> ControlParameters {
        crate::presets::paper_friction().control
    }

    #[test]
    fn every_claim_reads_a_metric_of_the_table() {
        for claim in NOMINAL_CLAIMS.iter().chain(FRICTION_CLAIMS) {
            let figure = match claim.measure {
                Single(_, figure) | Ratio(_, _, figure) => figure,
            };
            assert!(
                crate::metrics::metric(figure.metric).is_some(),
                "{}: no metric {}",
                claim.text,
                figure.metric
            );
        }
    }

    /// The friction claims over SMC's run and the proposed law's.
    fn friction_results(smc: &Metrics, proposed: Metrics) -> Vec<ClaimResult> {
        let runs = [(Smc, Some(smc)), (Proposed, Some(&proposed))];
        evaluate(FRICTION_CLAIMS, &runs, &control())
    }

    /// The result of the claim whose text holds `text`.
    fn result_of<'a>(results: &'a [ClaimResult], text: &str) -> &'a ClaimResult {
        results.iter().find(|r| r.claim.contains(text)).unwrap()
    }

    #[test]
    fn verdicts_follow_one_rule_both_ways() {
        let smc = metrics(0.2);
        let results = friction_results(&smc, metrics(0.02));
        let by_text = |text: &str| result_of(&results, text);
        // 0.2 is within a factor 2 of 0.125.
        assert_eq!(
            by_text("SMC max position error joint 1").verdict,
            Verdict::Held
        );
        // 0.02 > 2 x 6e-3.
        assert_eq!(
            by_text("proposed max position error joint 1").verdict,
            Verdict::NotHeld
        );
        // ratio 10 is within a factor 2 of 20 and of 11.
        assert_eq!(by_text("1/20").verdict, Verdict::Held);
        assert_eq!(by_text("1/11").verdict, Verdict::Held);
        // The conventional observer and the L2 law did not run.
        assert_eq!(by_text("4x more accurate").verdict, Verdict::NotMeasured);
        assert_eq!(by_text("observer's share").verdict, Verdict::NotMeasured);
        // Our threshold is marked as ours; the comparison names the SMC gain it assumes.
        let smooth = by_text("smooth control");
        assert!(smooth.expected.starts_with("ours"), "{}", smooth.expected);
        assert!(
            smooth.assumes.contains("SMC K = 50 N m"),
            "{}",
            smooth.assumes
        );
        assert!(
            by_text("proposed max position error joint 1")
                .assumes
                .is_empty()
        );

        // Better than the paper by more than the factor is not held either: one rule, both ways.
        let results = friction_results(&smc, metrics(1e-3));
        let by_text = |text: &str| result_of(&results, text);
        assert_eq!(
            by_text("proposed max position error joint 1").verdict,
            Verdict::NotHeld
        );
        // ratio 200 is more than twice 20.
        assert_eq!(by_text("1/20").verdict, Verdict::NotHeld);
    }

    #[test]
    fn the_observers_share_is_a_reference_row() {
        let l2 = metrics(0.01);
        let proposed = metrics(0.02);
        let runs = [(L2, Some(&l2)), (Proposed, Some(&proposed))];
        let results = evaluate(FRICTION_CLAIMS, &runs, &control());
        let share = results
            .iter()
            .find(|r| r.claim.ends_with("proposed): max |e|"))
            .unwrap();
        assert_eq!(share.verdict, Verdict::Reference);
        assert_eq!(share.measured, Some(0.5));
    }
}
