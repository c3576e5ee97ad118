//! Decimating a long recorded series to a plot's width: min and max per pixel column (so the
//! full history of every controller at 1 kHz stays cheap to draw), then Douglas-Peucker
//! simplification to the points that change the drawn line by more than
//! [`SIMPLIFY_TOLERANCE_PIXELS`]: a smooth curve needs a few dozen, and every point costs two
//! triangles, which a software renderer pays per frame.

use crate::sim::{Recorder, Signal};

/// Min/max decimation of `(x, y)` samples (x increasing) over `[x0, x1]` into at most two points
/// per pixel column, appended to `out`: the column's minimum and maximum, both at the column's
/// first sample time (within one pixel, where exactly does not show), the one nearer the
/// column's first value first so the line continues from the previous column. Non-finite
/// values are skipped. This is the sample-by-sample reference of [`Columns::decimate`].
#[cfg(test)]
pub fn decimate(
    samples: impl Iterator<Item = (f64, f64)>,
    x0: f64,
    x1: f64,
    columns: usize,
    out: &mut Vec<[f64; 2]>,
) {
    let scale = columns.max(1) as f64 / (x1 - x0).max(f64::MIN_POSITIVE);
    // (column, time of its first sample, first value, min, max)
    let mut current: Option<(usize, f64, f64, f64, f64)> = None;
    for (x, y) in samples {
        if x < x0 || x > x1 {
            continue;
        }
        let column = ((x - x0) * scale) as usize;
        match &mut current {
            Some((c, _, _, low, high)) if *c == column => {
                if y.is_finite() {
                    *low = low.min(y);
                    *high = high.max(y);
                }
            }
            _ => {
                if let Some(column) = current.take() {
                    emit(column.1, column.2, column.3, column.4, out);
                }
                let start = if y.is_finite() { y } else { f64::NAN };
                current = Some((
                    column,
                    x,
                    start,
                    start.min(f64::INFINITY),
                    start.max(f64::NEG_INFINITY),
                ));
            }
        }
    }
    if let Some(column) = current {
        emit(column.1, column.2, column.3, column.4, out);
    }
}

/// How far a simplified line may stray from the decimated one, physical pixels: under half of
/// the one-pixel line, so the two look the same.
pub const SIMPLIFY_TOLERANCE_PIXELS: f64 = 0.4;

/// Douglas-Peucker simplification, its scratch space reused from line to line.
#[derive(Default)]
pub struct Simplifier {
    stack: Vec<(usize, usize)>,
    keep: Vec<bool>,
}

impl Simplifier {
    /// Simplifies `points` into `out` (cleared first): keeps the first and the last point,
    /// and drops only points within `tolerance` of the kept polyline, distances measured with
    /// x scaled by `x_scale` and y by `y_scale` (data units to pixels).
    pub fn simplify(
        &mut self,
        points: &[[f64; 2]],
        (x_scale, y_scale): (f64, f64),
        tolerance: f64,
        out: &mut Vec<[f64; 2]>,
    ) {
        out.clear();
        let n = points.len();
        if n <= 2 || !(x_scale.is_finite() && y_scale.is_finite() && tolerance > 0.0) {
            out.extend_from_slice(points);
            return;
        }
        let pixel = |p: [f64; 2]| (p[0] * x_scale, p[1] * y_scale);
        let (stack, keep) = (&mut self.stack, &mut self.keep);
        keep.clear();
        keep.resize(n, false);
        keep[0] = true;
        keep[n - 1] = true;
        stack.clear();
        stack.push((0, n - 1));
        while let Some((first, last)) = stack.pop() {
            let (ax, ay) = pixel(points[first]);
            let (bx, by) = pixel(points[last]);
            let (dx, dy) = (bx - ax, by - ay);
            let length_squared = dx * dx + dy * dy;
            // Squared distances: no square root per point.
            let (mut worst, mut worst_squared) = (0, tolerance * tolerance);
            for (i, &point) in points.iter().enumerate().take(last).skip(first + 1) {
                let (px, py) = pixel(point);
                // Distance to the segment (not the infinite line): a spike back past an end
                // point must stay.
                let along = if length_squared > 0.0 {
                    (((px - ax) * dx + (py - ay) * dy) / length_squared).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (ex, ey) = (px - ax - along * dx, py - ay - along * dy);
                let squared = ex * ex + ey * ey;
                // Not-a-number coordinates (none reach here from the decimation) are kept.
                if squared.is_nan() || squared > worst_squared {
                    worst = i;
                    worst_squared = if squared.is_nan() {
                        f64::INFINITY
                    } else {
                        squared
                    };
                }
            }
            if worst != 0 {
                keep[worst] = true;
                stack.push((first, worst));
                stack.push((worst, last));
            }
        }
        out.extend(
            points
                .iter()
                .zip(keep.iter())
                .filter(|(_, keep)| **keep)
                .map(|(point, _)| *point),
        );
    }
}

/// One column's two points (or one, or none if it held no finite value).
#[inline]
fn emit(t: f64, first: f64, low: f64, high: f64, out: &mut Vec<[f64; 2]>) {
    if low > high {
        return;
    }
    let start = if first.is_finite() { first } else { low };
    let (a, b) = if start - low <= high - start {
        (low, high)
    } else {
        (high, low)
    };
    out.push([t, a]);
    if b != a {
        out.push([t, b]);
    }
}

/// Where each pixel column starts in a run's visible samples: computed once per run and frame
/// from the time series, shared by all of that run's plotted signals.
pub struct Columns {
    /// Index of the first visible sample.
    pub from: usize,
    /// Times of the visible samples.
    pub times: Vec<f64>,
    /// Start of each non-empty column in `times`, with `times.len()` at the end.
    pub starts: Vec<usize>,
}

impl Columns {
    pub fn new(recorder: &Recorder, x0: f64, x1: f64, columns: usize) -> Self {
        let from = recorder.first_at_or_after(x0);
        let times: Vec<f64> = recorder
            .values_from(Signal::Time, from)
            .take_while(|&t| t <= x1)
            .collect();
        let scale = columns.max(1) as f64 / (x1 - x0).max(f64::MIN_POSITIVE);
        let mut starts = Vec::with_capacity(columns + 1);
        let mut previous = usize::MAX;
        for (i, &t) in times.iter().enumerate() {
            let column = ((t - x0) * scale) as usize;
            if column != previous {
                starts.push(i);
                previous = column;
            }
        }
        starts.push(times.len());
        Self {
            from,
            times,
            starts,
        }
    }

    /// Min/max decimation of `values` (aligned with `times`), as [`decimate`] does it but a
    /// column at a time: the min and max folds vectorise (`f64::min` skips NaN).
    pub fn decimate(&self, values: &[f64], out: &mut Vec<[f64; 2]>) {
        for bounds in self.starts.windows(2) {
            let column = &values[bounds[0]..bounds[1]];
            // Non-finite values (log10 of 0, NaN) are skipped as the reference does: as NaN,
            // which `f64::min` and `f64::max` ignore.
            let finite = |v: &f64| if v.is_finite() { *v } else { f64::NAN };
            let low = column.iter().map(finite).fold(f64::INFINITY, f64::min);
            let high = column.iter().map(finite).fold(f64::NEG_INFINITY, f64::max);
            let low = if low.is_finite() { low } else { f64::INFINITY };
            let high = if high.is_finite() {
                high
            } else {
                f64::NEG_INFINITY
            };
            emit(self.times[bounds[0]], column[0], low, high, out);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::JointSignal;

    #[test]
    fn decimation_keeps_extremes_and_bounds_the_point_count() {
        // 10 000 samples of a fast oscillation into 100 columns.
        let samples: Vec<(f64, f64)> = (0..10_000)
            .map(|i| {
                let x = i as f64 * 1e-3;
                (x, (x * 300.0).sin() + if i == 5_000 { 10.0 } else { 0.0 })
            })
            .collect();
        let mut out = Vec::new();
        decimate(samples.iter().copied(), 0.0, 10.0, 100, &mut out);
        assert!(out.len() <= 202, "{} points", out.len());
        let max = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!((max - 10.0).abs() < 1.0 + 1e-9, "the spike survives: {max}");
        assert!(
            out.windows(2).all(|w| w[0][0] <= w[1][0]),
            "time order kept"
        );
    }

    #[test]
    fn column_decimation_matches_the_sample_by_sample_one() {
        let mut recorder = crate::sim::Recorder::new(1, 5000);
        let mut sample = crate::sim::Sample::at(0.0);
        for i in 0..6000 {
            sample.t = i as f64 * 1e-3;
            sample[JointSignal::Error][0] = match i {
                // Non-finite values inside a column are skipped by both.
                3000 => f64::NEG_INFINITY,
                3001 => f64::NAN,
                _ => (sample.t * 37.0).sin() * (1.0 + sample.t),
            };
            recorder.push(&sample);
        }
        let (x0, x1, width) = (2.3, 5.7, 333);
        let mut expected = Vec::new();
        decimate(
            recorder
                .values(Signal::Time)
                .zip(recorder.values(Signal::Joint(JointSignal::Error, 0))),
            x0,
            x1,
            width,
            &mut expected,
        );
        let columns = Columns::new(&recorder, x0, x1, width);
        let values: Vec<f64> = recorder
            .values_from(Signal::Joint(JointSignal::Error, 0), columns.from)
            .take(columns.times.len())
            .collect();
        let mut got = Vec::new();
        columns.decimate(&values, &mut got);
        assert_eq!(got, expected);
        assert!(got.len() <= 2 * width + 2);
    }

    #[test]
    fn decimation_skips_samples_outside_the_range_and_non_finite_ones() {
        let mut out = Vec::new();
        decimate(
            [(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (5.0, 4.0)].into_iter(),
            0.5,
            3.0,
            10,
            &mut out,
        );
        assert_eq!(out, vec![[2.0, 3.0]]);
    }
    /// Distance in pixels from `point` to the polyline `line`.
    fn distance_to(line: &[[f64; 2]], point: [f64; 2], (sx, sy): (f64, f64)) -> f64 {
        line.windows(2)
            .map(|w| {
                let (ax, ay, bx, by) = (w[0][0] * sx, w[0][1] * sy, w[1][0] * sx, w[1][1] * sy);
                let (px, py) = (point[0] * sx, point[1] * sy);
                let (dx, dy) = (bx - ax, by - ay);
                let l2 = dx * dx + dy * dy;
                let u = if l2 > 0.0 {
                    (((px - ax) * dx + (py - ay) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (px - ax - u * dx).hypot(py - ay - u * dy)
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn simplification_stays_within_its_tolerance_and_drops_most_of_a_smooth_curve() {
        // 800 columns over 4 s, y at 50 pixels per unit: a sine of 100 pixels' amplitude and
        // an 800-pixel period. Its curvature is at most A (2 pi / P)^2 = 6.2e-3 per pixel, and a
        // chord of length L strays k L^2 / 8 from the arc, so segments of 22 pixels fit the
        // 0.4-pixel tolerance: about 36 for the curve. Douglas-Peucker is not optimal; allow 80.
        let scales = (200.0, 50.0);
        let smooth: Vec<[f64; 2]> = (0..800)
            .map(|i| {
                let x = i as f64 / 200.0;
                [x, 2.0 * (std::f64::consts::TAU * x / 4.0).sin()]
            })
            .collect();
        let mut simplifier = Simplifier::default();
        let mut out = Vec::new();
        simplifier.simplify(&smooth, scales, SIMPLIFY_TOLERANCE_PIXELS, &mut out);
        assert!(out.len() <= 80, "{} points kept of 800", out.len());
        // A chattering signal with a spike, in min/max pairs at the same x as the decimation
        // makes them: most points stay, and none is lost beyond the tolerance.
        let mut rough = Vec::new();
        for i in 0..800 {
            let x = i as f64 / 200.0;
            let base = (x * 3.0).sin() + if i == 400 { 8.0 } else { 0.0 };
            rough.push([x, base - 0.3 * ((i * 7919) % 13) as f64 / 13.0]);
            rough.push([x, base + 0.3]);
        }
        for line in [&smooth, &rough] {
            simplifier.simplify(line, scales, SIMPLIFY_TOLERANCE_PIXELS, &mut out);
            assert_eq!(out.first(), line.first());
            assert_eq!(out.last(), line.last());
            for &point in line.iter() {
                let distance = distance_to(&out, point, scales);
                assert!(
                    distance <= SIMPLIFY_TOLERANCE_PIXELS + 1e-9,
                    "{point:?} is {distance} pixels from the simplified line"
                );
            }
        }
        let spike = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!(spike > 8.0, "the spike survives: {spike}");
        // Without a scale yet (a plot's first frame) nothing is dropped.
        simplifier.simplify(
            &rough,
            (200.0, f64::NAN),
            SIMPLIFY_TOLERANCE_PIXELS,
            &mut out,
        );
        assert_eq!(out, rough);
    }
}
