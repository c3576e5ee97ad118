//! The catalogue's names for the core's tables (controllers, tunable fields, plots, metrics),
//! keyed by their JSON names (`controller-proposed`, `field-control-c-name`). The catalogue's
//! checks walk the tables, so a row without its words fails.

use super::text;
use crate::control::ControllerKind;
use crate::control::templates::Template;
use crate::metrics::Metric;
use crate::plots::Plot;
use crate::tunable::Tunable;
use crate::view::View;

/// The key of a controller's name.
pub fn controller_key(kind: ControllerKind) -> String {
    format!("controller-{}", kind.name())
}

/// A controller's name for tables and legends.
pub fn controller(kind: ControllerKind) -> String {
    text(&controller_key(kind))
}

/// The key of a table row's `part`: `table-name-part`, the row's JSON name with its `.` and
/// `_` as `-` (`field-control-observer-beta-name`).
fn row_key(table: &str, name: &str, part: &str) -> String {
    format!("{table}-{}-{part}", name.replace(['.', '_'], "-"))
}

/// The key of a tunable field's `part` (`name`, `label` or `help`).
pub fn field_key(path: &str, part: &str) -> String {
    row_key("field", path, part)
}

/// What a slider calls the field, without the unit.
pub fn field_name(field: &Tunable) -> String {
    text(&field_key(field.path, "name"))
}

/// A picker's or an axis's short label, with the unit (`c, 1/s`).
pub fn field_label(field: &Tunable) -> String {
    text(&field_key(field.path, "label"))
}

/// What the field does, for a hover text.
pub fn field_help(field: &Tunable) -> String {
    text(&field_key(field.path, "help"))
}

/// The key of a plot's `part` (`label` or `title`), by its view's name.
pub fn plot_key(name: &str, part: &str) -> String {
    row_key("plot", name, part)
}

/// A plot's short name: menus, a picture's caption.
pub fn plot_label(plot: &Plot) -> String {
    text(&plot_key(plot.name, "label"))
}

/// What a plot shows.
pub fn plot_title(plot: &Plot) -> String {
    text(&plot_key(plot.name, "title"))
}

/// The key of a metric's `part` (`label`, `column` or `about`), by its JSON key.
pub fn metric_key(key: &str, part: &str) -> String {
    row_key("metric", key, part)
}

/// A metric's row or picker label.
pub fn metric_label(metric: &Metric) -> String {
    text(&metric_key(metric.key, "label"))
}

/// A metric's narrow column title.
pub fn metric_column(metric: &Metric) -> String {
    text(&metric_key(metric.key, "column"))
}

/// What a metric measures, in a sentence.
pub fn metric_about(metric: &Metric) -> String {
    text(&metric_key(metric.key, "about"))
}

/// The key of a scripted law's template's label, by its name.
pub fn template_key(name: &str) -> String {
    row_key("template", name, "label")
}

/// A template's label in the law editor.
pub fn template_label(template: &Template) -> String {
    text(&template_key(template.name))
}

/// The key of a view that is not a plot (`view-arm`).
pub fn view_key(view: View) -> String {
    format!("view-{}", view.name())
}

/// A view as a lesson's "Look at" names it: a plot by its label, the others by their keys.
pub fn view(view: View) -> String {
    match view.plot() {
        Some(plot) => plot_label(plot),
        None => text(&view_key(view)),
    }
}

/// The key of a shipped preset's description.
pub fn preset_key(name: &str) -> String {
    row_key("preset", name, "description")
}

/// What a configuration says of itself: a shipped preset's description in the reader's
/// language while it is the shipped one word for word (a configuration named after a preset
/// keeps a description of its own), else its own.
pub fn description<'a>(preset: &str, own: &'a str) -> std::borrow::Cow<'a, str> {
    static SHIPPED: std::sync::OnceLock<Vec<(&'static str, String)>> = std::sync::OnceLock::new();
    let shipped = SHIPPED.get_or_init(|| {
        (crate::presets::names())
            .filter_map(|name| Some((name, crate::presets::load(name).ok()?.description)))
            .collect()
    });
    if shipped
        .iter()
        .any(|(name, english)| *name == preset && english == own)
    {
        text(&preset_key(preset)).into()
    } else {
        own.into()
    }
}

/// A workbench window's title (its row's English `title`) in the reader's language: the top
/// bar's toggle, the window, and an error that names it say the same.
pub fn window_title(title: &str) -> String {
    match title {
        "Sweep map" => super::tr!("workbench-window-sweep-map"),
        "Auto-tune" => super::tr!("workbench-window-auto-tune"),
        "Robustness" => super::tr!("workbench-window-robustness"),
        "Inside the observer" => super::tr!("workbench-window-inside-the-observer"),
        "Your law" => super::tr!("workbench-window-your-law"),
        "Recorded log" => super::tr!("workbench-window-recorded-log"),
        "Record a lesson" => super::tr!("workbench-window-record-a-lesson"),
        "Keys" => super::tr!("workbench-window-keys"),
        other => other.to_string(),
    }
}
