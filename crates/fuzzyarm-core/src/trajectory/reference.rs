//! What a reference gives at one instant: the joints' desired positions, velocities and
//! accelerations, whichever kind of reference gives them.

use crate::linalg::{JointVector, ZERO_VECTOR};

/// Desired joint vectors at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointReference {
    pub position: JointVector,
    pub velocity: JointVector,
    pub acceleration: JointVector,
}

impl Default for JointReference {
    fn default() -> Self {
        Self {
            position: ZERO_VECTOR,
            velocity: ZERO_VECTOR,
            acceleration: ZERO_VECTOR,
        }
    }
}
