//! Inverse kinematics leg by leg, written once over any mechanism's
//! [`Layout`] as the provided methods of [`LegsInverse`] (docs/math.md,
//! "Inverse kinematics" and "Inverse kinematics for the actuators").

use nalgebra::{RealField, SVector};

use super::{IkStatus, InverseActuators, InverseKinematics};
use crate::error::KinematicsError;
use crate::leg::{IkOptions, JointKind, LegsIk, outside_limits, select, within_turn};
use crate::mechanism::Layout;

/// Each leg solved for the platform pose on its own, for every mechanism.
pub(crate) trait LegsInverse<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Layout<K, NC, NA, NP, R>
{
    /// The joints each leg's inverse kinematics gives at `pose`, the
    /// actuators sought `q_a` and the passive joints unknown (in closed
    /// form, the solution whose actuators are at `q_a`; iterating, from each
    /// joint with a declared mode well inside it).
    fn legs_at<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        pose: &Self::Pose<T>,
        params: &Self::Params<T>,
    ) -> Result<SVector<T, NC>, KinematicsError<T>> {
        let q_c = Self::passive_unknown(q_a);
        Self::legs_solved(pose, q_c, params, &IkOptions::default()).map(|ik| ik.q_c)
    }

    /// All the joints, the actuators `q_a` and the passive joints unknown
    /// (not a number: a seed that tells no solution from another).
    fn passive_unknown<T: RealField + Copy>(q_a: &SVector<T, NA>) -> SVector<T, NC> {
        let unknown = T::zero() / T::zero();
        Self::compose_joints(q_a, &SVector::repeat(unknown))
    }

    /// Each leg solved for `target` from its joints in `q_c`, and the
    /// outcome of the whole.
    fn legs_solved<T: RealField + Copy>(
        target: &Self::Pose<T>,
        mut q_c: SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> Result<InverseKinematics<T, NC, NA>, KinematicsError<T>> {
        let legs = Self::solve_each_leg(target, &mut q_c, params, options);
        Self::check_kinematics(q_c.as_slice(), params)?;
        Ok(InverseKinematics {
            status: Self::legs_status(&legs, options.singular_threshold),
            q_c,
            q_a: select(&q_c, &Self::ACTIVE),
            legs,
        })
    }

    /// The actuators at `target` from each leg's closed form at the pose
    /// alone, in its working mode, else nearest `seed` (a revolute one on
    /// the seed's turn, or on the turn within its travel); no passive joint
    /// is solved for, and only the actuators' modes and travel are checked.
    fn actuators_on_pose<T: RealField + Copy>(
        target: &Self::Pose<T>,
        seed: &SVector<T, NA>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> Result<InverseActuators<T, NA>, KinematicsError<T>> {
        let mut actuators = [None; NA];
        Self::actuators_at(
            target,
            seed,
            params,
            &Self::leg_inverses(params),
            &mut actuators,
        );
        // One actuator a leg: actuator `i` is leg `i`'s.
        let mut q_a = *seed;
        let mut failed = None;
        for (leg, (a, q)) in actuators.iter().zip(q_a.iter_mut()).enumerate() {
            match a {
                Some(a) => *q = a.value,
                None => failed = failed.or(Some(leg)),
            }
        }
        Self::check_kinematics(q_a.as_slice(), params)?;
        let mut other_branch = None;
        let mut outside = None;
        for (leg, (q, &at)) in q_a.iter_mut().zip(Self::ACTIVE.iter()).enumerate() {
            let Some(joint) = Self::JOINTS.get(at) else {
                continue;
            };
            if let (Some(limits), JointKind::Revolute) = (joint.limits, joint.kind) {
                *q = within_turn(*q, limits);
            }
            if joint.branch.is_some_and(|b| !b.holds(joint.kind, *q)) {
                other_branch = other_branch.or(Some((leg, at)));
            }
            if let Some(mut o) = outside_limits(core::slice::from_ref(joint), &[*q]) {
                o.joint = at;
                outside = outside.or(Some((leg, o)));
            }
        }
        let legs = LegsIk {
            failed,
            other_branch,
            outside,
            ..LegsIk::new()
        };
        Ok(InverseActuators {
            status: Self::legs_status(&legs, options.singular_threshold),
            q_a,
            at_pose: true,
        })
    }

    /// The outcome of every leg's inverse kinematics: the first leg that
    /// did not converge, else the first in another working mode, else the
    /// first outside its travel, else the worst-conditioned leg when it is
    /// under `singular_threshold` (with the singularity report).
    fn legs_status<T: RealField + Copy>(legs: &LegsIk<T>, singular_threshold: T) -> IkStatus<T> {
        match (legs.failed, legs.other_branch, legs.outside) {
            (Some(leg), _, _) => IkStatus::DidNotConverge { leg },
            (None, Some((leg, joint)), _) => IkStatus::OtherBranch {
                leg,
                joint,
                name: Self::joint_name(joint),
            },
            (None, None, Some((leg, outside))) => IkStatus::OutOfLimits { leg, outside },
            (None, None, None)
                if let Some(worst) = legs.worst
                    && worst.conditioning.sigma_min < singular_threshold =>
            {
                IkStatus::Singular { leg: worst.leg }
            }
            (None, None, None) => IkStatus::Converged,
        }
    }
}

impl<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    LegsInverse<K, NC, NA, NP, R> for M
where
    M: Layout<K, NC, NA, NP, R>,
{
}
