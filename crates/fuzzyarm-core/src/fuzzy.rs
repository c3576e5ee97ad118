//! Gaussian membership grids and the normalised product-inference basis (Eq. 8-10).
//!
//! Each input has `m` membership functions `mu_k(x) = exp(-((x - c_k) / w)^2)` with centres
//! evenly spaced over a span. With product inference the normalised rule strength is
//! `phi_r = prod_i mu_{k_i}(x_i) / sum_rules prod_i mu(x_i)`, and since the denominator factorises
//! (`sum over rules of a product = product of per-input sums`), `phi` is the outer product of
//! per-input normalised membership vectors. That is what makes the basis cheap: `m` values per
//! input, then products.

/// Fewest and most membership functions per input.
pub const MIN_MEMBERSHIPS: usize = 2;
pub const MAX_MEMBERSHIPS: usize = 9;

/// Largest rule count an observer may allocate (protects memory: the conventional observer has
/// `m^(2n)` rules with `n` weight vectors of that length).
pub const RULE_LIMIT: usize = 50_000;

/// `m^(inputs)` or `None` on overflow.
pub fn rule_count(memberships: usize, inputs: usize) -> Option<usize> {
    u32::try_from(inputs)
        .ok()
        .and_then(|inputs| memberships.checked_pow(inputs))
}

/// Evenly spaced Gaussian membership functions on one input.
#[derive(Debug, Clone, PartialEq)]
pub struct MembershipGrid {
    count: usize,
    first_centre: f64,
    spacing: f64,
    width: f64,
    inverse_spacing: f64,
    inverse_width: f64,
    /// `spacing / width`.
    ratio: f64,
    /// `exp(-(j * ratio)^2)` for `j = 0..count`.
    decay: [f64; MAX_MEMBERSHIPS],
}

impl MembershipGrid {
    /// `count` centres from `low` to `high`, width = `width_factor` x spacing.
    /// The caller validates `count` in 2..=9, `low < high` and `width_factor > 0`.
    pub fn new(count: usize, low: f64, high: f64, width_factor: f64) -> Self {
        let count = count.clamp(MIN_MEMBERSHIPS, MAX_MEMBERSHIPS);
        let spacing = (high - low) / (count - 1) as f64;
        let width = spacing * width_factor;
        let ratio = spacing / width;
        let mut decay = [0.0; MAX_MEMBERSHIPS];
        for (j, d) in decay.iter_mut().enumerate() {
            let x = j as f64 * ratio;
            *d = (-x * x).exp();
        }
        Self {
            count,
            first_centre: low,
            spacing,
            width,
            inverse_spacing: 1.0 / spacing,
            inverse_width: 1.0 / width,
            ratio,
            decay,
        }
    }

    pub fn count(&self) -> usize {
        self.count
    }

    pub fn centre(&self, k: usize) -> f64 {
        self.first_centre + k as f64 * self.spacing
    }

    pub fn width(&self) -> f64 {
        self.width
    }

    /// Normalised memberships `mu_k(x) / sum_k mu_k(x)` into `out[..count]`.
    pub fn normalized(&self, x: f64, out: &mut [f64]) {
        let inverse_sum = 1.0 / self.relative(x, out);
        for value in &mut out[..self.count] {
            *value *= inverse_sum;
        }
    }

    /// Memberships relative to the nearest centre's, `mu_k(x) / mu_{k0}(x)`, into
    /// `out[..count]`; returns their sum. Dividing by the sum gives the normalised memberships,
    /// which the observers fold into one reciprocal per joint. One `exp`, no division.
    ///
    /// Relative to the nearest centre `k0`, `mu_{k0+j} / mu_{k0} = a^j exp(-(j ratio)^2)` with
    /// `a = exp(2 ratio v)` and `v = (x - c_{k0}) / w`. Every ratio is at most 1 and the
    /// nearest one is exactly 1, so nothing underflows to 0/0 or overflows, however far `x` is
    /// outside the span.
    #[inline(always)]
    pub fn relative(&self, x: f64, out: &mut [f64]) -> f64 {
        let m = self.count;
        let position = (x - self.first_centre) * self.inverse_spacing;
        // Round to the nearest centre without libm's `round` (a call on baseline x86-64);
        // `as usize` saturates, and sends NaN to 0.
        let nearest = if position > 0.0 {
            ((position + 0.5) as usize).min(m - 1)
        } else {
            0
        };
        let v = (x - self.centre(nearest)) * self.inverse_width;
        let a = (2.0 * self.ratio * v).exp();
        let inverse_a = 1.0 / a;
        out[nearest] = 1.0;
        let mut sum = 1.0;
        let mut power = 1.0;
        for j in 1..(m - nearest) {
            power *= a;
            let value = power * self.decay[j];
            out[nearest + j] = value;
            sum += value;
        }
        power = 1.0;
        for j in 1..=nearest {
            power *= inverse_a;
            let value = power * self.decay[j];
            out[nearest - j] = value;
            sum += value;
        }
        sum
    }

    /// The plain formula, one `exp` per membership function, not normalised (reference path).
    pub fn memberships(&self, x: f64, out: &mut [f64]) {
        for (k, value) in out[..self.count].iter_mut().enumerate() {
            let z = (x - self.centre(k)) / self.width;
            *value = (-z * z).exp();
        }
    }
}

/// The plain rule basis, as the paper writes it: products of memberships over all inputs,
/// divided by their sum over all rules. The last input varies fastest. Allocates; used as the
/// reference the fast observers are tested against, and by [`crate::control::observer`]'s
/// reference mode.
pub fn reference_basis(grids: &[MembershipGrid], inputs: &[f64], out: &mut Vec<f64>) {
    let memberships: Vec<Vec<f64>> = grids
        .iter()
        .zip(inputs)
        .map(|(grid, &x)| {
            let mut mu = vec![0.0; grid.count()];
            grid.memberships(x, &mut mu);
            mu
        })
        .collect();
    out.clear();
    out.push(1.0);
    for mu in &memberships {
        let previous = std::mem::take(out);
        for strength in previous {
            for &value in mu {
                out.push(strength * value);
            }
        }
    }
    let sum: f64 = out.iter().sum();
    for value in out.iter_mut() {
        *value /= sum;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_normalised_memberships_match_the_plain_formula() {
        for &(m, factor) in &[(2, 1.0), (5, 1.0), (7, 0.6), (9, 2.5)] {
            let grid = MembershipGrid::new(m, -0.02, 0.02, factor);
            for &x in &[-0.031, -0.02, -0.0049, 0.0, 0.00731, 0.02, 0.05] {
                let mut fast = [0.0; MAX_MEMBERSHIPS];
                let mut plain = [0.0; MAX_MEMBERSHIPS];
                grid.normalized(x, &mut fast);
                grid.memberships(x, &mut plain);
                let sum: f64 = plain[..m].iter().sum();
                for k in 0..m {
                    let expected = plain[k] / sum;
                    assert!(
                        (fast[k] - expected).abs() < 1e-13,
                        "m={m} x={x} k={k}: {} vs {expected}",
                        fast[k]
                    );
                }
            }
        }
    }

    #[test]
    fn far_outside_the_span_stays_finite_and_picks_the_edge() {
        let grid = MembershipGrid::new(5, -0.2, 0.2, 1.0);
        let mut out = [0.0; MAX_MEMBERSHIPS];
        grid.normalized(1e6, &mut out);
        assert!(out[..5].iter().all(|v| v.is_finite()));
        assert_eq!(out[4], 1.0);
        grid.normalized(-1e300, &mut out);
        assert_eq!(out[0], 1.0);
        // The plain formula gives 0/0 there, which is why the fast path is the default.
        let mut plain = Vec::new();
        reference_basis(std::slice::from_ref(&grid), &[1e6], &mut plain);
        assert!(plain[0].is_nan());
    }

    #[test]
    fn basis_is_a_partition_of_unity_in_rule_order() {
        let grids = [
            MembershipGrid::new(3, -1.0, 1.0, 1.0),
            MembershipGrid::new(3, -2.0, 2.0, 1.0),
        ];
        let mut phi = Vec::new();
        reference_basis(&grids, &[0.3, -1.1], &mut phi);
        assert_eq!(phi.len(), 9);
        assert!((phi.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        let (mut u, mut v) = ([0.0; 9], [0.0; 9]);
        grids[0].normalized(0.3, &mut u);
        grids[1].normalized(-1.1, &mut v);
        assert!((phi[3 + 2] - u[1] * v[2]).abs() < 1e-15);
    }

    #[test]
    fn rule_counts() {
        assert_eq!(rule_count(5, 4), Some(625));
        assert_eq!(rule_count(7, 4), Some(2401));
        assert_eq!(rule_count(9, 64), None);
    }
}
