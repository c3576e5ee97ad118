//! The core's messages in the reader's language. The core keeps what it found as data (a
//! field's [`Problem`], a run's [`Breach`], a step's [`StepWarning`], a claim's id, its
//! expectation and baselines) beside its English sentence; these say the data with the
//! catalogue's words, the numbers written as the core writes them. A test holds each English
//! to the core's own sentence. What the core holds only as words (a serde parse error, a
//! URDF's problem, a script's failure) is shown as it is, in English.

use super::tr;
use crate::check::{FieldError, Problem};
use crate::claims::{Baseline, ClaimResult, Expectation};
use crate::config::ConfigError;
use crate::format::short_number;
use crate::model::ArmError;
use crate::sim::BuildError;
use crate::sim::{Breach, ChatterNote, Divergence, StepWarning};

/// What is wrong with a field (without its path, which is the document's, in any language).
pub fn problem(error: &FieldError) -> String {
    match error.problem.as_deref() {
        Some(Problem::NotFinite { got }) => tr!("lab-problem-not-finite", got = got.as_str()),
        Some(Problem::OutOfRange { range, got }) => {
            tr!(
                "lab-problem-range",
                range = range.as_str(),
                got = got.as_str()
            )
        }
        Some(Problem::PerJoint { joints, got }) => {
            let (joints, got) = (joints.to_string(), got.to_string());
            tr!("lab-problem-per-joint", joints = joints, got = got)
        }
        Some(Problem::Span { low, high }) => {
            tr!("lab-problem-span", low = low.as_str(), high = high.as_str())
        }
        None => error.message.clone(),
    }
}

/// A field error as the core's `Display` writes it: "path: problem".
pub fn field_error(error: &FieldError) -> String {
    format!("{}: {}", error.path, problem(error))
}

/// A configuration's problems as the core's `Display` writes them, one per line.
pub fn config_error(error: &ConfigError) -> String {
    let errors: Vec<String> = error.errors().iter().map(field_error).collect();
    errors.join("\n")
}

/// Why the runs could not be built: a configuration's or an arm's problems said here, the
/// rest (a law's, a reference's) as the core writes them.
pub fn build_error(error: &BuildError) -> String {
    match error {
        BuildError::Config(error) => config_error(error),
        BuildError::Arm(ArmError(errors)) => {
            let errors: Vec<String> = errors.iter().map(field_error).collect();
            tr!("lab-error-arm", errors = errors.join("; "))
        }
        other => other.to_string(),
    }
}

/// Why a run stopped: the breach the simulator found, or the reason as written.
pub fn reason(divergence: &Divergence) -> String {
    match divergence.breach {
        Some(Breach::TorqueNotFinite { joint }) => {
            tr!("lab-breach-torque", joint = joint.to_string())
        }
        Some(Breach::MassMatrix) => tr!("lab-breach-mass-matrix"),
        Some(Breach::PositionNotFinite { joint }) => {
            tr!("lab-breach-position", joint = joint.to_string())
        }
        Some(Breach::VelocityNotFinite { joint }) => {
            tr!("lab-breach-velocity", joint = joint.to_string())
        }
        Some(Breach::VelocityBound {
            joint,
            velocity,
            bound,
        }) => {
            let (joint, velocity) = (joint.to_string(), format!("{velocity:.3e}"));
            let bound = bound.to_string();
            tr!(
                "lab-breach-velocity-bound",
                joint = joint,
                velocity = velocity,
                bound = bound
            )
        }
        None => divergence.reason.clone(),
    }
}

/// A divergence as the core's `Display` writes it: "diverged at t = 1.2346 s: reason".
pub fn divergence(divergence: &Divergence) -> String {
    let time = format!("{:.4}", divergence.time);
    tr!("lab-diverged", time = time, reason = reason(divergence))
}

/// A step beyond, or near, its stability limit.
pub fn step_warning(warning: &StepWarning) -> String {
    let name = match warning.step_name {
        "control period" => tr!("lab-step-control-period"),
        other => other.to_string(),
    };
    let step = format!("{:.3e}", warning.step);
    let limit = format!("{:.2e}", warning.limit);
    let rate = format!("{:.3e}", warning.rate);
    if warning.beyond {
        let inertia = format!("{:.3}", warning.inertia);
        tr!(
            "lab-step-beyond",
            name = name,
            step = step,
            limit = limit,
            rate = rate,
            inertia = inertia
        )
    } else {
        tr!(
            "lab-step-near",
            name = name,
            step = step,
            limit = limit,
            rate = rate
        )
    }
}

/// An exact sgn law's chattering, sampled.
pub fn chatter_note(note: &ChatterNote) -> String {
    tr!(
        "lab-chatter-note",
        amplitude = format!("{:.2e}", note.amplitude)
    )
}

/// A claim of the paper, by its id; one the catalogue lacks is shown as the core writes it.
pub fn claim(result: &ClaimResult) -> String {
    let key = format!("claim-{}", result.id);
    match super::text(&key) {
        text if text == key => result.claim.to_string(),
        text => text,
    }
}

/// What a claim expects: "~0.1", "<= 10", "ours: >= 10", "-".
pub fn expected(result: &ClaimResult) -> String {
    match result.expectation {
        Expectation::OursAtLeast(x) => tr!("claim-expected-ours", at_least = short_number(x)),
        _ => result.expected.clone(),
    }
}

/// The baseline gains a claim assumes: "PD Kp = ...; SMC K = ... (ours: the paper gives none)".
pub fn baselines(baselines: &[Baseline]) -> String {
    if baselines.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = baselines.iter().map(baseline).collect();
    tr!("claim-baselines", gains = parts.join("; "))
}

fn baseline(baseline: &Baseline) -> String {
    match baseline {
        Baseline::Pd { kp, kd } => tr!("claim-baseline-pd", kp = kp.as_str(), kd = kd.as_str()),
        Baseline::Smc { k, layer: Some(l) } => {
            tr!(
                "claim-baseline-smc-layer",
                k = k.as_str(),
                layer = l.as_str()
            )
        }
        Baseline::Smc { k, layer: None } => tr!("claim-baseline-smc-exact", k = k.as_str()),
    }
}

/// The claims' keys, for the catalogue's checks.
#[cfg(test)]
pub fn claim_keys() -> Vec<String> {
    let claims = crate::claims::NOMINAL_CLAIMS.iter();
    let mut keys: Vec<String> = (claims.chain(crate::claims::FRICTION_CLAIMS))
        .map(|claim| format!("claim-{}", claim.id))
        .collect();
    keys.sort();
    keys.dedup();
    keys
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::lang::{self, Lang};
    use crate::check::{Checker, Range};

    /// The English of every kind of problem is the core's own sentence.
    #[test]
    fn a_field_s_problem_in_english_is_the_core_s() {
        lang::set(Lang::En);
        let mut check = Checker::default();
        check.range("mass", -1.0, Range::positive(10.0));
        check.range("length", f64::NAN, Range::positive(10.0));
        check.per_joint("kp", 3, 2);
        check.span("span", [2.0, 1.0], Range::symmetric(5.0));
        check.fail("other", "give either planar links or a URDF, not both");
        let errors = check.finish().unwrap_err();
        assert_eq!(errors.iter().filter(|e| e.problem.is_some()).count(), 4);
        for error in &errors {
            assert_eq!(field_error(error), error.to_string());
        }
        let invalid = ConfigError::Invalid(errors.clone());
        assert_eq!(config_error(&invalid), invalid.to_string());
        let arm = BuildError::Arm(ArmError(errors.clone()));
        assert_eq!(build_error(&arm), arm.to_string());
        lang::set(Lang::Es);
        assert_eq!(problem(&errors[0]), "debe estar en (0, 10], se recibió -1");
        lang::set(Lang::En);
    }

    #[test]
    fn a_breach_in_english_is_the_core_s() {
        lang::set(Lang::En);
        let breaches = [
            Breach::TorqueNotFinite { joint: 2 },
            Breach::MassMatrix,
            Breach::PositionNotFinite { joint: 1 },
            Breach::VelocityNotFinite { joint: 3 },
            Breach::VelocityBound {
                joint: 2,
                velocity: -1234.5,
                bound: 1000.0,
            },
        ];
        for breach in breaches {
            let stopped = Divergence {
                time: 1.23456,
                reason: breach.to_string(),
                breach: Some(breach),
            };
            assert_eq!(divergence(&stopped), stopped.to_string());
        }
        let script = Divergence {
            time: 0.5,
            reason: "line 2: x is not defined".into(),
            breach: None,
        };
        assert_eq!(divergence(&script), script.to_string());
    }

    #[test]
    fn a_stability_warning_in_english_is_the_core_s() {
        lang::set(Lang::En);
        for (beyond, step_name) in [(true, "dt"), (false, "control period")] {
            let warning = StepWarning {
                beyond,
                step_name,
                step: 1.5e-3,
                limit: 1.2e-3,
                rate: 2345.6,
                inertia: 0.0123,
            };
            assert_eq!(step_warning(&warning), warning.to_string());
        }
        let note = ChatterNote { amplitude: 0.0123 };
        assert_eq!(chatter_note(&note), note.to_string());
    }

    /// Every claim, its expectation and its baselines, in English, as the core writes them.
    #[test]
    fn the_claims_in_english_are_the_core_s() {
        lang::set(Lang::En);
        let mut control = crate::presets::load("paper-friction").unwrap().control;
        for layer in [0.0, 0.05] {
            control.smc.boundary_layer = layer;
            let claims = crate::claims::NOMINAL_CLAIMS.iter();
            let all: Vec<_> = claims
                .chain(crate::claims::FRICTION_CLAIMS)
                .copied()
                .collect();
            for result in crate::claims::evaluate(&all, &[], &control) {
                assert_eq!(claim(&result), result.claim, "{}", result.id);
                assert_eq!(expected(&result), result.expected, "{}", result.id);
                assert_eq!(
                    baselines(&result.baselines),
                    result.assumes,
                    "{}",
                    result.id
                );
            }
        }
    }
}
