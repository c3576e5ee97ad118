//! The metrics table per controller, the stability predictor's warnings, and the paper's claims
//! beside the measured figures for the paper presets.

use super::controller_color;
use crate::claims::{self, Verdict};
use crate::metrics::Metrics;
use crate::session::Session;
use eframe::egui;

/// The colour of a figure better than the compared design's.
const BETTER: egui::Color32 = egui::Color32::from_rgb(60, 170, 90);

/// Per-joint values stacked, joint 1 on top, so the table fits a window's width.
fn joints(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:.2e}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// What a column shows: a per-joint figure where lower is better (None: not measured for this
/// controller), or the L2 bound's verdict, which is not a number to compare.
#[derive(Clone, Copy)]
enum Figure {
    PerJoint(fn(&Metrics) -> Option<&[f64]>),
    L2Bound,
}

impl Figure {
    fn cell(self, m: &Metrics) -> String {
        match self {
            Figure::PerJoint(values) => values(m).map_or("-".into(), joints),
            Figure::L2Bound => m.l2_bound.map_or("-".into(), |b| {
                format!(
                    "{:.2e} {} {:.2e}\n{}",
                    b.sliding_energy,
                    if b.held { "<=" } else { ">" },
                    b.bound,
                    if b.held {
                        format!("held, B/J_s {:.1e}", b.margin)
                    } else {
                        "NOT held".to_string()
                    }
                )
            }),
        }
    }
}

const COLUMNS: [(&str, &str, Figure); 9] = [
    (
        "max |e|",
        "rad, over [0, horizon]",
        Figure::PerJoint(|m| Some(&m.max_abs_e)),
    ),
    (
        "max |e'| settled",
        "rad/s, after the settle time",
        Figure::PerJoint(|m| Some(&m.max_abs_de_after_settle)),
    ),
    ("RMS e", "rad", Figure::PerJoint(|m| Some(&m.rms_e))),
    (
        "max |e| > 2 s",
        "rad, steady precision",
        Figure::PerJoint(|m| Some(&m.max_abs_e_after_2s)),
    ),
    (
        "peak |tau|",
        "N m",
        Figure::PerJoint(|m| Some(&m.peak_abs_tau)),
    ),
    (
        "tau p-p > 2 s",
        "N m",
        Figure::PerJoint(|m| Some(&m.tau_pp_after_2s)),
    ),
    (
        "chattering",
        "total variation of tau per second, N m/s",
        Figure::PerJoint(|m| Some(&m.chattering_index)),
    ),
    (
        "RMS d_hat - d",
        "N m, after 1 s",
        Figure::PerJoint(|m| m.rms_dhat_error_after_1s.as_deref()),
    ),
    ("L2 bound J_s <= B", L2_BOUND_HINT, Figure::L2Bound),
];

/// Whether the live value is better or worse than the design's, by the largest over the
/// joints; within 0.5% is even.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Change {
    Better,
    Worse,
    Even,
}

pub fn change(live: &[f64], design: &[f64]) -> Change {
    let largest = |values: &[f64]| values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (live, design) = (largest(live), largest(design));
    if !(live.is_finite() && design.is_finite()) || (live - design).abs() <= 0.005 * design.abs() {
        Change::Even
    } else if live < design {
        Change::Better
    } else {
        Change::Worse
    }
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

/// What the bound column shows, in the theorem's terms.
pub const L2_BOUND_HINT: &str = "The L2 law of Eq. 12 guarantees J_s(t) = int_0^t |s|^2 dt <= B(t) = \
lambda^2 int_0^t |eps|^2 dt + 2 V(0), with V = 1/2 s'M0 s + |W - W*|^2 / (2 beta). The ideal weights \
W* are unknown: W* = 0 is always admissible, so eps = d (the true total disturbance against the \
nominal model) and, with W(0) = 0, 2 V(0) = s(0)' M0(q(0)) s(0). B/J_s says how conservative the \
bound is. The proof covers the continuous-time law; sampled control can break it at a large \
control period, and then this says NOT held. (The printed Eqs. 15-16 write beta^2 where lambda^2 \
completes the square.)";

/// The metrics and claims tables; `striped` fills every other row (a textured fill, which a
/// software renderer pays for per pixel: off without smooth drawing). With a compared design
/// (its name and runs), each live row is followed by the design's figures and the change.
pub fn metrics_ui(
    ui: &mut egui::Ui,
    session: &Session,
    compared: Option<(&str, &Session)>,
    striped: bool,
) {
    let horizon = session.config().simulation.horizon;
    let done = session.horizon_reached();
    ui.label(format!(
        "Metrics over [0, {horizon} s]{}; per joint, joint 1 on top",
        if done {
            ""
        } else {
            " (partial: the horizon is not reached yet)"
        }
    ));
    egui::Grid::new("metrics").striped(striped).show(ui, |ui| {
        ui.strong("controller");
        for (title, hint, _) in COLUMNS {
            ui.strong(title).on_hover_text(hint);
        }
        ui.strong("cost").on_hover_text(
            "wall-clock milliseconds per simulated second of this run, measured while it is \
             stepped here, on this machine and in this browser, since the run (re)started",
        );
        ui.end_row();
        for run in session.runs() {
            let metrics = run.simulation.metrics();
            ui.colored_label(controller_color(run.kind), run.kind.label());
            for (_, _, figure) in COLUMNS {
                ui.monospace(figure.cell(&metrics));
            }
            ui.monospace(
                run.wall_ms_per_simulated_second()
                    .map_or("-".into(), |ms| format!("{ms:.1} ms/s")),
            );
            ui.end_row();
            let Some((name, design)) = compared else {
                continue;
            };
            let Some(pinned) = design.runs().iter().find(|r| r.kind == run.kind) else {
                continue;
            };
            let pinned_metrics = pinned.simulation.metrics();
            ui.label(egui::RichText::new(format!("  vs {name}")).weak())
                .on_hover_text(format!(
                    "the pinned design '{name}' at t = {:.2} s; each cell: its value, then the \
                     live run's change against it (green: better, red: worse, by the largest \
                     over the joints)",
                    pinned.simulation.time()
                ));
            for (_, _, figure) in COLUMNS {
                let values = |m| match figure {
                    Figure::PerJoint(values) => values(m),
                    Figure::L2Bound => None,
                };
                match (values(&metrics), values(&pinned_metrics)) {
                    (Some(live), Some(design)) => {
                        let text = egui::RichText::new(compared_text(live, design)).monospace();
                        match change(live, design) {
                            Change::Better => ui.colored_label(BETTER, text),
                            Change::Worse => ui.colored_label(ui.visuals().error_fg_color, text),
                            Change::Even => ui.label(text),
                        };
                    }
                    _ => {
                        ui.label(
                            egui::RichText::new(figure.cell(&pinned_metrics))
                                .monospace()
                                .weak(),
                        );
                    }
                }
            }
            ui.end_row();
        }
    });
    for run in session.runs() {
        let color = controller_color(run.kind);
        if let Some(divergence) = run.diverged() {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!(
                    "{}: {divergence} — this run stopped; the others go on",
                    run.kind.name()
                ),
            );
        }
        let stability = run.simulation.stability();
        if let Some(warning) = &stability.warning {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{}: {warning}", run.kind.name()),
            );
        }
        if let Some(note) = &stability.note {
            ui.colored_label(color, format!("{}: {note}", run.kind.name()));
        }
    }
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
            "The paper's claims (section {}) beside this run{}. Held: a figure or ratio read off the paper's plots (~x) within a factor {} of it, either way; a bound of the paper's (<= x) as stated; 'ours' marks a threshold of ours where the paper gives no number; the observer's share (> 1: the observer helps, < 1: it costs) is no claim. The model is the consistent one (README, Faithfulness): where a claim is not held, the paper's figure does not follow from it.",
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
                Verdict::Held => ui.colored_label(egui::Color32::from_rgb(60, 170, 90), verdict),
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
