//! The arm and the true plant (Eq. 1, 17-20): the paper's planar arms and serial arms in 3-D.
pub mod arm;
pub mod frames;
pub mod planar;
pub mod plant;
pub mod spatial;
pub mod terms;
pub mod two_link;
pub mod urdf;
pub mod visual;

pub use arm::{ArmData, ArmError, ArmModel, DynamicsKernel, LinkParameters};
pub use plant::{ExternalTorque, FrictionParameters, JointFriction, Plant, PlantParameters, Push};
