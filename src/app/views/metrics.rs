//! The metrics table per controller (every metric of the core's table, then each run's cost),
//! the stability predictor's warnings, and the paper's claims beside the measured figures for
//! the paper presets.

use crate::app::access;
use crate::app::style::{BETTER, controller_label, text_color_on};
use crate::claims::{self, Verdict};
use crate::metrics::{Better, METRICS, Metric, Metrics};
use crate::session::{Run, Session};
use eframe::egui;

/// Whether the live value is better or worse than the design's, by the worst joint's value;
/// within 0.5% is even.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Change {
    Better,
    Worse,
    Even,
}

/// The live run's worst value against the design's, `better` deciding which way is better.
pub fn change(live: &[f64], design: &[f64], better: Better) -> Change {
    let (live, design) = (better.worst(live), better.worst(design));
    if !(live.is_finite() && design.is_finite()) || (live - design).abs() <= 0.005 * design.abs() {
        Change::Even
    } else if (live < design) == (better == Better::Lower) {
        Change::Better
    } else {
        Change::Worse
    }
}

/// The values of the joints the plots show (`joints`), in order; a run's single value, or
/// every joint's when none is shown, as they are.
fn shown(values: &[f64], joints: &[bool]) -> Vec<f64> {
    let picked: Vec<f64> = values
        .iter()
        .zip(joints)
        .filter(|(_, shown)| **shown)
        .map(|(v, _)| *v)
        .collect();
    if values.len() < 2 || picked.is_empty() {
        values.to_vec()
    } else {
        picked
    }
}

/// A metric's cell: its own text where it has one, else the shown joints' values stacked, the
/// first on top (so the table fits a window's width), or `-` where the law does not measure it.
fn cell(metric: &Metric, metrics: &Metrics, joints: &[bool]) -> String {
    if let Some(text) = metric.cell {
        return text(metrics).unwrap_or_else(|| "-".into());
    }
    (metric.values)(metrics).map_or("-".into(), |values| {
        shown(values, joints)
            .iter()
            .map(|v| format!("{v:.2e}"))
            .collect::<Vec<_>>()
            .join("\n")
    })
}

/// A design's per-joint values, each with the live run's change against it in percent.
fn compared_text(live: &[f64], design: &[f64]) -> String {
    live.iter()
        .zip(design)
        .map(|(l, d)| {
            let percent = if *d != 0.0 {
                format!("{:+.0}%", 100.0 * (l - d) / d.abs())
            } else {
                String::new()
            };
            format!("{d:.2e} {percent}")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A column's hover text: the unit and what it measures.
fn hint(metric: &Metric) -> String {
    if metric.unit.is_empty() {
        metric.about.to_string()
    } else {
        format!("{}, {}", metric.unit, metric.about)
    }
}

/// The metrics and claims tables; `striped` fills every other row (a textured fill, which a
/// software renderer pays for per pixel: off without smooth drawing). With a compared design
/// (its name and runs), each live row is followed by the design's figures and the change.
///
/// Per-joint figures are those of the joints the plots show (`joints`), the first on top.
pub fn metrics_ui(
    ui: &mut egui::Ui,
    session: &Session,
    compared: Option<(&str, &Session)>,
    striped: bool,
    joints: &[bool],
) {
    let horizon = session.config().simulation.horizon;
    let done = session.horizon_reached();
    let dof = session.config().dof();
    let listed: Vec<String> = (0..dof)
        .filter(|&j| joints.get(j).copied().unwrap_or(true))
        .map(|j| (j + 1).to_string())
        .collect();
    let which = if listed.len() == dof || listed.is_empty() {
        "per joint, joint 1 on top".to_string()
    } else {
        format!(
            "per joint: joints {} (as the plots show)",
            listed.join(", ")
        )
    };
    ui.label(format!(
        "Metrics over [0, {horizon} s]{}; {which}",
        if done {
            ""
        } else {
            " (partial: the horizon is not reached yet)"
        }
    ));
    egui::Grid::new("metrics").striped(striped).show(ui, |ui| {
        ui.strong("controller");
        for metric in METRICS {
            ui.strong(metric.column).on_hover_text(hint(metric));
        }
        ui.strong("cost").on_hover_text(
            "wall-clock milliseconds per simulated second of this run, measured while it is \
             stepped here, on this machine and in this browser, since the run (re)started",
        );
        ui.end_row();
        for run in session.runs() {
            run_row_ui(ui, run, joints);
            if let Some((name, design)) = compared
                && let Some(pinned) = design.runs().iter().find(|r| r.kind == run.kind)
            {
                design_row_ui(ui, run, pinned, name, joints);
            }
        }
    });
    notes_ui(ui, session);
    claims_ui(ui, session, done, striped);
}

/// A live run's row: its figures and its cost.
fn run_row_ui(ui: &mut egui::Ui, run: &Run, joints: &[bool]) {
    let metrics = run.simulation.metrics();
    controller_label(ui, run.kind, run.kind.label());
    for metric in METRICS {
        ui.monospace(cell(metric, &metrics, joints));
    }
    ui.monospace(
        run.wall_ms_per_simulated_second()
            .map_or("-".into(), |ms| format!("{ms:.1} ms/s")),
    );
    ui.end_row();
}

/// The compared design's row under a live run's: each figure with the live change against
/// it, green where the live run is better and red where worse.
fn design_row_ui(ui: &mut egui::Ui, run: &Run, pinned: &Run, name: &str, joints: &[bool]) {
    let (live, design) = (run.simulation.metrics(), pinned.simulation.metrics());
    ui.label(egui::RichText::new(format!("  vs {name}")).weak())
        .on_hover_text(format!(
            "the pinned design '{name}' at t = {:.2} s; each cell: its value, then the live \
             run's change against it (green: better, red: worse, by the worst joint)",
            pinned.simulation.time()
        ));
    for metric in METRICS {
        // A cell that says more than its number (the bound's verdict) is shown as it is.
        let values = |m| {
            (metric.cell.is_none())
                .then(|| (metric.values)(m))
                .flatten()
                .map(|values| shown(values, joints))
        };
        match (values(&live), values(&design)) {
            (Some(live), Some(theirs)) => {
                let text = egui::RichText::new(compared_text(&live, &theirs)).monospace();
                match change(&live, &theirs, metric.better) {
                    Change::Better => ui.colored_label(text_color_on(ui, BETTER), text),
                    Change::Worse => ui.colored_label(ui.visuals().error_fg_color, text),
                    Change::Even => ui.label(text),
                };
            }
            _ => {
                ui.label(
                    egui::RichText::new(cell(metric, &design, joints))
                        .monospace()
                        .weak(),
                );
            }
        }
    }
    ui.end_row();
}

/// What resolving the tool path warned of (once: every run resolves it alike), diverged runs,
/// and the stability predictor's warnings and notes.
fn notes_ui(ui: &mut egui::Ui, session: &Session) {
    let path_warnings = session
        .runs()
        .first()
        .map_or(&[][..], |run| run.simulation.path_warnings());
    for warning in path_warnings {
        ui.colored_label(ui.visuals().warn_fg_color, format!("path: {warning}"));
    }
    for run in session.runs() {
        if let Some(divergence) = run.diverged() {
            let said = ui.colored_label(
                ui.visuals().error_fg_color,
                format!(
                    "{}: {divergence} — this run stopped; the others go on",
                    run.kind.name()
                ),
            );
            access::mark_live(ui.ctx(), said.id, egui::accesskit::Live::Assertive);
        }
        let stability = run.simulation.stability();
        if let Some(warning) = &stability.warning {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{}: {warning}", run.kind.name()),
            );
        }
        if let Some(note) = &stability.note {
            controller_label(ui, run.kind, format!("{}: {note}", run.kind.name()));
        }
    }
}

/// The paper's claims beside this run, for the paper presets.
fn claims_ui(ui: &mut egui::Ui, session: &Session, done: bool, striped: bool) {
    let name = &session.config().name;
    let paper = claims::claims_for(name);
    if paper.is_empty() {
        return;
    }
    ui.separator();
    let unchanged = crate::presets::load(name).is_ok_and(|p| p == *session.config());
    wrapped_label(
        ui,
        format!(
            "The paper's claims (section {}) beside this run{}. Held: a figure or ratio read off the paper's plots (~x) within a factor {} of it, either way; a bound of the paper's (<= x) as stated; 'ours' marks a threshold of ours where the paper gives no number; the observer's share (> 1: the observer helps, < 1: it costs) is no claim. The model is the consistent one (see 'Where this departs from the printed paper' in the left panel): where a claim is not held, the paper's figure does not follow from it.",
            paper[0].section,
            if unchanged {
                ""
            } else {
                " (the configuration differs from the preset the paper's figures refer to)"
            },
            claims::SLACK,
        ),
    );
    let metrics: Vec<_> = session
        .runs()
        .iter()
        .map(|r| (r.kind, r.simulation.metrics(), r.diverged().is_none()))
        .collect();
    let measured: Vec<_> = metrics
        .iter()
        .map(|(k, m, ok)| (*k, ok.then_some(m)))
        .collect();
    let results = claims::evaluate(paper, &measured, &session.config().control);
    egui::Grid::new("claims").striped(striped).show(ui, |ui| {
        ui.strong("claim");
        ui.strong("expected");
        ui.strong("measured");
        ui.strong("verdict");
        ui.end_row();
        for result in &results {
            let label = ui.label(result.claim);
            if !result.assumes.is_empty() {
                label.on_hover_text(format!("assumes {}", result.assumes));
            }
            ui.monospace(&result.expected);
            ui.monospace(result.measured.map_or("-".into(), |m| format!("{m:.3e}")));
            let verdict = if done {
                result.verdict.to_string()
            } else {
                format!("{} (so far)", result.verdict)
            };
            match result.verdict {
                Verdict::Held => ui.colored_label(text_color_on(ui, BETTER), verdict),
                Verdict::NotHeld => ui.colored_label(ui.visuals().warn_fg_color, verdict),
                Verdict::NotMeasured | Verdict::Reference => ui.weak(verdict),
            };
            ui.end_row();
        }
    });
    for gains in claims::assumed_baselines(&results) {
        ui.label(
            egui::RichText::new(format!("Comparisons with a baseline assume {gains}."))
                .small()
                .weak(),
        );
    }
}

/// A paragraph wrapped to the visible width (the table's scroll area is wider than the panel).
fn wrapped_label(ui: &mut egui::Ui, text: String) {
    let width = ui.clip_rect().width().max(200.0) - 16.0;
    ui.scope(|ui| {
        ui.set_max_width(width);
        ui.add(egui::Label::new(text).wrap());
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_is_judged_by_the_worst_joint_in_the_metric_s_own_direction() {
        // Lower is better: the largest value decides.
        assert_eq!(
            change(&[1.0, 2.0], &[1.5, 3.0], Better::Lower),
            Change::Better
        );
        assert_eq!(
            change(&[1.0, 4.0], &[1.5, 3.0], Better::Lower),
            Change::Worse
        );
        // Within 0.5% is even.
        assert_eq!(change(&[3.01], &[3.0], Better::Lower), Change::Even);
        // Higher is better: the smallest value decides.
        assert_eq!(change(&[5.0], &[2.0], Better::Higher), Change::Better);
        assert_eq!(
            change(&[1.0, 9.0], &[2.0, 3.0], Better::Higher),
            Change::Worse
        );
        assert_eq!(change(&[f64::NAN], &[2.0], Better::Higher), Change::Even);
    }
}
