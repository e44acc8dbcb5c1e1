//! The operational-space control blocks of the paper's Figures 2 and 3
//! (docs/math.md, "Control"): the forward block N1 and its [`Tracker`], the
//! inverse block N2 with its damped pseudo-inverse `J*`, the clamp, the
//! control step with the clamp taken out of the loop, and the torque
//! mapping. [`Control`] puts them on every mechanism.

mod damping;
mod forward_block;
mod inverse_block;
mod null_space;
mod pose_tracker;
mod step;
mod tracker;
mod weights;

use core::marker::PhantomData;

use nalgebra::{RealField, SMatrix, SVector};

pub use damping::{DampedInverse, Damping, damped_inverse};
pub use forward_block::{ForwardBlock, ForwardOutput, JointState, OperationalState};
pub use inverse_block::{JointCorrection, OperationalError, inverse_block};
pub use null_space::{SecondaryMotion, null_space_projector};
pub use pose_tracker::{PoseBlock, PoseTracker};

use inverse_block::inverse_block_svd;
use null_space::null_space_of;
pub use step::{ControlOptions, ControlStep, Reference};
pub use tracker::Tracker;
pub use weights::{TaskWeights, clamp};

use crate::closed_loop::Kinematics;
use crate::error::{Input, KinematicsError, check_finite};
use crate::leg::{select, task_rows};
use crate::mechanism::{Actuation, Differential, Task};
use crate::solve::{FkOptions, NewtonOf};
use forward_block::check_state;

/// N1, N2, the clamp, the control step and the torque mapping for every
/// mechanism. N1 gives the platform's motion on all of its closure rows
/// (`K`); the reference, the clamp and N2 are on its task rows (`NT`, the
/// mechanism's [`Task`]).
pub trait Control<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>: Kinematics<K, NC, NA, NP, R> + Task<NT>
{
    /// The forward block N1 (eqs. 4-6): `(q_a, q̇_a, q̈_a) → (x, ẋ, ẍ)`,
    /// forward kinematics from the passive joints of `q_c_guess`. The
    /// closure at the answer and its factored `B_p` serve `J_c` and `J̇_c`
    /// too: one leg evaluation and one factorisation fewer than forward
    /// kinematics followed by [`differential`](Kinematics::differential).
    fn forward_block<T: RealField + Copy>(
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        Self::newton::<T>().forward_block(state, &Self::passive(q_c_guess), params, options)
    }

    /// N1 warm-started from the previous cycle's output: the first guess of
    /// forward kinematics is the predictor `q_p + (∂q_p/∂q_a) Δq_a`. This is
    /// the call a control loop makes every cycle.
    fn forward_block_warm<T: RealField + Copy>(
        state: &JointState<T, NA>,
        previous: &ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_finite(state.q.as_slice(), Input::ActiveJoints)?;
        let guess =
            Self::predict_passive(&state.q, &previous.fk.q_c, &previous.differential.dqp_dqa);
        Self::newton::<T>().forward_block(state, &guess, params, options)
    }

    /// A [`Tracker`]: N1 for a control loop, which keeps the last cycle's
    /// closure and factorisation for the next (cheaper per cycle than
    /// [`forward_block_warm`](Control::forward_block_warm)). Starts with
    /// [`forward_block`](Control::forward_block) at `state`.
    fn tracker<T: RealField + Copy>(
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<Tracker<Self, T, K, NC, NA, NP, R>, KinematicsError<T>> {
        Tracker::new(state, q_c_guess, params, options)
    }

    /// A [`PoseTracker`]: N1 on the platform pose for a control loop, for
    /// a mechanism whose every actuator is a function of the pose alone
    /// ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE);
    /// `Err(NotTaskSpace)` otherwise). Its output is the
    /// [`tracker`](Control::tracker)'s but the passive joints, at a
    /// fraction of the cost. Starts with forward kinematics on the pose
    /// from `pose_guess`.
    fn pose_tracker<T: RealField + Copy>(
        state: &JointState<T, NA>,
        pose_guess: &Self::Pose<T>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<PoseTracker<Self, T, K, NC, NA, NP, R>, KinematicsError<T>> {
        PoseTracker::new(state, pose_guess, params, options)
    }

    /// One control step with the clamp out of the loop (eq. 48), on the
    /// task rows: `Δx = clamp(x_ref ⊖ x)`, `Δẋ = ẋ_ref − ẋ`,
    /// `Δẍ = ẍ_ref − ẍ`, then N2 through the task rows of `J_c`. N1 is
    /// [`forward_block`](Control::forward_block) from `q_c_guess`.
    fn control_step<T: RealField + Copy>(
        reference: &Reference<T, Self::Pose<T>, NT>,
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &ControlOptions<T, NT>,
    ) -> Result<ControlStep<T, Self::Pose<T>, K, NC, NA, NP, NT>, KinematicsError<T>> {
        Self::check_pose(&reference.pose, Input::TargetPose)?;
        let forward = Self::forward_block(state, q_c_guess, params, &options.fk)?;
        Self::control_step_after(reference, &forward, options)
    }

    /// The control step after N1, from its output `forward`: the clamp and
    /// N2 of [`control_step`](Control::control_step), for a loop whose N1 is
    /// a [`Tracker`] (a [`ForwardBlock`]) or a [`PoseTracker`] (a
    /// [`PoseBlock`]).
    fn control_step_after<T: RealField + Copy, F: ForwardOutput<T, Self::Pose<T>, K, NA>>(
        reference: &Reference<T, Self::Pose<T>, NT>,
        forward: &F,
        options: &ControlOptions<T, NT>,
    ) -> Result<ControlStep<T, Self::Pose<T>, K, NC, NA, NP, NT, F>, KinematicsError<T>> {
        let (error, unclamped_norm, j, j_dot) = Self::task_error(reference, forward, options)?;
        let (mut correction, inverse) =
            inverse_block(&error, &j, &j_dot, options.damping, &options.weights)?;
        if let Some(actuation) = forward.actuation() {
            correct_actuation(&mut correction, actuation);
        }
        Ok(ControlStep {
            correction,
            error,
            unclamped_norm,
            forward: *forward,
            inverse,
            pose: PhantomData,
        })
    }

    /// [`control_step_after`](Control::control_step_after) with a secondary
    /// objective in the joint motions the task leaves free (docs/math.md,
    /// "Task redundancy"), `state` being the joint state N1 was at: the
    /// corrections of the rates and accelerations also take their free
    /// part to the secondary motion's, `Δq̇_a += N (q̇_0 − q̇_a)` and
    /// `Δq̈_a += N (q̈_0 − q̈_a)`, with `N = I − J_T⁺ J_T` the null-space
    /// projector of the task rows of `J_c` (singular values under `√ε` of
    /// the largest count as zero). The task's own correction is unchanged,
    /// and what is added does not move the task rows (`J_T N = 0`). Where
    /// the task takes every degree of freedom, `N = 0` and this is
    /// `control_step_after`.
    fn control_step_after_with<T: RealField + Copy, F: ForwardOutput<T, Self::Pose<T>, K, NA>>(
        reference: &Reference<T, Self::Pose<T>, NT>,
        forward: &F,
        state: &JointState<T, NA>,
        options: &ControlOptions<T, NT>,
        secondary: &SecondaryMotion<T, NA>,
    ) -> Result<ControlStep<T, Self::Pose<T>, K, NC, NA, NP, NT, F>, KinematicsError<T>> {
        check_finite(secondary.q_dot.as_slice(), Input::SecondaryMotion)?;
        check_finite(secondary.q_ddot.as_slice(), Input::SecondaryMotion)?;
        check_state(state)?;
        // The null space of the task rows of J_c is that of the weighted ones,
        // whose SVD N2 has taken.
        let (error, unclamped_norm, j, j_dot) = Self::task_error(reference, forward, options)?;
        let (mut correction, inverse, svd) =
            inverse_block_svd(&error, &j, &j_dot, options.damping, &options.weights)?;
        let mut n = null_space_of(&svd, crate::scalar::sqrt(T::default_epsilon()));
        if let Some(actuation) = forward.actuation() {
            // The null space of J_T N holds the forbidden rates, P, which the
            // free motion must not take.
            n -= actuation.forbidden;
            correct_actuation(&mut correction, actuation);
        }
        correction.dq_dot += n * (secondary.q_dot - state.q_dot);
        correction.dq_ddot += n * (secondary.q_ddot - state.q_ddot);
        Ok(ControlStep {
            correction,
            error,
            unclamped_norm,
            forward: *forward,
            inverse,
            pose: PhantomData,
        })
    }

    /// The row weights of this mechanism's task with characteristic length `length`.
    fn task_weights<T: RealField + Copy>(length: T) -> TaskWeights<T, NT> {
        let rows = Self::TASK.map(|c| Self::CLOSURE.get(c).copied().unwrap_or(usize::MAX));
        TaskWeights::for_task(Self::SPACE, &rows, length)
    }

    /// Torque mapping (eqs. 46-47): the torque measured at the active joints,
    /// `τ_c = τ_a + (∂q_p/∂q_a)ᵀ τ_p = τ_a − B_aᵀ (B_p⁻¹)ᵀ τ_p`.
    fn torques<T: RealField + Copy>(
        differential: &Differential<T, K, NA, NP>,
        tau_a: &SVector<T, NA>,
        tau_p: &SVector<T, NP>,
    ) -> SVector<T, NA> {
        tau_a + differential.dqp_dqa.transpose() * tau_p
    }
}

impl<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
> Control<K, NC, NA, NP, R, NT> for M
where
    M: Kinematics<K, NC, NA, NP, R> + Task<NT>,
{
}

/// N2's correction with the actuation's added: the actuator values and
/// accelerations taken back to those that keep the loop closed.
#[inline]
fn correct_actuation<T: RealField + Copy, const NA: usize>(
    correction: &mut JointCorrection<T, NA>,
    actuation: &Actuation<T, NA>,
) {
    correction.dq += actuation.position_correction;
    correction.dq_ddot += actuation.acceleration_correction;
}

/// The operational error of the control step, for every mechanism.
pub(crate) trait TaskError<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>: Kinematics<K, NC, NA, NP, R> + Task<NT>
{
    /// The operational error of the control step on the task rows (clamped),
    /// its norm before the clamp, and the task rows of `J_c` and `J̇_c`. With
    /// redundant actuators (docs/math.md, "Redundant actuation"), the task rows
    /// of `J_c N` instead, along which N2's corrections keep the loop closed,
    /// and the errors from the state made consistent: the pose and
    /// acceleration errors less what the actuation's corrections (which
    /// [`correct_actuation`] adds to N2's) move the task by.
    #[allow(clippy::type_complexity)]
    #[inline(always)]
    fn task_error<T: RealField + Copy, F: ForwardOutput<T, Self::Pose<T>, K, NA>>(
        reference: &Reference<T, Self::Pose<T>, NT>,
        forward: &F,
        options: &ControlOptions<T, NT>,
    ) -> Result<
        (
            OperationalError<T, NT>,
            T,
            SMatrix<T, NT, NA>,
            SMatrix<T, NT, NA>,
        ),
        KinematicsError<T>,
    > {
        Self::check_pose(&reference.pose, Input::TargetPose)?;
        let task = &Self::TASK;
        let state = forward.state();
        let dx = select(&Self::pose_error(&reference.pose, &state.pose), task);
        let unclamped_norm = crate::scalar::norm(&options.weights.apply(&dx));
        let mut error = OperationalError {
            dx: clamp(&dx, options.d_max, &options.weights),
            dx_dot: reference.velocity - select(&state.velocity, task),
            dx_ddot: reference.acceleration - select(&state.acceleration, task),
        };
        let mut j = task_rows(forward.jacobian(), task);
        if let Some(a) = forward.actuation() {
            error.dx -= j * a.position_correction;
            error.dx_ddot -= j * a.acceleration_correction;
            j *= SMatrix::<T, NA, NA>::identity() - a.forbidden;
        }
        Ok((
            error,
            unclamped_norm,
            j,
            task_rows(forward.jacobian_dot(), task),
        ))
    }
}

impl<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
> TaskError<K, NC, NA, NP, R, NT> for M
where
    M: Kinematics<K, NC, NA, NP, R> + Task<NT>,
{
}
