//! The forward block N1 (docs/math.md, "N1"): joint state to operational
//! state, with the forward kinematics and differential it took.

use nalgebra::{RealField, SMatrix, SVector};

use crate::error::{Input, KinematicsError, check_finite};
use crate::mechanism::{Actuation, Differential, Layout};
use crate::solve::{FkOptions, ForwardKinematics, Newton};

/// The joint state `y = [q_a; q̇_a; q̈_a]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct JointState<T, const NA: usize> {
    /// Actuator positions.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q: SVector<T, NA>,
    /// Actuator velocities.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_dot: SVector<T, NA>,
    /// Actuator accelerations.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_ddot: SVector<T, NA>,
}

/// The operational state N1 returns: pose, velocity and acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct OperationalState<T, P, const K: usize> {
    /// `x = F_c(q_a)`.
    pub pose: P,
    /// `ẋ = J_c q̇_a`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub velocity: SVector<T, K>,
    /// `ẍ = J_c q̈_a + J̇_c q̇_a`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub acceleration: SVector<T, K>,
}

/// The output of N1 with what it computed on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct ForwardBlock<T, P, const K: usize, const NC: usize, const NA: usize, const NP: usize> {
    /// `(x, ẋ, ẍ)`.
    pub state: OperationalState<T, P, K>,
    /// The forward kinematics solve (joints, status, iterations).
    pub fk: ForwardKinematics<T, P, NC>,
    /// `∂q_p/∂q_a`, `J_c` and `J̇_c` at the answer.
    pub differential: Differential<T, K, NA, NP>,
}

/// What the control step takes from N1, whichever way N1 solved: the
/// operational state, `J_c`, `J̇_c` and, with redundant actuators, which
/// actuator motions keep the loop closed. [`ForwardBlock`] (forward
/// kinematics on the passive joints) and
/// [`PoseBlock`](super::PoseBlock) (on the pose) have it.
pub trait ForwardOutput<T, P, const K: usize, const NA: usize>: Copy {
    /// `(x, ẋ, ẍ)`.
    fn state(&self) -> &OperationalState<T, P, K>;
    /// `J_c` at the answer.
    fn jacobian(&self) -> &SMatrix<T, K, NA>;
    /// `J̇_c` at the answer, along N1's `q̇_a`.
    fn jacobian_dot(&self) -> &SMatrix<T, K, NA>;
    /// The admissible actuator motions, when the actuators are redundant.
    fn actuation(&self) -> Option<&Actuation<T, NA>>;
}

impl<T: Copy, P: Copy, const K: usize, const NC: usize, const NA: usize, const NP: usize>
    ForwardOutput<T, P, K, NA> for ForwardBlock<T, P, K, NC, NA, NP>
{
    fn state(&self) -> &OperationalState<T, P, K> {
        &self.state
    }
    fn jacobian(&self) -> &SMatrix<T, K, NA> {
        &self.differential.jacobian
    }
    fn jacobian_dot(&self) -> &SMatrix<T, K, NA> {
        &self.differential.jacobian_dot
    }
    fn actuation(&self) -> Option<&Actuation<T, NA>> {
        self.differential.actuation.as_ref()
    }
}

/// Joint values, rates and accelerations all finite.
pub(crate) fn check_state<T: RealField + Copy, const NA: usize>(
    state: &JointState<T, NA>,
) -> Result<(), KinematicsError<T>> {
    check_finite(state.q.as_slice(), Input::ActiveJoints)?;
    check_finite(state.q_dot.as_slice(), Input::ActiveRates)?;
    check_finite(state.q_ddot.as_slice(), Input::ActiveAccelerations)
}

impl<M, T, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Newton<M, T, K, NC, NA, NP, R>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    /// N1 from the passive guess `q_p_guess`: forward kinematics, then
    /// `J_c` and `J̇_c` from the closure and factorisation it ended on,
    /// which this iteration holds afterwards.
    pub(crate) fn forward_block(
        &mut self,
        state: &JointState<T, NA>,
        q_p_guess: &SVector<T, NP>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardBlock<T, M::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_state(state)?;
        check_finite(q_p_guess.as_slice(), Input::PassiveJoints)?;
        self.start(M::compose_joints(&state.q, q_p_guess), params);
        let fk = self.run(params, options)?;
        let differential = self.differential(state, params, options)?;
        Ok(ForwardBlock {
            state: operational(
                fk.pose,
                &differential.jacobian,
                &differential.jacobian_dot,
                state,
            ),
            fk,
            differential,
        })
    }

    /// `∂q_p/∂q_a`, `J_c` and `J̇_c` from the closure and factorisation
    /// the iteration ended on, along the joint rates of `state`.
    pub(crate) fn differential(
        &self,
        state: &JointState<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>> {
        M::differential_from(
            &self.closure,
            &self.qr,
            &self.q_c,
            &self.trig,
            Some(&state.q_dot),
            Some(&state.q_ddot),
            params,
            options.singular_threshold,
        )
    }
}

/// `(x, ẋ, ẍ)` at `pose`: `ẋ = J_c q̇_a`, `ẍ = J_c q̈_a + J̇_c q̇_a`.
pub(crate) fn operational<T: RealField + Copy, P, const K: usize, const NA: usize>(
    pose: P,
    jacobian: &SMatrix<T, K, NA>,
    jacobian_dot: &SMatrix<T, K, NA>,
    state: &JointState<T, NA>,
) -> OperationalState<T, P, K> {
    OperationalState {
        pose,
        velocity: jacobian * state.q_dot,
        acceleration: jacobian * state.q_ddot + jacobian_dot * state.q_dot,
    }
}
