//! Sines and cosines of slowly moving angles, exact to a rounding and cheaper than `sin_cos`.
//!
//! The simulation evaluates the same few angles (link angles, the trajectory's phase) at every
//! RK4 stage, and they move far less than a cell of [`ANGLE_CELL`] per step. [`CellSinCos`]
//! keeps the exact sine and cosine of the last cell's centre and rotates it by the offset's
//! short Taylor series, so `sin_cos` runs once per cell crossed.

/// Width of the cells, rad (a power of two, so a cell's centre and an angle's offset from it
/// are exact). An angle is its cell's centre plus an offset `d` of at most half a cell, whose
/// sine and cosine short Taylor series give to double precision: the first omitted terms,
/// d^7/7! (relative to d) and d^6/6! at d = 1/256, are 1e-18 and 5e-18, below the 1.1e-16 of
/// a rounding. The result depends on the angle alone, not on the order of the calls, so runs
/// stay bit-for-bit reproducible.
pub const ANGLE_CELL: f64 = 1.0 / 128.0;

/// `(sin d, cos d)` for `|d| <= ANGLE_CELL / 2`, Horner form of the Taylor series (by
/// multiplications: a division per term cost more than the `sin_cos` it replaces).
#[inline(always)]
fn small_sin_cos(d: f64) -> (f64, f64) {
    const S3: f64 = 1.0 / 6.0;
    const S5: f64 = 1.0 / 20.0;
    const C2: f64 = 1.0 / 2.0;
    const C4: f64 = 1.0 / 12.0;
    let d2 = d * d;
    let sin = d * (1.0 - d2 * S3 * (1.0 - d2 * S5));
    let cos = 1.0 - d2 * C2 * (1.0 - d2 * C4);
    (sin, cos)
}

/// One angle's cache: the cell of the last call and the exact `(sin, cos)` of its centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellSinCos {
    cell: i64,
    centre_sin_cos: (f64, f64),
}

impl Default for CellSinCos {
    fn default() -> Self {
        Self {
            cell: i64::MIN,
            centre_sin_cos: (0.0, 1.0),
        }
    }
}

impl CellSinCos {
    /// `(sin theta, cos theta)` through the angle's cell.
    #[inline(always)]
    pub fn sin_cos(&mut self, theta: f64) -> (f64, f64) {
        const CELLS_PER_RADIAN: f64 = 1.0 / ANGLE_CELL;
        let x = theta * CELLS_PER_RADIAN;
        // Far angles (and NaN) go straight to sin_cos: the cell index would not be exact there.
        if x.is_nan() || x.abs() >= 1e12 {
            return theta.sin_cos();
        }
        // Round half away from zero by truncation (a conversion instruction, where `round` is
        // a library call on the baseline x86-64).
        let index = (x + 0.5f64.copysign(x)) as i64;
        let centre = index as f64 * ANGLE_CELL;
        if self.cell != index {
            self.cell = index;
            self.centre_sin_cos = centre.sin_cos();
        }
        let (sin_centre, cos_centre) = self.centre_sin_cos;
        let (sin_d, cos_d) = small_sin_cos(theta - centre);
        (
            sin_centre * cos_d + cos_centre * sin_d,
            cos_centre * cos_d - sin_centre * sin_d,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_trigonometry_matches_sin_cos_whatever_the_order_of_the_calls() {
        let mut cache = CellSinCos::default();
        let mut worst: f64 = 0.0;
        // Forwards and backwards through many cells, and back to the first angles: the same
        // angle gives the same bits whichever cell was cached before.
        let angles: Vec<f64> = (-4000..4000).map(|k| k as f64 * 1.3e-3 - 0.7).collect();
        let first: Vec<(f64, f64)> = angles.iter().map(|&a| cache.sin_cos(a)).collect();
        for (&a, &(s, c)) in angles.iter().zip(&first).rev() {
            let (s2, c2) = cache.sin_cos(a);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (s2.to_bits(), c2.to_bits()),
                "at {a}"
            );
            let (exact_s, exact_c) = a.sin_cos();
            worst = worst.max((s - exact_s).abs()).max((c - exact_c).abs());
        }
        // A few rounding errors of values of size 1.
        assert!(worst < 1e-15, "largest error {worst:e}");
        // Near zero the sine is small: its error must be relative, not a rounding of 1.
        for &a in &[1e-10, -3e-7, 2e-3, ANGLE_CELL / 2.0] {
            let (s, _) = cache.sin_cos(a);
            assert!((s - a.sin()).abs() <= 5e-16 * a.abs(), "sin {a}: {s:e}");
        }
        let far = cache.sin_cos(1e15);
        assert_eq!(far, 1e15f64.sin_cos());
        assert!(cache.sin_cos(f64::NAN).0.is_nan());
    }
}
