//! What the workbench's forms share: a parameter (the sweep's axes, the tuner's gains) with its
//! default range and its label from the table of tunable fields, and the controller picker.

use crate::app::lang::{names, tr};
use crate::control::ControllerKind;
use crate::metrics::Metric;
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

/// A parameter's label, as shown (its path when it has none).
pub fn parameter_label(path: &str) -> String {
    match fuzzyarm_tune::tunable_at(path) {
        Some(tunable) => names::field_label(tunable),
        None => path.to_string(),
    }
}

/// `label, unit` (or the label alone for a ratio), as shown: a colour bar's or a picker's.
pub fn metric_with_unit(metric: &Metric) -> String {
    metric.label_with_unit_of(&names::metric_label(metric))
}

/// `label (unit)` (or the label alone for a ratio), as shown: a row's or a hover's.
pub fn metric_row_label(metric: &Metric) -> String {
    metric.row_label_of(&names::metric_label(metric))
}

/// The controller a form runs, labelled "controller" (`id` keeps each form's picker apart). The
/// picker shows the controllers' ids (`--controller`'s), each with its name on hover.
pub fn controller_ui(ui: &mut egui::Ui, id: &str, controller: &mut ControllerKind) {
    let label = ui.label(tr!("workbench-controller"));
    egui::ComboBox::from_id_salt(id)
        .selected_text(controller.name())
        .show_ui(ui, |ui| {
            for kind in ControllerKind::ALL {
                ui.selectable_value(controller, kind, kind.name())
                    .on_hover_text(names::controller(kind));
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
    labelled(
        ui,
        &tr!("workbench-plants"),
        egui::DragValue::new(plants).range(range),
    );
    labelled(ui, &tr!("workbench-seed"), egui::DragValue::new(seed));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field of the table has its label in the catalogue, the same in English.
    #[test]
    fn every_tunable_field_has_its_label_in_the_catalogue() {
        crate::app::lang::set(crate::app::lang::Lang::En);
        for tunable in fuzzyarm_tune::TUNABLE {
            assert_eq!(
                parameter_label(tunable.path),
                tunable.label,
                "{}",
                tunable.path
            );
        }
        for metric in crate::metrics::METRICS {
            assert_eq!(metric_with_unit(metric), metric.label_with_unit());
            assert_eq!(metric_row_label(metric), metric.row_label());
        }
    }
}
