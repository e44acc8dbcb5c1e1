//! The outcome of inverse kinematics, each leg solved for the platform
//! pose on its own (docs/math.md, "Inverse kinematics"; the legs' solver is
//! the `leg` module's, the mechanism's [`Kinematics::inverse_kinematics`](crate::Kinematics::inverse_kinematics)).

use nalgebra::SVector;

use crate::leg::{LegsIk, OutsideLimits};

/// How an inverse kinematics solve ended.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub enum IkStatus<T> {
    /// Every leg reached the target.
    Converged,
    /// Leg `leg` did not within the iteration bound (the target may be out
    /// of its reach).
    DidNotConverge {
        /// The first leg that did not converge.
        leg: usize,
    },
    /// Leg `leg` reached the target only in the other working mode than
    /// its declaration's (`branch(…)` on joint `name`, index `joint` in
    /// `q_c`), from its seed and from the mirrored joints.
    OtherBranch {
        /// The leg.
        leg: usize,
        /// The joint, by index in `q_c`.
        joint: usize,
        /// Its name in the leg's declaration.
        name: &'static str,
    },
    /// Leg `leg` reached the target with a joint outside its declared
    /// travel.
    OutOfLimits {
        /// The leg.
        leg: usize,
        /// The joint, its value and its travel.
        outside: OutsideLimits<T>,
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
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::SerdeScalar",
        deserialize = "T: crate::SerdeScalar, 'de: 'static"
    ))
)]
pub struct InverseKinematics<T, const NC: usize, const NA: usize> {
    /// How the solve ended.
    pub status: IkStatus<T>,
    /// All joints, leg by leg.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_c: SVector<T, NC>,
    /// The actuator set points, `S_a q_c`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_a: SVector<T, NA>,
    /// Per-leg summary.
    pub legs: LegsIk<T>,
}

/// The answer of inverse kinematics for the actuators alone
/// ([`Kinematics::inverse_actuators`](crate::Kinematics::inverse_actuators)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::SerdeScalar",
        deserialize = "T: crate::SerdeScalar, 'de: 'static"
    ))
)]
pub struct InverseActuators<T, const NA: usize> {
    /// How the solve ended, as for the whole of inverse kinematics; where
    /// the passive joints were not solved for, only the actuators' working
    /// modes and travel are checked.
    pub status: IkStatus<T>,
    /// The actuator set points.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_a: SVector<T, NA>,
    /// Whether each actuator came from its leg's closed form at the pose
    /// alone (the mechanism is
    /// [`TASK_SPACE`](crate::Mechanism::TASK_SPACE), closed forms are on and
    /// no singularity report is asked for), without the passive joints;
    /// otherwise from the whole of inverse kinematics.
    pub at_pose: bool,
}
