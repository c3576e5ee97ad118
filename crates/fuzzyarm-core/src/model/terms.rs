//! What the dynamics algorithms compute, whichever model computes it: the terms of Eq. 1,
//! `M(q) q'' + C(q, q') q' + G(q) = tau - d`, in joint space.

use crate::check::FieldError;
use crate::linalg::{JointMatrix, JointVector, ZERO_MATRIX, ZERO_VECTOR};

/// The results of the last call of each algorithm (Pinocchio keeps them in `data` the same way).
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicsTerms {
    /// Mass matrix `M(q)`.
    pub mass: JointMatrix,
    /// Coriolis matrix `C(q, q')`, chosen so that `M' = C + C'` (`M' - 2C` skew-symmetric).
    pub coriolis: JointMatrix,
    /// Coriolis and centrifugal torque `C(q, q') q'`.
    pub coriolis_torque: JointVector,
    /// Gravity torque `G(q)`.
    pub gravity: JointVector,
    /// Joint acceleration from the last forward dynamics.
    pub acceleration: JointVector,
}

impl Default for DynamicsTerms {
    fn default() -> Self {
        Self {
            mass: ZERO_MATRIX,
            coriolis: ZERO_MATRIX,
            coriolis_torque: ZERO_VECTOR,
            gravity: ZERO_VECTOR,
            acceleration: ZERO_VECTOR,
        }
    }
}

/// Why an arm could not be built: every problem found, each with its field path.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("; "))]
pub struct ArmError(pub Vec<FieldError>);
