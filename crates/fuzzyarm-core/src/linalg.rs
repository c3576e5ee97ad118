//! Fixed-capacity joint-space vectors and matrices.
//!
//! The arm has at most [`MAX_JOINTS`] joints, chosen at run time. Storing joint quantities in
//! fixed arrays (only the leading `n` entries are meaningful) keeps every per-step computation
//! free of heap allocation without fixing `n` at compile time, which is why this small module
//! exists instead of nalgebra's dynamic (allocating) or static (compile-time sized) matrices.

/// Largest number of joints an arm may have.
pub const MAX_JOINTS: usize = 7;

/// A joint-space vector; entries at index `n` and above are unused and kept at zero.
pub type JointVector = [f64; MAX_JOINTS];

/// A joint-space matrix, row-major; only the leading `n x n` block is meaningful.
pub type JointMatrix = [[f64; MAX_JOINTS]; MAX_JOINTS];

pub const ZERO_VECTOR: JointVector = [0.0; MAX_JOINTS];
pub const ZERO_MATRIX: JointMatrix = [[0.0; MAX_JOINTS]; MAX_JOINTS];

/// `out = a * v` on the leading `n x n` block.
#[inline(always)]
pub fn mat_vec(n: usize, a: &JointMatrix, v: &JointVector, out: &mut JointVector) {
    for (row, out_j) in a.iter().zip(out.iter_mut()).take(n) {
        *out_j = dot(n, row, v);
    }
}

/// Dot product of the leading `n` entries.
#[inline(always)]
pub fn dot(n: usize, a: &JointVector, b: &JointVector) -> f64 {
    a.iter().zip(b).take(n).map(|(x, y)| x * y).sum()
}

/// `v' a v` on the leading `n x n` block.
#[inline]
pub fn quadratic_form(n: usize, a: &JointMatrix, v: &JointVector) -> f64 {
    let mut av = ZERO_VECTOR;
    mat_vec(n, a, v, &mut av);
    dot(n, v, &av)
}

/// The matrix was not symmetric positive definite (Cholesky met a non-positive pivot).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NotPositiveDefinite;

/// Calls `$f::<K>(args)` (or the method `receiver.$f::<K>(args)`) with the compile-time `K`
/// equal to the run-time `$k`: one of the listed values, else the last.
macro_rules! with_const {
    ($k:expr, [$($v:literal),*] else $last:literal, $receiver:ident . $f:ident $args:tt) => {
        match $k {
            $($v => $receiver.$f::<$v> $args,)*
            _ => $receiver.$f::<$last> $args,
        }
    };
    ($k:expr, [$($v:literal),*] else $last:literal, $f:ident $args:tt) => {
        match $k {
            $($v => $f::<$v> $args,)*
            _ => $f::<$last> $args,
        }
    };
}
pub(crate) use with_const;

/// [`with_const`] over the joint count `$n` (1..=7), so small-arm loops unroll and touch only
/// the `N x N` block.
macro_rules! with_dof {
    ($n:expr, $($call:tt)*) => {
        $crate::linalg::with_const!($n, [1, 2, 3, 4, 5, 6] else 7, $($call)*)
    };
}
pub(crate) use with_dof;

/// Solves `a x = b` for a symmetric positive definite `a` by an LDL' factorisation (Cholesky
/// without square roots; one division per pivot). Reads only the lower triangle of `a`.
pub fn cholesky_solve(
    n: usize,
    a: &JointMatrix,
    b: &JointVector,
    x: &mut JointVector,
) -> Result<(), NotPositiveDefinite> {
    with_dof!(n, cholesky_solve_n(a, b, x))
}

/// [`cholesky_solve`] for a compile-time size. The divisions and square roots of a plain
/// Cholesky form one long dependency chain that dominated the step time; LDL' keeps `N`
/// reciprocals and multiplies by them.
#[inline(always)]
pub fn cholesky_solve_n<const N: usize>(
    a: &JointMatrix,
    b: &JointVector,
    x: &mut JointVector,
) -> Result<(), NotPositiveDefinite> {
    let mut l = [[0.0; N]; N];
    let mut d = [0.0; N];
    let mut inverse_d = [0.0; N];
    for j in 0..N {
        let mut pivot = a[j][j];
        for k in 0..j {
            pivot -= l[j][k] * l[j][k] * d[k];
        }
        // M must be positive definite; NaN fails too.
        if pivot.is_nan() || pivot <= 0.0 {
            return Err(NotPositiveDefinite);
        }
        d[j] = pivot;
        inverse_d[j] = 1.0 / pivot;
        for i in (j + 1)..N {
            let mut sum = a[i][j];
            for k in 0..j {
                sum -= l[i][k] * l[j][k] * d[k];
            }
            l[i][j] = sum * inverse_d[j];
        }
    }
    // L y = b (unit lower triangular), then D z = y, then L' x = z.
    for i in 0..N {
        let mut sum = b[i];
        for k in 0..i {
            sum -= l[i][k] * x[k];
        }
        x[i] = sum;
    }
    for i in 0..N {
        x[i] *= inverse_d[i];
    }
    for i in (0..N).rev() {
        let mut sum = x[i];
        for k in (i + 1)..N {
            sum -= l[k][i] * x[k];
        }
        x[i] = sum;
    }
    Ok(())
}

/// Smallest eigenvalue of the leading `n x n` block of a symmetric matrix (not for hot loops).
pub fn smallest_eigenvalue(n: usize, a: &JointMatrix) -> f64 {
    match n {
        1 => a[0][0],
        2 => {
            let mean = 0.5 * (a[0][0] + a[1][1]);
            let half_gap = (0.5 * (a[0][0] - a[1][1])).hypot(a[0][1]);
            mean - half_gap
        }
        _ => {
            let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a[i][j]);
            m.symmetric_eigenvalues().min()
        }
    }
}

/// Largest eigenvalue of the leading `n x n` block of a symmetric matrix (not for hot loops).
pub fn largest_eigenvalue(n: usize, a: &JointMatrix) -> f64 {
    match n {
        1 => a[0][0],
        _ => {
            let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a[i][j]);
            m.symmetric_eigenvalues().max()
        }
    }
}

/// Copies the leading `n` entries of a slice into a zero-padded joint vector.
pub fn vector_from_slice(values: &[f64]) -> JointVector {
    let mut v = ZERO_VECTOR;
    for (dst, src) in v.iter_mut().zip(values) {
        *dst = *src;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A matrix of `rows`, zero beyond them.
    fn matrix(rows: &[&[f64]]) -> JointMatrix {
        let mut a = ZERO_MATRIX;
        for (row, values) in a.iter_mut().zip(rows) {
            row[..values.len()].copy_from_slice(values);
        }
        a
    }

    #[test]
    fn cholesky_solves_a_known_system() {
        let a = matrix(&[&[4.0, 2.0, 0.6], &[2.0, 3.0, 0.4], &[0.6, 0.4, 2.0]]);
        let expected = vector_from_slice(&[1.0, -2.0, 0.5]);
        let mut b = ZERO_VECTOR;
        mat_vec(3, &a, &expected, &mut b);
        let mut x = ZERO_VECTOR;
        cholesky_solve(3, &a, &b, &mut x).unwrap();
        for i in 0..3 {
            assert!((x[i] - expected[i]).abs() < 1e-14, "{x:?}");
        }
    }

    #[test]
    fn cholesky_rejects_indefinite_and_nan() {
        let mut a = matrix(&[&[1.0, 2.0], &[2.0, 1.0]]);
        let mut x = ZERO_VECTOR;
        assert_eq!(
            cholesky_solve(2, &a, &ZERO_VECTOR, &mut x),
            Err(NotPositiveDefinite)
        );
        a[1][1] = f64::NAN;
        assert_eq!(
            cholesky_solve(2, &a, &ZERO_VECTOR, &mut x),
            Err(NotPositiveDefinite)
        );
    }

    #[test]
    fn smallest_eigenvalue_closed_form_matches_nalgebra() {
        let mut a = matrix(&[&[3.0, 0.7], &[0.7, 0.5]]);
        let general: f64 = nalgebra::Matrix2::new(3.0, 0.7, 0.7, 0.5)
            .symmetric_eigenvalues()
            .min();
        assert!((smallest_eigenvalue(2, &a) - general).abs() < 1e-14);
        a[2][2] = 0.1;
        assert!((smallest_eigenvalue(3, &a) - 0.1).abs() < 1e-14);
    }
}
