//! N1 on the platform pose (docs/math.md, "N1 on the pose"): for a
//! mechanism whose every actuator is a function of the pose alone, the
//! forward block by forward kinematics on the pose, cycle after cycle.

use core::marker::PhantomData;

use nalgebra::{RealField, SMatrix, SVector};

use super::forward_block::{ForwardOutput, JointState, OperationalState, check_state, operational};
use crate::Kinematics;
use crate::error::{Input, KinematicsError};
use crate::mechanism::{Actuation, Layout};
use crate::solve::{
    FkOptions, FkStatus, ForwardKinematics, Maybe, PoseNewton, TaskSpaceDifferential, TaskSpaceFk,
};

/// N1's output on the pose: `(x, ẋ, ẍ)`, with the forward kinematics on
/// the pose and the `J_c`, `J̇_c` it took. No passive joint is in it:
/// [`PoseTracker::joints`] solves for them when they are wanted.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue + Copy")
)]
pub struct PoseBlock<T: RealField + Copy, P, const K: usize, const NA: usize> {
    /// `(x, ẋ, ẍ)`.
    pub state: OperationalState<T, P, K>,
    /// The forward kinematics solve on the pose (status, iterations, the
    /// sign of `det J_inv`, `J_inv`).
    pub fk: TaskSpaceFk<T, P, K, NA>,
    /// `J_c`, `J̇_c` and, with redundant actuators, the admissible actuator
    /// motions.
    pub differential: TaskSpaceDifferential<T, K, NA>,
}

impl<T: RealField + Copy, P: Copy, const K: usize, const NA: usize> ForwardOutput<T, P, K, NA>
    for PoseBlock<T, P, K, NA>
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

/// N1 (eqs. 4-6) on the platform pose, cycle after cycle, for a mechanism
/// whose every actuator is a function of the pose alone
/// ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE)): what
/// [`Tracker`](super::Tracker) gives but the passive joints, at a fraction
/// of its cost (measured in `kinematics-runtime/benches`).
///
/// Each cycle is Newton on `g(x) = IK_a(x) − q_a`
/// ([`forward_kinematics_task_space`](Kinematics::forward_kinematics_task_space))
/// from the predictor `x ⊕ (J_c Δq_a + ½ h J̇_c Δq_a)` (second order along
/// the last cycle's rates), then `J_c = J_inv⁻¹` and
/// `J̇_c = −J_c J̇_inv J_c` from the same legs. A jump too far for Newton,
/// or one that lands in another assembly mode (the sign of `det J_inv`),
/// is taken again in steps from the last answer, halved while they fail;
/// one that still lands in another mode is `AssemblyModeChanged`.
///
/// Keep one per loop, in place. Nothing is allocated.
#[derive(Clone, Copy, Debug)]
pub struct PoseTracker<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
> where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    block: PoseBlock<T, M::Pose<T>, K, NA>,
    /// The actuators of the last answer.
    q_a: SVector<T, NA>,
    /// Their rates, along which the last answer's `J̇_c` is.
    q_a_dot: SVector<T, NA>,
    mechanism: PhantomData<M>,
}

impl<M, T, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    PoseTracker<M, T, K, NC, NA, NP, R>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    /// Starts tracking with N1 at `state`, forward kinematics on the pose
    /// from `pose_guess`. `Err(NotTaskSpace)` for a mechanism with an
    /// actuator that is not a function of the pose alone.
    pub fn new(
        state: &JointState<T, NA>,
        pose_guess: &M::Pose<T>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<Self, KinematicsError<T>> {
        check_state(state)?;
        M::check_pose(pose_guess, Input::TargetPose)?;
        let fk = M::pose_newton(&state.q, pose_guess, params, options)?;
        Ok(PoseTracker {
            block: Self::block_at(fk, state, options)?,
            q_a: state.q,
            q_a_dot: state.q_dot,
            mechanism: PhantomData,
        })
    }

    /// One control cycle: N1 at `state`, from the last cycle's answer.
    ///
    /// On an error the last answer stays (and [`block`](PoseTracker::block)
    /// returns it): the next cycle starts from it.
    pub fn step(
        &mut self,
        state: &JointState<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<&PoseBlock<T, M::Pose<T>, K, NA>, KinematicsError<T>> {
        check_state(state)?;
        let previous = &self.block;
        let guess = M::closure_moved(&previous.state.pose, &self.predicted_step(&state.q));
        // Borrowed in the result, not moved out of it: the answer is copied
        // once, into the block.
        let mut solved = M::pose_newton(&state.q, &guess, params, options);
        let fk = match &mut solved {
            Ok(fk) => fk,
            Err(e) => return Err(*e),
        };
        let branch = previous.fk.branch;
        let jumped = fk.status == FkStatus::DidNotConverge || changed(fk.branch, branch);
        if jumped && previous.fk.status.closed() {
            if let Some(stepped) = self.in_steps(&state.q, params, options)? {
                *fk = stepped;
            }
            if fk.status == FkStatus::Converged && changed(fk.branch, branch) {
                fk.status = FkStatus::AssemblyModeChanged;
            }
        }
        let differential = Self::differential_at(fk, state, options);
        let differential = match &differential {
            Ok(d) => d,
            Err(e) => return Err(*e),
        };
        // Field by field, not built and then moved in.
        self.block.state = operational(
            fk.pose,
            &differential.jacobian,
            &differential.jacobian_dot,
            state,
        );
        self.block.fk = *fk;
        self.block.differential = *differential;
        self.q_a = state.q;
        self.q_a_dot = state.q_dot;
        Ok(&self.block)
    }

    /// The pose's step from the last answer to the actuators `q_a`, to
    /// second order along the last cycle's motion (docs/math.md, "N1 on
    /// the pose"): `J_c Δq_a + ½ h J̇_c Δq_a`, where `J̇_c` is along the
    /// last rates `q̇_a` and `h = Δq_a·q̇_a / q̇_a·q̇_a` is the time they
    /// take to cover `Δq_a`. At rest, or where the second-order term is
    /// not the smaller, `J_c Δq_a` alone.
    #[inline]
    fn predicted_step(&self, q_a: &SVector<T, NA>) -> SVector<T, K> {
        let moved = q_a - self.q_a;
        let differential = &self.block.differential;
        let first = differential.jacobian * moved;
        let rates = self.q_a_dot.norm_squared();
        if rates <= T::zero() {
            return first;
        }
        let h = moved.dot(&self.q_a_dot) / rates;
        let second = differential.jacobian_dot * moved * (h * nalgebra::convert::<f64, T>(0.5));
        if second.amax() < first.amax() {
            first + second
        } else {
            first
        }
    }

    /// The last cycle's output.
    pub fn block(&self) -> &PoseBlock<T, M::Pose<T>, K, NA> {
        &self.block
    }

    /// All the joints at the last cycle's pose
    /// ([`joints_at_pose`](Kinematics::joints_at_pose)): for a cycle that
    /// needs the passive joints too, or to hand over to a
    /// [`Tracker`](super::Tracker).
    pub fn joints(
        &self,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, M::Pose<T>, NC>, KinematicsError<T>> {
        M::joints_at_pose(&self.q_a, &self.block.state.pose, params, options)
    }

    /// `J_c`, `J̇_c` and the actuation at the answer `fk`, along `state`.
    #[inline(always)]
    fn differential_at(
        fk: &TaskSpaceFk<T, M::Pose<T>, K, NA>,
        state: &JointState<T, NA>,
        options: &FkOptions<T>,
    ) -> Result<TaskSpaceDifferential<T, K, NA>, KinematicsError<T>> {
        fk.differential(
            M::SPACE,
            &M::CLOSURE,
            Some(&state.q_dot),
            Some(&state.q_ddot),
            options.singular_threshold,
        )
    }

    /// N1's output from the answer `fk` at `state`.
    fn block_at(
        fk: TaskSpaceFk<T, M::Pose<T>, K, NA>,
        state: &JointState<T, NA>,
        options: &FkOptions<T>,
    ) -> Result<PoseBlock<T, M::Pose<T>, K, NA>, KinematicsError<T>> {
        let differential = Self::differential_at(&fk, state, options)?;
        Ok(PoseBlock {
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

    /// The actuators taken from the last answer's to `q_a` in steps, each
    /// solved from the last answer and its `J_c`: a quarter of the way
    /// first, doubled after each success and halved after a failure or a
    /// change of assembly mode, down to `1/1024` of the way. The answer at
    /// `q_a` in the last answer's mode, or `None`.
    #[cold]
    #[inline(never)]
    fn in_steps(
        &self,
        q_a: &SVector<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Maybe<T, M::Pose<T>, K, NA> {
        let from = self.q_a;
        let (mut pose, mut jacobian) = (self.block.state.pose, self.block.differential.jacobian);
        let (mut done, mut step) = (T::zero(), nalgebra::convert::<f64, T>(0.25));
        let mut mode = self.block.fk.branch;
        let smallest = nalgebra::convert::<f64, T>(1.0 / 1024.0);
        while step >= smallest {
            let t = (done + step).min(T::one());
            let at = from + (q_a - from) * t;
            let guess = M::closure_moved(&pose, &(jacobian * (q_a - from) * (t - done)));
            let fk = M::pose_newton(&at, &guess, params, options)?;
            let differential = (fk.status == FkStatus::Converged && !changed(fk.branch, mode))
                .then(|| {
                    fk.differential(M::SPACE, &M::CLOSURE, None, None, T::zero())
                        .ok()
                })
                .flatten();
            match differential {
                Some(_) if t >= T::one() => return Ok(Some(fk)),
                Some(d) => {
                    (done, pose, jacobian, mode) = (t, fk.pose, d.jacobian, fk.branch);
                    step += step;
                }
                None => step *= nalgebra::convert::<f64, T>(0.5),
            }
        }
        Ok(None)
    }
}

/// Whether the sign of `det J_inv` is another than `branch` (`0`, unknown,
/// is no other).
fn changed(now: i8, branch: i8) -> bool {
    now != 0 && branch != 0 && now != branch
}
