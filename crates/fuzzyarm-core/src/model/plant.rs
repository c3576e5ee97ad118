//! The true plant: what the controller's nominal model does not know (docs/model.md, "The model").
//!
//! Eq. 1 is `M(q) q'' + C(q, q') q' + G(q) + d = tau`. Relative to the nominal `M0, C0, G0` the
//! controller uses, the total disturbance is
//! `d = friction + external + (M - M0) q'' + (C - C0) q' + (G - G0)`,
//! where the last three terms are the "model parameter perturbation" of the paper.

use crate::check::{Checker, Range};
use crate::linalg::{JointVector, MAX_JOINTS, ZERO_VECTOR};
use crate::model::arm::{ArmData, ArmError, ArmModel, LinkParameters};
use crate::model::frames::{self, BodyPoint};
use crate::script::{Entry, Script};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How the true plant differs from the nominal arm, and the disturbance torques acting on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlantParameters {
    /// Factor on every link's mass and inertia in the true plant (1 = no mismatch).
    #[schemars(transform = PlantParameters::MASS_SCALE.schema())]
    pub mass_scale: f64,
    /// Point mass at the tip of the last link (a URDF arm: at its end effector) in the true
    /// plant, kg.
    #[schemars(transform = PlantParameters::PAYLOAD_MASS.schema())]
    pub payload_mass: f64,
    /// Factor per link (link j moves with joint j) on its mass and inertia, on top of
    /// `mass_scale`: one link heavier than its model, of the same shape. Empty: 1 for every
    /// link.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schemars(transform = PlantParameters::MASS_SCALE.schema())]
    pub link_mass_scale: Vec<f64>,
    /// Factor per link on its rotational inertia about its centre of mass alone: the mass laid
    /// out differently than modelled. Empty: 1 for every link.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schemars(transform = PlantParameters::MASS_SCALE.schema())]
    pub link_inertia_scale: Vec<f64>,
    pub friction: FrictionParameters,
    pub external: ExternalTorque,
    /// Forces on points of the links, each for a while (a pointer's push, recorded).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pushes: Vec<Push>,
}

impl PlantParameters {
    pub const MASS_SCALE: Range = Range::closed(0.1, 10.0);
    pub const PAYLOAD_MASS: Range = Range::non_negative(1e4);

    /// Checks every field; a push is checked against the arm's links where `links` gives them
    /// (None: the arm does not build, and says why elsewhere).
    pub fn check(&self, joints: usize, links: Option<&ArmLinks>, check: &mut Checker) {
        check.range("mass_scale", self.mass_scale, Self::MASS_SCALE);
        check.range("payload_mass", self.payload_mass, Self::PAYLOAD_MASS);
        for (field, values) in [
            ("link_mass_scale", &self.link_mass_scale),
            ("link_inertia_scale", &self.link_inertia_scale),
        ] {
            if !values.is_empty() {
                check.joint_values(field, values, joints, Self::MASS_SCALE);
            }
        }
        check.field("friction", |check| self.friction.check(joints, check));
        check.field("external", |check| self.external.check(joints, check));
        for (i, push) in self.pushes.iter().enumerate() {
            check.field("pushes", |check| {
                check.index(i, |check| push.check(links, check))
            });
        }
    }
}

impl PlantParameters {
    /// Link `link`'s factors in the true plant: on its mass (and with it its inertia), and on
    /// its rotational inertia about its centre of mass.
    pub fn link_scales(&self, link: usize) -> (f64, f64) {
        let mass = self.mass_scale * self.link_mass_scale.get(link).copied().unwrap_or(1.0);
        let inertia = mass * self.link_inertia_scale.get(link).copied().unwrap_or(1.0);
        (mass, inertia)
    }
}

impl Default for PlantParameters {
    fn default() -> Self {
        Self {
            mass_scale: 1.0,
            payload_mass: 0.0,
            link_mass_scale: Vec::new(),
            link_inertia_scale: Vec::new(),
            friction: FrictionParameters::default(),
            external: ExternalTorque::None,
            pushes: Vec::new(),
        }
    }
}

/// A force on a point of a link for a while: a pointer's push as the configuration records it,
/// or one written by hand. It acts on the plant as `tau_push = J(q)' F` (Eq. 1's left side then
/// holds `d - J' F`: the true disturbance gains `-J' F`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Push {
    /// The link as the arm names it: a planar arm's `link1` ... `linkN`, a URDF's own (fixed
    /// links such as `tool0` too).
    pub link: String,
    /// The point in the link's frame, m (a planar link's: at its joint, x along the link).
    #[schemars(transform = Push::POINT.schema())]
    pub point: [f64; 3],
    /// The force in the world frame, N.
    #[schemars(transform = Push::FORCE.schema())]
    pub force: [f64; 3],
    /// It acts for `from <= t < to`, s.
    #[schemars(transform = Push::TIME.schema())]
    pub from: f64,
    #[schemars(transform = Push::TIME.schema())]
    pub to: f64,
}

/// The links a push may name (the ones that move), those fixed to the base, and whether the
/// arm moves in the x-y plane alone.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmLinks {
    pub names: Vec<String>,
    pub fixed: Vec<String>,
    pub planar: bool,
}

impl ArmLinks {
    pub fn of(arm: &ArmModel) -> Self {
        let (moving, fixed): (Vec<_>, Vec<_>) = arm
            .link_frames()
            .into_iter()
            .partition(|f| f.body.is_some());
        Self {
            names: moving.into_iter().map(|f| f.name).collect(),
            fixed: fixed.into_iter().map(|f| f.name).collect(),
            planar: matches!(arm, ArmModel::Planar(_)),
        }
    }

    /// `link` is one of the links that move (a push or a path on one fixed to the base would
    /// move nothing).
    pub fn check_link(&self, field: &str, link: &str, check: &mut Checker) {
        if self.fixed.iter().any(|fixed| fixed == link) {
            check.fail(
                field,
                format!("'{link}' is fixed to the base: a force or a path on it moves nothing"),
            );
        } else if !self.names.iter().any(|name| name == link) {
            let some: Vec<&str> = self.names.iter().take(8).map(String::as_str).collect();
            let more = if self.names.len() > some.len() {
                ", ..."
            } else {
                ""
            };
            check.fail(
                field,
                format!(
                    "the arm has no link '{link}' (its links: {}{more})",
                    some.join(", ")
                ),
            );
        }
    }
}

impl Push {
    /// A point within 100 m of its link's frame.
    pub const POINT: Range = Range::symmetric(100.0);
    pub const FORCE: Range = Range::symmetric(1e6);
    pub const TIME: Range = Range::non_negative(1e6);

    pub fn check(&self, links: Option<&ArmLinks>, check: &mut Checker) {
        check.all("point", &self.point, Self::POINT);
        check.all("force", &self.force, Self::FORCE);
        check.range("from", self.from, Self::TIME);
        if check.range("to", self.to, Self::TIME) && self.to < self.from {
            check.fail("to", format!("must be at least from ({})", self.from));
        }
        let Some(links) = links else {
            return;
        };
        links.check_link("link", &self.link, check);
        if links.planar {
            for (field, values) in [("point", self.point), ("force", self.force)] {
                if values[2] != 0.0 {
                    check.fail(
                        field,
                        format!(
                            "a planar arm moves in the x-y plane: z must be 0, got {}",
                            values[2]
                        ),
                    );
                }
            }
        }
    }
}

/// Joint friction `d_f = coulomb * sgn(q') + viscous * q'` (paper section 4.2: coulomb = 30 N m),
/// times a factor per joint where `per_joint` gives one; plus each joint's own terms where
/// `joints` gives them (beyond the paper: friction fitted to a recorded log).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields, default)]
pub struct FrictionParameters {
    /// Coulomb friction amplitude, N m.
    #[schemars(transform = FrictionParameters::COULOMB.schema())]
    pub coulomb: f64,
    /// 0 for the exact sgn(q'); otherwise sgn is replaced by tanh(q' / smoothing), rad/s.
    #[schemars(transform = FrictionParameters::SMOOTHING.schema())]
    pub smoothing: f64,
    /// Viscous friction coefficient, N m s/rad.
    #[schemars(transform = FrictionParameters::VISCOUS.schema())]
    pub viscous: f64,
    /// Factor on both per joint (a wrist's friction is a fraction of a shoulder's); empty: 1
    /// for every joint.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schemars(transform = FrictionParameters::FACTOR.schema())]
    pub per_joint: Vec<f64>,
    /// Each joint's own friction, added to the terms above; empty: none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub joints: Vec<JointFriction>,
}

/// One joint's own friction: `coulomb * sgn(q') + viscous * q' + offset` (sgn smoothed as the
/// shared term's), N m and N m s/rad (N and N s/m for a prismatic joint).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields, default)]
pub struct JointFriction {
    #[schemars(transform = FrictionParameters::COULOMB.schema())]
    pub coulomb: f64,
    #[schemars(transform = FrictionParameters::VISCOUS.schema())]
    pub viscous: f64,
    /// A constant torque in d's sign, N m (N).
    #[schemars(transform = JointFriction::OFFSET.schema())]
    pub offset: f64,
}

impl JointFriction {
    pub const OFFSET: Range = Range::symmetric(1e4);

    pub fn check(&self, check: &mut Checker) {
        check.range("coulomb", self.coulomb, FrictionParameters::COULOMB);
        check.range("viscous", self.viscous, FrictionParameters::VISCOUS);
        check.range("offset", self.offset, Self::OFFSET);
    }
}

impl FrictionParameters {
    pub const COULOMB: Range = Range::non_negative(1e4);
    pub const SMOOTHING: Range = Range::non_negative(100.0);
    pub const VISCOUS: Range = Range::non_negative(1e4);
    pub const FACTOR: Range = Range::non_negative(100.0);

    pub fn check(&self, joints: usize, check: &mut Checker) {
        check.range("coulomb", self.coulomb, Self::COULOMB);
        check.range("smoothing", self.smoothing, Self::SMOOTHING);
        check.range("viscous", self.viscous, Self::VISCOUS);
        if !self.per_joint.is_empty() {
            check.joint_values("per_joint", &self.per_joint, joints, Self::FACTOR);
        }
        if !self.joints.is_empty() && check.per_joint("joints", self.joints.len(), joints) {
            for (i, joint) in self.joints.iter().enumerate() {
                check.field("joints", |check| check.index(i, |check| joint.check(check)));
            }
        }
    }

    /// Joint `j`'s factor.
    pub fn factor(&self, joint: usize) -> f64 {
        self.per_joint.get(joint).copied().unwrap_or(1.0)
    }
}

/// External disturbance torque per joint, entering `d` on the left of Eq. 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ExternalTorque {
    #[default]
    None,
    /// `torque` from `start_time` on.
    Step {
        /// s
        #[schemars(transform = ExternalTorque::TIME.schema())]
        start_time: f64,
        /// N m, one per joint.
        #[schemars(transform = ExternalTorque::TORQUE.schema())]
        torque: Vec<f64>,
    },
    /// `amplitude * sin(angular_frequency * t)`.
    Sine {
        /// N m, one per joint.
        #[schemars(transform = ExternalTorque::TORQUE.schema())]
        amplitude: Vec<f64>,
        /// rad/s
        #[schemars(transform = ExternalTorque::ANGULAR_FREQUENCY.schema())]
        angular_frequency: f64,
    },
    /// `fn disturbance(x)` in Rhai (beyond the paper; `docs/scripts.md`): `x` holds `t`, `q`
    /// and `dq`, and it returns one torque per joint, in d's sign (as friction: it opposes a
    /// positive tau). Evaluated at each step's start and held over the step.
    Script { source: String },
}

impl ExternalTorque {
    /// Largest external torque, N m.
    pub const TORQUE: Range = Range::symmetric(1e6);
    pub const TIME: Range = Range::non_negative(1e6);
    pub const ANGULAR_FREQUENCY: Range = Range::non_negative(1e5);

    pub fn check(&self, joints: usize, check: &mut Checker) {
        match self {
            ExternalTorque::None => {}
            ExternalTorque::Step { start_time, torque } => {
                check.range("start_time", *start_time, Self::TIME);
                check.joint_values("torque", torque, joints, Self::TORQUE);
            }
            ExternalTorque::Sine {
                amplitude,
                angular_frequency,
            } => {
                check.range(
                    "angular_frequency",
                    *angular_frequency,
                    Self::ANGULAR_FREQUENCY,
                );
                check.joint_values("amplitude", amplitude, joints, Self::TORQUE);
            }
            ExternalTorque::Script { source } => {
                if let Err(error) = Script::compile(source, Entry::Disturbance) {
                    check.fail("source", error.to_string());
                }
            }
        }
    }
}

/// The true plant: its own arm model and the disturbance torques.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    pub arm: ArmModel,
    friction: FrictionParameters,
    /// `friction.factor(j)` per joint and each joint's own terms, read in the step loop.
    friction_factors: JointVector,
    own_friction: [JointFriction; MAX_JOINTS],
    external: ExternalTorque,
    external_vector: JointVector,
    /// By their start, with the longest one's length.
    pushes: Vec<AppliedPush>,
    longest_push: f64,
    /// A scripted disturbance, the torque it gave at this step's start, and why it failed.
    script: Option<Script>,
    script_torque: JointVector,
    script_fault: Option<String>,
}

/// A push as the plant applies it: at a point of a body.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AppliedPush {
    at: BodyPoint,
    force: [f64; 3],
    from: f64,
    to: f64,
}

impl AppliedPush {
    fn acts_at(&self, t: f64) -> bool {
        self.from <= t && t < self.to
    }
}

/// The pushes on `arm`'s bodies, by their start; a push on a link the arm lacks or on its base
/// (the configuration's check refuses them) is left out.
fn applied_pushes(arm: &ArmModel, pushes: &[Push]) -> Vec<AppliedPush> {
    let frames = arm.link_frames();
    let mut applied: Vec<AppliedPush> = pushes
        .iter()
        .filter_map(|push| {
            let at =
                frames::point_on(&frames, &push.link, push.point).filter(|at| at.body.is_some())?;
            Some(AppliedPush {
                at,
                force: push.force,
                from: push.from,
                to: push.to,
            })
        })
        .collect();
    applied.sort_by(|a, b| a.from.total_cmp(&b.from));
    applied
}

/// The longest push, s: no push that started longer ago than this acts now.
fn longest(pushes: &[AppliedPush]) -> f64 {
    pushes.iter().map(|p| p.to - p.from).fold(0.0, f64::max)
}

impl Plant {
    /// The true plant of a nominal arm: masses scaled, the payload at the tip.
    pub fn new(nominal: &ArmModel, parameters: &PlantParameters) -> Result<Self, ArmError> {
        let arm = match nominal {
            ArmModel::Planar(arm) => {
                ArmModel::planar(&true_links(arm.links(), parameters), arm.gravity())?
            }
            ArmModel::Spatial(chain) => ArmModel::Spatial(
                chain.with_mismatch(|link| parameters.link_scales(link), parameters.payload_mass),
            ),
        };
        let external_vector = match &parameters.external {
            ExternalTorque::None | ExternalTorque::Script { .. } => ZERO_VECTOR,
            ExternalTorque::Step { torque, .. } => crate::linalg::vector_from_slice(torque),
            ExternalTorque::Sine { amplitude, .. } => crate::linalg::vector_from_slice(amplitude),
        };
        // Checked with the configuration: a script that does not compile never gets here.
        let script = match &parameters.external {
            ExternalTorque::Script { source } => Script::compile(source, Entry::Disturbance).ok(),
            _ => None,
        };
        let pushes = applied_pushes(&arm, &parameters.pushes);
        Ok(Self {
            friction_factors: friction_factors(&parameters.friction),
            own_friction: own_friction(&parameters.friction),
            longest_push: longest(&pushes),
            pushes,
            arm,
            friction: parameters.friction.clone(),
            external: parameters.external.clone(),
            external_vector,
            script,
            script_torque: ZERO_VECTOR,
            script_fault: None,
        })
    }

    /// Evaluates the scripted disturbance at a step's start `(t, q, q')`; the step's stages
    /// hold it. A fault leaves a non-finite torque and [`Plant::fault`].
    pub fn sample_script<const N: usize>(&mut self, t: f64, q: &JointVector, dq: &JointVector) {
        let Some(script) = &self.script else {
            return;
        };
        if self.script_fault.is_some() {
            return;
        }
        let mut x = rhai::Map::new();
        x.insert("t".into(), rhai::Dynamic::from_float(t));
        x.insert("q".into(), crate::script::array(&q[..N]));
        x.insert("dq".into(), crate::script::array(&dq[..N]));
        let outcome = script
            .call(rhai::Dynamic::from_map(x))
            .map_err(|error| error.to_string())
            .and_then(|value| {
                crate::script::read_numbers(&value, "the torque", &mut self.script_torque[..N])
            });
        if let Err(reason) = outcome {
            self.script_torque = [f64::NAN; MAX_JOINTS];
            self.script_fault = Some(format!(
                "the disturbance's fn disturbance(x) failed at t = {t:.4} s: {reason}"
            ));
        }
    }

    pub fn has_script(&self) -> bool {
        self.script.is_some()
    }

    /// Why the scripted disturbance stopped the run.
    pub fn fault(&self) -> Option<&str> {
        self.script_fault.as_deref()
    }

    /// Back before any step: the scripted disturbance's last torque and fault forgotten (a
    /// reset, a fork's restore; the next step samples it afresh).
    pub fn forget_script_sample(&mut self) {
        self.script_torque = ZERO_VECTOR;
        self.script_fault = None;
    }

    pub fn friction(&self) -> &FrictionParameters {
        &self.friction
    }

    /// What may change while a simulation runs: the friction (a live slider) and the pushes
    /// (a pointer's, recorded as it pushes).
    pub fn set_live(&mut self, parameters: &PlantParameters) {
        self.friction_factors = friction_factors(&parameters.friction);
        self.own_friction = own_friction(&parameters.friction);
        self.friction = parameters.friction.clone();
        self.pushes = applied_pushes(&self.arm, &parameters.pushes);
        self.longest_push = longest(&self.pushes);
    }

    /// Adds `J(q)' F` of every push acting at `t` to `tau` (a spatial arm's kinematics at `q`
    /// are left in `data`). Without pushes it returns at once.
    #[inline]
    pub fn add_push_torque(
        &self,
        t: f64,
        q: &JointVector,
        data: &mut ArmData,
        tau: &mut JointVector,
    ) {
        if self.pushes.is_empty() {
            return;
        }
        let joints = self.arm.dof();
        for push in self.pushes_at(t) {
            let jacobian = frames::point_jacobian(&self.arm, data, q, &push.at);
            let torque = jacobian.transpose_times(joints, &push.force);
            for j in 0..joints {
                tau[j] += torque[j];
            }
        }
    }

    /// The pushes acting at `t`: of those started by then, the ones started within the longest
    /// push's length (a recorded push is many short samples: a few are looked at, not all).
    fn pushes_at(&self, t: f64) -> impl Iterator<Item = &AppliedPush> {
        let end = self.pushes.partition_point(|p| p.from <= t);
        let start = self.pushes[..end].partition_point(|p| p.from + self.longest_push <= t);
        self.pushes[start..end].iter().filter(move |p| p.acts_at(t))
    }

    /// The sum of the forces acting at `t`, world frame, N.
    pub fn push_force(&self, t: f64) -> [f64; 3] {
        let mut total = [0.0; 3];
        for push in self.pushes_at(t) {
            for (sum, f) in total.iter_mut().zip(push.force) {
                *sum += f;
            }
        }
        total
    }

    /// The part of `d` that is not model mismatch: friction plus external torque at time `t`,
    /// for the arm's joint count `N` (compile-time, the simulation's step's).
    #[inline(always)]
    pub fn disturbance_n<const N: usize>(&self, t: f64, dq: &JointVector) -> [f64; N] {
        debug_assert_eq!(N, self.arm.dof());
        let mut out = [0.0; N];
        let external_factor = match self.external {
            ExternalTorque::None | ExternalTorque::Script { .. } => 0.0,
            ExternalTorque::Step { start_time, .. } => {
                if t >= start_time {
                    1.0
                } else {
                    0.0
                }
            }
            ExternalTorque::Sine {
                angular_frequency, ..
            } => (angular_frequency * t).sin(),
        };
        let f = &self.friction;
        for j in 0..N {
            let direction = if f.smoothing > 0.0 {
                (dq[j] / f.smoothing).tanh()
            } else {
                sgn(dq[j])
            };
            let own = &self.own_friction[j];
            out[j] = self.friction_factors[j] * (f.coulomb * direction + f.viscous * dq[j])
                + (own.coulomb * direction + own.viscous * dq[j] + own.offset)
                + external_factor * self.external_vector[j]
                + self.script_torque[j];
        }
        out
    }
}

fn friction_factors(friction: &FrictionParameters) -> JointVector {
    let mut factors = [1.0; MAX_JOINTS];
    for (j, factor) in factors.iter_mut().enumerate() {
        *factor = friction.factor(j);
    }
    factors
}

/// Each joint's own friction terms, zero where the configuration gives none.
fn own_friction(friction: &FrictionParameters) -> [JointFriction; MAX_JOINTS] {
    let mut own = [JointFriction::default(); MAX_JOINTS];
    for (slot, joint) in own.iter_mut().zip(&friction.joints) {
        *slot = *joint;
    }
    own
}

/// sgn with sgn(0) = 0, as in the paper's friction and sliding-mode laws.
#[inline]
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The true plant's links: masses and inertias scaled ([`PlantParameters::link_scales`]), the
/// payload lumped into the last link.
pub fn true_links(nominal: &[LinkParameters], parameters: &PlantParameters) -> Vec<LinkParameters> {
    let mut links: Vec<LinkParameters> = nominal
        .iter()
        .enumerate()
        .map(|(j, l)| {
            let (mass, inertia) = parameters.link_scales(j);
            LinkParameters {
                mass: l.mass * mass,
                inertia: l.inertia * inertia,
                ..*l
            }
        })
        .collect();
    if let Some(last) = links.last_mut()
        && parameters.payload_mass > 0.0
    {
        let payload = parameters.payload_mass;
        let mass = last.mass + payload;
        let com = (last.mass * last.com + payload * last.length) / mass;
        let inertia = last.inertia
            + last.mass * (last.com - com).powi(2)
            + payload * (last.length - com).powi(2);
        *last = LinkParameters {
            mass,
            length: last.length,
            com,
            inertia,
        };
    }
    links
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn payload_moves_the_centre_of_mass_and_adds_inertia() {
        let rod = LinkParameters::uniform_rod(1.0, 2.0);
        let links = true_links(
            &[rod],
            &PlantParameters {
                payload_mass: 1.0,
                ..Default::default()
            },
        );
        let l = links[0];
        assert_eq!(l.mass, 2.0);
        assert!((l.com - 1.5).abs() < 1e-15);
        // Inertia about the joint must be the rod's m l^2 / 3 plus the payload's m l^2.
        let about_joint = l.inertia + l.mass * l.com * l.com;
        assert!((about_joint - (4.0 / 3.0 + 4.0)).abs() < 1e-12);
    }

    #[test]
    fn a_link_s_factors_scale_its_own_mass_and_inertia() {
        let rods = [
            LinkParameters::uniform_rod(1.0, 2.0),
            LinkParameters::uniform_rod(0.8, 1.5),
        ];
        let scaled = |parameters: PlantParameters| true_links(&rods, &parameters);
        // The same factor on every link is the whole plant's factor, to the bit.
        assert_eq!(
            scaled(PlantParameters {
                link_mass_scale: vec![1.3, 1.3],
                ..Default::default()
            }),
            scaled(PlantParameters {
                mass_scale: 1.3,
                ..Default::default()
            })
        );
        // One link's factors touch that link alone; the inertia factor leaves its mass.
        let links = scaled(PlantParameters {
            mass_scale: 2.0,
            link_mass_scale: vec![1.0, 0.5],
            link_inertia_scale: vec![3.0, 1.0],
            ..Default::default()
        });
        assert_eq!(
            (links[0].mass, links[0].inertia),
            (2.0, rods[0].inertia * 6.0)
        );
        assert_eq!((links[1].mass, links[1].inertia), (0.8, rods[1].inertia));
        assert_eq!(
            (links[0].com, links[1].length),
            (rods[0].com, rods[1].length)
        );
    }

    #[test]
    fn friction_opposes_motion_and_is_zero_at_rest() {
        let plant = Plant::new(
            &ArmModel::planar(&[LinkParameters::uniform_rod(1.0, 1.0); 2], 1.0).unwrap(),
            &PlantParameters {
                friction: FrictionParameters {
                    coulomb: 30.0,
                    ..Default::default()
                },
                ..Default::default()
            },
        )
        .unwrap();
        let d = plant.disturbance_n::<2>(0.0, &crate::linalg::vector_from_slice(&[0.5, 0.0]));
        assert_eq!(d, [30.0, 0.0]);
    }

    #[test]
    fn each_joints_own_friction_adds_to_the_shared_terms_and_is_checked_per_joint() {
        let arm = ArmModel::planar(&[LinkParameters::uniform_rod(1.0, 1.0); 2], 1.0).unwrap();
        let own = |coulomb, viscous, offset| JointFriction {
            coulomb,
            viscous,
            offset,
        };
        let friction = FrictionParameters {
            coulomb: 30.0,
            per_joint: vec![1.0, 0.5],
            joints: vec![own(2.0, 1.0, 0.25), own(0.0, 4.0, -1.0)],
            ..Default::default()
        };
        let parameters = PlantParameters {
            friction: friction.clone(),
            ..Default::default()
        };
        let plant = Plant::new(&arm, &parameters).unwrap();
        let d = plant.disturbance_n::<2>(0.0, &crate::linalg::vector_from_slice(&[0.5, -2.0]));
        assert_eq!(d, [30.0 + 2.0 + 0.5 + 0.25, -15.0 - 8.0 - 1.0]);
        // At rest only the offsets are left.
        assert_eq!(plant.disturbance_n::<2>(0.0, &ZERO_VECTOR), [0.25, -1.0]);
        let mut check = Checker::default();
        let one_joint = FrictionParameters {
            joints: vec![own(-1.0, 0.0, 0.0)],
            ..friction
        };
        one_joint.check(2, &mut check);
        let errors = check.finish().unwrap_err();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert_eq!(errors[0].path, "joints");
        let mut check = Checker::default();
        let negative = FrictionParameters {
            joints: vec![own(-1.0, 0.0, 0.0), own(0.0, 0.0, 0.0)],
            ..Default::default()
        };
        negative.check(2, &mut check);
        let errors = check.finish().unwrap_err();
        assert_eq!(errors[0].path, "joints[0].coulomb", "{errors:?}");
    }
}
