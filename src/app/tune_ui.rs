//! The auto-tune window: minimise a metric of one controller's run over chosen parameters
//! within ranges, subject to limits on others (argmin's Nelder-Mead, see `fuzzyarm-tune`), in
//! the background with progress and cancel. The result is applied to the live runs and pinned
//! against the design it started from.

use super::background::TuneTask;
use super::sweep_ui::{PARAMETERS, default_parameter};
use super::{FuzzyArmApp, Notice};
use crate::control::ControllerKind;
use crate::metrics::Metrics;
use eframe::egui;
use fuzzyarm_tune::{Comparison, Limit, Parameter, TuneSpec};

/// Wall time an auto-tune may take of each frame in the browser, s; an iteration (one to a few
/// runs) is never split, so a frame may take longer.
pub const TUNE_BUDGET_SECONDS: f64 = 0.05;

pub struct TunePanel {
    pub open: bool,
    pub controller: ControllerKind,
    /// Every parameter on offer, and whether it is tuned.
    pub parameters: Vec<(bool, Parameter)>,
    pub cost: &'static str,
    pub limits: Vec<Limit>,
    pub evaluations: usize,
    pub task: Option<TuneTask>,
    /// The start button's rectangle (published for the browser test).
    pub start_rect: Option<egui::Rect>,
    /// The top bar's button that opens the window.
    pub toggle_rect: Option<egui::Rect>,
}

impl Default for TunePanel {
    fn default() -> Self {
        // The example: c, lambda and beta for max|e| after 2 s, under 850 N m.
        let tuned = ["control.c", "control.l2.lambda", "control.observer.beta"];
        Self {
            open: false,
            controller: ControllerKind::Proposed,
            parameters: PARAMETERS
                .iter()
                .map(|(path, _)| (tuned.contains(path), default_parameter(path)))
                .collect(),
            cost: "max_abs_e_after_2s",
            limits: vec![Limit {
                metric: "peak_abs_tau".into(),
                comparison: Comparison::AtMost,
                bound: 850.0,
            }],
            evaluations: 200,
            task: None,
            start_rect: None,
            toggle_rect: None,
        }
    }
}

impl TunePanel {
    pub fn running(&self) -> bool {
        self.task.as_ref().is_some_and(TuneTask::running)
    }

    pub fn poll(&mut self, budget: f64) {
        if let Some(task) = &mut self.task {
            task.poll(budget);
        }
    }

    fn spec(&self) -> Result<TuneSpec, String> {
        let parameters: Vec<Parameter> = self
            .parameters
            .iter()
            .filter(|(tuned, _)| *tuned)
            .map(|(_, p)| {
                Parameter::new(&p.path, Some(&format!("{}..{}", p.low, p.high)))
                    .map(|checked| Parameter {
                        log: p.log && p.low > 0.0,
                        ..checked
                    })
                    .map_err(|e| e.to_string())
            })
            .collect::<Result<_, _>>()?;
        if parameters.is_empty() {
            return Err("choose at least one parameter".into());
        }
        Ok(TuneSpec {
            controller: self.controller,
            parameters,
            cost: self.cost.to_string(),
            limits: self.limits.clone(),
            max_evaluations: self.evaluations,
        })
    }
}

fn metric_combo(ui: &mut egui::Ui, id: &str, metric: &mut String) {
    egui::ComboBox::from_id_salt(id)
        .selected_text(metric.as_str())
        .width(170.0)
        .show_ui(ui, |ui| {
            for name in Metrics::PER_JOINT_NAMES {
                if ui.selectable_label(metric == name, name).clicked() {
                    *metric = name.to_string();
                }
            }
        });
}

pub fn tune_window(ctx: &egui::Context, app: &mut FuzzyArmApp) {
    let mut open = app.tune.open;
    egui::Window::new("Auto-tune")
        .frame(super::window_frame(ctx, app.plots.smooth))
        .open(&mut open)
        .default_width(440.0)
        .default_pos([360.0, 110.0])
        .resizable(false)
        .show(ctx, |ui| tune_ui(ui, app));
    app.tune.open = open;
}

fn form_ui(ui: &mut egui::Ui, panel: &mut TunePanel) {
    ui.horizontal(|ui| {
        let label = ui.label("controller");
        egui::ComboBox::from_id_salt("tune controller")
            .selected_text(panel.controller.name())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    ui.selectable_value(&mut panel.controller, kind, kind.name());
                }
            })
            .response
            .labelled_by(label.id);
        ui.label("runs at most");
        ui.add(egui::DragValue::new(&mut panel.evaluations).range(10..=2000));
    });
    ui.horizontal(|ui| {
        ui.label("minimise the worst joint's");
        let mut cost = panel.cost.to_string();
        metric_combo(ui, "tune cost", &mut cost);
        if let Some(name) = Metrics::PER_JOINT_NAMES.iter().find(|n| **n == cost) {
            panel.cost = name;
        }
    });
    ui.label("subject to, on every joint:");
    let mut remove = None;
    for (index, limit) in panel.limits.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            metric_combo(ui, &format!("limit {index}"), &mut limit.metric);
            egui::ComboBox::from_id_salt(format!("limit {index} comparison"))
                .selected_text(match limit.comparison {
                    Comparison::AtMost | Comparison::Below => "<=",
                    Comparison::AtLeast | Comparison::Above => ">=",
                })
                .width(44.0)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut limit.comparison, Comparison::AtMost, "<=");
                    ui.selectable_value(&mut limit.comparison, Comparison::AtLeast, ">=");
                });
            let speed = limit.bound.abs() * 0.01;
            ui.add(egui::DragValue::new(&mut limit.bound).speed(speed));
            if ui.small_button("remove").clicked() {
                remove = Some(index);
            }
        });
    }
    if let Some(index) = remove {
        panel.limits.remove(index);
    }
    if ui.small_button("add a limit").clicked() {
        panel.limits.push(Limit {
            metric: "peak_abs_tau".into(),
            comparison: Comparison::AtMost,
            bound: 1000.0,
        });
    }
    ui.label("over (ranges searched):");
    egui::ScrollArea::vertical()
        .max_height(170.0)
        .id_salt("tune parameters")
        .show(ui, |ui| {
            egui::Grid::new("tune parameters grid")
                .num_columns(4)
                .show(ui, |ui| {
                    for (tuned, parameter) in &mut panel.parameters {
                        ui.checkbox(tuned, super::sweep_ui::parameter_label(&parameter.path));
                        let speed = (parameter.high - parameter.low).abs() * 0.005;
                        ui.add_enabled(
                            *tuned,
                            egui::DragValue::new(&mut parameter.low).speed(speed),
                        );
                        ui.add_enabled(
                            *tuned,
                            egui::DragValue::new(&mut parameter.high).speed(speed),
                        );
                        ui.add_enabled(*tuned, egui::Checkbox::new(&mut parameter.log, "log"));
                        ui.end_row();
                    }
                });
        });
}

fn tune_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    let running = app.tune.running();
    ui.add_enabled_ui(!running, |ui| form_ui(ui, &mut app.tune));
    let spec = app.tune.spec();
    ui.horizontal(|ui| {
        if running {
            if ui.button("Cancel").clicked()
                && let Some(task) = &mut app.tune.task
            {
                task.cancel();
            }
        } else {
            let start = ui
                .add_enabled(spec.is_ok(), egui::Button::new("Tune"))
                .on_hover_text(
                    "Nelder-Mead from the live configuration; a run that diverges or breaks a \
                     limit is infeasible and pushed back from",
                );
            app.tune.start_rect = Some(start.rect);
            if start.clicked()
                && let Ok(spec) = &spec
            {
                app.tune.task = Some(TuneTask::start(app.session.config(), spec.clone()));
            }
        }
        if let Err(problem) = &spec {
            ui.colored_label(ui.visuals().error_fg_color, problem);
        }
    });
    let Some(task) = &app.tune.task else {
        return;
    };
    if let Some(error) = &task.error {
        ui.colored_label(ui.visuals().error_fg_color, error);
        return;
    }
    let (evaluations, max) = task.progress.map_or((0, task.spec.max_evaluations), |p| {
        (p.evaluations, p.max_evaluations)
    });
    let state = if task.running() {
        "tuning"
    } else if task.cancelled {
        "cancelled"
    } else {
        "done"
    };
    ui.add(
        egui::ProgressBar::new((evaluations as f32 / max.max(1) as f32).min(1.0))
            .text(format!(
                "{state}: {evaluations} / {max} runs, {:.1} s",
                task.elapsed()
            ))
            .desired_height(16.0),
    );
    let start_cost = task.start.as_ref().map(|s| s.cost);
    match (&task.best, start_cost) {
        (Some(best), Some(start)) => {
            ui.label(format!(
                "best {} = {:.4e} (start {:.4e}, {:.2}x lower)",
                task.spec.cost,
                best.cost,
                start,
                start / best.cost
            ));
            let values: Vec<String> = task
                .spec
                .parameters
                .iter()
                .zip(&best.values)
                .map(|(p, v)| format!("{} = {}", p.path, crate::config::significant(*v, 4)))
                .collect();
            ui.weak(values.join(", "));
        }
        (None, Some(start)) => {
            ui.label(format!(
                "no feasible setting yet (start {} = {start:.4e})",
                task.spec.cost
            ));
        }
        _ => {
            ui.weak("evaluating the start");
        }
    }
    let apply = !task.running() && task.best.is_some() && task.start.is_some();
    if apply
        && ui
            .button("Apply and pin")
            .on_hover_text(
                "pin the starting configuration and the tuned one as designs, compared, and \
                 run the tuned one live",
            )
            .clicked()
    {
        apply_result(app);
    }
}

/// Pins the start and the result, compares the live runs (now the result) with the start.
fn apply_result(app: &mut FuzzyArmApp) {
    let Some(task) = &app.tune.task else {
        return;
    };
    let (Some(start), Some(best)) = (&task.start, &task.best) else {
        return;
    };
    let (start_config, best_config) = (task.base.clone(), best.config.clone());
    let ratio = start.cost / best.cost;
    let taken = |k: &usize| {
        let name = format!("tuned {k}");
        app.designs.list.iter().any(|d| d.name == name)
    };
    let number = (1..).find(|k| !taken(k)).unwrap_or(1);
    let pinned = app
        .designs
        .pin(format!("before tune {number}"), start_config)
        .and_then(|()| {
            app.designs
                .pin(format!("tuned {number}"), best_config.clone())
        });
    if let Err(error) = pinned {
        app.notice = Some(Notice::Error(super::error::AppError::Build(error)));
        return;
    }
    // The live runs become the tuned design; the table compares them with the start.
    app.designs.compare = Some(app.designs.list.len() - 2);
    app.apply_config(best_config);
    if !matches!(app.notice, Some(Notice::Error(_))) {
        app.notice = Some(Notice::Info(format!(
            "applied the tuned setting ({ratio:.2}x lower {}), compared with the start",
            app.tune.task.as_ref().map_or("", |t| t.spec.cost.as_str())
        )));
    }
}
