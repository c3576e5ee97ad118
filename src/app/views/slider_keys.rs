//! The keys a focused slider takes beyond egui's arrows: Page Up/Down (a tenth of the rail, in
//! the rail's own scale) and Home/End (its ends), as ARIA's slider pattern has them. Every
//! slider of the app goes through [`jump`].

use eframe::egui;

/// `response`'s slider, focused, moved by a jump key: `value` set and the response marked
/// changed.
pub fn jump(
    ui: &egui::Ui,
    mut response: egui::Response,
    value: &mut f64,
    (low, high): (f64, f64),
    logarithmic: bool,
) -> egui::Response {
    if response.has_focus()
        && let Some(jumped) = jump_key(ui, *value, low, high, logarithmic)
    {
        *value = jumped;
        response.mark_changed();
    }
    response
}

/// A focused slider's Page Up/Down (a tenth of the rail, in the rail's own scale) and Home/End
/// (its ends), as ARIA's slider pattern has them; egui's slider takes only the arrows.
fn jump_key(ui: &egui::Ui, value: f64, low: f64, high: f64, logarithmic: bool) -> Option<f64> {
    // A rail is a range; one that is not (NaN, or reversed) takes no jump.
    if low.partial_cmp(&high).is_none_or(|order| order.is_gt()) {
        return None;
    }
    let pressed = |key| ui.input_mut(|input| input.consume_key(egui::Modifiers::NONE, key));
    if pressed(egui::Key::Home) {
        return Some(low);
    }
    if pressed(egui::Key::End) {
        return Some(high);
    }
    let direction = if pressed(egui::Key::PageUp) {
        1.0
    } else if pressed(egui::Key::PageDown) {
        -1.0
    } else {
        return None;
    };
    let on_log_rail = logarithmic && low > 0.0 && value > 0.0;
    let moved = if on_log_rail {
        (value.ln() + direction * (high / low).ln() / PAGE_STEPS).exp()
    } else {
        value + direction * (high - low) / PAGE_STEPS
    };
    Some(round_dragged(moved).clamp(low, high))
}

/// Page Up presses from one end of a slider's rail to the other.
const PAGE_STEPS: f64 = 10.0;

/// Rounds a dragged value to 4 significant digits, so a drag gives 37.28, not 37.2840909.
pub fn round_dragged(value: f64) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(3 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}
