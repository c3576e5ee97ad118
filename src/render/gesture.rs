//! What both arm views do with the pointer alike.

use eframe::egui;

/// Zooms by a wheel, or a pinch on a touch screen (egui's zoom delta; also ctrl + wheel), over
/// the view, within 0.2 to 20 times the view that fits the reach.
pub fn zoom(ui: &egui::Ui, response: &egui::Response, zoom: &mut f64) {
    if !response.hovered() {
        return;
    }
    let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
    let factor = (f64::from(scroll) * 0.003).exp() * f64::from(pinch);
    if factor != 1.0 {
        *zoom = (*zoom * factor).clamp(0.2, 20.0);
    }
}
