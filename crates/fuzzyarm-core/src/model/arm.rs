//! The arm whatever its kind: the paper's planar arms in closed form ([`planar`]) or a serial
//! chain in 3-D from a URDF ([`spatial`]). The controllers, the plant and the simulation call
//! the algorithms here; each dispatches to the model's own.
//!
//! As in Pinocchio, a read-only [`ArmModel`] and a mutable [`ArmData`] workspace: evaluating the
//! dynamics allocates nothing, and the results of the last call are in `data.terms()`.

use crate::linalg::{JointMatrix, JointVector, NotPositiveDefinite, ZERO_VECTOR, mat_vec};
use crate::model::planar::{self, PlanarArm, PlanarData};
use crate::model::spatial::{self, SpatialData, SpatialModel};
use crate::model::terms::DynamicsTerms;

pub use crate::model::planar::{DynamicsKernel, LinkParameters};
pub use crate::model::terms::ArmError;

/// An arm's constant description.
#[derive(Debug, Clone, PartialEq)]
#[expect(
    clippy::large_enum_variant,
    reason = "one model per simulation; boxing the planar arm would put a pointer in the paper's hot loop"
)]
pub enum ArmModel {
    /// The paper's planar arm of rods under gravity along -y.
    Planar(PlanarArm),
    /// A serial chain in 3-D (from a URDF), gravity along -z unless configured otherwise.
    Spatial(SpatialModel),
}

/// The workspace of the algorithms on one [`ArmModel`] (made by [`ArmData::new`] for it).
#[derive(Debug, Clone)]
#[expect(
    clippy::large_enum_variant,
    reason = "the planar workspace is the paper's hot loop and stays inline; the spatial one (4 kB) is boxed"
)]
pub enum ArmData {
    Planar(PlanarData),
    Spatial(Box<SpatialData>),
}

impl ArmData {
    pub fn new(model: &ArmModel) -> Self {
        match model {
            ArmModel::Planar(arm) => ArmData::Planar(PlanarData::new(arm)),
            ArmModel::Spatial(chain) => ArmData::Spatial(Box::new(SpatialData::new(chain))),
        }
    }

    /// The results of the last calls: `M`, `C`, `C q'`, `G`, `q''`.
    #[inline]
    pub fn terms(&self) -> &DynamicsTerms {
        match self {
            ArmData::Planar(data) => &data.terms,
            ArmData::Spatial(data) => &data.terms,
        }
    }
}

impl ArmModel {
    /// The paper's planar arm; `gravity` is its magnitude along -y (m/s^2).
    pub fn planar(links: &[LinkParameters], gravity: f64) -> Result<Self, ArmError> {
        PlanarArm::new(links, gravity).map(ArmModel::Planar)
    }

    /// Number of moving joints.
    #[inline]
    pub fn dof(&self) -> usize {
        match self {
            ArmModel::Planar(arm) => arm.dof(),
            ArmModel::Spatial(chain) => chain.dof(),
        }
    }

    /// Chooses the planar arm's code (its closed form applies to two links only).
    pub fn set_kernel(&mut self, kernel: DynamicsKernel) {
        if let ArmModel::Planar(arm) = self {
            arm.set_kernel(kernel);
        }
    }

    /// The code in use: the planar closed form or the general path (every spatial arm).
    pub fn kernel(&self) -> DynamicsKernel {
        match self {
            ArmModel::Planar(arm) => arm.kernel(),
            ArmModel::Spatial(_) => DynamicsKernel::General,
        }
    }

    /// Distance from the first joint to the tip when stretched (planar) or at `q = 0`
    /// (spatial), m.
    pub fn reach(&self) -> f64 {
        match self {
            ArmModel::Planar(arm) => arm.reach(),
            ArmModel::Spatial(chain) => chain.reach(),
        }
    }

    /// Whether the arm moves in 3-D (a view needs depth and an orbit camera).
    pub fn is_spatial(&self) -> bool {
        matches!(self, ArmModel::Spatial(_))
    }
}

/// A workspace made for another model: a defect of the caller (debug builds stop on it).
#[cold]
fn mismatched() {
    debug_assert!(false, "ArmData was made for another kind of ArmModel");
}

/// `$planar` or `$spatial` with `$arm` and `$data` bound to the model's and the data's kind;
/// written in braces, so that each stays on one line;
/// `$mismatched` (after a debug assertion) where they are not of one kind.
macro_rules! on_arm {
    (($model:ident as $arm:ident, $data:ident) $planar:expr, $spatial:expr $(, else $mismatched:expr)?) => {
        match ($model, $data) {
            (ArmModel::Planar($arm), ArmData::Planar($data)) => $planar,
            (ArmModel::Spatial($arm), ArmData::Spatial($data)) => $spatial,
            _ => {
                mismatched();
                $($mismatched)?
            }
        }
    };
}

/// The kinematics every other algorithm reads: call it first for a new `q`.
#[inline(always)]
pub fn kinematics(model: &ArmModel, data: &mut ArmData, q: &JointVector) {
    on_arm! { (model as arm, data)
        planar::compute_angles(arm, data, q),
        spatial::forward_kinematics(arm, data, q)
    }
}

/// `M(q)` (after [`kinematics`]).
#[inline(always)]
pub fn mass_matrix(model: &ArmModel, data: &mut ArmData) {
    on_arm! { (model as arm, data)
        planar::mass_matrix(arm, data),
        spatial::crba(arm, data)
    }
}

/// `C(q, q')` with `M' - 2C` skew-symmetric (after [`kinematics`]).
#[inline(always)]
pub fn coriolis_matrix(model: &ArmModel, data: &mut ArmData, dq: &JointVector) {
    on_arm! { (model as arm, data)
        planar::coriolis_matrix(arm, data, dq),
        spatial::coriolis_matrix(arm, data, dq)
    }
}

/// `C(q, q') q'` without forming `C` (after [`kinematics`]).
#[inline]
pub fn coriolis_torque(model: &ArmModel, data: &mut ArmData, dq: &JointVector) {
    on_arm! { (model as arm, data)
        planar::coriolis_torque(arm, data, dq),
        spatial::coriolis_torque(arm, data, dq)
    }
}

/// `G(q)` (after [`kinematics`]).
#[inline(always)]
pub fn gravity_torque(model: &ArmModel, data: &mut ArmData) {
    on_arm! { (model as arm, data)
        planar::gravity_torque(arm, data),
        spatial::gravity(arm, data)
    }
}

/// Forward dynamics of Eq. 1: solves `M(q) q'' = tau - C(q, q') q' - G(q) - d` into
/// `terms().acceleration`, leaving `M`, `C q'` and `G` in the terms as well.
#[inline(always)]
pub fn forward_dynamics(
    model: &ArmModel,
    data: &mut ArmData,
    q: &JointVector,
    dq: &JointVector,
    tau_minus_d: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    on_arm! { (model as arm, data)
        planar::forward_dynamics(arm, data, q, dq, tau_minus_d),
        spatial::forward_dynamics(arm, data, q, dq, tau_minus_d),
        else Err(NotPositiveDefinite)
    }
}

/// Inverse dynamics `M q'' + C q' + G` (the torque for a given acceleration, no disturbance),
/// leaving `M`, `C q'` and `G` in the terms.
#[inline]
pub fn inverse_dynamics(
    model: &ArmModel,
    data: &mut ArmData,
    q: &JointVector,
    dq: &JointVector,
    ddq: &JointVector,
) -> JointVector {
    kinematics(model, data, q);
    mass_matrix(model, data);
    coriolis_torque(model, data, dq);
    gravity_torque(model, data);
    let terms = data.terms();
    let mut tau = ZERO_VECTOR;
    mat_vec(model.dof(), &terms.mass, ddq, &mut tau);
    for j in 0..model.dof() {
        tau[j] += terms.coriolis_torque[j] + terms.gravity[j];
    }
    tau
}

/// Kinetic energy `1/2 q' M q'` (after [`mass_matrix`]).
pub fn kinetic_energy(model: &ArmModel, data: &ArmData, dq: &JointVector) -> f64 {
    0.5 * crate::linalg::quadratic_form(model.dof(), &data.terms().mass, dq)
}

/// Potential energy of gravity (after [`kinematics`]).
pub fn potential_energy(model: &ArmModel, data: &ArmData) -> f64 {
    on_arm! { (model as arm, data)
        planar::potential_energy(arm, data),
        spatial::potential_energy(arm, data),
        else 0.0
    }
}

/// Points to draw the arm through, in metres: the base, every joint and the tip. A planar arm
/// lies in the z = 0 plane (its first joint is the base: `n + 1` points); a spatial arm's base
/// is the world's origin (`n + 2` points).
pub fn joint_positions(model: &ArmModel, data: &mut ArmData, q: &[f64]) -> Vec<[f64; 3]> {
    match (model, data) {
        (ArmModel::Planar(arm), _) => planar::joint_positions(arm, q)
            .into_iter()
            .map(|[x, y]| [x, y, 0.0])
            .collect(),
        (ArmModel::Spatial(chain), ArmData::Spatial(data)) => {
            spatial::forward_kinematics(chain, data, &crate::linalg::vector_from_slice(q));
            spatial::joint_positions(chain, data)
        }
        _ => {
            mismatched();
            Vec::new()
        }
    }
}

/// Each moving body's frame in the world at joint angles `q`, base to tip (what a body's
/// visuals are drawn in); a planar arm, drawn in its plane, has none.
pub fn body_placements(model: &ArmModel, data: &mut ArmData, q: &[f64]) -> Vec<spatial::Placement> {
    match (model, data) {
        (ArmModel::Spatial(chain), ArmData::Spatial(data)) => {
            spatial::forward_kinematics(chain, data, &crate::linalg::vector_from_slice(q));
            data.placements[..chain.dof()].to_vec()
        }
        _ => Vec::new(),
    }
}

/// The range a joint sweeps when looking for the smallest inertia: its limits, else a full
/// turn (a revolute joint) or a metre about zero (a prismatic one).
fn joint_range(model: &ArmModel, joint: usize) -> (f64, f64) {
    let full = (0.0, std::f64::consts::TAU);
    match model {
        ArmModel::Planar(_) => full,
        ArmModel::Spatial(chain) => {
            let joint = &chain.joints()[joint];
            let unlimited = match joint.kind {
                crate::model::spatial::JointKind::Prismatic => (-0.5, 0.5),
                _ => full,
            };
            joint.limits.range().unwrap_or(unlimited)
        }
    }
}

/// How light the arm can get, over a grid of configurations: what sets the closed loop's
/// fastest rate (the stability predictor's and the inertia-weighted law's input).
#[derive(Debug, Clone, PartialEq)]
pub struct InertiaBounds {
    /// Smallest eigenvalue of `M`, kg m^2.
    pub smallest: f64,
    /// Per joint, the smallest inertia it drives with the other joints free, `1 / (M^-1)_jj`.
    pub joint: JointVector,
    /// `M^-1` at up to [`INVERSE_SAMPLES`] of the grid's configurations, spread over it, and at
    /// the refined lightest ones: what a diagonal gain's fastest mode, the largest eigenvalue of
    /// `M^-1 K`, is found on.
    pub inverse_samples: Vec<JointMatrix>,
}

/// How many of the grid's `M^-1` [`InertiaBounds`] keeps.
pub const INVERSE_SAMPLES: usize = 256;

/// [`InertiaBounds`] over a grid (`M` does not depend on the first joint: it turns the whole
/// arm), each bound then refined from the grid point that gave it ([`refine`]): on a 6- or
/// 7-joint arm the grid has 4 or 5 points per joint, and an arm's lightest configuration can
/// lie between them. Not for the step loop.
pub fn inertia_bounds(model: &ArmModel) -> InertiaBounds {
    let n = model.dof();
    let dims = n.saturating_sub(1);
    let mut data = ArmData::new(model);
    // A fine grid for two joints (M depends on q2 alone: 0.5 degree steps), about 4 000
    // configurations for more (64 per angle for 3, 16 for 4, ...); one for a single joint.
    let per_dim = match dims {
        0 => 1,
        1 => 720,
        _ => ((4_096f64).powf(1.0 / dims as f64).floor() as usize).max(4),
    };
    let total = per_dim.pow(dims as u32);
    let ranges: Vec<(f64, f64)> = (0..n).map(|j| joint_range(model, j)).collect();
    let mut q: JointVector = ZERO_VECTOR;
    let mut bounds = InertiaBounds {
        smallest: f64::INFINITY,
        joint: [f64::INFINITY; crate::linalg::MAX_JOINTS],
        inverse_samples: Vec::with_capacity(INVERSE_SAMPLES.min(total) + n + 1),
    };
    // Where each bound was found: the smallest eigenvalue's, then each joint's.
    let mut lightest = vec![ZERO_VECTOR; n + 1];
    let stride = total.div_ceil(INVERSE_SAMPLES).max(1);
    for index in 0..total {
        let mut rest = index;
        for (j, joint) in q.iter_mut().enumerate().take(n).skip(1) {
            let (low, high) = ranges[j];
            *joint = low + (rest % per_dim) as f64 / per_dim as f64 * (high - low);
            rest /= per_dim;
        }
        let at = inertias_at(model, &mut data, &q);
        if at.smallest < bounds.smallest {
            (bounds.smallest, lightest[0]) = (at.smallest, q);
        }
        let Some(inverse) = at.inverse else {
            continue;
        };
        for j in 0..n {
            if at.joint[j] < bounds.joint[j] {
                (bounds.joint[j], lightest[j + 1]) = (at.joint[j], q);
            }
        }
        if index % stride == 0 {
            bounds.inverse_samples.push(inverse);
        }
    }
    if dims > 1 {
        let step = |j: usize| (ranges[j].1 - ranges[j].0) / per_dim as f64;
        for (target, start) in lightest.into_iter().enumerate() {
            let measure = |at: &Inertias| match target {
                0 => at.smallest,
                j => at.joint[j - 1],
            };
            let (q, at) = refine(model, &mut data, start, &ranges, step, measure);
            bounds.smallest = bounds.smallest.min(at.smallest);
            for j in 0..n {
                bounds.joint[j] = bounds.joint[j].min(at.joint[j]);
            }
            if let Some(inverse) = inertias_at(model, &mut data, &q).inverse {
                bounds.inverse_samples.push(inverse);
            }
        }
    }
    bounds
}

/// What [`inertia_bounds`] reads of `M(q)`: its smallest eigenvalue, each joint's inertia with
/// the others free `1 / (M^-1)_jj`, and `M^-1` (None if `M` is not positive definite).
struct Inertias {
    smallest: f64,
    joint: JointVector,
    inverse: Option<crate::linalg::JointMatrix>,
}

fn inertias_at(model: &ArmModel, data: &mut ArmData, q: &JointVector) -> Inertias {
    let n = model.dof();
    kinematics(model, data, q);
    mass_matrix(model, data);
    let mass = &data.terms().mass;
    let mut at = Inertias {
        smallest: crate::linalg::smallest_eigenvalue(n, mass),
        joint: [f64::INFINITY; crate::linalg::MAX_JOINTS],
        inverse: None,
    };
    let mut inverse = crate::linalg::ZERO_MATRIX;
    for j in 0..n {
        let mut unit = ZERO_VECTOR;
        unit[j] = 1.0;
        let mut column = ZERO_VECTOR;
        if crate::linalg::cholesky_solve(n, mass, &unit, &mut column).is_err() {
            return at;
        }
        at.joint[j] = 1.0 / column[j];
        for i in 0..n {
            inverse[i][j] = column[i];
        }
    }
    at.inverse = Some(inverse);
    at
}

/// Coordinate descent on `measure` from `start` within `ranges` (joint 0 turns the whole arm and
/// is left alone): steps of a half, a quarter, an eighth and a sixteenth of a grid cell
/// (`cell(j)`), each tried both ways on every joint until none lowers it (at most four sweeps a
/// size), at configurations where `M` is positive definite.
fn refine(
    model: &ArmModel,
    data: &mut ArmData,
    start: JointVector,
    ranges: &[(f64, f64)],
    cell: impl Fn(usize) -> f64,
    measure: impl Fn(&Inertias) -> f64,
) -> (JointVector, Inertias) {
    const HALVINGS: usize = 4;
    const SWEEPS: usize = 4;
    let n = model.dof();
    let mut q = start;
    let mut best = inertias_at(model, data, &q);
    for halving in 0..HALVINGS {
        let scale = 0.5_f64.powi(halving as i32 + 1);
        for _ in 0..SWEEPS {
            let mut improved = false;
            for j in 1..n {
                for sign in [-1.0, 1.0] {
                    let mut trial = q;
                    trial[j] = (q[j] + sign * scale * cell(j)).clamp(ranges[j].0, ranges[j].1);
                    let at = inertias_at(model, data, &trial);
                    if at.inverse.is_some() && measure(&at) < measure(&best) {
                        (q, best, improved) = (trial, at, true);
                    }
                }
            }
            if !improved {
                break;
            }
        }
    }
    (q, best)
}

/// Smallest eigenvalue of `M` over a grid of configurations ([`inertia_bounds`]).
pub fn smallest_mass_eigenvalue(model: &ArmModel) -> f64 {
    inertia_bounds(model).smallest
}
