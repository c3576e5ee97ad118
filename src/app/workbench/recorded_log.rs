//! The recorded-log window: a log a real arm recorded, opened or dropped, read against the
//! live configuration's arm. It shows the log, each joint's friction fitted to the model
//! residual with the tip's payload, and the residual against the observer replayed on the
//! log; "Use as plant" makes the plant the log's, and the controllers then run against it.

use crate::app::action::Action;
use crate::app::lang::{names, tr};
use crate::app::views::table::{cell, row_node, table_ui};
use crate::config::Config;
use crate::control::ControllerKind;
use crate::format::{significant, with_error};
use crate::log::{
    Clamped, ClampedTerm, FitOptions, FrictionFit, JointLog, LogSummary, ObserverReplay, Residual,
    ResidualOptions,
};
use eframe::egui;
use egui::accesskit::Role;
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// Points a plot's line keeps at most (a log's every sample would be too many to draw).
const PLOT_POINTS: usize = 800;

#[derive(Default)]
pub struct LogView {
    pub open: bool,
    loaded: Option<Loaded>,
    /// The joint the plot shows (the arm's order).
    joint: usize,
}

/// A log as opened: its file's name and what was read of it.
struct Loaded {
    origin: String,
    read: Result<Read, String>,
}

struct Read {
    log: JointLog,
    /// Made once: it sorts the log's time steps.
    summary: LogSummary,
    analysis: Result<Analysis, String>,
}

/// The log against one configuration's arm.
struct Analysis {
    against: String,
    /// The arm it was fitted on: a plant made from the fit belongs to that arm alone.
    arm: crate::config::ArmParameters,
    residual: Residual,
    fit: Result<FrictionFit, String>,
    replay: Result<ObserverReplay, String>,
    /// The samples the plot draws, chosen once: at most [`PLOT_POINTS`], none within the
    /// log's first and last window (there the filter is not centred).
    plotted: Vec<usize>,
}

impl LogView {
    /// Reads `bytes` (from `origin`: a text format or MCAP) as a log and analyses it against
    /// `config`; a log that does not read is shown with why, and nothing else changes.
    pub fn load(&mut self, origin: &str, bytes: &[u8], config: &Config) {
        let read = crate::log::read_bytes(bytes)
            .map(|log| {
                let analysis = analyse(&log, config);
                let summary = log.summary();
                Read {
                    log,
                    summary,
                    analysis,
                }
            })
            .map_err(|error| error.to_string());
        self.loaded = Some(Loaded {
            origin: origin.to_string(),
            read,
        });
        self.joint = 0;
    }

    /// The open log's fit, when it read and fitted (for the app's status).
    pub fn fitted(&self) -> Option<&FrictionFit> {
        let read = self.loaded.as_ref()?.read.as_ref().ok()?;
        read.analysis.as_ref().ok()?.fit.as_ref().ok()
    }

    pub fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        let mut actions = Vec::new();
        ui.horizontal(|ui| {
            if ui
                .button(tr!("workbench-log-open"))
                .on_hover_text(tr!("workbench-log-open-hover"))
                .clicked()
            {
                actions.push(Action::PickLog);
            }
            let can_refit = self.loaded.as_ref().is_some_and(|l| l.read.is_ok());
            let refit = ui
                .add_enabled(can_refit, egui::Button::new(tr!("workbench-log-fit-again")))
                .on_hover_text(tr!("workbench-log-fit-again-hover"));
            if refit.clicked()
                && let Some(Ok(read)) = self.loaded.as_mut().map(|l| &mut l.read)
            {
                read.analysis = analyse(&read.log, config);
            }
        });
        let Some(loaded) = &self.loaded else {
            ui.label(tr!("workbench-log-none"));
            return actions;
        };
        let error = ui.visuals().error_fg_color;
        let origin = loaded.origin.as_str();
        let read = match &loaded.read {
            Ok(read) => read,
            Err(why) => {
                ui.colored_label(
                    error,
                    tr!(
                        "workbench-log-refused",
                        origin = origin,
                        error = why.as_str()
                    ),
                );
                return actions;
            }
        };
        summary_ui(ui, origin, &read.summary);
        let analysis = match &read.analysis {
            Ok(analysis) => analysis,
            Err(why) => {
                ui.colored_label(error, why.as_str());
                return actions;
            }
        };
        let pairing = match analysis.residual.matched.by_name {
            true => tr!("workbench-log-by-name"),
            false => tr!("workbench-log-by-order"),
        };
        ui.label(tr!(
            "workbench-log-against",
            config = analysis.against.as_str(),
            pairing = pairing
        ));
        match &analysis.fit {
            Ok(fit) => {
                fit_ui(ui, fit);
                if analysis.arm != config.arm {
                    ui.colored_label(error, tr!("workbench-log-other-arm"));
                } else if let Some(action) = use_as_plant_ui(ui, origin, fit, config) {
                    actions.push(action);
                }
            }
            Err(why) => {
                ui.colored_label(error, why.as_str());
            }
        }
        ui.separator();
        plot_ui(ui, &mut self.joint, analysis);
        actions
    }
}

/// The chosen joint's residual, the replayed d_hat and the fitted friction over time.
fn plot_ui(ui: &mut egui::Ui, joint: &mut usize, analysis: &Analysis) {
    let residual = &analysis.residual;
    let joints = residual.joints.len();
    if joints == 0 {
        return;
    }
    *joint = (*joint).min(joints.saturating_sub(1));
    ui.horizontal(|ui| {
        let label = ui.label(tr!("workbench-log-plot-joint"));
        egui::ComboBox::from_id_salt("log joint")
            .selected_text(residual.joints.get(*joint).map_or("", String::as_str))
            .show_ui(ui, |ui| {
                for (j, name) in residual.joints.iter().enumerate() {
                    ui.selectable_value(joint, j, name.as_str());
                }
            })
            .response
            .labelled_by(label.id);
    });
    let j = *joint;
    let (t, first) = (&residual.t, residual.t.first().copied().unwrap_or(0.0));
    let line = |values: &dyn Fn(usize) -> f64| -> PlotPoints<'static> {
        (analysis.plotted.iter())
            .map(|&k| [t[k] - first, values(k)])
            .collect()
    };
    let r = line(&|k| residual.r[j][k]);
    let d_hat = analysis.replay.as_ref().ok().map(|replay| {
        let colour = crate::app::style::controller_color(replay.kind);
        (
            line(&|k| replay.d_hat[j][k]),
            names::controller(replay.kind),
            colour,
        )
    });
    let friction = analysis
        .fit
        .as_ref()
        .ok()
        .and_then(|fit| fit.joints.get(j))
        .map(|f| {
            line(&|k| {
                let v = residual.dq[j][k];
                f.coulomb * crate::model::plant::sgn(v) + f.viscous * v + f.offset
            })
        });
    let ink = ui.visuals().text_color();
    Plot::new("log residual")
        .height(220.0)
        .legend(Legend::default())
        .x_axis_label("t, s")
        .y_axis_label("N m")
        .show(ui, |plot_ui| {
            plot_ui.line(Line::new(tr!("workbench-log-residual"), r).color(ink));
            if let Some((points, law, colour)) = d_hat {
                let name = tr!("workbench-log-dhat", law = law);
                plot_ui.line(Line::new(name, points).color(colour));
            }
            if let Some(points) = friction {
                let name = tr!("workbench-log-friction");
                plot_ui.line(
                    Line::new(name, points)
                        .color(crate::app::style::HIGHLIGHT)
                        .style(egui_plot::LineStyle::Dashed { length: 6.0 }),
                );
            }
        });
    match &analysis.replay {
        Ok(replay) => {
            let law = names::controller(replay.kind);
            ui.small(tr!("workbench-log-replay-note", law = law));
        }
        Err(why) => {
            ui.small(why.as_str());
        }
    }
    let (ms, speed) = (
        significant(1e3 * residual.half_window, 3),
        significant(FitOptions::default().min_speed, 3),
    );
    ui.small(tr!("workbench-log-method", ms = ms, speed = speed));
}

/// The log's joints, samples, rate and span.
fn summary_ui(ui: &mut egui::Ui, origin: &str, summary: &LogSummary) {
    ui.label(tr!(
        "workbench-log-summary",
        origin = origin,
        format = summary.format.name(),
        joints = summary.joints.len(),
        samples = summary.samples,
        rate = significant(summary.rate, 4),
        span = significant(summary.span, 4)
    ));
}

/// The residual, the fit and the replayed observer of `log` on `config`'s nominal arm.
fn analyse(log: &JointLog, config: &Config) -> Result<Analysis, String> {
    let model = config.arm.model().map_err(|e| e.to_string())?;
    let residual =
        crate::log::residual(&model, log, ResidualOptions::default()).map_err(|e| e.to_string())?;
    let fit = crate::log::fit_friction(&residual, FitOptions::default()).map_err(|e| e.to_string());
    let observer = (config.controllers.iter().copied())
        .find(|kind| kind.has_observer())
        .unwrap_or(ControllerKind::Proposed);
    let replay =
        crate::log::replay_observer(config, observer, log, &residual).map_err(|e| e.to_string());
    let plotted = plotted_samples(&residual);
    Ok(Analysis {
        against: config.shown_name().to_string(),
        arm: config.arm.clone(),
        residual,
        fit,
        replay,
        plotted,
    })
}

/// At most [`PLOT_POINTS`] evenly spaced samples, none within the log's first and last half
/// window: there the filter is not centred.
fn plotted_samples(residual: &Residual) -> Vec<usize> {
    let (t, h) = (&residual.t, residual.options.half_window);
    let (Some(&first), Some(&end)) = (t.first(), t.last()) else {
        return Vec::new();
    };
    let centred: Vec<usize> = (0..t.len())
        .filter(|&k| t[k] - first >= h && end - t[k] >= h)
        .collect();
    let step = centred.len().div_ceil(PLOT_POINTS).max(1);
    centred.into_iter().step_by(step).collect()
}

/// The fitted friction as a table: a row per joint, each term with its standard error.
fn fit_ui(ui: &mut egui::Ui, fit: &FrictionFit) {
    table_ui(ui, tr!("workbench-log-table"), |ui, table| {
        egui::Grid::new("log fit").striped(true).show(ui, |ui| {
            let row = row_node(ui, table);
            for header in [
                tr!("workbench-log-joint"),
                tr!("workbench-log-coulomb"),
                tr!("workbench-log-viscous"),
                tr!("workbench-log-offset"),
                tr!("workbench-log-samples"),
                tr!("workbench-log-rms-left"),
            ] {
                cell(ui, row, Role::ColumnHeader, |ui| {
                    ui.strong(header);
                });
            }
            ui.end_row();
            for joint in &fit.joints {
                let row = row_node(ui, table);
                cell(ui, row, Role::RowHeader, |ui| {
                    ui.label(joint.name.as_str());
                });
                for text in joint.cells() {
                    cell(ui, row, Role::Cell, |ui| {
                        ui.monospace(text);
                    });
                }
                ui.end_row();
            }
        });
    });
    if let Some(payload) = &fit.payload {
        ui.label(tr!(
            "workbench-log-payload",
            mass = with_error(payload.mass, payload.mass_se)
        ));
    }
}

/// "Use as plant": the live configuration with the plant the log describes.
fn use_as_plant_ui(
    ui: &mut egui::Ui,
    origin: &str,
    fit: &FrictionFit,
    config: &Config,
) -> Option<Action> {
    let (plant, clamped) = fit.plant(&config.plant);
    for note in &clamped {
        ui.small(clamped_text(note));
    }
    let button = ui
        .button(tr!("workbench-log-use"))
        .on_hover_text(tr!("workbench-log-use-hover"));
    crate::app::layout::rects::record(ui.ctx(), "log.use", button.rect);
    let pressed = button.clicked();
    pressed.then(|| Action::ApplyAndSay {
        config: Box::new(Config {
            plant,
            ..config.clone()
        }),
        note: tr!("workbench-log-used", origin = origin),
    })
}

/// A value a plant cannot take, set to 0, in the reader's language.
fn clamped_text(clamped: &Clamped) -> String {
    let value = significant(clamped.fitted, 3);
    let joint = clamped.joint.as_deref().unwrap_or_default();
    match clamped.term {
        ClampedTerm::Coulomb => tr!(
            "workbench-log-clamped-coulomb",
            joint = joint,
            value = value
        ),
        ClampedTerm::Viscous => tr!(
            "workbench-log-clamped-viscous",
            joint = joint,
            value = value
        ),
        ClampedTerm::Payload => tr!("workbench-log-clamped-payload", value = value),
    }
}
