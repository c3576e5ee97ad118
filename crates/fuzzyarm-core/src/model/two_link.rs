//! Closed-form dynamics of the two-link arm (Eq. 17-20 of the paper, signs as in docs/model.md, "The model"):
//!
//!   M  = [[p1 + p2 + 2 p3 cos q2, p2 + p3 cos q2], [p2 + p3 cos q2, p2]]
//!   C q' = p3 sin q2 [-(2 q1' q2' + q2'^2), q1'^2]
//!   G  = [g1 cos q1 + g2 cos(q1 + q2), g2 cos(q1 + q2)]
//!
//! and an explicit 2x2 solve. The constants are read off the general model's coefficient
//! matrices, so both paths describe the same arm; they differ only in rounding (tests/kernels.rs).
//! The general path loops over pair terms and factors `M`; for two links this does the same in
//! a few multiplications, and the two-link arm is what the paper and most presets simulate.

use crate::linalg::{JointMatrix, JointVector, NotPositiveDefinite};

/// p1 + p2, p2, p3, g1 and g2 of the paper's two-link model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoLinkConstants {
    pub p1_plus_p2: f64,
    pub p2: f64,
    pub p3: f64,
    pub g1: f64,
    pub g2: f64,
}

/// The sines and cosines the closed form reads: of `q1` and `q1 + q2` (absolute link angles)
/// and of `q2` (their difference).
#[derive(Debug, Clone, Copy)]
pub struct TwoLinkAngles {
    pub cos_q1: f64,
    pub cos_q12: f64,
    pub cos_q2: f64,
    pub sin_q2: f64,
}

#[inline(always)]
pub fn mass_matrix(k: &TwoLinkConstants, a: &TwoLinkAngles, mass: &mut JointMatrix) {
    let off_diagonal = k.p2 + k.p3 * a.cos_q2;
    mass[0][0] = k.p1_plus_p2 + 2.0 * k.p3 * a.cos_q2;
    mass[0][1] = off_diagonal;
    mass[1][0] = off_diagonal;
    mass[1][1] = k.p2;
}

/// `C(q, q')` in the Christoffel form the general path uses (so `M' - 2C` is skew).
#[inline(always)]
pub fn coriolis_matrix(
    k: &TwoLinkConstants,
    a: &TwoLinkAngles,
    dq: &JointVector,
    c: &mut JointMatrix,
) {
    let h = k.p3 * a.sin_q2;
    c[0][0] = -h * dq[1];
    c[0][1] = -h * (dq[0] + dq[1]);
    c[1][0] = h * dq[0];
    c[1][1] = 0.0;
}

#[inline(always)]
pub fn coriolis_torque(
    k: &TwoLinkConstants,
    a: &TwoLinkAngles,
    dq: &JointVector,
    out: &mut JointVector,
) {
    let h = k.p3 * a.sin_q2;
    out[0] = -h * (2.0 * dq[0] + dq[1]) * dq[1];
    out[1] = h * dq[0] * dq[0];
}

#[inline(always)]
pub fn gravity_torque(k: &TwoLinkConstants, a: &TwoLinkAngles, out: &mut JointVector) {
    out[1] = k.g2 * a.cos_q12;
    out[0] = k.g1 * a.cos_q1 + out[1];
}

/// Solves `M x = b` by the explicit inverse. `M` is positive definite exactly when
/// `M11 > 0` and `det M > 0` (Sylvester); NaN fails both.
#[inline(always)]
pub fn solve(
    mass: &JointMatrix,
    b: &JointVector,
    x: &mut JointVector,
) -> Result<(), NotPositiveDefinite> {
    let det = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
    if !(mass[1][1] > 0.0 && det > 0.0) {
        return Err(NotPositiveDefinite);
    }
    let inverse_det = 1.0 / det;
    // One two-lane store: the caller reads `x` right away, and a wide load of two separate
    // narrow stores stalls store forwarding.
    x[..2].copy_from_slice(&[
        (mass[1][1] * b[0] - mass[0][1] * b[1]) * inverse_det,
        (mass[0][0] * b[1] - mass[1][0] * b[0]) * inverse_det,
    ]);
    Ok(())
}
