//! The configuration in and out: Export JSON (a save dialog natively, a download in the
//! browser), Import JSON (a file picker, or a file dropped on the window), Copy JSON, pasted
//! text applied, and Export CSV of the recorded signals. A rejected document changes nothing,
//! and its every problem is listed under the box.

use crate::app::action::Action;
use crate::app::error::AppError;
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
                .button("Export JSON")
                .on_hover_text(
                    "the current configuration, in the schema of assets/config.schema.json",
                )
                .clicked()
            {
                actions.push(Action::ExportConfig);
            }
            if ui
                .button("Import JSON or URDF…")
                .on_hover_text(
                    "a configuration (.json), or a robot (.urdf): a new configuration for that \
                     arm, with defaults argued from it. Or drop either file on the window",
                )
                .clicked()
            {
                actions.push(Action::PickFile);
            }
            if ui
                .button("Export CSV")
                .on_hover_text("the recorded signals of every run")
                .clicked()
            {
                actions.push(Action::ExportCsv);
            }
        });
        ui.horizontal(|ui| {
            if ui.button("Copy JSON").clicked() {
                ui.ctx().copy_text(config.to_json());
            }
            if ui.button("Show current").clicked() {
                self.text = config.to_json();
            }
            if ui
                .button("Apply text")
                .on_hover_text("import the JSON in the box below")
                .clicked()
            {
                actions.push(Action::Import {
                    origin: "the pasted text".into(),
                    text: self.text.clone(),
                });
            }
        });
        ui.add(
            egui::TextEdit::multiline(&mut self.text)
                .code_editor()
                .desired_rows(6)
                .hint_text("paste a configuration here, then Apply text"),
        );
        if let Some(AppError::Rejected { origin, errors }) = rejected {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!("{origin} was rejected; nothing changed:"),
            );
            for error in errors {
                ui.colored_label(ui.visuals().error_fg_color, format!("• {error}"));
            }
        }
        actions
    }
}
