//! The views in words, for a screen reader: what the arm view and each plot show at the time
//! they show (the live time, or the scrubbed one). Given to AccessKit as the view's
//! description, so the native platform and the page's mirror read the same text.

use crate::app::lang::{names, tr};
use crate::format::short_number_to;
use crate::plots::{Plot, Series};
use crate::session::Run;
use crate::sim::{Divergence, JointSignal, Recorder, Signal};

/// How far back a trend looks, seconds: long enough that the integrator's steps and a
/// sampled law's ripple do not flip it, short against the plots' 5 s window.
const TREND_SECONDS: f64 = 0.5;

/// A change smaller than this share of the larger of the two values is "steady".
const STEADY_SHARE: f64 = 0.05;

/// Significant digits of a described value: a listener needs the size, not the last digit,
/// and fewer digits change less often.
const DIGITS: usize = 2;

/// The sample of `run` shown at `at`, the first one's time kept in `time`; None for a run
/// with no sample yet, or one that stopped, which `parts` then says.
fn going(
    run: &Run,
    at: Option<f64>,
    time: &mut Option<f64>,
    parts: &mut Vec<String>,
) -> Option<usize> {
    let recorder = run.simulation.recorder();
    let i = recorder.shown_at(at)?;
    time.get_or_insert(recorder.value(Signal::Time, i));
    if let Some(divergence) = run.stopped_by(at) {
        parts.push(stopped_text(run.kind, divergence));
        return None;
    }
    Some(i)
}

/// A run stopped by a divergence: the core's sentence (its time to 4 decimals, its reason) in
/// the reader's words.
fn stopped_text(kind: crate::control::ControllerKind, divergence: &Divergence) -> String {
    tr!(
        "access-describe-stopped",
        controller = names::controller(kind),
        time = format!("{:.4}", divergence.time),
        reason = crate::app::lang::messages::reason(divergence),
    )
}

/// "rising", "falling" or "steady" from `TREND_SECONDS` before sample `i` to it.
fn trend(recorder: &Recorder, signal: Signal, i: usize) -> String {
    let t = recorder.value(Signal::Time, i);
    let before = recorder.first_at_or_after(t - TREND_SECONDS).min(i);
    let (then, now) = (recorder.value(signal, before), recorder.value(signal, i));
    let scale = then.abs().max(now.abs());
    // A NaN (a stopped run's tail) or a zero signal is steady too.
    let moved = (now - then).abs() > STEADY_SHARE * scale;
    if !moved {
        tr!("access-describe-steady")
    } else if now > then {
        tr!("access-describe-rising")
    } else {
        tr!("access-describe-falling")
    }
}

/// The arm view: each run's joint angles and how far it is from the reference, in joint space
/// (the largest joint error).
pub fn arm<'a>(runs: impl Iterator<Item = &'a Run>, at: Option<f64>) -> String {
    let mut parts = Vec::new();
    let mut time = None;
    for run in runs {
        let recorder = run.simulation.recorder();
        let Some(i) = going(run, at, &mut time, &mut parts) else {
            continue;
        };
        let joints = recorder.joints();
        let angles: Vec<String> = (0..joints)
            .map(|j| {
                short_number_to(
                    recorder.value(Signal::Joint(JointSignal::Position, j), i),
                    DIGITS,
                )
            })
            .collect();
        let worst = (0..joints)
            .map(|j| {
                (
                    j,
                    recorder
                        .value(Signal::Joint(JointSignal::Error, j), i)
                        .abs(),
                )
            })
            .fold(
                (0, 0.0),
                |best, next| if next.1 > best.1 { next } else { best },
            );
        parts.push(tr!(
            "access-describe-arm-run",
            controller = names::controller(run.kind),
            angles = angles.join(", "),
            error = short_number_to(worst.1, DIGITS),
            joint = (worst.0 + 1).to_string(),
        ));
    }
    match time {
        Some(t) => tr!(
            "access-describe-arm",
            time = format!("{t:.1}"),
            runs = parts.join(&tr!("access-describe-sentence-separator")),
        ),
        None => tr!("access-describe-no-run"),
    }
}

/// A plot: each drawn run's latest value per shown joint (or its one value), with its trend.
pub fn plot<'a>(
    plot: &Plot,
    runs: impl Iterator<Item = &'a Run>,
    shown_joints: &[bool],
    at: Option<f64>,
) -> String {
    let mut parts = Vec::new();
    let mut time = None;
    for run in runs.filter(|run| {
        plot.runs
            .include(run.kind, &run.simulation.config().control)
    }) {
        let recorder = run.simulation.recorder();
        let Some(i) = going(run, at, &mut time, &mut parts) else {
            continue;
        };
        let mut values = Vec::new();
        for line in plot.lines {
            let Some(name) = line.name_in(recorder) else {
                continue;
            };
            let joints: Vec<Option<usize>> = match line.series {
                Series::Joint(_) => (0..recorder.joints())
                    .filter(|j| shown_joints.get(*j).copied().unwrap_or(false))
                    .map(Some)
                    .collect(),
                Series::Scalar(_) => vec![None],
            };
            for joint in joints {
                let signal = line.series.signal(joint.unwrap_or(0));
                let value = short_number_to(recorder.value(signal, i), DIGITS);
                let what = match (name.is_empty(), joint) {
                    (true, Some(j)) => tr!("access-describe-joint", joint = (j + 1).to_string()),
                    (true, None) => String::new(),
                    (false, Some(j)) => tr!(
                        "access-describe-line-joint",
                        line = name,
                        joint = (j + 1).to_string(),
                    ),
                    (false, None) => name.to_owned(),
                };
                let trend = trend(recorder, signal, i);
                values.push(if what.is_empty() {
                    tr!("access-describe-value", value = value, trend = trend)
                } else {
                    tr!(
                        "access-describe-named-value",
                        what = what,
                        value = value,
                        trend = trend,
                    )
                });
            }
        }
        if !values.is_empty() {
            parts.push(tr!(
                "access-describe-plot-run",
                controller = names::controller(run.kind),
                values = values.join(&tr!("access-describe-value-separator")),
            ));
        }
    }
    match time {
        Some(t) if parts.is_empty() => {
            tr!("access-describe-plot-empty", time = format!("{t:.1}"))
        }
        Some(t) => tr!(
            "access-describe-plot",
            unit = plot.unit,
            time = format!("{t:.1}"),
            runs = parts.join(&tr!("access-describe-sentence-separator")),
        ),
        None => tr!("access-describe-no-line"),
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used, reason = "tests")]

    use super::*;
    use crate::plots::PLOTS;
    use crate::session::Session;

    fn session_at(seconds: f64) -> Session {
        let config = crate::presets::load("paper-friction").unwrap();
        let steps = (seconds / config.simulation.dt).round() as u64;
        let mut session = Session::new(config).unwrap();
        session.step_for(steps, f64::INFINITY);
        session
    }

    /// The English of a stopped run is the core's own sentence for its divergence.
    #[test]
    fn a_stopped_run_is_said_as_the_core_says_its_divergence() {
        crate::app::lang::set(crate::app::lang::Lang::En);
        let divergence = Divergence {
            time: 1.23456,
            reason: "joint 2 velocity is 1.3e3 rad/s, beyond the 1000 rad/s bound".into(),
            breach: None,
        };
        let kind = crate::control::ControllerKind::Smc;
        let core = format!("{}: stopped ({divergence})", kind.label());
        assert_eq!(stopped_text(kind, &divergence), core);
    }

    #[test]
    fn the_arm_is_described_by_its_angles_and_its_error() {
        let session = session_at(1.0);
        let text = arm(session.runs().iter(), None);
        assert!(text.starts_with("At t = 1.0 s."), "{text}");
        for run in session.runs() {
            assert!(text.contains(run.kind.label()), "{text}");
        }
        // The described error is the recorder's largest |e| of the first run.
        let recorder = session.runs()[0].simulation.recorder();
        let last = recorder.len() - 1;
        let worst = (0..recorder.joints())
            .map(|j| {
                recorder
                    .value(Signal::Joint(JointSignal::Error, j), last)
                    .abs()
            })
            .fold(0.0, f64::max);
        assert!(
            text.contains(&format!(
                "{} rad from the reference",
                short_number_to(worst, DIGITS)
            )),
            "{text}"
        );
    }

    #[test]
    fn a_plot_is_described_by_each_runs_latest_values_and_trend() {
        let session = session_at(2.0);
        let error = PLOTS.iter().find(|p| p.name == "error").unwrap();
        let text = plot(error, session.runs().iter(), &[true, false], None);
        assert!(text.starts_with("In rad, at t = 2.0 s."), "{text}");
        assert!(
            text.contains("joint 1") && !text.contains("joint 2"),
            "only joint 1 is shown: {text}"
        );
        // PD's joint 1 is said at the recorder's newest value, to two digits.
        let pd = session.runs()[0].simulation.recorder();
        let e1 = pd.value(Signal::Joint(JointSignal::Error, 0), pd.len() - 1);
        let said = format!(
            "{}: joint 1 {},",
            session.runs()[0].kind.label(),
            short_number_to(e1, DIGITS)
        );
        assert!(text.contains(&said), "{said} not in {text}");
        // Scrubbed back, the plot describes that time.
        let back = plot(error, session.runs().iter(), &[true, true], Some(0.5));
        assert!(
            back.starts_with("In rad, at t = 0.5 s.") && back.contains("joint 2"),
            "{back}"
        );
    }

    #[test]
    fn trends_follow_the_signal() {
        let session = session_at(1.0);
        let recorder = session.runs()[0].simulation.recorder();
        let last = recorder.len() - 1;
        // Time grows by half a second against one: well past the steady share.
        assert_eq!(trend(recorder, Signal::Time, last), "rising");
        // At the first sample there is nothing before it to differ from.
        assert_eq!(
            trend(recorder, Signal::Joint(JointSignal::Error, 0), 0),
            "steady"
        );
    }
}
