//! The sweep map drawn: its cells in colour, the axes, the hovered cell's readout and the colour
//! bar; a click loads a cell.

use super::parameter::{metric_with_unit, parameter_label};
use crate::app::lang::tr;
use crate::config::Config;
use crate::format::significant;
use crate::metrics::Metric;
use eframe::egui;
use fuzzyarm_tune::sweep::{CellOutcome, ColourScale, SweepMap, SweepSpec, colour};

/// The map's height in points (the colour bar beside it).
const MAP_HEIGHT: f32 = 300.0;
const COLOUR_BAR_WIDTH: f32 = 14.0;
/// Room for the colour bar's labels.
const COLOUR_BAR_LABELS: f32 = 64.0;
const AXIS_LABELS: f32 = 18.0;
/// Text for a value on the colour bar or in the readout: four significant digits.
fn value_text(value: f64) -> String {
    significant(value, 4)
}

/// Where the map's cells are drawn.
struct Grid {
    rect: egui::Rect,
    columns: usize,
    rows: usize,
    cell: egui::Vec2,
}

impl Grid {
    fn new(rect: egui::Rect, spec: &SweepSpec) -> Self {
        let rect = egui::Rect::from_min_max(
            rect.min + egui::vec2(AXIS_LABELS + 44.0, AXIS_LABELS),
            egui::pos2(
                rect.max.x - COLOUR_BAR_WIDTH - COLOUR_BAR_LABELS,
                rect.min.y + AXIS_LABELS + MAP_HEIGHT,
            ),
        );
        let (columns, rows) = (spec.x.cells, spec.y.cells);
        let cell = egui::vec2(rect.width() / columns as f32, rect.height() / rows as f32);
        Self {
            rect,
            columns,
            rows,
            cell,
        }
    }

    /// Cell `index`'s rectangle; row 0 (the low end of y) at the bottom.
    fn cell_rect(&self, spec: &SweepSpec, index: usize) -> egui::Rect {
        let (column, row) = spec.position(index);
        let min = egui::pos2(
            self.rect.min.x + column as f32 * self.cell.x,
            self.rect.max.y - (row + 1) as f32 * self.cell.y,
        );
        egui::Rect::from_min_size(min, self.cell)
    }

    /// The cell under `pointer`.
    fn cell_at(&self, spec: &SweepSpec, pointer: egui::Pos2) -> Option<usize> {
        self.rect.contains(pointer).then(|| {
            let column =
                (((pointer.x - self.rect.min.x) / self.cell.x) as usize).min(self.columns - 1);
            let row = (((self.rect.max.y - pointer.y) / self.cell.y) as usize).min(self.rows - 1);
            spec.index(column, row)
        })
    }
}

/// Draws the map; returns the cell clicked, and the cells' rectangle.
pub(super) fn map_ui(
    ui: &mut egui::Ui,
    map: &SweepMap,
    base: &Config,
    loaded: Option<usize>,
) -> (Option<usize>, egui::Rect) {
    let spec = &map.spec;
    let scale = map.scale();
    let width = ui.available_width().max(200.0);
    let (rect, response) = ui.allocate_exact_size(
        egui::vec2(width, MAP_HEIGHT + 3.0 * AXIS_LABELS),
        egui::Sense::click(),
    );
    let grid = Grid::new(rect, spec);
    let painter = ui.painter_at(rect);
    let text = ui.visuals().text_color();
    cells_ui(&painter, &grid, map, scale, ui.visuals().faint_bg_color);
    if let Some(index) = loaded.filter(|&i| i < map.cells.len()) {
        painter.rect_stroke(
            grid.cell_rect(spec, index),
            0.0,
            egui::Stroke::new(2.0, text),
            egui::StrokeKind::Inside,
        );
    }
    axes_ui(&painter, &grid, rect, spec, base.simulation.dt, text);
    colour_bar_ui(&painter, grid.rect, scale, spec.metric, text);
    let hovered = response.hover_pos().and_then(|p| grid.cell_at(spec, p));
    if let Some(index) = hovered {
        painter.rect_stroke(
            grid.cell_rect(spec, index),
            0.0,
            egui::Stroke::new(1.0, text),
            egui::StrokeKind::Inside,
        );
        response
            .clone()
            .on_hover_ui_at_pointer(|ui| readout_ui(ui, map, base, index));
    }
    ui.horizontal_wrapped(|ui| {
        ui.weak(tr!("workbench-map-legend"));
    });
    (hovered.filter(|_| response.clicked()), grid.rect)
}

/// Each cell in its colour, with the marks for a divergence and a rejected step.
fn cells_ui(
    painter: &egui::Painter,
    grid: &Grid,
    map: &SweepMap,
    scale: Option<ColourScale>,
    missing: egui::Color32,
) {
    for (index, cell) in map.cells.iter().enumerate() {
        let r = grid.cell_rect(&map.spec, index);
        let Some(cell) = cell else {
            painter.rect_filled(r, 0.0, missing);
            continue;
        };
        let fill = match (&cell.outcome, scale) {
            (CellOutcome::Measured(v), Some(scale)) => {
                let [red, green, blue] = colour(scale.position(*v));
                egui::Color32::from_rgb(red, green, blue)
            }
            (CellOutcome::Diverged(_), _) => egui::Color32::from_gray(110),
            _ => egui::Color32::from_gray(60),
        };
        painter.rect_filled(r, 0.0, fill);
        if matches!(cell.outcome, CellOutcome::Diverged(_)) {
            let d = r.shrink(r.width().min(r.height()) * 0.2);
            let stroke = egui::Stroke::new(1.5, egui::Color32::BLACK);
            painter.line_segment([d.left_top(), d.right_bottom()], stroke);
            painter.line_segment([d.right_top(), d.left_bottom()], stroke);
        }
        if cell.rejected {
            painter.circle_stroke(
                r.center(),
                r.width().min(r.height()) * 0.25,
                egui::Stroke::new(1.5, egui::Color32::WHITE),
            );
        }
    }
}

/// The axes' labels: the ends and the middle of each range, and the parameters' names.
fn axes_ui(
    painter: &egui::Painter,
    grid: &Grid,
    rect: egui::Rect,
    spec: &SweepSpec,
    dt: f64,
    text: egui::Color32,
) {
    let font = egui::FontId::proportional(11.0);
    let short = |v: f64| significant(v, 3);
    let (columns, rows, cell) = (grid.columns, grid.rows, grid.cell);
    for (i, anchor) in [
        (0, egui::Align2::LEFT_TOP),
        (columns / 2, egui::Align2::CENTER_TOP),
        (columns - 1, egui::Align2::RIGHT_TOP),
    ] {
        let x = grid.rect.min.x + (i as f32 + 0.5) * cell.x;
        painter.text(
            egui::pos2(x, grid.rect.max.y + 2.0),
            anchor,
            short(spec.x.value(i, dt)),
            font.clone(),
            text,
        );
    }
    painter.text(
        egui::pos2(grid.rect.center().x, grid.rect.max.y + AXIS_LABELS),
        egui::Align2::CENTER_TOP,
        parameter_label(&spec.x.parameter.path),
        font.clone(),
        text,
    );
    for (j, anchor) in [
        (0, egui::Align2::RIGHT_BOTTOM),
        (rows / 2, egui::Align2::RIGHT_CENTER),
        (rows - 1, egui::Align2::RIGHT_TOP),
    ] {
        let y = grid.rect.max.y - (j as f32 + 0.5) * cell.y;
        painter.text(
            egui::pos2(grid.rect.min.x - 3.0, y),
            anchor,
            short(spec.y.value(j, dt)),
            font.clone(),
            text,
        );
    }
    let y_name = painter.layout_no_wrap(parameter_label(&spec.y.parameter.path), font, text);
    painter.add(
        egui::epaint::TextShape::new(
            egui::pos2(rect.min.x, grid.rect.center().y + y_name.size().x / 2.0),
            y_name,
            text,
        )
        .with_angle(-std::f32::consts::FRAC_PI_2),
    );
}

/// The hovered cell: its two values, the metric, the peak torque, or why there is none.
fn readout_ui(ui: &mut egui::Ui, map: &SweepMap, base: &Config, index: usize) {
    let spec = &map.spec;
    let short = |v: f64| significant(v, 3);
    let (x, y) = spec.values(base, index);
    ui.label(format!(
        "{} = {}\n{} = {}",
        spec.x.parameter.path,
        short(x),
        spec.y.parameter.path,
        short(y)
    ));
    let Some(cell) = map.cells[index].as_ref() else {
        ui.weak(tr!("workbench-map-not-computed"));
        return;
    };
    let outcome = match &cell.outcome {
        CellOutcome::Measured(v) => {
            format!("{} = {}", metric_with_unit(spec.metric), value_text(*v))
        }
        CellOutcome::Unmeasured => tr!(
            "workbench-map-unmeasured",
            controller = spec.controller.name()
        ),
        CellOutcome::Diverged(d) => tr!(
            "workbench-map-diverged",
            time = format!("{:.3}", d.time),
            reason = crate::app::lang::messages::reason(d)
        ),
        CellOutcome::Invalid(message) => {
            tr!("workbench-map-invalid", message = message.as_str())
        }
    };
    ui.label(outcome);
    if let Some(metrics) = &cell.metrics {
        let peak = metrics.peak_abs_tau.iter().copied().fold(0.0, f64::max);
        ui.weak(tr!("workbench-map-peak-tau", peak = format!("{peak:.1}")));
    }
    if cell.rejected {
        ui.colored_label(ui.visuals().warn_fg_color, tr!("workbench-map-rejected"));
    }
    ui.weak(tr!("workbench-map-click"));
}

fn colour_bar_ui(
    painter: &egui::Painter,
    grid: egui::Rect,
    scale: Option<ColourScale>,
    metric: &Metric,
    text: egui::Color32,
) {
    let font = egui::FontId::proportional(11.0);
    let bar = egui::Rect::from_min_max(
        egui::pos2(grid.max.x + 8.0, grid.min.y),
        egui::pos2(grid.max.x + 8.0 + COLOUR_BAR_WIDTH, grid.max.y),
    );
    // The metric names the map, above it.
    painter.text(
        egui::pos2(grid.center().x, grid.min.y - 3.0),
        egui::Align2::CENTER_BOTTOM,
        metric_with_unit(metric),
        font.clone(),
        text,
    );
    let Some(scale) = scale else {
        return;
    };
    let steps = 40;
    for k in 0..steps {
        let (t0, t1) = (k as f32 / steps as f32, (k + 1) as f32 / steps as f32);
        let [r, g, b] = colour(f64::from(t0));
        painter.rect_filled(
            egui::Rect::from_min_max(
                egui::pos2(bar.min.x, bar.max.y - t1 * bar.height()),
                egui::pos2(bar.max.x, bar.max.y - t0 * bar.height()),
            ),
            0.0,
            egui::Color32::from_rgb(r, g, b),
        );
    }
    for (t, anchor) in [
        (0.0, egui::Align2::LEFT_BOTTOM),
        (0.5, egui::Align2::LEFT_CENTER),
        (1.0, egui::Align2::LEFT_TOP),
    ] {
        painter.text(
            egui::pos2(bar.max.x + 3.0, bar.max.y - t * bar.height()),
            anchor,
            value_text(scale.value(f64::from(t))),
            font.clone(),
            text,
        );
    }
    if scale.log {
        painter.text(
            egui::pos2(bar.max.x + 3.0, bar.max.y + 2.0),
            egui::Align2::LEFT_TOP,
            tr!("workbench-log"),
            font,
            text,
        );
    }
}
