//! A zero-phase smoothing and derivative of a sampled signal: at each sample, a least-squares
//! quadratic over the samples within `half_window` seconds on either side (Savitzky–Golay's
//! filter, fitted at the recorded times, which jitter). The window is centred, so nothing is
//! delayed: a delayed q'' would pair with another instant's torque in the residual.
//!
//! For a sine of angular frequency w (h the half window) the quadratic keeps
//! `1 - (w h)^4 / 280` of its value, `1 - (w h)^2 / 10` of its first derivative and
//! `1 - (w h)^2 / 14` of its second: at h = 20 ms a 2 Hz motion loses 0.6% of its velocity and
//! 0.45% of its acceleration from its position (0.6% as the derivative of a logged velocity). Near the log's ends
//! the window is cut, and the fit uses what is there.

use nalgebra::{Matrix3, Vector3};

/// A signal's value, first and second derivative at each sample, from the local quadratic.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Smoothed {
    pub value: Vec<f64>,
    pub first: Vec<f64>,
    pub second: Vec<f64>,
}

/// [`Smoothed`] of `x` sampled at the increasing times `t`, over `half_window` seconds either
/// side: as many samples on each side as the median step puts in it (at least 2), so the
/// window stays centred when the times jitter, and is shifted inward at the log's ends.
pub fn smooth(t: &[f64], x: &[f64], half_window: f64) -> Smoothed {
    let n = t.len().min(x.len());
    smooth_over(t, x, window_side(&t[..n], half_window), half_window)
}

/// [`smooth`] over `side` samples each side ([`window_side`], found once for every signal of
/// a log), the times scaled by `scale` seconds in the fit.
pub(crate) fn smooth_over(t: &[f64], x: &[f64], side: usize, scale: f64) -> Smoothed {
    let n = t.len().min(x.len());
    let mut out = Smoothed {
        value: vec![0.0; n],
        first: vec![0.0; n],
        second: vec![0.0; n],
    };
    let width = (2 * side + 1).min(n);
    for i in 0..n {
        let from = i.saturating_sub(side).min(n - width);
        let to = from + width;
        let [a, b, c] = quadratic(&t[from..to], &x[from..to], t[i], scale);
        out.value[i] = a;
        out.first[i] = b;
        out.second[i] = 2.0 * c;
    }
    out
}

/// The samples [`smooth`] takes on each side of a sample: `half_window` over the median step,
/// rounded, at least 2 and at most the samples there are.
pub fn window_side(t: &[f64], half_window: f64) -> usize {
    let step = super::data::median_step(t);
    let side = (half_window / step).round();
    if side.is_finite() {
        (side.min(t.len() as f64) as usize).max(2)
    } else {
        2
    }
}

/// `[a, b, c]` of the least-squares `x ≈ a + b u + c u^2`, `u = t - centre`. The times are
/// scaled by `scale` so the normal equations stay well conditioned.
fn quadratic(t: &[f64], x: &[f64], centre: f64, scale: f64) -> [f64; 3] {
    let mut normal = Matrix3::zeros();
    let mut right = Vector3::zeros();
    for (&time, &value) in t.iter().zip(x) {
        let u = (time - centre) / scale;
        let powers = Vector3::new(1.0, u, u * u);
        right += powers * value;
        normal += powers * powers.transpose();
    }
    match normal.cholesky() {
        Some(factor) => {
            let fit = factor.solve(&right);
            [fit[0], fit[1] / scale, fit[2] / (scale * scale)]
        }
        None => [f64::NAN; 3],
    }
}
