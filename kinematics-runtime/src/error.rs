//! Typed errors of the runtime: what went wrong, with the numbers.

use core::fmt;

/// Which input of a call was at fault.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Joint values (`q_a`, `q_p` or `q_c`).
    JointValues,
    /// Joint rates.
    JointRates,
    /// The target pose of an inverse kinematics call.
    Target,
    /// The mechanism's parameters (seen as non-finite kinematics).
    Parameters,
}

/// Why a kinematics call returned no answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KinematicsError<T> {
    /// An input, or what the legs computed from it, is NaN or infinite.
    NonFinite {
        /// Which input.
        input: Input,
        /// Index of the first non-finite entry.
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
            KinematicsError::NonFinite { input, index } => {
                write!(f, "non-finite value in {input:?} at index {index}")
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
