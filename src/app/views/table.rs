//! A grid on the screen that is a table to a screen reader: a node of role Table, rows of
//! role Row (each a node of no size, the parent of its cells), and cells of role Cell,
//! ColumnHeader or RowHeader. The grid lays the cells out; the tree says how they relate.

use eframe::egui;
use egui::accesskit::Role;

/// A table named `label`; `contents` draws its grid, given the table's id for its rows.
pub fn table_ui(ui: &mut egui::Ui, label: String, contents: impl FnOnce(&mut egui::Ui, egui::Id)) {
    let table = egui::UiBuilder::new()
        .accessibility_role(Role::Table)
        .accessibility_label(label);
    ui.scope_builder(table, |ui| {
        let table = ui.unique_id();
        contents(ui, table);
    });
}

/// A row of `table` in the accessibility tree: a node of no size of its own, the parent of
/// the row's cells (the grid lays the cells out).
pub fn row_node(ui: &mut egui::Ui, table: egui::Id) -> egui::Id {
    let at = egui::Rect::from_min_size(ui.cursor().min, egui::Vec2::ZERO);
    let row = egui::UiBuilder::new()
        .accessibility_role(Role::Row)
        .accessibility_parent(table)
        .max_rect(at);
    ui.new_child(row).unique_id()
}

/// One cell of `row`: its contents in a scope of `role` (a column's or a row's header, or a
/// cell), one cell of the grid.
pub fn cell(ui: &mut egui::Ui, row: egui::Id, role: Role, contents: impl FnOnce(&mut egui::Ui)) {
    let builder = egui::UiBuilder::new()
        .accessibility_role(role)
        .accessibility_parent(row);
    ui.scope_builder(builder, contents);
}
