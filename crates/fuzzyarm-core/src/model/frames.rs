//! Points on an arm's links: where each link's frame rides ([`LinkFrame`]), and a point's world
//! position and position Jacobian (Pinocchio's `getFrameJacobian` in `LOCAL_WORLD_ALIGNED`, its
//! linear rows). A push on the arm enters the plant as `J' F` through these.

use crate::linalg::{JointVector, ZERO_VECTOR};
use crate::model::arm::{ArmData, ArmModel};
use crate::model::planar;
use crate::model::spatial::{self, Mat3, Placement, Vec3};

pub use crate::model::spatial::LinkFrame;

/// A point fixed on the arm: the moving body it rides on (None: the base) and its coordinates
/// in that body's frame, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoint {
    pub body: Option<usize>,
    pub point: [f64; 3],
}

/// A point of a link at some `q`: where it is in the world, m, and its position Jacobian, rows
/// x, y, z and a column per moving joint (m/rad, or m/m for a prismatic joint).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointJacobian {
    pub position: [f64; 3],
    pub rows: [JointVector; 3],
}

impl PointJacobian {
    /// `J' F`: the joint torques (N m, or N) of a force `F` at the point (world frame, N).
    #[inline]
    pub fn transpose_times(&self, joints: usize, force: &[f64; 3]) -> JointVector {
        let mut tau = ZERO_VECTOR;
        for (row, f) in self.rows.iter().zip(force) {
            for j in 0..joints {
                tau[j] += row[j] * f;
            }
        }
        tau
    }
}

impl ArmModel {
    /// The moving joints' names, base first: a planar arm's `joint1` ... `jointN`, a URDF's own.
    pub fn joint_names(&self) -> Vec<String> {
        match self {
            ArmModel::Planar(arm) => (1..=arm.dof()).map(|j| format!("joint{j}")).collect(),
            ArmModel::Spatial(chain) => chain.joints().iter().map(|j| j.name.clone()).collect(),
        }
    }

    /// Whether joint `j` slides (its torque is a force, N) rather than turns.
    pub fn is_prismatic(&self, joint: usize) -> bool {
        match self {
            ArmModel::Planar(_) => false,
            ArmModel::Spatial(chain) => chain
                .joints()
                .get(joint)
                .is_some_and(|j| j.kind == spatial::JointKind::Prismatic),
        }
    }

    /// The arm's links: a planar arm's `link1` ... `linkN` (each at its joint, x along it), a
    /// URDF's own, fixed links included, each in its own frame.
    pub fn link_frames(&self) -> Vec<LinkFrame> {
        match self {
            ArmModel::Planar(arm) => (0..arm.dof())
                .map(|j| LinkFrame {
                    name: format!("link{}", j + 1),
                    body: Some(j),
                    placement: Placement::IDENTITY,
                })
                .collect(),
            ArmModel::Spatial(chain) => chain.links().to_vec(),
        }
    }

    /// Where `point` of the link named `link` (in the link's frame, m) rides; None where the
    /// arm has no such link.
    pub fn body_point(&self, link: &str, point: [f64; 3]) -> Option<BodyPoint> {
        point_on(&self.link_frames(), link, point)
    }
}

/// Where `point` of the link named `link` (in the link's frame, m) rides, among `frames`.
pub fn point_on(frames: &[LinkFrame], link: &str, point: [f64; 3]) -> Option<BodyPoint> {
    let frame = frames.iter().find(|f| f.name == link)?;
    let on_body = frame.placement.act_point(&Vec3::from(point));
    Some(BodyPoint {
        body: frame.body,
        point: on_body.into(),
    })
}

/// `at`'s world position and position Jacobian at `q` (a spatial arm's kinematics are left in
/// `data`, at `q`). A point on the base does not move: its Jacobian is zero.
pub fn point_jacobian(
    model: &ArmModel,
    data: &mut ArmData,
    q: &JointVector,
    at: &BodyPoint,
) -> PointJacobian {
    let Some(body) = at.body else {
        return PointJacobian {
            position: at.point,
            rows: [ZERO_VECTOR; 3],
        };
    };
    match (model, data) {
        (ArmModel::Planar(arm), _) => {
            let (position, rows) = planar::point_jacobian(arm, q, body, at.point);
            PointJacobian { position, rows }
        }
        (ArmModel::Spatial(chain), ArmData::Spatial(data)) => {
            spatial::forward_kinematics(chain, data, q);
            let (position, rows) = spatial::point_jacobian(chain, data, body, &at.point.into());
            PointJacobian {
                position: position.into(),
                rows,
            }
        }
        (ArmModel::Spatial(_), _) => {
            debug_assert!(false, "ArmData was made for another kind of ArmModel");
            PointJacobian {
                position: at.point,
                rows: [ZERO_VECTOR; 3],
            }
        }
    }
}

/// Body `body`'s rotation in the world and its angular Jacobian, rows x, y, z, for a spatial
/// arm whose kinematics `data` holds (after [`point_jacobian`] at the same `q`); None for a
/// planar arm, whose links turn about z alone.
pub fn body_rotation(
    model: &ArmModel,
    data: &ArmData,
    body: usize,
) -> Option<(Mat3, [JointVector; 3])> {
    match (model, data) {
        (ArmModel::Spatial(chain), ArmData::Spatial(data)) => Some((
            data.placements[body].rotation,
            spatial::angular_jacobian(chain, data, body),
        )),
        _ => None,
    }
}

/// A world point in body `body`'s frame at `q` (a spatial arm's kinematics are left in `data`,
/// at `q`).
pub fn world_to_body(
    model: &ArmModel,
    data: &mut ArmData,
    q: &JointVector,
    body: usize,
    world: [f64; 3],
) -> [f64; 3] {
    let placement = match (model, data) {
        (ArmModel::Planar(arm), _) => planar::body_placement(arm, q, body),
        (ArmModel::Spatial(chain), ArmData::Spatial(data)) => {
            spatial::forward_kinematics(chain, data, q);
            data.placements[body]
        }
        (ArmModel::Spatial(_), _) => Placement::IDENTITY,
    };
    let local = placement.rotation.transpose() * (Vec3::from(world) - placement.translation);
    local.into()
}
