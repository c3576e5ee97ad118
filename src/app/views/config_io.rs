//! The configuration in and out: Export JSON (a save dialog natively, a download in the
//! browser), Import JSON (a file picker, or a file dropped on the window), a recorded log
//! opened, Copy JSON, pasted text applied, and Export CSV of the recorded signals. A rejected document changes nothing,
//! and its every problem is listed under the box.

use crate::app::action::Action;
use crate::app::error::{AppError, PASTED_ORIGIN, origin_text};
use crate::app::lang::tr;
use crate::config::Config;
use eframe::egui;

/// The JSON box's text.
#[derive(Default)]
pub struct ConfigView {
    text: String,
}

impl ConfigView {
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        config: &Config,
        rejected: Option<&AppError>,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        ui.horizontal_wrapped(|ui| {
            if ui
                .button(tr!("controls-export-json"))
                .on_hover_text(tr!("controls-export-json-hover"))
                .clicked()
            {
                actions.push(Action::ExportConfig);
            }
            if ui
                .button(tr!("controls-import"))
                .on_hover_text(tr!("controls-import-hover"))
                .clicked()
            {
                actions.push(Action::PickFile);
            }
            if ui
                .button(tr!("workbench-log-open"))
                .on_hover_text(tr!("workbench-log-open-hover"))
                .clicked()
            {
                actions.push(Action::PickLog);
            }
            if ui
                .button(tr!("controls-export-csv"))
                .on_hover_text(tr!("controls-export-csv-hover"))
                .clicked()
            {
                actions.push(Action::ExportCsv);
            }
        });
        ui.horizontal(|ui| {
            if ui.button(tr!("controls-copy-json")).clicked() {
                ui.ctx().copy_text(config.to_json());
            }
            if ui.button(tr!("controls-show-current")).clicked() {
                self.text = config.to_json();
            }
            if ui
                .button(tr!("controls-apply-text"))
                .on_hover_text(tr!("controls-apply-text-hover"))
                .clicked()
            {
                actions.push(Action::Import {
                    origin: PASTED_ORIGIN.into(),
                    text: self.text.clone(),
                });
            }
        });
        ui.add(
            egui::TextEdit::multiline(&mut self.text)
                .code_editor()
                .desired_rows(6)
                .hint_text(tr!("controls-paste-hint")),
        );
        if let Some(AppError::Rejected { origin, errors }) = rejected {
            ui.colored_label(
                ui.visuals().error_fg_color,
                tr!("controls-rejected", origin = origin_text(origin)),
            );
            for error in errors {
                let said = crate::app::lang::messages::field_error(error);
                ui.colored_label(ui.visuals().error_fg_color, format!("• {said}"));
            }
        }
        actions
    }
}
