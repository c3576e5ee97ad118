//! A job window's Start button, or Cancel while its job runs: each asks through an action, so
//! the app's one guard sees it.

use crate::app::action::{Action, Window};
use crate::app::lang::tr;
use crate::app::layout::rects;
use eframe::egui;

/// What the Start button says: its label, its place's name for the browser test, its hover.
pub type StartButton = (&'static str, &'static str, &'static str);

/// Cancel while `running`; else Start, enabled when the form is `ready`: `name` is its place's
/// name, `label` and `hint` its words as shown.
pub fn start_or_cancel(
    ui: &mut egui::Ui,
    window: Window,
    (running, ready): (bool, bool),
    (label, name, hint): (String, &str, String),
) -> Option<Action> {
    if running {
        return ui
            .button(tr!("workbench-cancel"))
            .clicked()
            .then_some(Action::CancelJob(window));
    }
    let start = ui
        .add_enabled(ready, egui::Button::new(label))
        .on_hover_text(hint);
    rects::record(ui.ctx(), name, start.rect);
    start.clicked().then_some(Action::StartJob(window))
}

/// The row under a job window's form: its Start button (or Cancel), then why the form's `spec`
/// does not check, or `note` on it when it does. A window without a Start button has no row.
pub fn start_row<T>(
    ui: &mut egui::Ui,
    (window, running): (Window, bool),
    spec: &Result<T, String>,
    note: impl FnOnce(&mut egui::Ui, &T),
) -> Vec<Action> {
    let row = window.row();
    let Some((_, name, _)) = row.start else {
        return Vec::new();
    };
    let (label, hint) = row.start_shown();
    ui.horizontal(|ui| {
        let asked = start_or_cancel(ui, window, (running, spec.is_ok()), (label, name, hint));
        match spec {
            Err(problem) => {
                ui.colored_label(ui.visuals().error_fg_color, problem);
            }
            Ok(spec) => note(ui, spec),
        }
        asked.into_iter().collect()
    })
    .inner
}
