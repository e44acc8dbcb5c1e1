//! The outcome of inverse kinematics, each leg solved for the platform
//! pose on its own (docs/math.md, "Inverse kinematics"; the legs' solver is
//! the `leg` module's, the mechanism's [`Kinematics::inverse_kinematics`](crate::Kinematics::inverse_kinematics)).

use nalgebra::SVector;

use crate::leg::LegsIk;

/// How an inverse kinematics solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IkStatus {
    /// Every leg reached the target.
    Converged,
    /// Leg `leg` did not within the iteration bound (the target may be out
    /// of its reach).
    DidNotConverge {
        /// The first leg that did not converge.
        leg: usize,
    },
    /// Every leg reached the target, but leg `leg`'s Jacobian is singular
    /// there (a Type I singularity).
    Singular {
        /// The worst leg.
        leg: usize,
    },
}

/// The answer of inverse kinematics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseKinematics<T, const NC: usize, const NA: usize> {
    /// How the solve ended.
    pub status: IkStatus,
    /// All joints, leg by leg.
    pub q_c: SVector<T, NC>,
    /// The actuator set points, `S_a q_c`.
    pub q_a: SVector<T, NA>,
    /// Per-leg summary.
    pub legs: LegsIk<T>,
}
