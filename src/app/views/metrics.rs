//! The metrics table per controller (every metric of the core's table, then each run's cost),
//! the stability predictor's warnings, and the paper's claims beside the measured figures for
//! the paper presets.

use super::table::{cell, row_node, table_ui};
use crate::app::access;
use crate::app::lang::{messages, names, tr};
use crate::app::style::{BETTER, controller_label, text_color_on};
use crate::claims::{self, Verdict};
use crate::metrics::{Better, L2Bound, METRICS, Metric, Metrics};
use crate::session::{Run, Session};
use eframe::egui;
use egui::accesskit::Role;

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
fn cell_text(metric: &Metric, metrics: &Metrics, joints: &[bool]) -> String {
    if let Some(text) = metric.cell {
        let l2 = metrics
            .l2_bound
            .as_ref()
            .filter(|_| metric.key == L2_MARGIN);
        return l2
            .map(l2_cell)
            .or_else(|| text(metrics))
            .unwrap_or_else(|| "-".into());
    }
    (metric.values)(metrics).map_or("-".into(), |values| {
        shown(values, joints)
            .iter()
            .map(|v| format!("{v:.2e}"))
            .collect::<Vec<_>>()
            .join("\n")
    })
}

/// The L2 bound's metric, whose cell says whether the bound held.
const L2_MARGIN: &str = "l2_margin";

/// The L2 bound's cell, as the core's table writes it (`L2Bound::cell`), its verdict in the
/// reader's words.
fn l2_cell(bound: &L2Bound) -> String {
    let verdict = if bound.held {
        tr!("views-metrics-l2-held", margin = bound.margin_text())
    } else {
        tr!("views-metrics-l2-not-held")
    };
    bound.cell(&verdict)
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
        names::metric_about(metric)
    } else {
        format!("{}, {}", metric.unit, names::metric_about(metric))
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
        tr!("views-metrics-per-joint")
    } else {
        tr!("views-metrics-per-shown-joint", joints = listed.join(", "))
    };
    let horizon = horizon.to_string();
    ui.label(if done {
        tr!("views-metrics-over", horizon = horizon, which = which)
    } else {
        tr!(
            "views-metrics-over-partial",
            horizon = horizon,
            which = which
        )
    });
    // A table to a screen reader (a table of rows of cells, the first row its column
    // headers), a grid on the screen.
    table_ui(ui, tr!("views-metrics-table"), |ui, table| {
        egui::Grid::new("metrics").striped(striped).show(ui, |ui| {
            let row = row_node(ui, table);
            cell(ui, row, Role::ColumnHeader, |ui| {
                ui.strong(tr!("views-metrics-controller"));
            });
            for metric in METRICS {
                cell(ui, row, Role::ColumnHeader, |ui| {
                    ui.strong(names::metric_column(metric))
                        .on_hover_text(hint(metric));
                });
            }
            cell(ui, row, Role::ColumnHeader, |ui| {
                ui.strong(tr!("views-metrics-cost"))
                    .on_hover_text(tr!("views-metrics-cost-hover"));
            });
            ui.end_row();
            for run in session.runs() {
                run_row_ui(ui, table, run, joints);
                if let Some((name, design)) = compared
                    && let Some(pinned) = design.runs().iter().find(|r| r.kind == run.kind)
                {
                    design_row_ui(ui, table, (run, pinned), name, joints);
                }
            }
        });
    });
    notes_ui(ui, session);
    claims_ui(ui, session, done, striped);
}

/// A live run's row: its figures and its cost.
fn run_row_ui(ui: &mut egui::Ui, table: egui::Id, run: &Run, joints: &[bool]) {
    let metrics = run.simulation.metrics();
    let row = row_node(ui, table);
    cell(ui, row, Role::RowHeader, |ui| {
        controller_label(ui, run.kind, names::controller(run.kind));
    });
    for metric in METRICS {
        cell(ui, row, Role::Cell, |ui| {
            ui.monospace(cell_text(metric, &metrics, joints));
        });
    }
    cell(ui, row, Role::Cell, |ui| {
        ui.monospace(
            run.wall_ms_per_simulated_second()
                .map_or("-".into(), |ms| format!("{ms:.1} ms/s")),
        );
    });
    ui.end_row();
}

/// The compared design's row under a live run's: each figure with the live change against
/// it, green where the live run is better and red where worse.
fn design_row_ui(
    ui: &mut egui::Ui,
    table: egui::Id,
    (run, pinned): (&Run, &Run),
    name: &str,
    joints: &[bool],
) {
    let (live, design) = (run.simulation.metrics(), pinned.simulation.metrics());
    let versus = format!("  {}", tr!("views-metrics-versus", design = name));
    let row = row_node(ui, table);
    cell(ui, row, Role::RowHeader, |ui| {
        ui.label(egui::RichText::new(versus).weak())
            .on_hover_text(tr!(
                "views-metrics-versus-hover",
                design = name,
                time = format!("{:.2}", pinned.simulation.time())
            ));
    });
    for metric in METRICS {
        // A cell that says more than its number (the bound's verdict) is shown as it is.
        let values = |m| {
            (metric.cell.is_none())
                .then(|| (metric.values)(m))
                .flatten()
                .map(|values| shown(values, joints))
        };
        cell(ui, row, Role::Cell, |ui| {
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
                        egui::RichText::new(cell_text(metric, &design, joints))
                            .monospace()
                            .weak(),
                    );
                }
            }
        });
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
        ui.colored_label(
            ui.visuals().warn_fg_color,
            tr!("views-metrics-path-warning", warning = warning.to_string()),
        );
    }
    for run in session.runs() {
        if let Some(divergence) = run.diverged() {
            let said = ui.colored_label(
                ui.visuals().error_fg_color,
                tr!(
                    "views-metrics-diverged",
                    controller = run.kind.name(),
                    divergence = messages::divergence(divergence)
                ),
            );
            access::mark_live(ui.ctx(), said.id, egui::accesskit::Live::Assertive);
        }
        let stability = run.simulation.stability();
        if let Some(warning) = &stability.warning {
            let warning = messages::step_warning(warning);
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{}: {warning}", run.kind.name()),
            );
        }
        if let Some(note) = &stability.note {
            let note = messages::chatter_note(note);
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
        tr!(
            "views-claims-intro",
            section = paper[0].section.to_string(),
            differs = if unchanged {
                String::new()
            } else {
                tr!("views-claims-differs")
            },
            slack = claims::SLACK.to_string(),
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
    table_ui(ui, tr!("views-claims-table"), |ui, table| {
        egui::Grid::new("claims").striped(striped).show(ui, |ui| {
            let row = row_node(ui, table);
            for header in [
                tr!("views-claims-claim"),
                tr!("views-claims-expected"),
                tr!("views-claims-measured"),
                tr!("views-claims-verdict"),
            ] {
                cell(ui, row, Role::ColumnHeader, |ui| {
                    ui.strong(header);
                });
            }
            ui.end_row();
            for result in &results {
                claim_row_ui(ui, table, result, done);
            }
        });
    });
    for baselines in claims::assumed_baselines(&results) {
        let gains = messages::baselines(baselines);
        ui.label(
            egui::RichText::new(tr!("views-claims-baseline", gains = gains))
                .small()
                .weak(),
        );
    }
}

/// One claim's row: the claim (its header), what is expected, what was measured, the verdict.
fn claim_row_ui(ui: &mut egui::Ui, table: egui::Id, result: &claims::ClaimResult, done: bool) {
    let row = row_node(ui, table);
    cell(ui, row, Role::RowHeader, |ui| {
        let label = ui.label(messages::claim(result));
        if !result.baselines.is_empty() {
            let assumes = messages::baselines(&result.baselines);
            label.on_hover_text(tr!("views-claims-assumes", assumes = assumes));
        }
    });
    cell(ui, row, Role::Cell, |ui| {
        ui.monospace(messages::expected(result));
    });
    cell(ui, row, Role::Cell, |ui| {
        ui.monospace(result.measured.map_or("-".into(), |m| format!("{m:.3e}")));
    });
    let verdict = if done {
        verdict_text(result.verdict)
    } else {
        tr!(
            "views-claims-so-far",
            verdict = verdict_text(result.verdict)
        )
    };
    cell(ui, row, Role::Cell, |ui| {
        match result.verdict {
            Verdict::Held => ui.colored_label(text_color_on(ui, BETTER), verdict),
            Verdict::NotHeld => ui.colored_label(ui.visuals().warn_fg_color, verdict),
            Verdict::NotMeasured | Verdict::Reference => ui.weak(verdict),
        };
    });
    ui.end_row();
}

/// A verdict's words (the core's `Verdict::text` in English).
fn verdict_text(verdict: Verdict) -> String {
    match verdict {
        Verdict::Held => tr!("views-verdict-held"),
        Verdict::NotHeld => tr!("views-verdict-not-held"),
        Verdict::NotMeasured => tr!("views-verdict-not-measured"),
        Verdict::Reference => tr!("views-verdict-reference"),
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

    /// In English the bound's cell is the core's own, held or not.
    #[test]
    fn the_bound_s_cell_is_the_core_s_in_english() {
        crate::app::lang::set(crate::app::lang::Lang::En);
        let metric = crate::metrics::metric(L2_MARGIN).unwrap();
        let config = crate::presets::load("paper-friction").unwrap();
        let mut session = crate::session::Session::new(config).unwrap();
        session.step_for(2_000, f64::INFINITY);
        for run in session.runs() {
            let mut metrics = run.simulation.metrics();
            for held in [true, false] {
                if let Some(bound) = metrics.l2_bound.as_mut() {
                    bound.held = held;
                }
                let core = (metric.cell.unwrap())(&metrics).unwrap_or_else(|| "-".into());
                assert_eq!(
                    cell_text(metric, &metrics, &[true, true]),
                    core,
                    "{}",
                    run.kind
                );
            }
        }
    }
}
