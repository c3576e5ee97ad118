//! Figures written to files, drawn with plotters: the sweep map as a PNG. Text is set in the
//! app's own font, so a figure looks the same on every machine and needs no system fonts.

use anyhow::{Result, anyhow};
use fuzzyarm_tune::sweep::{ColourScale, colour};
use plotters::coord::ranged1d::SegmentValue;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;

/// The figure's font family, registered once from egui's default font.
const FAMILY: &str = "sans-serif";
/// The size of a sweep map's PNG, pixels.
const MAP_SIZE: (u32, u32) = (960, 760);
/// Axis ticks on a map, at most (the rest of the cells go unlabelled).
const MAP_TICKS: usize = 10;

/// A cell of a map as a figure draws it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HeatCell {
    Value(f64),
    Diverged,
    /// Not measured, or no valid configuration.
    Missing,
}

/// A heat map over two axes of labelled values.
pub struct HeatMap<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub x_ticks: &'a [String],
    pub y_ticks: &'a [String],
    /// Row-major, rows from the first y value; with the predictor's rejection.
    pub cells: &'a [(HeatCell, bool)],
    pub colour_label: &'a str,
}

fn register_font() -> Result<()> {
    plotters::style::register_font(
        FAMILY,
        FontStyle::Normal,
        epaint_default_fonts::UBUNTU_LIGHT,
    )
    .map_err(|_| anyhow!("the figure font could not be read"))
}

fn rgb([r, g, b]: [u8; 3]) -> RGBColor {
    RGBColor(r, g, b)
}

/// A tick's text: every k-th cell's value, so at most [`MAP_TICKS`] are shown.
fn tick(ticks: &[String], value: &SegmentValue<i32>) -> String {
    let every = ticks.len().div_ceil(MAP_TICKS).max(1);
    match value {
        SegmentValue::CenterOf(i) if *i >= 0 && (*i as usize).is_multiple_of(every) => {
            ticks.get(*i as usize).cloned().unwrap_or_default()
        }
        _ => String::new(),
    }
}

/// Writes `map` as a PNG with its colour bar and a key to the marks.
pub fn heat_map_png(path: &Path, map: &HeatMap<'_>) -> Result<()> {
    register_font()?;
    let (columns, rows) = (map.x_ticks.len(), map.y_ticks.len());
    if columns * rows != map.cells.len() || columns == 0 {
        return Err(anyhow!(
            "a map of {columns} x {rows} cells was given {} values",
            map.cells.len()
        ));
    }
    let scale = ColourScale::over(map.cells.iter().filter_map(|(cell, _)| match cell {
        HeatCell::Value(v) => Some(*v),
        _ => None,
    }));
    let root = BitMapBackend::new(path, MAP_SIZE).into_drawing_area();
    let draw = |e: DrawingAreaErrorKind<_>| anyhow!("drawing {}: {e}", path.display());
    root.fill(&WHITE).map_err(draw)?;
    let (body, key) = root.split_vertically(MAP_SIZE.1 - 40);
    let (plot, bar) = body.split_horizontally(MAP_SIZE.0 - 170);
    let mut chart = ChartBuilder::on(&plot)
        .caption(map.title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(56)
        .y_label_area_size(96)
        .build_cartesian_2d(
            // An integer range holds its end: n cells are 0..n-1.
            (0..columns as i32 - 1).into_segmented(),
            (0..rows as i32 - 1).into_segmented(),
        )
        .map_err(draw)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(columns)
        .y_labels(rows)
        .x_label_formatter(&|v| tick(map.x_ticks, v))
        .y_label_formatter(&|v| tick(map.y_ticks, v))
        .x_desc(map.x_label)
        .y_desc(map.y_label)
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 17))
        .draw()
        .map_err(draw)?;
    let corner =
        |i: usize, j: usize| (SegmentValue::Exact(i as i32), SegmentValue::Exact(j as i32));
    let centre = |i: usize, j: usize| {
        (
            SegmentValue::CenterOf(i as i32),
            SegmentValue::CenterOf(j as i32),
        )
    };
    for (index, &(cell, rejected)) in map.cells.iter().enumerate() {
        let (i, j) = (index % columns, index / columns);
        let fill = match (cell, scale) {
            (HeatCell::Value(v), Some(scale)) => rgb(colour(scale.position(v))),
            (HeatCell::Diverged, _) => RGBColor(150, 150, 150),
            _ => RGBColor(235, 235, 235),
        };
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [corner(i, j), corner(i + 1, j + 1)],
                fill.filled(),
            )))
            .map_err(draw)?;
        if cell == HeatCell::Diverged {
            chart
                .draw_series(std::iter::once(Text::new(
                    "x",
                    centre(i, j),
                    (FAMILY, 16).into_font().color(&BLACK).pos(text_centre()),
                )))
                .map_err(draw)?;
        }
        if rejected {
            chart
                .draw_series(std::iter::once(Circle::new(
                    centre(i, j),
                    5,
                    WHITE.stroke_width(2),
                )))
                .map_err(draw)?;
        }
    }
    colour_bar(&bar, scale, map.colour_label).map_err(draw)?;
    key.draw(&Text::new(
        "x: the run diverged    o: the step-size predictor rejects the setting    light grey: not measured",
        (90, 10),
        (FAMILY, 15).into_font().color(&BLACK),
    ))
    .map_err(draw)?;
    root.present().map_err(draw)?;
    Ok(())
}

fn text_centre() -> plotters::style::text_anchor::Pos {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    Pos::new(HPos::Center, VPos::Center)
}

/// A vertical colour bar with five labelled values (on the map's scale).
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    scale: Option<ColourScale>,
    label: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (_, height) = area.dim_in_pixel();
    let (top, bottom) = (50i32, height as i32 - 70);
    let (left, right) = (20i32, 44i32);
    area.draw(&Text::new(
        label.to_string(),
        (8, 18),
        (FAMILY, 15).into_font().color(&BLACK),
    ))?;
    let Some(scale) = scale else {
        return area.draw(&Text::new(
            "nothing measured",
            (left, top),
            (FAMILY, 14).into_font().color(&BLACK),
        ));
    };
    let steps = 120;
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let y0 = bottom - ((bottom - top) as f64 * t0) as i32;
        let y1 = bottom - ((bottom - top) as f64 * (k + 1) as f64 / steps as f64) as i32;
        area.draw(&Rectangle::new(
            [(left, y1), (right, y0)],
            rgb(colour(t0)).filled(),
        ))?;
    }
    for k in 0..=4 {
        let t = k as f64 / 4.0;
        let y = bottom - ((bottom - top) as f64 * t) as i32;
        area.draw(&PathElement::new(vec![(right, y), (right + 5, y)], BLACK))?;
        area.draw(&Text::new(
            format!("{:.3e}", scale.value(t)),
            (right + 8, y - 7),
            (FAMILY, 14).into_font().color(&BLACK),
        ))?;
    }
    let scale_name = if scale.log { "log scale" } else { "linear" };
    area.draw(&Text::new(
        scale_name,
        (left, bottom + 14),
        (FAMILY, 13).into_font().color(&BLACK),
    ))?;
    Ok(())
}
