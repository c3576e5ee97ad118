//! The controllers' markers: a shape per controller on its plotted lines and before its name
//! above the plots, so runs differ by shape as well as by colour (a reader who cannot tell
//! the hues apart, a picture printed in grey).

use crate::app::style::{controller_color, text_color_on};
use crate::control::ControllerKind;
use eframe::egui;

/// Each controller's marker.
pub fn controller_marker(kind: ControllerKind) -> egui_plot::MarkerShape {
    use egui_plot::MarkerShape;
    match kind {
        ControllerKind::Pd => MarkerShape::Circle,
        ControllerKind::Smc => MarkerShape::Square,
        ControllerKind::L2 => MarkerShape::Diamond,
        ControllerKind::Proposed => MarkerShape::Up,
        ControllerKind::Conventional => MarkerShape::Down,
        ControllerKind::Script => MarkerShape::Cross,
    }
}

/// A legend's entry: the controller's marker, then `text`, in its colour, as one widget (a
/// wrapped row never parts them; a screen reader reads `text`).
pub fn legend_entry_ui(ui: &mut egui::Ui, kind: ControllerKind, text: &str) -> egui::Response {
    let color = text_color_on(ui, controller_color(kind));
    let font = egui::TextStyle::Body.resolve(ui.style());
    let galley = ui.painter().layout_no_wrap(text.to_string(), font, color);
    let (marker, gap) = (0.7 * galley.size().y, 2.0);
    let size = egui::vec2(marker + gap + galley.size().x, galley.size().y);
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    let key = egui::Rect::from_min_size(rect.min, egui::vec2(marker, rect.height()));
    paint_marker(ui.painter(), key, kind);
    let at = egui::pos2(key.max.x + gap, rect.min.y);
    ui.painter().galley(at, galley, color);
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, text));
    response
}

/// A controller's marker centred in `rect`, in its colour: the shapes egui_plot draws.
fn paint_marker(painter: &egui::Painter, rect: egui::Rect, kind: ControllerKind) {
    use egui_plot::MarkerShape;
    let color = controller_color(kind);
    let (c, r) = (rect.center(), 0.4 * rect.width());
    let at = |x: f32, y: f32| c + egui::vec2(x * r, y * r);
    let filled = |points: Vec<egui::Pos2>| {
        painter.add(egui::Shape::convex_polygon(
            points,
            color,
            egui::Stroke::NONE,
        ));
    };
    match controller_marker(kind) {
        MarkerShape::Circle => {
            painter.circle_filled(c, r, color);
        }
        MarkerShape::Square => filled(vec![
            at(-0.8, -0.8),
            at(0.8, -0.8),
            at(0.8, 0.8),
            at(-0.8, 0.8),
        ]),
        MarkerShape::Diamond => filled(vec![
            at(0.0, 1.0),
            at(-1.0, 0.0),
            at(0.0, -1.0),
            at(1.0, 0.0),
        ]),
        MarkerShape::Up => filled(vec![at(0.0, -1.0), at(0.87, 0.5), at(-0.87, 0.5)]),
        MarkerShape::Down => filled(vec![at(0.0, 1.0), at(-0.87, -0.5), at(0.87, -0.5)]),
        _ => {
            let stroke = egui::Stroke::new(1.5, color);
            painter.line_segment([at(-0.8, -0.8), at(0.8, 0.8)], stroke);
            painter.line_segment([at(-0.8, 0.8), at(0.8, -0.8)], stroke);
        }
    }
}

/// Markers along a line: this many over the shown window, each controller's shifted by a
/// fraction of their spacing so that two runs' markers do not cover each other.
const MARKERS_PER_LINE: usize = 6;
/// Points: small beside the text, large enough to tell a triangle from a square.
pub const MARKER_RADIUS: f32 = 3.5;

/// Where a controller's markers go on a line's drawn `points` (sorted by time): the points
/// nearest to evenly spaced times.
pub fn marker_points(points: &[[f64; 2]], kind: ControllerKind) -> Vec<[f64; 2]> {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Vec::new();
    };
    let span = last[0] - first[0];
    if span.is_nan() || span <= 0.0 {
        return Vec::new();
    }
    let index = ControllerKind::EVERY
        .iter()
        .position(|k| *k == kind)
        .unwrap_or(0);
    let shift = (index as f64 + 0.5) / ControllerKind::EVERY.len() as f64;
    let spacing = span / MARKERS_PER_LINE as f64;
    (0..MARKERS_PER_LINE)
        .filter_map(|k| {
            let t = first[0] + (k as f64 + shift) * spacing;
            let at = points.partition_point(|p| p[0] < t);
            points.get(at.min(points.len() - 1)).copied()
        })
        .filter(|p| p[1].is_finite())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No two controllers share a marker: a run is told apart by its shape alone.
    #[test]
    fn every_controller_has_its_own_marker() {
        let shapes: Vec<_> = ControllerKind::EVERY.map(controller_marker).to_vec();
        for (i, a) in shapes.iter().enumerate() {
            for b in &shapes[i + 1..] {
                assert_ne!(a, b, "{shapes:?}");
            }
        }
    }

    /// Each controller's markers lie on its line, spread over the window, and two
    /// controllers' markers fall at different times.
    #[test]
    fn markers_lie_on_the_line_spread_and_apart() {
        let line: Vec<[f64; 2]> = (0..=1000)
            .map(|k| [f64::from(k) * 0.01, f64::from(k)])
            .collect();
        let pd = marker_points(&line, ControllerKind::Pd);
        let smc = marker_points(&line, ControllerKind::Smc);
        assert_eq!(pd.len(), MARKERS_PER_LINE);
        assert!(pd.iter().all(|p| line.contains(p)));
        // One marker per sixth of the window.
        for (k, p) in pd.iter().enumerate() {
            let sixth = 10.0 / MARKERS_PER_LINE as f64;
            assert!(
                p[0] >= k as f64 * sixth && p[0] < (k + 1) as f64 * sixth,
                "{pd:?}"
            );
        }
        assert!(pd.iter().zip(&smc).all(|(a, b)| a[0] != b[0]));
        assert!(marker_points(&line[..1], ControllerKind::Pd).is_empty());
        assert!(marker_points(&[], ControllerKind::Pd).is_empty());
    }
}
