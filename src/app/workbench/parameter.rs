//! What the workbench's forms share: a parameter (the sweep's axes, the tuner's gains) with its
//! default range and its label from the table of tunable fields, and the controller picker.

use crate::control::ControllerKind;
use eframe::egui;
use fuzzyarm_tune::Parameter;

/// A parameter with its default range (`TUNABLE`'s; 0..1 for another).
pub fn default_parameter(path: &str) -> Parameter {
    Parameter::new(path, None).unwrap_or(Parameter {
        path: path.to_string(),
        low: 0.0,
        high: 1.0,
        log: false,
    })
}

/// A parameter's label (its path when it has none).
pub fn parameter_label(path: &str) -> &str {
    fuzzyarm_tune::tunable_at(path).map_or(path, |t| t.label)
}

/// The controller a form runs, labelled "controller" (`id` keeps each form's picker apart).
pub fn controller_ui(ui: &mut egui::Ui, id: &str, controller: &mut ControllerKind) {
    let label = ui.label("controller");
    egui::ComboBox::from_id_salt(id)
        .selected_text(controller.name())
        .show_ui(ui, |ui| {
            for kind in ControllerKind::ALL {
                ui.selectable_value(controller, kind, kind.name());
            }
        })
        .response
        .labelled_by(label.id);
}

/// `widget` after a label of `text` that names it.
pub fn labelled(ui: &mut egui::Ui, text: &str, widget: impl egui::Widget) -> egui::Response {
    let label = ui.label(text);
    ui.add(widget).labelled_by(label.id)
}

/// A sampled plants' count, within `range`, and their seed.
pub fn plants_and_seed(
    ui: &mut egui::Ui,
    plants: &mut usize,
    range: std::ops::RangeInclusive<usize>,
    seed: &mut u64,
) {
    labelled(ui, "plants", egui::DragValue::new(plants).range(range));
    labelled(ui, "seed", egui::DragValue::new(seed));
}
