//! Figures written to files, drawn with plotters: the sweep map as a PNG, and the paper's figure
//! set of a scenario as SVG and PNG. Text is set in the app's own font, so a figure looks the
//! same on every machine and needs no system fonts.

use anyhow::{Result, anyhow};
use fuzzyarm::config::Config;
use fuzzyarm::plots::{Line as PlotLine, PLOTS, Plot, Role, Scale};
use fuzzyarm::sim::{RunOutput, Signal};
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

/// Points per line in a figure at most: the recorded samples are reduced to the smallest and
/// largest value of each of half as many time buckets, so a chattering torque keeps its extent.
const LINE_POINTS: usize = 2400;
/// A time-series figure's size, pixels (and SVG units).
const FIGURE_SIZE: (u32, u32) = (1100, 720);

/// One line of a panel.
pub struct Line {
    /// Its legend entry; None: not listed.
    pub label: Option<String>,
    pub colour: [u8; 3],
    pub dashed: bool,
    pub points: Vec<(f64, f64)>,
}

/// One plot of a figure, sharing the time axis with the others.
pub struct Panel {
    pub y_label: String,
    pub log_y: bool,
    pub lines: Vec<Line>,
}

/// A figure of panels stacked over a common time axis.
pub struct Figure {
    /// File name without extension.
    pub name: &'static str,
    pub title: String,
    pub x_label: String,
    pub panels: Vec<Panel>,
}

/// The smallest and largest sample of each bucket of a series, in time order.
pub fn reduced(times: &[f64], values: &[f64]) -> Vec<(f64, f64)> {
    let n = times.len().min(values.len());
    let buckets = LINE_POINTS / 2;
    if n <= LINE_POINTS {
        return (0..n).map(|i| (times[i], values[i])).collect();
    }
    let mut points = Vec::with_capacity(LINE_POINTS);
    for b in 0..buckets {
        let (from, to) = (
            b * n / buckets,
            ((b + 1) * n / buckets).max(b * n / buckets + 1),
        );
        let range = from..to.min(n);
        let finite = range.clone().filter(|&i| values[i].is_finite());
        let low = finite
            .clone()
            .min_by(|&i, &j| values[i].total_cmp(&values[j]));
        let high = finite.max_by(|&i, &j| values[i].total_cmp(&values[j]));
        if let (Some(low), Some(high)) = (low, high) {
            let (first, second) = if low <= high {
                (low, high)
            } else {
                (high, low)
            };
            points.push((times[first], values[first]));
            if second != first {
                points.push((times[second], values[second]));
            }
        }
    }
    points
}

/// The range a panel's values span, a little wider; for a log axis, over the positive ones.
fn value_range(panel: &Panel) -> (f64, f64) {
    let values = panel
        .lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .filter(|v| v.is_finite() && (!panel.log_y || *v > 0.0));
    let (low, high) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if low > high {
        return if panel.log_y {
            (1e-3, 1.0)
        } else {
            (-1.0, 1.0)
        };
    }
    if panel.log_y {
        (low / 1.5, high * 1.5)
    } else {
        let pad = ((high - low) * 0.05)
            .max(high.abs().max(low.abs()) * 1e-3)
            .max(1e-12);
        (low - pad, high + pad)
    }
}

/// An axis tick: three significant digits, and 0 for a rounding of zero (not "-0.0").
fn tick_label(value: f64) -> String {
    if value.abs() < 1e-12 {
        "0".into()
    } else {
        fuzzyarm::format::significant(value, 3)
    }
}

/// Draws `figure` on any plotters backend.
fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    figure: &Figure,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(44);
    top.draw(&Text::new(
        figure.title.clone(),
        (16, 12),
        (FAMILY, 22).into_font().color(&BLACK),
    ))?;
    let t_end = figure
        .panels
        .iter()
        .flat_map(|p| p.lines.iter().flat_map(|l| l.points.last().map(|p| p.0)))
        .fold(0.0, f64::max)
        .max(1e-6);
    let areas = body.split_evenly((figure.panels.len().max(1), 1));
    for (index, (area, panel)) in areas.iter().zip(&figure.panels).enumerate() {
        let last = index + 1 == figure.panels.len();
        let (low, high) = value_range(panel);
        let mut builder = ChartBuilder::on(area);
        builder
            .margin_left(12)
            .margin_right(24)
            .margin_top(6)
            .x_label_area_size(if last { 48 } else { 22 })
            .y_label_area_size(96);
        macro_rules! finish {
            ($chart:expr) => {{
                let mut chart = $chart;
                let mut mesh = chart.configure_mesh();
                mesh.y_desc(panel.y_label.as_str())
                    .y_label_formatter(&|v| tick_label(*v))
                    .label_style((FAMILY, 14))
                    .axis_desc_style((FAMILY, 16))
                    .light_line_style(RGBColor(236, 236, 236))
                    .bold_line_style(RGBColor(215, 215, 215));
                if last {
                    mesh.x_desc(figure.x_label.as_str());
                }
                mesh.draw()?;
                for line in &panel.lines {
                    let colour = rgb(line.colour);
                    let style = colour.stroke_width(if line.dashed { 1 } else { 2 });
                    let points = line
                        .points
                        .iter()
                        .copied()
                        .filter(|p| p.1.is_finite() && (!panel.log_y || p.1 > 0.0));
                    let series = if line.dashed {
                        chart.draw_series(DashedLineSeries::new(points, 8, 5, style))?
                    } else {
                        chart.draw_series(LineSeries::new(points, style))?
                    };
                    if let Some(label) = &line.label {
                        let dashed = line.dashed;
                        series.label(label.clone()).legend(move |(x, y)| {
                            // A dashed line's key is two dashes.
                            let ends = if dashed {
                                [(0, 8), (13, 22)]
                            } else {
                                [(0, 22), (0, 22)]
                            };
                            EmptyElement::at((x, y))
                                + PathElement::new(
                                    vec![(ends[0].0, 0), (ends[0].1, 0)],
                                    colour.stroke_width(3),
                                )
                                + PathElement::new(
                                    vec![(ends[1].0, 0), (ends[1].1, 0)],
                                    colour.stroke_width(3),
                                )
                        });
                    }
                }
                if panel.lines.iter().any(|l| l.label.is_some()) {
                    chart
                        .configure_series_labels()
                        .position(SeriesLabelPosition::UpperRight)
                        .label_font((FAMILY, 14))
                        .background_style(WHITE.mix(0.85))
                        .border_style(RGBColor(190, 190, 190))
                        .draw()?;
                }
            }};
        }
        if panel.log_y {
            finish!(builder.build_cartesian_2d(0.0..t_end, (low..high).log_scale())?);
        } else {
            finish!(builder.build_cartesian_2d(0.0..t_end, low..high)?);
        }
    }
    root.present()
}

/// Writes `figure` as `DIR/NAME.svg` and `DIR/NAME.png`; returns the two paths.
pub fn write_figure(dir: &Path, figure: &Figure) -> Result<[std::path::PathBuf; 2]> {
    register_font()?;
    let svg = dir.join(format!("{}.svg", figure.name));
    let png = dir.join(format!("{}.png", figure.name));
    let failed = |path: &Path, e: String| anyhow!("drawing {}: {e}", path.display());
    draw_figure(
        &SVGBackend::new(&svg, FIGURE_SIZE).into_drawing_area(),
        figure,
    )
    .map_err(|e| failed(&svg, e.to_string()))?;
    draw_figure(
        &BitMapBackend::new(&png, FIGURE_SIZE).into_drawing_area(),
        figure,
    )
    .map_err(|e| failed(&png, e.to_string()))?;
    Ok([svg, png])
}

/// `figure` as an SVG document in a string (for a self-contained report).
pub fn figure_svg(figure: &Figure) -> Result<String> {
    register_font()?;
    let mut text = String::new();
    draw_figure(
        &SVGBackend::with_string(&mut text, FIGURE_SIZE).into_drawing_area(),
        figure,
    )
    .map_err(|e| anyhow!("drawing {}: {e}", figure.name))?;
    Ok(text)
}

/// The figure set of one scenario's runs: one figure per plot of [`PLOTS`], with one panel per
/// joint for a plot of joint signals (the app overlays the joints in one plot), over the same
/// signals, in the app's colours. A figure with nothing to show is left out.
pub fn paper_figures(config: &Config, runs: &[RunOutput]) -> Vec<Figure> {
    let scenario = config.shown_name();
    PLOTS
        .iter()
        .filter_map(|plot| plot_figure(plot, config, scenario, runs))
        .collect()
}

fn plot_figure(
    plot: &'static Plot,
    config: &Config,
    scenario: &str,
    runs: &[RunOutput],
) -> Option<Figure> {
    let joints = config.dof();
    let drawn: Vec<&RunOutput> = runs
        .iter()
        .filter(|r| plot.runs.include(r.kind, &config.control))
        .collect();
    drawn.first()?;
    let panels = if plot.per_joint() { joints } else { 1 };
    let figure = Figure {
        name: plot.figure,
        title: format!("{}, {scenario}", plot.title),
        x_label: "time t, s".into(),
        panels: (0..panels)
            .map(|joint| Panel {
                y_label: if plot.per_joint() {
                    format!("joint {}: {}, {}", joint + 1, plot.symbol, plot.unit)
                } else {
                    format!("{}, {}", plot.symbol, plot.unit)
                },
                log_y: plot.scale == Scale::Log,
                lines: plot
                    .lines
                    .iter()
                    .flat_map(|line| panel_lines(line, joint, &drawn))
                    .collect(),
            })
            .collect(),
    };
    // A script that names no signals leaves its plot without lines.
    (!figure.panels.iter().all(|panel| panel.lines.is_empty())).then_some(figure)
}

/// One plot line's lines in the panel of `joint`: one per run, but the truth once (from the
/// first run) in black; the legend lists them in the first panel.
fn panel_lines(line: &PlotLine, joint: usize, runs: &[&RunOutput]) -> Vec<Line> {
    let series = |run: &RunOutput| {
        let times: Vec<f64> = run.recorder.values(Signal::Time).collect();
        let values: Vec<f64> = run.recorder.values(line.series.signal(joint)).collect();
        reduced(&times, &values)
    };
    let legend = |run: &RunOutput| match &run.divergence {
        Some(d) => format!("{} (diverged at {:.3} s)", run.kind.label(), d.time),
        None => run.kind.label().to_string(),
    };
    let first = joint == 0;
    match line.role {
        Role::Truth => runs
            .first()
            .map(|run| Line {
                label: first.then(|| format!("true {}", line.name)),
                colour: [30, 30, 30],
                dashed: true,
                points: series(run),
            })
            .into_iter()
            .collect(),
        Role::Main | Role::Bound => runs
            .iter()
            .filter_map(|run| {
                let who = if line.role == Role::Bound {
                    run.kind.label().to_string()
                } else {
                    legend(run)
                };
                let name = line.name_in(&run.recorder)?;
                Some(Line {
                    label: first.then(|| {
                        if name.is_empty() {
                            who
                        } else {
                            format!("{name}, {who}")
                        }
                    }),
                    colour: run.kind.rgb(),
                    // A script's second and fourth signals dashed, told apart from the others.
                    dashed: line.role == Role::Bound
                        || line.script_slot().is_some_and(|k| k % 2 == 1),
                    points: series(run),
                })
            })
            .collect(),
    }
}
