//! Typed errors of the runtime: what went wrong, with the numbers.

use core::fmt;

/// Which input of a call was at fault.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Input {
    /// `q_a`, the actuators' values (of a call, or of a joint state).
    ActiveJoints,
    /// `q_p`, the passive joints given as a guess (or predicted from the
    /// previous cycle's).
    PassiveJoints,
    /// `q_c`, all joints (a configuration, or a seed).
    AllJoints,
    /// `q̇_a`, the actuators' rates.
    ActiveRates,
    /// `q̈_a`, the actuators' accelerations.
    ActiveAccelerations,
    /// The target pose of inverse kinematics, or a control reference's pose.
    TargetPose,
    /// An operational error given to N2 (in a control step: the reference's
    /// velocity or acceleration).
    OperationalError,
    /// A secondary motion's `q̇_0` or `q̈_0`.
    SecondaryMotion,
    /// A Jacobian given to a control block.
    Jacobian,
    /// Parameter `name` of leg `leg`: `params.leg.name` (legs from 0, in
    /// declaration order).
    Parameter {
        /// The leg.
        leg: usize,
        /// The parameter's name in the leg's declaration.
        name: &'static str,
    },
    /// What the legs computed from finite inputs (the closure, a Jacobian):
    /// the joints or parameters are too large for the scalar type.
    Kinematics,
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::ActiveJoints => f.write_str("q_a (the active joints)"),
            Input::PassiveJoints => f.write_str("q_p (the passive joints)"),
            Input::AllJoints => f.write_str("q_c (all joints)"),
            Input::ActiveRates => f.write_str("q̇_a (the active joints' rates)"),
            Input::ActiveAccelerations => f.write_str("q̈_a (the active joints' accelerations)"),
            Input::TargetPose => f.write_str("the target pose"),
            Input::OperationalError => {
                f.write_str("the operational error (the reference's velocity or acceleration)")
            }
            Input::SecondaryMotion => f.write_str("the secondary motion"),
            Input::Jacobian => f.write_str("the Jacobian"),
            Input::Parameter { leg, name } => write!(f, "parameter `params.{leg}.{name}`"),
            Input::Kinematics => {
                f.write_str("the legs' kinematics (finite inputs too large for the scalar type)")
            }
        }
    }
}

/// Why a kinematics call returned no answer.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub enum KinematicsError<T> {
    /// An input, or what the legs computed from it, is NaN or infinite.
    NonFinite {
        /// Which input.
        input: Input,
        /// Index of the first non-finite entry (of the vector or matrix,
        /// column-major; `0` for a parameter or a pose).
        index: usize,
    },
    /// `σ_min(B_p)` is under the threshold: a Type II singularity, where
    /// `∂q_p/∂q_a` and `J_c` do not exist.
    Singular {
        /// The smallest singular value of `B_p`.
        sigma_min: T,
        /// The threshold it fell under.
        threshold: T,
    },
    /// `σ_min(J_c N)` is under the threshold: a Type I singularity, where
    /// some actuator motion leaves the platform still and the inverse
    /// Jacobian does not exist.
    ActuationSingular {
        /// The smallest of the singular values of `J_c N` that must not
        /// vanish.
        sigma_min: T,
        /// The threshold it fell under.
        threshold: T,
    },
    /// `σ_min(J_inv)` is under the threshold, where `J_inv = ∂q_a/∂x` is
    /// the inverse Jacobian of forward kinematics on the pose: a Type II
    /// singularity, where `J_c` does not exist.
    PoseSingular {
        /// The smallest singular value of `J_inv`.
        sigma_min: T,
        /// The threshold it fell under.
        threshold: T,
    },
    /// Forward kinematics on the platform pose was asked of a mechanism
    /// with a leg it does not apply to
    /// ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE)).
    NotTaskSpace {
        /// The mechanism's name.
        mechanism: &'static str,
    },
    /// An index names no active joint.
    NoSuchJoint {
        /// The index given.
        index: usize,
        /// How many active joints there are.
        active_joints: usize,
    },
}

impl<T: fmt::Display> fmt::Display for KinematicsError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KinematicsError::NonFinite {
                input: input @ (Input::Parameter { .. } | Input::TargetPose),
                ..
            } => write!(f, "{input} is not finite"),
            KinematicsError::NonFinite { input, index } => {
                write!(f, "non-finite value in {input} at index {index}")
            }
            KinematicsError::Singular {
                sigma_min,
                threshold,
            } => {
                write!(
                    f,
                    "Type II singularity: σ_min(B_p) = {sigma_min} < {threshold}"
                )
            }
            KinematicsError::ActuationSingular {
                sigma_min,
                threshold,
            } => {
                write!(
                    f,
                    "Type I singularity: σ_min(J_c N) = {sigma_min} < {threshold}, so some actuator motion leaves the platform still"
                )
            }
            KinematicsError::PoseSingular {
                sigma_min,
                threshold,
            } => {
                write!(
                    f,
                    "Type II singularity: σ_min(J_inv) = {sigma_min} < {threshold}"
                )
            }
            KinematicsError::NotTaskSpace { mechanism } => {
                write!(
                    f,
                    "`{mechanism}` has a leg whose actuator is not a function of the platform pose alone (forward kinematics on the pose needs every leg to have as many joints as closure rows, a closed-form inverse, and one actuator, the joint that sets the distance it reaches)"
                )
            }
            KinematicsError::NoSuchJoint {
                index,
                active_joints,
            } => {
                write!(
                    f,
                    "no active joint {index}: the mechanism has {active_joints} (0 to {})",
                    active_joints.saturating_sub(1)
                )
            }
        }
    }
}

impl<T: fmt::Debug + fmt::Display> core::error::Error for KinematicsError<T> {}

/// Whether every value is finite. Each is tested, with no early exit, so
/// that the loop vectorises: it runs on every closure of every cycle.
#[inline]
pub(crate) fn all_finite<T: nalgebra::RealField + Copy>(values: &[T]) -> bool {
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

/// `Err(NonFinite)` at the first non-finite entry of `values`.
pub(crate) fn check_finite<T: nalgebra::RealField + Copy>(
    values: &[T],
    input: Input,
) -> Result<(), KinematicsError<T>> {
    if all_finite(values) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(KinematicsError::NonFinite { input, index }),
        None => Ok(()),
    }
}
