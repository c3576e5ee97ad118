//! The "Keys" sheet (`?`): every key of the app's one map ([`KEYS`]), by where the focus is,
//! then the keys the widgets themselves take. Read from the table, so it cannot fall behind it.

use crate::app::action::Action;
use crate::app::keys::{KEYS, Scopes};
use eframe::egui;

/// The keys egui's widgets take, and the app's additions to them (a slider's Page Up/Down and
/// Home/End, in `views/controls.rs`).
const WIDGET_KEYS: [(&str, &str); 8] = [
    (
        "Tab, Shift+Tab",
        "the next or the previous control, in the layout's order",
    ),
    (
        "Enter, Space",
        "press the focused button, tick the focused box",
    ),
    ("Left, Right", "move the focused slider a step"),
    (
        "Page Up, Page Down",
        "move the focused slider a tenth of its rail",
    ),
    ("Home, End", "the focused slider's ends"),
    (
        "Escape",
        "leave a text field or the law editor (where Tab indents); close a menu",
    ),
    ("Ctrl+Enter", "apply the law in the editor"),
    (
        "arrows",
        "in the arm view, kept from the app's keys while it has the focus",
    ),
];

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
        let groups = [
            (Scopes::Free, "With nothing in focus (or the arm view)"),
            (Scopes::App, "Anywhere outside a text field"),
            (
                Scopes::ArmView,
                "With the arm view in focus (click it, or Tab to it)",
            ),
            (Scopes::Text, "In a text field"),
        ];
        for (scopes, heading) in groups {
            ui.label(egui::RichText::new(heading).strong());
            keys_grid(
                ui,
                heading,
                KEYS.iter()
                    .filter(|b| b.scopes == scopes)
                    .map(|b| (key_text(b.key), b.does)),
            );
        }
        ui.label(egui::RichText::new("The controls' own keys").strong());
        keys_grid(ui, "widgets", WIDGET_KEYS.iter().copied());
    }
}

/// A key as the sheet writes it: its symbol (`]`, `?`) where the fonts have it, else its name
/// (the arrows' symbols are not in the app's fonts).
fn key_text(key: egui::Key) -> &'static str {
    let symbol = key.symbol_or_name();
    if symbol.is_ascii() {
        symbol
    } else {
        key.name()
    }
}

fn keys_grid<'a>(ui: &mut egui::Ui, id: &str, rows: impl Iterator<Item = (&'a str, &'a str)>) {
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
