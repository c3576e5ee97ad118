//! The true plant: what the controller's nominal model does not know (docs/model.md, "The model").
//!
//! Eq. 1 is `M(q) q'' + C(q, q') q' + G(q) + d = tau`. Relative to the nominal `M0, C0, G0` the
//! controller uses, the total disturbance is
//! `d = friction + external + (M - M0) q'' + (C - C0) q' + (G - G0)`,
//! where the last three terms are the "model parameter perturbation" of the paper.

use crate::check::{Checker, Range};
use crate::linalg::{JointVector, MAX_JOINTS, ZERO_VECTOR};
use crate::model::arm::{ArmError, ArmModel, LinkParameters};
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
}

impl PlantParameters {
    pub const MASS_SCALE: Range = Range::closed(0.1, 10.0);
    pub const PAYLOAD_MASS: Range = Range::non_negative(1e4);

    pub fn check(&self, joints: usize, check: &mut Checker) {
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
        }
    }
}

/// Joint friction `d_f = coulomb * sgn(q') + viscous * q'` (paper section 4.2: coulomb = 30 N m),
/// times a factor per joint where `per_joint` gives one.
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
        }
    }
}

/// The true plant: its own arm model and the disturbance torques.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    pub arm: ArmModel,
    friction: FrictionParameters,
    /// `friction.factor(j)` per joint, read in the step loop.
    friction_factors: JointVector,
    external: ExternalTorque,
    external_vector: JointVector,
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
            ExternalTorque::None => ZERO_VECTOR,
            ExternalTorque::Step { torque, .. } => crate::linalg::vector_from_slice(torque),
            ExternalTorque::Sine { amplitude, .. } => crate::linalg::vector_from_slice(amplitude),
        };
        Ok(Self {
            friction_factors: friction_factors(&parameters.friction),
            arm,
            friction: parameters.friction.clone(),
            external: parameters.external.clone(),
            external_vector,
        })
    }

    pub fn friction(&self) -> &FrictionParameters {
        &self.friction
    }

    /// Friction can change while a simulation runs (a live slider).
    pub fn set_friction(&mut self, friction: FrictionParameters) {
        self.friction_factors = friction_factors(&friction);
        self.friction = friction;
    }

    /// The part of `d` that is not model mismatch: friction plus external torque at time `t`,
    /// for the arm's joint count `N` (compile-time, the simulation's step's).
    #[inline(always)]
    pub fn disturbance_n<const N: usize>(&self, t: f64, dq: &JointVector) -> [f64; N] {
        debug_assert_eq!(N, self.arm.dof());
        let mut out = [0.0; N];
        let external_factor = match self.external {
            ExternalTorque::None => 0.0,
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
            out[j] = self.friction_factors[j] * (f.coulomb * direction + f.viscous * dq[j])
                + external_factor * self.external_vector[j];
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
}
