//! Inverse kinematics of a mechanism: each leg solved for the platform
//! pose on its own (docs/math.md, "Inverse kinematics").

use nalgebra::{RealField, SVector};

use crate::error::{Input, KinematicsError, check_finite};
use crate::leg::{IkOptions, LegsIk, select};
use crate::mechanism::Layout;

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

/// Each leg solved for `target` from its joints in `seed`.
pub(crate) fn inverse_kinematics<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    target: &M::Pose<T>,
    seed: &SVector<T, NC>,
    params: &M::Params<T>,
    options: &IkOptions<T>,
) -> Result<InverseKinematics<T, NC, NA>, KinematicsError<T>>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    if !M::pose_finite(target) {
        return Err(KinematicsError::NonFinite {
            input: Input::Target,
            index: 0,
        });
    }
    check_finite(seed.as_slice(), Input::JointValues)?;
    let mut q_c = *seed;
    let legs = M::solve_each_leg(target, &mut q_c, params, options);
    check_finite(q_c.as_slice(), Input::Parameters)?;
    let status = match legs.failed {
        Some(leg) => IkStatus::DidNotConverge { leg },
        None if legs.worst.conditioning.sigma_min < options.singular_threshold => {
            IkStatus::Singular {
                leg: legs.worst.leg,
            }
        }
        None => IkStatus::Converged,
    };
    Ok(InverseKinematics {
        status,
        q_c,
        q_a: select(&q_c, &M::ACTIVE),
        legs,
    })
}
