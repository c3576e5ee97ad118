//! The "Keys" sheet (`?`): every key of the app's one map ([`KEYS`]), by where the focus is,
//! then the keys the widgets themselves take. Read from the table, so it cannot fall behind it.

use crate::app::action::Action;
use crate::app::keys::{KEYS, Scopes};
use crate::app::lang::tr;
use eframe::egui;

/// The keys egui's widgets take, and the app's additions to them (a slider's Page Up/Down and
/// Home/End, in `views/controls.rs`; a plot's, in `views/plots.rs`).
fn widget_keys() -> [(String, String); 9] {
    [
        (tr!("access-keys-tab"), tr!("access-keys-tab-does")),
        (tr!("access-keys-press"), tr!("access-keys-press-does")),
        (tr!("access-keys-step"), tr!("access-keys-step-does")),
        (tr!("access-keys-page"), tr!("access-keys-page-does")),
        (tr!("access-keys-ends"), tr!("access-keys-ends-does")),
        (tr!("access-keys-escape"), tr!("access-keys-escape-does")),
        (tr!("access-keys-apply"), tr!("access-keys-apply-does")),
        (tr!("access-keys-arrows"), tr!("access-keys-arrows-does")),
        (tr!("access-keys-plot"), tr!("access-keys-plot-does")),
    ]
}

/// The sheet's state: open or not.
#[derive(Default)]
pub struct KeysSheet {
    pub open: bool,
}

impl KeysSheet {
    pub fn show(&mut self, ui: &mut egui::Ui) -> Vec<Action> {
        // Within the screen at 1280x720 and on a phone: the list scrolls.
        let height = 0.7 * ui.ctx().content_rect().height();
        egui::ScrollArea::vertical()
            .max_height(height)
            .show(ui, |ui| self.list_ui(ui));
        Vec::new()
    }

    fn list_ui(&self, ui: &mut egui::Ui) {
        // Each grid's id is its scope's, not its heading's: the same in every language.
        let groups = [
            (Scopes::Free, "free", tr!("access-keys-free")),
            (Scopes::App, "app", tr!("access-keys-app")),
            (Scopes::ArmView, "arm-view", tr!("access-keys-arm-view")),
            (Scopes::Text, "text", tr!("access-keys-text")),
        ];
        for (scopes, id, heading) in groups {
            ui.label(egui::RichText::new(heading).strong());
            keys_grid(
                ui,
                id,
                KEYS.iter()
                    .filter(|b| b.scopes == scopes)
                    .map(|b| (key_text(b.key), (b.says)())),
            );
        }
        ui.label(egui::RichText::new(tr!("access-keys-widgets")).strong());
        keys_grid(ui, "widgets", widget_keys().into_iter());
    }
}

/// A key as the sheet writes it: its name in the UI's language where it has one, else its
/// symbol (`]`, `?`) where the fonts have it, else egui's name (the arrows' symbols are not in
/// the app's fonts).
fn key_text(key: egui::Key) -> String {
    match key {
        egui::Key::Space => tr!("access-key-name-space"),
        egui::Key::ArrowRight => tr!("access-key-name-right"),
        egui::Key::Backspace => tr!("access-key-name-backspace"),
        egui::Key::Escape => tr!("access-key-name-escape"),
        _ => {
            let symbol = key.symbol_or_name();
            if symbol.is_ascii() {
                symbol
            } else {
                key.name()
            }
            .to_owned()
        }
    }
}

fn keys_grid(ui: &mut egui::Ui, id: &str, rows: impl Iterator<Item = (String, String)>) {
    egui::Grid::new(("keys", id))
        .striped(true)
        .num_columns(2)
        .show(ui, |ui| {
            for (key, does) in rows {
                ui.monospace(key);
                ui.label(does);
                ui.end_row();
            }
        });
}
