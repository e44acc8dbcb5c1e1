//! [`Kinematics`]: the closed-loop kinematics of every mechanism, written
//! once on what `mechanism!` lays out.

use nalgebra::{RealField, SMatrix, SVector};

use crate::error::{Input, KinematicsError, all_finite, check_finite};
use crate::leg::{IkOptions, OutsideLimits, outside_limits, select};
use crate::linalg::{BlockQr, conditioning};
use crate::mechanism::{
    Closure, ClosureRates, Differential, DifferentialOptions, Layout, SingularityReport,
};
use crate::solve::{
    FkOptions, FkStatus, ForwardKinematics, InverseActuators, InverseKinematics, LegsInverse,
    NewtonOf, PoseNewton, TaskSpaceDifferential, TaskSpaceFk,
};

/// The closed-loop kinematics of a [`Mechanism`](crate::Mechanism):
/// forward kinematics `F_c`, `J_c` and `J̇_c`, inverse kinematics, the
/// singularity report, and the closure they are made of. Every mechanism
/// has it (`mechanism!` writes what it needs); bring it into scope to call
/// it: `use kinematics::Kinematics;` and then `ThreeRpr::forward_kinematics(…)`.
pub trait Kinematics<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Layout<K, NC, NA, NP, R>
{
    /// Forward kinematics `F_c`: Newton on the closure from the passive
    /// guess `q_p`, with the exact `B_p` (docs/math.md, "Forward
    /// kinematics"). Joint order and outcomes:
    /// [conventions](crate::conventions#joints-in-order),
    /// [outcomes](crate::conventions#outcomes-and-errors).
    fn forward_kinematics<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        q_p: &SVector<T, NP>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        check_finite(q_a.as_slice(), Input::ActiveJoints)?;
        check_finite(q_p.as_slice(), Input::PassiveJoints)?;
        let mut newton = Self::newton::<T>();
        newton.start(Self::compose(q_a, q_p), params);
        newton.run(params, options)
    }

    /// Forward kinematics from a guess of the platform pose instead of the
    /// passive joints (docs/math.md, "Working modes, travel, and forward
    /// kinematics from a pose"). Where every actuator is a function of the
    /// pose alone ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE)),
    /// first
    /// [`forward_kinematics_task_space`](Kinematics::forward_kinematics_task_space)
    /// from the guess and, when it converges in the guess's assembly mode
    /// (the sign of `det J_inv`), the joints there by
    /// [`joints_at_pose`](Kinematics::joints_at_pose). Otherwise, and for
    /// every other mechanism: each leg's inverse kinematics at
    /// `pose_guess` gives the joints there (in closed form, the solution
    /// whose actuators are nearest `q_a` in the declared working modes;
    /// iterating, from the actuators at `q_a` and each joint with a
    /// declared mode well inside it, `±π/2`, or `±1` for a prismatic
    /// joint), and [`forward_kinematics`](Kinematics::forward_kinematics)
    /// solves the closure at `q_a` from those passive joints. When that
    /// does not converge, or converges in another assembly mode than the
    /// guess's (the sign of `det B_p`), and the guess is in reach, the
    /// actuators are instead taken from the guess's to `q_a` in steps, each
    /// solved from the last and halved while it fails (a Newton homotopy
    /// from the closure at the legs' joints, zero when the guess is in
    /// reach), so the answer is the pose in the guess's assembly mode
    /// ([conventions](crate::conventions#working-modes-assembly-modes-and-travel)).
    fn forward_kinematics_from_pose<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        pose_guess: &Self::Pose<T>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        check_finite(q_a.as_slice(), Input::ActiveJoints)?;
        Self::check_pose(pose_guess, Input::TargetPose)?;
        if Self::TASK_SPACE {
            let on_pose = Self::pose_newton(q_a, pose_guess, params, options)?;
            if on_pose.status == FkStatus::Converged && on_pose.branch == on_pose.guess_branch {
                let fk = Self::joints_at_pose(q_a, &on_pose.pose, params, options)?;
                if fk.status.closed() {
                    return Ok(fk);
                }
            }
        }
        // The passive joints unknown: each leg's inverse kinematics takes
        // the solution whose actuators are at q_a (in closed form), or
        // starts them inside their working modes (iterating).
        let q_c = Self::legs_at(q_a, pose_guess, params)?;
        let direct = Self::forward_kinematics(q_a, &Self::passive(&q_c), params, options)?;
        // The guess's own assembly mode, at the legs' joints there.
        let mut newton = Self::newton::<T>();
        newton.start(q_c, params);
        let mode = newton.qr.determinant_sign();
        if direct.status.closed() && !direct.changed_mode_from(mode) {
            return Ok(direct);
        }
        Ok(newton
            .homotopy_from_here(q_a, params, options)?
            .unwrap_or(direct))
    }

    /// All the joints at `pose`, the platform pose of actuators `q_a` (an
    /// answer of
    /// [`forward_kinematics_task_space`](Kinematics::forward_kinematics_task_space)
    /// or a [`PoseTracker`](crate::control::PoseTracker)): each leg's inverse
    /// kinematics there, the solution whose actuators are at `q_a`, then
    /// [`forward_kinematics`](Kinematics::forward_kinematics) from those
    /// passive joints, which closes the loop to its tolerance (none or one
    /// step from an answer on the pose) and gives the sign of `det B_p` and
    /// its status.
    fn joints_at_pose<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        pose: &Self::Pose<T>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        check_finite(q_a.as_slice(), Input::ActiveJoints)?;
        Self::check_pose(pose, Input::TargetPose)?;
        let q_c = Self::legs_at(q_a, pose, params)?;
        Self::forward_kinematics(q_a, &Self::passive(&q_c), params, options)
    }

    /// Forward kinematics on the platform pose itself, from `pose_guess`
    /// (docs/math.md, "Task-space forward kinematics"), for a mechanism
    /// whose every actuator is a function of the pose alone
    /// ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE); `Err(NotTaskSpace)` otherwise): Newton on
    /// `g(x) = IK_a(x) − q_a`, each leg's actuator in closed form and the
    /// inverse Jacobian `J_inv = ∂q_a/∂x` from its derivatives, in least
    /// squares when the actuators are redundant; steps bounded by
    /// `options.max_step` and halved while `‖g‖` grows or a leg is out of
    /// reach. Each actuator is taken on the leg's declared working mode,
    /// else nearest `q_a`. No passive joint is solved for:
    /// [`forward_kinematics_from_pose`](Kinematics::forward_kinematics_from_pose)
    /// starts here and completes the joints.
    fn forward_kinematics_task_space<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        pose_guess: &Self::Pose<T>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<TaskSpaceFk<T, Self::Pose<T>, K, NA>, KinematicsError<T>> {
        check_finite(q_a.as_slice(), Input::ActiveJoints)?;
        Self::check_pose(pose_guess, Input::TargetPose)?;
        Self::pose_newton(q_a, pose_guess, params, options)
    }

    /// `J_c = J_inv⁻¹` and, given `q̇_a`, `J̇_c = −J_c J̇_inv J_c` at an
    /// answer of
    /// [`forward_kinematics_task_space`](Kinematics::forward_kinematics_task_space),
    /// from the legs' actuators there (docs/math.md, "Task-space forward
    /// kinematics"): the same matrices as
    /// [`differential`](Kinematics::differential) gives at the joints of
    /// that pose. `Err(PoseSingular)` when `σ_min(J_inv)` is under the
    /// options' threshold.
    fn task_space_differential<T: RealField + Copy>(
        fk: &TaskSpaceFk<T, Self::Pose<T>, K, NA>,
        q_a_dot: Option<&SVector<T, NA>>,
        options: &DifferentialOptions<T>,
    ) -> Result<TaskSpaceDifferential<T, K, NA>, KinematicsError<T>> {
        if let Some(v) = q_a_dot {
            check_finite(v.as_slice(), Input::ActiveRates)?;
        }
        fk.differential(
            Self::SPACE,
            &Self::CLOSURE,
            q_a_dot,
            None,
            options.singular_threshold,
        )
    }

    /// Forward kinematics warm-started from the previous cycle: the first
    /// guess is the predictor `q_p + (∂q_p/∂q_a) Δq_a`
    /// ([conventions](crate::conventions#joints-in-order)).
    fn forward_kinematics_warm<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        previous_q_c: &SVector<T, NC>,
        dqp_dqa: &SMatrix<T, NP, NA>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        let guess = Self::predict_passive(q_a, previous_q_c, dqp_dqa);
        let fk = Self::forward_kinematics(q_a, &guess, params, options)?;
        let mut fk = if fk.status.closed() {
            fk
        } else {
            Self::in_steps(fk, previous_q_c, q_a, params, options)?
        };
        // A passive revolute joint on its turn nearest the last answer.
        Self::unwind(&mut fk.q_c, previous_q_c);
        Ok(fk)
    }

    /// A jump too far for Newton from the prediction, taken in steps from
    /// the previous answer (a homotopy); `fk` where that fails too.
    #[cold]
    #[inline(never)]
    fn in_steps<T: RealField + Copy>(
        fk: ForwardKinematics<T, Self::Pose<T>, NC>,
        previous_q_c: &SVector<T, NC>,
        q_a: &SVector<T, NA>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        if !all_finite(previous_q_c.as_slice()) {
            return Ok(fk);
        }
        let mut newton = Self::newton::<T>();
        Ok(newton
            .homotopy(*previous_q_c, q_a, params, options)?
            .unwrap_or(fk))
    }

    /// Warm-started forward kinematics that watches the assembly mode: when
    /// the answer's branch signature (the sign of `det B_p`) differs from
    /// `previous`'s, the status is `AssemblyModeChanged` instead of
    /// `Converged`, so that a controller does not silently follow the
    /// platform onto another mode
    /// ([conventions](crate::conventions#working-modes-assembly-modes-and-travel)).
    fn forward_kinematics_tracking<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        previous: &ForwardKinematics<T, Self::Pose<T>, NC>,
        dqp_dqa: &SMatrix<T, NP, NA>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        let mut fk = Self::forward_kinematics_warm(q_a, &previous.q_c, dqp_dqa, params, options)?;
        if fk.changed_mode_from(previous.branch) {
            // Newton may have jumped to another mode: in steps from the
            // previous answer, the platform's own mode, unless it passes
            // a Type II singularity on the way.
            fk = Self::in_steps(fk, &previous.q_c, q_a, params, options)?;
        }
        if fk.status == FkStatus::Converged && fk.changed_mode_from(previous.branch) {
            fk.status = FkStatus::AssemblyModeChanged;
        }
        Ok(fk)
    }

    /// `∂q_p/∂q_a`, `J_c` and, given `q̇_a`, `J̇_c` (docs/math.md, "`J_c`"
    /// and "`J̇_c`"; what they are derivatives of:
    /// [conventions](crate::conventions#jacobians-and-their-derivatives)), at
    /// a closed configuration `q_c`. One QR factorisation of `B_p` serves
    /// both. Fails when `σ_min(B_p)` is under the options' threshold: there
    /// `J_c` does not exist.
    fn differential<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        q_a_dot: Option<&SVector<T, NA>>,
        params: &Self::Params<T>,
        options: &DifferentialOptions<T>,
    ) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>> {
        check_finite(q_c.as_slice(), Input::AllJoints)?;
        if let Some(v) = q_a_dot {
            check_finite(v.as_slice(), Input::ActiveRates)?;
        }
        let trig = Self::trig_at(q_c, params);
        let mut c = Closure::zeroed(Self::Pose::<T>::default());
        Self::fill_closure(q_c, &trig, params, &mut c);
        Self::check_kinematics(c.b_a.as_slice(), params)?;
        Self::check_kinematics(c.b_p.as_slice(), params)?;
        let qr = BlockQr::<T, Self, K, R, NP>::new(&c.b_p);
        Self::differential_from(
            &c,
            &qr,
            q_c,
            &trig,
            q_a_dot,
            None,
            params,
            options.singular_threshold,
        )
    }

    /// `∂J_c/∂q_a,i`: `J̇_c` along `q̇_a = e_i`
    /// ([conventions](crate::conventions#jacobians-and-their-derivatives)).
    /// `NoSuchJoint` when `i` is not under `NA`.
    fn jacobian_partial<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        i: usize,
        params: &Self::Params<T>,
        options: &DifferentialOptions<T>,
    ) -> Result<SMatrix<T, K, NA>, KinematicsError<T>> {
        let mut e = SVector::<T, NA>::zeros();
        let Some(slot) = e.get_mut(i) else {
            return Err(KinematicsError::NoSuchJoint {
                index: i,
                active_joints: NA,
            });
        };
        *slot = T::one();
        Ok(Self::differential(q_c, Some(&e), params, options)?.jacobian_dot)
    }

    /// Position inverse kinematics (docs/math.md, "Inverse kinematics" and
    /// "Closed-form leg inverses"): each leg solved for `target` on its
    /// own, in closed form where `leg!` recognised its shape, else from the
    /// joints of `seed`; the declared working modes kept
    /// ([conventions](crate::conventions#working-modes-assembly-modes-and-travel)).
    fn inverse_kinematics<T: RealField + Copy>(
        target: &Self::Pose<T>,
        seed: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> Result<InverseKinematics<T, NC, NA>, KinematicsError<T>> {
        Self::check_pose(target, Input::TargetPose)?;
        check_finite(seed.as_slice(), Input::AllJoints)?;
        Self::legs_solved(target, *seed, params, options)
    }

    /// The actuator set points for `target`: the inverse kinematics a
    /// joint-space controller needs each cycle (docs/math.md, "Inverse
    /// kinematics for the actuators"). Where the mechanism is
    /// [`TASK_SPACE`](crate::Mechanism::TASK_SPACE), closed forms are on and
    /// no singularity report is asked for, each leg's actuator comes from
    /// its closed form at the pose alone, as forward kinematics on the pose
    /// evaluates it: in its working mode, else nearest `seed` (a revolute
    /// one on the seed's turn, or on the turn within its travel), and no
    /// passive joint is solved for. Otherwise they are the actuators of
    /// [`inverse_kinematics`](Kinematics::inverse_kinematics), the passive
    /// joints' seed unknown. The statuses are that method's; where no
    /// passive joint was solved, `DidNotConverge { leg }` is a target out
    /// of the leg's reach and only the actuators' modes and travel are
    /// checked.
    fn inverse_actuators<T: RealField + Copy>(
        target: &Self::Pose<T>,
        seed: &SVector<T, NA>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> Result<InverseActuators<T, NA>, KinematicsError<T>> {
        Self::check_pose(target, Input::TargetPose)?;
        check_finite(seed.as_slice(), Input::ActiveJoints)?;
        if !(Self::TASK_SPACE && options.closed_form && !options.singularity_report) {
            let q_c = Self::passive_unknown(seed);
            let ik = Self::legs_solved(target, q_c, params, options)?;
            return Ok(InverseActuators {
                status: ik.status,
                q_a: ik.q_a,
                at_pose: false,
            });
        }
        Self::actuators_on_pose(target, seed, params, options)
    }

    /// The first joint of `q_c` outside its declared travel (`limits(…)` in
    /// `leg!`; a revolute joint on the turn nearest it), with its value and
    /// travel ([conventions](crate::conventions#working-modes-assembly-modes-and-travel)).
    fn outside_limits<T: RealField + Copy>(q_c: &SVector<T, NC>) -> Option<OutsideLimits<T>> {
        outside_limits(&Self::JOINTS, q_c.as_slice())
    }

    /// Distances to Type I and Type II singularities at `q_c`
    /// ([outcomes](crate::conventions#outcomes-and-errors)).
    fn singularities<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> SingularityReport<T> {
        let c = Self::closure(q_c, params);
        SingularityReport {
            type_two: conditioning(&c.b_p),
            type_one: Self::worst_leg(q_c, params),
        }
    }

    /// `target ⊖ actual` on the closure rows
    /// ([conventions](crate::conventions#differences-of-poses)).
    fn pose_error<T: RealField + Copy>(
        target: &Self::Pose<T>,
        actual: &Self::Pose<T>,
    ) -> SVector<T, K> {
        Self::closure_error(target, actual)
    }

    /// `pose ⊕ step` on the closure rows, the inverse of
    /// [`pose_error`](Kinematics::pose_error): `pose_error(&pose_moved(a,
    /// s), a) = s` ([conventions](crate::conventions#differences-of-poses)).
    fn pose_moved<T: RealField + Copy>(
        pose: &Self::Pose<T>,
        step: &SVector<T, K>,
    ) -> Self::Pose<T> {
        Self::closure_moved(pose, step)
    }

    /// Evaluates every leg at `q_c` and assembles the closure: `r`, `B_a`,
    /// `B_p`, `W_a`, `W_p`.
    fn closure<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> Closure<T, Self::Pose<T>, K, NA, NP, R> {
        let mut c = Closure::zeroed(Self::Pose::<T>::default());
        Self::fill_closure(q_c, &Self::trig_at(q_c, params), params, &mut c);
        c
    }

    /// The closure's rates `Ḃ Q` and `Ẇ Q` along `q̇_c`, for
    /// `Q = dq_c = ∂q_c/∂q_a`, from each leg's `J̇`.
    fn closure_rates<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        q_c_dot: &SVector<T, NC>,
        dq_c: &SMatrix<T, NC, NA>,
        params: &Self::Params<T>,
    ) -> ClosureRates<T, K, NA, R> {
        Self::fill_rates(q_c, &Self::trig_at(q_c, params), q_c_dot, dq_c, params)
    }

    /// `B = B_a S_a + B_p S_p`, the whole `R × n_c` closure matrix, for
    /// inspection: the solvers use the two blocks.
    fn closure_matrix<T: RealField + Copy>(
        closure: &Closure<T, Self::Pose<T>, K, NA, NP, R>,
    ) -> SMatrix<T, R, NC> {
        closure.b_a * Self::selection_active::<T>() + closure.b_p * Self::selection_passive::<T>()
    }

    /// `q_c = S_aᵀ q_a + S_pᵀ q_p` (eq. 30).
    fn compose<T: RealField + Copy>(q_a: &SVector<T, NA>, q_p: &SVector<T, NP>) -> SVector<T, NC> {
        Self::compose_joints(q_a, q_p)
    }

    /// `q_a = S_a q_c` (eq. 26).
    fn active<T: RealField + Copy>(q_c: &SVector<T, NC>) -> SVector<T, NA> {
        select(q_c, &Self::ACTIVE)
    }

    /// `q_p = S_p q_c` (eq. 25).
    fn passive<T: RealField + Copy>(q_c: &SVector<T, NC>) -> SVector<T, NP> {
        select(q_c, &Self::PASSIVE)
    }

    /// `S_a` as a matrix, for inspection: the code uses the index map.
    fn selection_active<T: RealField + Copy>() -> SMatrix<T, NA, NC> {
        SMatrix::from_fn(|i, c| {
            if Self::ACTIVE[i] == c {
                T::one()
            } else {
                T::zero()
            }
        })
    }

    /// `S_p` as a matrix, for inspection.
    fn selection_passive<T: RealField + Copy>() -> SMatrix<T, NP, NC> {
        SMatrix::from_fn(|i, c| {
            if Self::PASSIVE[i] == c {
                T::one()
            } else {
                T::zero()
            }
        })
    }
}

impl<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Kinematics<K, NC, NA, NP, R> for M
where
    M: Layout<K, NC, NA, NP, R>,
{
}
