//! The arm and the true plant (Eq. 1, 17-20).
pub mod arm;
pub mod plant;
pub mod two_link;

pub use arm::{ArmData, ArmError, ArmModel, DynamicsKernel, LinkParameters};
pub use plant::{ExternalTorque, FrictionParameters, Plant, PlantParameters};
