//! Serial chains of revolute and prismatic joints in 3-D (from a URDF: [`super::urdf`]), with
//! Featherstone's algorithms written as Pinocchio writes them: a read-only [`SpatialModel`], a
//! [`SpatialData`] workspace holding the results, `algorithm(model, data, ...)`.
//!
//! Everything is expressed in the world frame after one kinematics pass, which is what keeps
//! the algorithms short on a serial chain:
//! - joint `i`'s motion subspace `S_i` (a unit twist) is fixed in body `i`, so `S_i' = v_i x S_i`;
//! - body velocities are sums, `v_i = v_{i-1} + S_i q'_i`;
//! - spatial inertias add, so composite inertias are suffix sums.
//!
//! Spatial vectors are 6-vectors ordered as Pinocchio orders them: linear part first, then
//! angular. A spatial inertia about the world origin is `[[m 1, -[h]x], [[h]x, I_o]]` with
//! `h = m c` and `I_o` the rotational inertia about the origin.
//!
//! - RNEA: `tau = sum_{k >= i} S_i' (I_k a_k + v_k x* I_k v_k)`, gravity as the base's
//!   acceleration `-g` (Featherstone, RBDA, section 5.3).
//! - CRBA: `M_ij = S_i' Ic_j S_j` for `i <= j`, `Ic_j = sum_{k >= j} I_k` (RBDA 6.2).
//! - Coriolis matrix (Echeandia and Wensing 2021, as Pinocchio's `computeCoriolisMatrix`):
//!   `C = sum_k J_k' (I_k J_k' + B_k J_k)` with
//!   `B_k = 1/2 [(v_k x*) I_k - I_k (v_k x) + (I_k v_k) xbar*]`, which gives `M' = C + C'` and
//!   `C q' = ` the RNEA's velocity terms.
//! - ABA in the world frame (RBDA 7.3), and forward dynamics by CRBA and an LDL' solve.

use crate::linalg::{JointVector, MAX_JOINTS, NotPositiveDefinite, ZERO_VECTOR, cholesky_solve};
use crate::model::terms::DynamicsTerms;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;
type Twist = Vector6<f64>;
type Spatial6 = Matrix6<f64>;

/// A rigid placement `aMb`: `x_a = rotation * x_b + translation` (Pinocchio's `SE3`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub rotation: Mat3,
    pub translation: Vec3,
}

impl Default for Placement {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Placement {
    pub const IDENTITY: Placement = Placement {
        rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        translation: Vector3::new(0.0, 0.0, 0.0),
    };

    /// A URDF `<origin xyz rpy>`: rotation `Rz(yaw) Ry(pitch) Rx(roll)`, then the translation.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        let [roll, pitch, yaw] = rpy;
        let rotation = *nalgebra::Rotation3::from_euler_angles(roll, pitch, yaw).matrix();
        Self {
            rotation,
            translation: Vec3::from(xyz),
        }
    }

    /// `self * other`: `aMc = aMb * bMc`.
    #[inline]
    pub fn compose(&self, other: &Placement) -> Placement {
        Placement {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// A point of frame `b` in frame `a`.
    #[inline]
    pub fn act_point(&self, point: &Vec3) -> Vec3 {
        self.rotation * point + self.translation
    }
}

/// How a joint moves its child body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis, rad.
    Revolute,
    /// Translation along the axis, m.
    Prismatic,
}

/// A joint's limits as the URDF gives them; infinite where it gives none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Position, rad or m.
    pub lower: f64,
    pub upper: f64,
    /// Speed, rad/s or m/s.
    pub velocity: f64,
    /// Torque or force, N m or N.
    pub effort: f64,
}

impl JointLimits {
    pub const NONE: JointLimits = JointLimits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        velocity: f64::INFINITY,
        effort: f64::INFINITY,
    };

    /// The position range, when both ends are given (a continuous joint has none).
    pub fn range(&self) -> Option<(f64, f64)> {
        (self.lower.is_finite() && self.upper.is_finite()).then_some((self.lower, self.upper))
    }
}

/// One moving joint of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialJoint {
    pub name: String,
    pub kind: JointKind,
    /// Unit axis in the joint's own frame.
    pub axis: Vec3,
    /// The joint's frame in its parent joint's frame (the world's for the first) at `q = 0`,
    /// with every fixed or locked joint between them folded in (Pinocchio's `jointPlacements`).
    pub placement: Placement,
    pub limits: JointLimits,
}

impl SpatialJoint {
    /// The joint's own motion at `q`: its child's frame in its frame.
    #[inline]
    pub fn motion(&self, q: f64) -> Placement {
        match self.kind {
            JointKind::Revolute => Placement {
                rotation: axis_rotation(&self.axis, q),
                translation: Vec3::zeros(),
            },
            JointKind::Prismatic => Placement {
                rotation: Mat3::identity(),
                translation: self.axis * q,
            },
        }
    }
}

/// Rotation by `angle` about a unit `axis` (Rodrigues).
#[inline]
fn axis_rotation(axis: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    let k = axis.cross_matrix();
    Mat3::identity() + k * s + k * k * (1.0 - c)
}

/// A body's mass properties in its joint's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyInertia {
    /// kg
    pub mass: f64,
    /// Centre of mass, m.
    pub com: Vec3,
    /// Rotational inertia about the centre of mass, kg m^2.
    pub inertia: Mat3,
}

impl BodyInertia {
    pub const ZERO: BodyInertia = BodyInertia {
        mass: 0.0,
        com: Vector3::new(0.0, 0.0, 0.0),
        inertia: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The same body seen from frame `a`, given as `placement = aMb` of its own frame `b`.
    pub fn placed(&self, placement: &Placement) -> BodyInertia {
        let r = &placement.rotation;
        BodyInertia {
            mass: self.mass,
            com: placement.act_point(&self.com),
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// Two bodies in one frame, as one rigid body (the parallel-axis theorem).
    pub fn plus(&self, other: &BodyInertia) -> BodyInertia {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return BodyInertia {
                inertia: self.inertia + other.inertia,
                ..BodyInertia::ZERO
            };
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shifted = |body: &BodyInertia| {
            let d = body.com - com;
            body.inertia + (Mat3::identity() * d.norm_squared() - d * d.transpose()) * body.mass
        };
        BodyInertia {
            mass,
            com,
            inertia: shifted(self) + shifted(other),
        }
    }

    /// Masses and inertias scaled by `factor` (the centre of mass stays).
    pub fn scaled(&self, factor: f64) -> BodyInertia {
        BodyInertia {
            mass: self.mass * factor,
            com: self.com,
            inertia: self.inertia * factor,
        }
    }

    /// The 6x6 spatial inertia about the frame's origin.
    fn spatial(&self) -> Spatial6 {
        let h = self.com * self.mass;
        let hx = h.cross_matrix();
        let cx = self.com.cross_matrix();
        let about_origin = self.inertia - cx * cx * self.mass;
        let mut out = Spatial6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Mat3::identity() * self.mass));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&about_origin);
        out
    }
}

/// The constant description of a serial chain.
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialModel {
    pub name: String,
    joints: Vec<SpatialJoint>,
    /// Body `i` moves with joint `i`, in joint `i`'s frame.
    inertias: Vec<BodyInertia>,
    /// Gravity's acceleration in the world frame, m/s^2.
    gravity: Vec3,
    /// The end effector's frame in the last joint's frame (where a payload sits).
    tip: Placement,
    /// Every link of the robot, fixed ones too, and where its frame rides.
    links: Vec<LinkFrame>,
}

/// A link's frame on a chain: the moving body it rides on (None: the base, which does not
/// move) and its placement in that body's frame (the base's: the world).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkFrame {
    pub name: String,
    pub body: Option<usize>,
    pub placement: Placement,
}

impl SpatialModel {
    /// A chain from its joints and bodies (one each, base first; the URDF reader checks them).
    pub fn new(
        name: String,
        joints: Vec<SpatialJoint>,
        inertias: Vec<BodyInertia>,
        gravity: Vec3,
        tip: Placement,
    ) -> Self {
        Self {
            name,
            joints,
            inertias,
            gravity,
            tip,
            links: Vec::new(),
        }
    }

    /// The chain with its links' frames (the URDF reader's).
    pub fn with_links(self, links: Vec<LinkFrame>) -> Self {
        Self { links, ..self }
    }

    /// The robot's links, in document order.
    pub fn links(&self) -> &[LinkFrame] {
        &self.links
    }

    #[inline]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    pub fn joints(&self) -> &[SpatialJoint] {
        &self.joints
    }

    pub fn inertias(&self) -> &[BodyInertia] {
        &self.inertias
    }

    pub fn gravity(&self) -> Vec3 {
        self.gravity
    }

    pub fn tip(&self) -> &Placement {
        &self.tip
    }

    /// The true plant's chain: body j's mass and inertia times `scales(j).0`, its rotational
    /// inertia about its centre of mass times `scales(j).1` in all, and a point `payload` (kg)
    /// at the tip.
    pub fn with_mismatch(
        &self,
        scales: impl Fn(usize) -> (f64, f64),
        payload: f64,
    ) -> SpatialModel {
        let mut out = self.clone();
        for (j, body) in out.inertias.iter_mut().enumerate() {
            let (mass, inertia) = scales(j);
            *body = BodyInertia {
                inertia: body.inertia * inertia,
                ..body.scaled(mass)
            };
        }
        if payload > 0.0
            && let Some(last) = out.inertias.last_mut()
        {
            let point = BodyInertia {
                mass: payload,
                com: self.tip.translation,
                inertia: Mat3::zeros(),
            };
            *last = last.plus(&point);
        }
        out
    }

    /// Distance from the first joint to the tip when every joint is at zero, m: the scale
    /// of a view.
    pub fn reach(&self) -> f64 {
        let mut placement = Placement::IDENTITY;
        let mut reach: f64 = 0.0;
        let first = self.joints.first().map(|j| j.placement.translation);
        for joint in &self.joints {
            placement = placement.compose(&joint.placement);
            if let Some(first) = first {
                reach = reach.max((placement.translation - first).norm());
            }
        }
        let tip = placement.act_point(&self.tip.translation);
        reach.max(first.map_or(0.0, |first| (tip - first).norm()))
    }
}

/// The workspace of the algorithms on one [`SpatialModel`], and their results.
#[derive(Debug, Clone)]
pub struct SpatialData {
    /// Each joint's frame in the world (Pinocchio's `oMi`), from [`forward_kinematics`].
    pub placements: [Placement; MAX_JOINTS],
    /// Each joint's motion subspace in the world frame.
    axes: [Twist; MAX_JOINTS],
    /// Each body's spatial inertia in the world frame.
    inertias: [Spatial6; MAX_JOINTS],
    /// Each body's spatial velocity, from the last algorithm given `q'`.
    velocities: [Twist; MAX_JOINTS],
    /// Joint torque from the last [`rnea`].
    pub tau: JointVector,
    pub terms: DynamicsTerms,
}

impl SpatialData {
    pub fn new(_model: &SpatialModel) -> Self {
        Self {
            placements: [Placement::IDENTITY; MAX_JOINTS],
            axes: [Twist::zeros(); MAX_JOINTS],
            inertias: [Spatial6::zeros(); MAX_JOINTS],
            velocities: [Twist::zeros(); MAX_JOINTS],
            tau: ZERO_VECTOR,
            terms: DynamicsTerms::default(),
        }
    }
}

#[inline]
fn linear(v: &Twist) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

#[inline]
fn angular(v: &Twist) -> Vec3 {
    Vec3::new(v[3], v[4], v[5])
}

#[inline]
fn twist(linear: Vec3, angular: Vec3) -> Twist {
    Twist::new(
        linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
    )
}

/// `v x m` of two motions.
#[inline]
fn cross_motion(v: &Twist, m: &Twist) -> Twist {
    let (w, u) = (angular(v), linear(v));
    twist(
        w.cross(&linear(m)) + u.cross(&angular(m)),
        w.cross(&angular(m)),
    )
}

/// `v x* f` of a motion and a force.
#[inline]
fn cross_force(v: &Twist, f: &Twist) -> Twist {
    let (w, u) = (angular(v), linear(v));
    twist(
        w.cross(&linear(f)),
        u.cross(&linear(f)) + w.cross(&angular(f)),
    )
}

/// The matrix of `m -> v x m`.
fn cross_motion_matrix(v: &Twist) -> Spatial6 {
    let wx = angular(v).cross_matrix();
    let ux = linear(v).cross_matrix();
    let mut out = Spatial6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&wx);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&ux);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&wx);
    out
}

/// The matrix of `u -> u x* f` (Echeandia and Wensing's `f xbar*`).
fn force_bar_matrix(f: &Twist) -> Spatial6 {
    let fx = linear(f).cross_matrix();
    let nx = angular(f).cross_matrix();
    let mut out = Spatial6::zeros();
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-fx));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-fx));
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-nx));
    out
}

/// Placements, motion subspaces and inertias in the world frame at `q`: what every other
/// algorithm here reads, so call this first for a new `q`.
pub fn forward_kinematics(model: &SpatialModel, data: &mut SpatialData, q: &JointVector) {
    let mut parent = Placement::IDENTITY;
    for (i, (joint, body)) in model.joints.iter().zip(&model.inertias).enumerate() {
        let placement = parent.compose(&joint.placement.compose(&joint.motion(q[i])));
        let axis = placement.rotation * joint.axis;
        data.axes[i] = match joint.kind {
            JointKind::Revolute => twist(placement.translation.cross(&axis), axis),
            JointKind::Prismatic => twist(axis, Vec3::zeros()),
        };
        data.inertias[i] = body.placed(&placement).spatial();
        data.placements[i] = placement;
        parent = placement;
    }
}

/// Body velocities `v_i = v_{i-1} + S_i q'_i` (after [`forward_kinematics`]).
#[inline]
fn compute_velocities(model: &SpatialModel, data: &mut SpatialData, dq: &JointVector) {
    let mut v = Twist::zeros();
    for i in 0..model.dof() {
        v += data.axes[i] * dq[i];
        data.velocities[i] = v;
    }
}

/// The base's acceleration that stands for gravity.
#[inline]
fn gravity_acceleration(model: &SpatialModel) -> Twist {
    twist(-model.gravity, Vec3::zeros())
}

/// Recursive Newton-Euler: `data.tau = M(q) a + C(q, v) v + G(q)`.
pub fn rnea(
    model: &SpatialModel,
    data: &mut SpatialData,
    q: &JointVector,
    v: &JointVector,
    a: &JointVector,
) {
    forward_kinematics(model, data, q);
    compute_velocities(model, data, v);
    let mut tau = ZERO_VECTOR;
    newton_euler(model, data, v, a, gravity_acceleration(model), &mut tau);
    data.tau = tau;
}

/// The RNEA's two passes over the kinematics and velocities in `data`, with the base
/// accelerating at `base` (`-g` for gravity, zero without).
#[inline]
fn newton_euler(
    model: &SpatialModel,
    data: &SpatialData,
    v: &JointVector,
    a: &JointVector,
    base: Twist,
    tau: &mut JointVector,
) {
    let n = model.dof();
    let mut forces = [Twist::zeros(); MAX_JOINTS];
    let mut acceleration = base;
    for i in 0..n {
        let velocity = &data.velocities[i];
        acceleration += data.axes[i] * a[i] + cross_motion(velocity, &data.axes[i]) * v[i];
        let inertia = &data.inertias[i];
        forces[i] = inertia * acceleration + cross_force(velocity, &(inertia * velocity));
    }
    let mut force = Twist::zeros();
    for i in (0..n).rev() {
        force += forces[i];
        tau[i] = data.axes[i].dot(&force);
    }
}

/// Composite-rigid-body algorithm: `data.terms.mass = M(q)`, and `data.terms.gravity = G(q)`
/// from the same composite inertias (after [`forward_kinematics`]).
pub fn crba(model: &SpatialModel, data: &mut SpatialData) {
    let n = model.dof();
    let gravity = gravity_acceleration(model);
    let mut composite = Spatial6::zeros();
    for j in (0..n).rev() {
        composite += data.inertias[j];
        let column = composite * data.axes[j];
        for i in 0..=j {
            let value = data.axes[i].dot(&column);
            data.terms.mass[i][j] = value;
            data.terms.mass[j][i] = value;
        }
        data.terms.gravity[j] = data.axes[j].dot(&(composite * gravity));
    }
}

/// `data.terms.gravity = G(q)` (after [`forward_kinematics`]).
pub fn gravity(model: &SpatialModel, data: &mut SpatialData) {
    let gravity = gravity_acceleration(model);
    let mut force = Twist::zeros();
    for j in (0..model.dof()).rev() {
        force += data.inertias[j] * gravity;
        data.terms.gravity[j] = data.axes[j].dot(&force);
    }
}

/// `data.terms.coriolis_torque = C(q, q') q'`, the RNEA's velocity terms alone (after
/// [`forward_kinematics`]).
pub fn coriolis_torque(model: &SpatialModel, data: &mut SpatialData, dq: &JointVector) {
    compute_velocities(model, data, dq);
    let mut tau = ZERO_VECTOR;
    newton_euler(model, data, dq, &ZERO_VECTOR, Twist::zeros(), &mut tau);
    data.terms.coriolis_torque = tau;
}

/// `data.terms.coriolis = C(q, q')` with `M' = C + C'` (after [`forward_kinematics`]):
/// `C_ij = S_i' (Ic_m S_j' + Bc_m S_j)` with `m = max(i, j)` and `Ic`, `Bc` suffix sums.
pub fn coriolis_matrix(model: &SpatialModel, data: &mut SpatialData, dq: &JointVector) {
    let n = model.dof();
    compute_velocities(model, data, dq);
    let mut axis_rates = [Twist::zeros(); MAX_JOINTS];
    for j in 0..n {
        axis_rates[j] = cross_motion(&data.velocities[j], &data.axes[j]);
    }
    let mut composite = Spatial6::zeros();
    let mut composite_b = Spatial6::zeros();
    for m in (0..n).rev() {
        let (inertia, v) = (&data.inertias[m], &data.velocities[m]);
        composite += inertia;
        composite_b += (-cross_motion_matrix(v).transpose() * inertia
            - inertia * cross_motion_matrix(v)
            + force_bar_matrix(&(inertia * v)))
            * 0.5;
        // Column m, rows i <= m.
        let column = composite * axis_rates[m] + composite_b * data.axes[m];
        for i in 0..=m {
            data.terms.coriolis[i][m] = data.axes[i].dot(&column);
        }
        // Row m, columns j < m.
        let row_rate = composite * data.axes[m];
        let row_axis = composite_b.transpose() * data.axes[m];
        for j in 0..m {
            data.terms.coriolis[m][j] = row_rate.dot(&axis_rates[j]) + row_axis.dot(&data.axes[j]);
        }
    }
}

/// Forward dynamics by CRBA and an LDL' solve: `data.terms.acceleration` from
/// `M q'' = tau - C q' - G`, leaving `M`, `C q'` and `G` in `data.terms`.
pub fn forward_dynamics(
    model: &SpatialModel,
    data: &mut SpatialData,
    q: &JointVector,
    dq: &JointVector,
    tau: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    forward_kinematics(model, data, q);
    crba(model, data);
    coriolis_torque(model, data, dq);
    let n = model.dof();
    let mut rhs = ZERO_VECTOR;
    for j in 0..n {
        rhs[j] = tau[j] - data.terms.coriolis_torque[j] - data.terms.gravity[j];
    }
    cholesky_solve(n, &data.terms.mass, &rhs, &mut data.terms.acceleration)
}

/// Articulated-body algorithm in the world frame: `data.terms.acceleration` for `tau`.
// The signature of `forward_dynamics`: the same quantity by another algorithm (tests and
// benches compare the two).
pub fn aba(
    model: &SpatialModel,
    data: &mut SpatialData,
    q: &JointVector,
    dq: &JointVector,
    tau: &JointVector,
) -> Result<(), NotPositiveDefinite> {
    let n = model.dof();
    forward_kinematics(model, data, q);
    compute_velocities(model, data, dq);
    let mut bias_accelerations = [Twist::zeros(); MAX_JOINTS];
    let mut articulated = [Spatial6::zeros(); MAX_JOINTS];
    let mut bias_forces = [Twist::zeros(); MAX_JOINTS];
    for i in 0..n {
        let v = &data.velocities[i];
        bias_accelerations[i] = cross_motion(v, &data.axes[i]) * dq[i];
        articulated[i] = data.inertias[i];
        bias_forces[i] = cross_force(v, &(data.inertias[i] * v));
    }
    let mut u_columns = [Twist::zeros(); MAX_JOINTS];
    let mut inverse_d = ZERO_VECTOR;
    let mut u = ZERO_VECTOR;
    for i in (0..n).rev() {
        let axis = &data.axes[i];
        let column = articulated[i] * axis;
        let d = axis.dot(&column);
        if d.is_nan() || d <= 0.0 {
            return Err(NotPositiveDefinite);
        }
        inverse_d[i] = 1.0 / d;
        u[i] = tau[i] - axis.dot(&bias_forces[i]);
        u_columns[i] = column;
        if i > 0 {
            let reduced = articulated[i] - column * column.transpose() * inverse_d[i];
            let force =
                bias_forces[i] + reduced * bias_accelerations[i] + column * (u[i] * inverse_d[i]);
            articulated[i - 1] += reduced;
            bias_forces[i - 1] += force;
        }
    }
    let mut acceleration = gravity_acceleration(model);
    for i in 0..n {
        acceleration += bias_accelerations[i];
        let ddq = (u[i] - u_columns[i].dot(&acceleration)) * inverse_d[i];
        acceleration += data.axes[i] * ddq;
        data.terms.acceleration[i] = ddq;
    }
    Ok(())
}

/// Potential energy of gravity, zero with every centre of mass at the world's origin
/// (after [`forward_kinematics`]).
pub fn potential_energy(model: &SpatialModel, data: &SpatialData) -> f64 {
    (0..model.dof())
        .map(|i| {
            let inertia = &data.inertias[i];
            // h = m c is the angular-linear block's axial vector, read off [h]x.
            let h = Vec3::new(inertia[(5, 1)], inertia[(3, 2)], inertia[(4, 0)]);
            -h.dot(&model.gravity)
        })
        .sum()
}

/// The world position of `point`, given in body `body`'s frame, and its position Jacobian:
/// rows x, y, z, a column per joint, zero past `body` (after [`forward_kinematics`]). Joint
/// `j`'s twist `S_j = (v_O, w)` moves a point `p` at `v_O + w x p`.
pub fn point_jacobian(
    model: &SpatialModel,
    data: &SpatialData,
    body: usize,
    point: &Vec3,
) -> (Vec3, [JointVector; 3]) {
    let p = data.placements[body].act_point(point);
    let mut rows = [ZERO_VECTOR; 3];
    for j in 0..=body.min(model.dof().saturating_sub(1)) {
        let axis = &data.axes[j];
        let linear = Vec3::new(axis[0], axis[1], axis[2]);
        let angular = Vec3::new(axis[3], axis[4], axis[5]);
        let column = linear + angular.cross(&p);
        for (row, value) in rows.iter_mut().zip(column.iter()) {
            row[j] = *value;
        }
    }
    (p, rows)
}

/// Body `body`'s angular velocity Jacobian in the world frame, rows x, y, z (after
/// [`forward_kinematics`]): joint `j`'s column is its axis, zero for a prismatic joint.
pub fn angular_jacobian(model: &SpatialModel, data: &SpatialData, body: usize) -> [JointVector; 3] {
    let mut rows = [ZERO_VECTOR; 3];
    for j in 0..=body.min(model.dof().saturating_sub(1)) {
        for (row, value) in rows.iter_mut().zip(&data.axes[j].as_slice()[3..]) {
            row[j] = *value;
        }
    }
    rows
}

/// World positions of the base (the world's origin), every joint's origin and the tip:
/// `n + 2` points (after [`forward_kinematics`]).
pub fn joint_positions(model: &SpatialModel, data: &SpatialData) -> Vec<[f64; 3]> {
    let n = model.dof();
    let mut points = vec![[0.0; 3]];
    points.extend(
        data.placements[..n]
            .iter()
            .map(|p| <[f64; 3]>::from(p.translation)),
    );
    if let Some(last) = data.placements[..n].last() {
        points.push(last.act_point(&model.tip.translation).into());
    }
    points
}
