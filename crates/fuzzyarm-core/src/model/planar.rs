//! Planar serial arm of revolute joints built from physical link parameters (docs/model.md, "The model").
//!
//! Joint `j` rotates about the z axis, link `i` points along its x axis, gravity points along -y.
//! With absolute link angles `theta_i = q_0 + ... + q_i`, the kinetic energy gives
//!
//!   M_jk = sum_{i >= max(j,k)} [ I_i + m_i sum_{a=j..i} sum_{b=k..i} l_a l_b cos(theta_a - theta_b) ]
//!
//! where `l_a` is the length of link `a` for `a < i` and the centre-of-mass distance of link `i`
//! for `a = i`. Every `cos(theta_a - theta_b)` with `a < b` is a "pair term": `M` is a constant
//! matrix plus one constant coefficient matrix per pair times that cosine, all precomputed here.
//! The Coriolis matrix follows from the Christoffel symbols of `M` (so `M' - 2C` is skew-symmetric)
//! and gravity from the potential `V = sum_a gamma_a sin(theta_a)`.
//!
//! Algorithms follow Pinocchio's split: a read-only [`PlanarArm`] and a mutable [`PlanarData`]
//! workspace, so evaluating the dynamics allocates nothing. A two-link model evaluates the same
//! dynamics in closed form ([`two_link`](super::two_link)) unless built for the general path
//! ([`DynamicsKernel`]).

use crate::check::{Checker, Range};
use crate::linalg::with_dof;
use crate::linalg::{
    JointMatrix, JointVector, MAX_JOINTS, NotPositiveDefinite, ZERO_MATRIX, ZERO_VECTOR,
    cholesky_solve_n,
};
use crate::model::spatial::{Mat3, Placement, Vec3};
use crate::model::terms::{ArmError, DynamicsTerms};
use crate::model::two_link::{self, TwoLinkAngles, TwoLinkConstants};
use crate::trig::CellSinCos;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Physical parameters of one link (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LinkParameters {
    /// Mass, kg.
    #[schemars(transform = LinkParameters::MASS.schema())]
    pub mass: f64,
    /// Length from this joint to the next, m.
    #[schemars(transform = LinkParameters::LENGTH.schema())]
    pub length: f64,
    /// Distance from this joint to the link's centre of mass along the link, m; in [0, length].
    #[schemars(transform = LinkParameters::LENGTH_OR_ZERO.schema())]
    pub com: f64,
    /// Moment of inertia about the centre of mass (z axis), kg m^2.
    #[schemars(transform = LinkParameters::INERTIA.schema())]
    pub inertia: f64,
}

impl LinkParameters {
    /// A document's ranges: beyond any arm the app is for, they are typing errors.
    pub const MASS: Range = Range::positive(1e4);
    pub const LENGTH: Range = Range::positive(100.0);
    const LENGTH_OR_ZERO: Range = Range::non_negative(100.0);
    pub const INERTIA: Range = Range::non_negative(1e6);

    /// The document's ranges, then what the dynamics need ([`LinkParameters::check_physics`]).
    pub fn check(&self, check: &mut Checker) {
        let before = check.error_count();
        check.range("mass", self.mass, Self::MASS);
        check.range("length", self.length, Self::LENGTH);
        check.range("inertia", self.inertia, Self::INERTIA);
        check.range("com", self.com, Self::LENGTH_OR_ZERO);
        if check.error_count() == before {
            self.check_physics(check);
        }
    }

    /// What the dynamics need, whatever the size: positive mass and length, the centre of mass
    /// on the link, and inertia about the joint. The true plant's scaled links are checked by
    /// this alone.
    pub fn check_physics(&self, check: &mut Checker) {
        let finite = [self.mass, self.length, self.com, self.inertia]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            check.fail("", "parameters must be finite");
        } else if self.mass <= 0.0 {
            check.fail("mass", format!("must be > 0, got {}", self.mass));
        } else if self.length <= 0.0 {
            check.fail("length", format!("must be > 0, got {}", self.length));
        } else if self.inertia < 0.0 {
            check.fail("inertia", format!("must be >= 0, got {}", self.inertia));
        } else if self.com < 0.0 || self.com > self.length {
            check.fail(
                "com",
                format!("must be in [0, length = {}], got {}", self.length, self.com),
            );
        } else if self.inertia + self.mass * self.com * self.com <= 0.0 {
            check.fail(
                "inertia",
                "inertia + mass * com^2 must be > 0 (the link needs inertia about its joint)",
            );
        }
    }

    /// 1 to [`MAX_JOINTS`] links, each checked by `check_link` (`check` or `check_physics`).
    pub fn check_chain(
        links: &[LinkParameters],
        check: &mut Checker,
        check_link: fn(&LinkParameters, &mut Checker),
    ) {
        let n = links.len();
        if n == 0 || n > MAX_JOINTS {
            check.fail("", format!("must have 1 to {MAX_JOINTS} links, got {n}"));
        }
        for (i, link) in links.iter().enumerate() {
            check.index(i, |check| check_link(link, check));
        }
    }

    /// A uniform rod: centre of mass at mid-length, inertia m l^2 / 12.
    pub fn uniform_rod(mass: f64, length: f64) -> Self {
        Self {
            mass,
            length,
            com: 0.5 * length,
            inertia: mass * length * length / 12.0,
        }
    }
}

/// Number of pair terms `cos(theta_a - theta_b)`, `a < b`, for the largest arm.
const MAX_PAIRS: usize = MAX_JOINTS * (MAX_JOINTS - 1) / 2;

#[derive(Debug, Clone, PartialEq)]
struct PairTerm {
    /// The pair's angle is `theta_b - theta_a = q_{a+1} + ... + q_b`.
    a: usize,
    b: usize,
    /// Coefficient of `cos(theta_b - theta_a)` in `M`.
    coefficient: JointMatrix,
}

impl PairTerm {
    /// Whether joint `l` moves the pair's angle (`a < l <= b`).
    #[inline]
    fn spans(&self, l: usize) -> bool {
        self.a < l && l <= self.b
    }
}

/// Which code evaluates `M`, `C`, `G` and the forward dynamics; chosen once, when the model
/// is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DynamicsKernel {
    /// The closed form for two links, the general path otherwise.
    #[default]
    Fastest,
    /// The pair-term sums and an LDL' solve for every arm (to test the closed form against).
    General,
}

/// The arm's constant description: link parameters and the precomputed dynamic coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarArm {
    links: Vec<LinkParameters>,
    gravity: f64,
    mass_constant: JointMatrix,
    pairs: Vec<PairTerm>,
    /// `G_j = sum_{a >= j} gamma_a cos(theta_a)`.
    gravity_coefficients: JointVector,
    /// Set for two links under [`DynamicsKernel::Fastest`]: the algorithms use the closed form.
    two_link: Option<TwoLinkConstants>,
}

impl PlanarArm {
    /// Builds the model; `gravity` is the magnitude of gravity along -y (m/s^2).
    pub fn new(links: &[LinkParameters], gravity: f64) -> Result<Self, ArmError> {
        let mut check = Checker::at("links");
        LinkParameters::check_chain(links, &mut check, LinkParameters::check_physics);
        check.finish().map_err(ArmError)?;
        let n = links.len();

        let mut mass_constant = ZERO_MATRIX;
        let mut pairs = Vec::with_capacity(n * (n - 1) / 2);
        for a in 0..n {
            for b in (a + 1)..n {
                pairs.push(PairTerm {
                    a,
                    b,
                    coefficient: ZERO_MATRIX,
                });
            }
        }
        let pair_index = |a: usize, b: usize| -> usize {
            // Pairs are stored in order (0,1), (0,2), ..., (1,2), ...
            let (a, b) = if a < b { (a, b) } else { (b, a) };
            a * n - a * (a + 1) / 2 + (b - a - 1)
        };
        // Lever arm of absolute angle `a` in the position of link `i`'s centre of mass.
        let lever = |a: usize, i: usize| {
            if a < i { links[a].length } else { links[i].com }
        };
        for (i, link) in links.iter().enumerate() {
            for j in 0..=i {
                for k in 0..=i {
                    mass_constant[j][k] += link.inertia;
                    for a in j..=i {
                        for b in k..=i {
                            let coefficient = link.mass * lever(a, i) * lever(b, i);
                            if a == b {
                                mass_constant[j][k] += coefficient;
                            } else {
                                pairs[pair_index(a, b)].coefficient[j][k] += coefficient;
                            }
                        }
                    }
                }
            }
        }

        let mut gravity_coefficients = ZERO_VECTOR;
        for a in 0..n {
            let outboard_mass: f64 = links[a + 1..].iter().map(|l| l.mass).sum();
            gravity_coefficients[a] =
                gravity * (links[a].mass * links[a].com + links[a].length * outboard_mass);
        }

        let mut model = Self {
            links: links.to_vec(),
            gravity,
            mass_constant,
            pairs,
            gravity_coefficients,
            two_link: None,
        };
        model.set_kernel(DynamicsKernel::Fastest);
        Ok(model)
    }

    /// Chooses the code that evaluates the dynamics (the closed form applies to two links only).
    pub fn set_kernel(&mut self, kernel: DynamicsKernel) {
        self.two_link = match (kernel, self.links.len()) {
            (DynamicsKernel::Fastest, 2) => Some(TwoLinkConstants {
                p1_plus_p2: self.mass_constant[0][0],
                p2: self.mass_constant[1][1],
                // The pair term's coefficient is [[2 p3, p3], [p3, 0]].
                p3: self.pairs[0].coefficient[0][1],
                g1: self.gravity_coefficients[0],
                g2: self.gravity_coefficients[1],
            }),
            _ => None,
        };
    }

    pub fn kernel(&self) -> DynamicsKernel {
        if self.two_link.is_some() {
            DynamicsKernel::Fastest
        } else {
            DynamicsKernel::General
        }
    }

    /// Number of joints.
    #[inline]
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    pub fn links(&self) -> &[LinkParameters] {
        &self.links
    }

    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Total reach when fully stretched, m.
    pub fn reach(&self) -> f64 {
        self.links.iter().map(|l| l.length).sum()
    }
}

/// Workspace for the algorithms on one [`PlanarArm`]; the results of the last call live in `terms`.
#[derive(Debug, Clone)]
pub struct PlanarData {
    cos_theta: JointVector,
    sin_theta: JointVector,
    /// Per link: the trigonometry of its absolute angle's cell.
    angle_cells: [CellSinCos; MAX_JOINTS],
    /// `cos` and `sin` of each pair angle `theta_b - theta_a`.
    cos_pair: [f64; MAX_PAIRS],
    sin_pair: [f64; MAX_PAIRS],
    pub terms: DynamicsTerms,
}

impl PlanarData {
    pub fn new(_model: &PlanarArm) -> Self {
        Self {
            cos_theta: ZERO_VECTOR,
            sin_theta: ZERO_VECTOR,
            angle_cells: [CellSinCos::default(); MAX_JOINTS],
            cos_pair: [0.0; MAX_PAIRS],
            sin_pair: [0.0; MAX_PAIRS],
            terms: DynamicsTerms::default(),
        }
    }
}

/// Absolute link angles' and pair angles' sines and cosines (by [`CellSinCos`]): the only
/// trigonometry the dynamics need. Every other algorithm here reads them, so call this first for a new `q`.
///
/// The two-link arm's closed forms here are inlined into the caller (the step's hot path); the
/// general arm's loops are a call.
#[inline(always)]
pub fn compute_angles(model: &PlanarArm, data: &mut PlanarData, q: &JointVector) {
    if model.two_link.is_some() {
        compute_two_link_angles(data, q);
        return;
    }
    general_compute_angles(model, data, q);
}

fn general_compute_angles(model: &PlanarArm, data: &mut PlanarData, q: &JointVector) {
    with_dof!(model.dof(), compute_angles_n(model, data, q))
}

#[inline(always)]
fn compute_angles_n<const N: usize>(model: &PlanarArm, data: &mut PlanarData, q: &JointVector) {
    let mut theta = 0.0;
    for i in 0..N {
        theta += q[i];
        let (s, c) = data.angle_cells[i].sin_cos(theta);
        data.sin_theta[i] = s;
        data.cos_theta[i] = c;
    }
    for (p, pair) in model.pairs.iter().enumerate() {
        let (ca, sa) = (data.cos_theta[pair.a], data.sin_theta[pair.a]);
        let (cb, sb) = (data.cos_theta[pair.b], data.sin_theta[pair.b]);
        data.cos_pair[p] = cb * ca + sb * sa;
        data.sin_pair[p] = sb * ca - cb * sa;
    }
}

/// The closed form's angles from [`compute_angles`]' results.
#[inline(always)]
fn two_link_angles(data: &PlanarData) -> TwoLinkAngles {
    TwoLinkAngles {
        cos_q1: data.cos_theta[0],
        cos_q12: data.cos_theta[1],
        cos_q2: data.cos_pair[0],
        sin_q2: data.sin_pair[0],
    }
}

/// [`compute_angles_n`] for two links, returning the closed form's angles from registers (read
/// back from `data`, they would wait on the stores just made).
#[inline(always)]
fn compute_two_link_angles(data: &mut PlanarData, q: &JointVector) -> TwoLinkAngles {
    let (s1, c1) = data.angle_cells[0].sin_cos(q[0]);
    let (s12, c12) = data.angle_cells[1].sin_cos(q[0] + q[1]);
    let (cos_q2, sin_q2) = (c12 * c1 + s12 * s1, s12 * c1 - c12 * s1);
    data.sin_theta[..2].copy_from_slice(&[s1, s12]);
    data.cos_theta[..2].copy_from_slice(&[c1, c12]);
    data.cos_pair[0] = cos_q2;
    data.sin_pair[0] = sin_q2;
    TwoLinkAngles {
        cos_q1: c1,
        cos_q12: c12,
        cos_q2,
        sin_q2,
    }
}

/// A term of the dynamics, `pub fn $name(model, data, args)`: the closed form `two_link::$name`
/// for two links, inlined, else `$name_n` for the arm's fixed joint count `N`, out of line in
/// `$general`; the result in `data.terms.$out`.
macro_rules! planar_term {
    ($(#[$doc:meta])* $name:ident, $general:ident, $n:ident, ($($arg:ident: $ty:ty),*), $out:ident) => {
        $(#[$doc])*
        #[inline(always)]
        pub fn $name(model: &PlanarArm, data: &mut PlanarData $(, $arg: $ty)*) {
            if let Some(k) = &model.two_link {
                let angles = two_link_angles(data);
                return two_link::$name(k, &angles $(, $arg)*, &mut data.terms.$out);
            }
            $general(model, data $(, $arg)*);
        }

        fn $general(model: &PlanarArm, data: &mut PlanarData $(, $arg: $ty)*) {
            with_dof!(model.dof(), $n(model, data $(, $arg)*))
        }
    };
}

planar_term!(
    /// `data.terms.mass = M(q)` (after [`compute_angles`]).
    mass_matrix, general_mass_matrix, mass_matrix_n, (), mass
);

#[inline(always)]
fn mass_matrix_n<const N: usize>(model: &PlanarArm, data: &mut PlanarData) {
    for j in 0..N {
        data.terms.mass[j][..N].copy_from_slice(&model.mass_constant[j][..N]);
    }
    for (p, pair) in model.pairs.iter().enumerate() {
        let c = data.cos_pair[p];
        for j in 0..N {
            for k in 0..N {
                data.terms.mass[j][k] += c * pair.coefficient[j][k];
            }
        }
    }
}

/// Rate of each pair angle, `q'_{a+1} + ... + q'_b`.
#[inline]
fn pair_rate(pair: &PairTerm, dq: &JointVector) -> f64 {
    dq[pair.a + 1..=pair.b].iter().sum()
}

/// `A q'` for a pair's coefficient matrix.
#[inline(always)]
fn coefficient_times<const N: usize>(pair: &PairTerm, dq: &JointVector) -> [f64; N] {
    let mut out = [0.0; N];
    for (j, value) in out.iter_mut().enumerate() {
        for k in 0..N {
            *value += pair.coefficient[j][k] * dq[k];
        }
    }
    out
}

planar_term!(
    /// `data.terms.coriolis = C(q, q')` from the Christoffel symbols of `M` (after
    /// [`compute_angles`]): `C_jk = 1/2 sum_l (dM_jk/dq_l + dM_jl/dq_k - dM_kl/dq_j) q'_l`.
    coriolis_matrix, general_coriolis_matrix, coriolis_matrix_n, (dq: &JointVector), coriolis
);

#[inline(always)]
fn coriolis_matrix_n<const N: usize>(model: &PlanarArm, data: &mut PlanarData, dq: &JointVector) {
    for row in data.terms.coriolis.iter_mut().take(N) {
        row[..N].fill(0.0);
    }
    for (p, pair) in model.pairs.iter().enumerate() {
        // dM/dq_l = -sin(pair) * coefficient for every l the pair spans.
        let half_slope = -0.5 * data.sin_pair[p];
        let rate = pair_rate(pair, dq);
        let a_dq = coefficient_times::<N>(pair, dq);
        for j in 0..N {
            for k in 0..N {
                let mut term = pair.coefficient[j][k] * rate;
                if pair.spans(k) {
                    term += a_dq[j];
                }
                if pair.spans(j) {
                    term -= a_dq[k];
                }
                data.terms.coriolis[j][k] += half_slope * term;
            }
        }
    }
}

/// `data.terms.coriolis_torque = C(q, q') q'` without forming `C` (after [`compute_angles`]).
pub fn coriolis_torque(model: &PlanarArm, data: &mut PlanarData, dq: &JointVector) {
    if let Some(k) = &model.two_link {
        let angles = two_link_angles(data);
        return two_link::coriolis_torque(k, &angles, dq, &mut data.terms.coriolis_torque);
    }
    with_dof!(model.dof(), coriolis_torque_n(model, data, dq))
}

#[inline(always)]
fn coriolis_torque_n<const N: usize>(model: &PlanarArm, data: &mut PlanarData, dq: &JointVector) {
    data.terms.coriolis_torque[..N].fill(0.0);
    for (p, pair) in model.pairs.iter().enumerate() {
        let slope = -data.sin_pair[p];
        let rate = pair_rate(pair, dq);
        let a_dq = coefficient_times::<N>(pair, dq);
        let mut half_quadratic = 0.0;
        for j in 0..N {
            half_quadratic += 0.5 * dq[j] * a_dq[j];
        }
        for j in 0..N {
            let mut term = rate * a_dq[j];
            if pair.spans(j) {
                term -= half_quadratic;
            }
            data.terms.coriolis_torque[j] += slope * term;
        }
    }
}

planar_term!(
    /// `data.terms.gravity = G(q)` (after [`compute_angles`]).
    gravity_torque, general_gravity_torque, gravity_torque_n, (), gravity
);

#[inline(always)]
fn gravity_torque_n<const N: usize>(model: &PlanarArm, data: &mut PlanarData) {
    let mut suffix = 0.0;
    for a in (0..N).rev() {
        suffix += model.gravity_coefficients[a] * data.cos_theta[a];
        data.terms.gravity[a] = suffix;
    }
}

/// Time derivative of the mass matrix, `M'(q, q') = sum_l dM/dq_l q'_l` (after [`compute_angles`]).
pub fn mass_matrix_derivative(
    model: &PlanarArm,
    data: &PlanarData,
    dq: &JointVector,
) -> JointMatrix {
    let n = model.dof();
    let mut out = ZERO_MATRIX;
    for (p, pair) in model.pairs.iter().enumerate() {
        let factor = -data.sin_pair[p] * pair_rate(pair, dq);
        for j in 0..n {
            for k in 0..n {
                out[j][k] += factor * pair.coefficient[j][k];
            }
        }
    }
    out
}

/// Potential energy of gravity, zero with every link horizontal (after [`compute_angles`]).
pub fn potential_energy(model: &PlanarArm, data: &PlanarData) -> f64 {
    (0..model.dof())
        .map(|a| model.gravity_coefficients[a] * data.sin_theta[a])
        .sum()
}

/// Forward dynamics of Eq. 1: solves `M(q) q'' = tau - C(q, q') q' - G(q) - d` into
/// `data.terms.acceleration`, leaving `M`, `C q'` and `G` in `data` as well.
#[inline(always)]
pub fn forward_dynamics(
    model: &PlanarArm,
    data: &mut PlanarData,
    q: &JointVector,
    dq: &JointVector,
    tau_minus_d: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    if let Some(k) = &model.two_link {
        return two_link_forward_dynamics(k, data, q, dq, tau_minus_d);
    }
    general_forward_dynamics(model, data, q, dq, tau_minus_d)
}

// The signature of `forward_dynamics`, out of line: the closed form stays small enough to inline.
fn general_forward_dynamics(
    model: &PlanarArm,
    data: &mut PlanarData,
    q: &JointVector,
    dq: &JointVector,
    tau_minus_d: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    with_dof!(
        model.dof(),
        forward_dynamics_n(model, data, q, dq, tau_minus_d)
    )
}

#[inline(always)]
fn two_link_forward_dynamics(
    k: &TwoLinkConstants,
    data: &mut PlanarData,
    q: &JointVector,
    dq: &JointVector,
    tau_minus_d: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    let angles = compute_two_link_angles(data, q);
    two_link::mass_matrix(k, &angles, &mut data.terms.mass);
    two_link::coriolis_torque(k, &angles, dq, &mut data.terms.coriolis_torque);
    two_link::gravity_torque(k, &angles, &mut data.terms.gravity);
    let mut rhs = ZERO_VECTOR;
    for j in 0..2 {
        rhs[j] = tau_minus_d[j] - data.terms.coriolis_torque[j] - data.terms.gravity[j];
    }
    two_link::solve(&data.terms.mass, &rhs, &mut data.terms.acceleration)
}

#[inline(always)]
fn forward_dynamics_n<const N: usize>(
    model: &PlanarArm,
    data: &mut PlanarData,
    q: &JointVector,
    dq: &JointVector,
    tau_minus_d: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    compute_angles_n::<N>(model, data, q);
    mass_matrix_n::<N>(model, data);
    coriolis_torque_n::<N>(model, data, dq);
    gravity_torque_n::<N>(model, data);
    let mut rhs = ZERO_VECTOR;
    for j in 0..N {
        rhs[j] = tau_minus_d[j] - data.terms.coriolis_torque[j] - data.terms.gravity[j];
    }
    cholesky_solve_n::<N>(&data.terms.mass, &rhs, &mut data.terms.acceleration)
}

/// Positions (x, y) of every joint and of the tip, base first: `n + 1` points.
pub fn joint_positions(model: &PlanarArm, q: &[f64]) -> Vec<[f64; 2]> {
    let mut points = Vec::with_capacity(model.dof() + 1);
    let (mut x, mut y, mut theta) = (0.0, 0.0, 0.0);
    points.push([x, y]);
    for (link, qi) in model.links.iter().zip(q) {
        theta += qi;
        x += link.length * theta.cos();
        y += link.length * theta.sin();
        points.push([x, y]);
    }
    points
}

/// Link `body`'s frame in the world at `q`: at its joint, turned by the joints up to it about z.
pub fn body_placement(model: &PlanarArm, q: &JointVector, body: usize) -> Placement {
    let (origin, theta) = body_origin(model, q, body);
    let (sin, cos) = theta.sin_cos();
    Placement {
        rotation: Mat3::new(cos, -sin, 0.0, sin, cos, 0.0, 0.0, 0.0, 1.0),
        translation: Vec3::new(origin[0], origin[1], 0.0),
    }
}

/// Link `body`'s joint in the world and the link's angle to the x axis, at `q`.
fn body_origin(model: &PlanarArm, q: &JointVector, body: usize) -> ([f64; 2], f64) {
    let (mut x, mut y, mut theta) = (0.0, 0.0, 0.0);
    for (j, link) in model.links.iter().enumerate().take(body) {
        theta += q[j];
        x += link.length * theta.cos();
        y += link.length * theta.sin();
    }
    ([x, y], theta + q[body])
}

/// The world position of `point`, given in link `body`'s frame (at its joint, x along the
/// link, z out of the plane), and its position Jacobian at `q`: rows x, y, z, a column per
/// joint, zero past `body`. Joint `j` turns the point about z through its origin `o_j`, so its
/// column is `z x (p - o_j)`.
pub fn point_jacobian(
    model: &PlanarArm,
    q: &JointVector,
    body: usize,
    point: [f64; 3],
) -> ([f64; 3], [JointVector; 3]) {
    let mut origins = [[0.0; 2]; MAX_JOINTS];
    let (mut x, mut y, mut theta) = (0.0, 0.0, 0.0);
    for (j, link) in model.links.iter().enumerate().take(body + 1) {
        origins[j] = [x, y];
        theta += q[j];
        if j < body {
            x += link.length * theta.cos();
            y += link.length * theta.sin();
        }
    }
    let (sin, cos) = theta.sin_cos();
    let p = [
        x + cos * point[0] - sin * point[1],
        y + sin * point[0] + cos * point[1],
        point[2],
    ];
    let mut rows = [ZERO_VECTOR; 3];
    for (j, origin) in origins.iter().enumerate().take(body + 1) {
        rows[0][j] = -(p[1] - origin[1]);
        rows[1][j] = p[0] - origin[0];
    }
    (p, rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::vector_from_slice;

    fn paper_arm() -> PlanarArm {
        PlanarArm::new(
            &[
                LinkParameters::uniform_rod(2.0 / 3.0, 1.5),
                LinkParameters::uniform_rod(4.0 / 3.0, 1.5),
            ],
            1.0,
        )
        .unwrap()
    }

    /// The closed form of the paper's constants: p1 = 3.5, p2 = 1, p3 = 1.5, g1 = 2.5, g2 = 1.
    #[test]
    fn two_rods_reproduce_the_papers_matrices() {
        let (p1, p2, p3, g1, g2) = (3.5, 1.0, 1.5, 2.5, 1.0);
        let model = paper_arm();
        let mut data = PlanarData::new(&model);
        for &(q1, q2, dq1, dq2) in &[
            (0.3, -1.2, 0.7, -2.0),
            (2.0, 3.0, -1.0, 0.5),
            (0.0, 0.0, 1.0, 1.0),
        ] {
            let q = vector_from_slice(&[q1, q2]);
            let dq = vector_from_slice(&[dq1, dq2]);
            compute_angles(&model, &mut data, &q);
            mass_matrix(&model, &mut data);
            coriolis_matrix(&model, &mut data, &dq);
            gravity_torque(&model, &mut data);
            let (c2, s2) = (q2.cos(), q2.sin());
            let m = [[p1 + p2 + 2.0 * p3 * c2, p2 + p3 * c2], [p2 + p3 * c2, p2]];
            let c = [
                [-p3 * dq2 * s2, -p3 * (dq1 + dq2) * s2],
                [p3 * dq1 * s2, 0.0],
            ];
            let g = [g1 * q1.cos() + g2 * (q1 + q2).cos(), g2 * (q1 + q2).cos()];
            for j in 0..2 {
                assert!((data.terms.gravity[j] - g[j]).abs() < 1e-14);
                for k in 0..2 {
                    assert!((data.terms.mass[j][k] - m[j][k]).abs() < 1e-14);
                    assert!((data.terms.coriolis[j][k] - c[j][k]).abs() < 1e-14);
                }
            }
        }
    }

    #[test]
    fn rejects_bad_links() {
        let error = PlanarArm::new(&[], 1.0).unwrap_err();
        assert_eq!(error.to_string(), "links: must have 1 to 7 links, got 0");
        let bad = LinkParameters {
            mass: -1.0,
            ..LinkParameters::uniform_rod(1.0, 1.0)
        };
        let error = PlanarArm::new(&[bad], 1.0).unwrap_err();
        assert_eq!(error.0[0].path, "links[0].mass");
    }

    #[test]
    fn tip_position_of_a_stretched_arm() {
        let model = paper_arm();
        let points = joint_positions(&model, &[0.0, std::f64::consts::FRAC_PI_2]);
        assert!((points[2][0] - 1.5).abs() < 1e-12 && (points[2][1] - 1.5).abs() < 1e-12);
    }
}
