//! What `mechanism!` writes for each mechanism: [`Layout`], the functions
//! that evaluate its legs in place (the constants they are built from are
//! `assemble`'s). Not part of the public API: the generated code reaches it
//! through `__private`.

use nalgebra::{RealField, SMatrix, SVector};

use super::differential::admissible;
use super::{Closure, ClosureRates, Differential, Mechanism};
use crate::closed_form::Actuator;
use crate::error::{Input, KinematicsError, all_finite};
use crate::leg::{IkOptions, JointTrig, LegConditioning, LegsIk, select};
use crate::linalg::{BlockColumns, BlockQr, gated_sigma_min};
use crate::pose::wrap_angle;

/// The functions `mechanism!` writes for each mechanism: each evaluates
/// every leg at its joints of `q_c`, in place, so that the algorithms
/// ([`Kinematics`](crate::Kinematics), [`Control`](crate::Control)),
/// written once, are specialised to the mechanism's legs. The column
/// blocks of its `B_p` are its legs' passive joints ([`BlockColumns`]).
///
/// The provided functions are what the algorithms build on the layout:
/// the maps between `q_a`, `q_p` and `q_c`, the warm start, and `J_c` and
/// `J̇_c` from a factored closure.
#[doc(hidden)]
pub trait Layout<const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>:
    Mechanism<K, NC, NA, NP, R> + BlockColumns
{
    /// Each leg's [`angles`](crate::Leg::angles) at its joints of `q_c`:
    /// the angles whose sines and cosines the legs take.
    fn leg_angles<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> SVector<T, NC>;

    /// The closure at `q_c` into `c`, from `trig`, the sines and cosines of
    /// [`leg_angles`](Layout::leg_angles) at `q_c`: fills the blocks that
    /// depend on `q_c` and leaves the structural zeros of `c` as they are
    /// (start from a closure this mechanism made).
    fn fill_closure<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        params: &Self::Params<T>,
        c: &mut Closure<T, Self::Pose<T>, K, NA, NP, R>,
    );

    /// The closure's rates `Ḃ Q` and `Ẇ Q` along `q̇_c`, for
    /// `Q = dq_c = ∂q_c/∂q_a`, from each leg's `J̇`.
    fn fill_rates<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        q_c_dot: &SVector<T, NC>,
        dq_c: &SMatrix<T, NC, NA>,
        params: &Self::Params<T>,
    ) -> ClosureRates<T, K, NA, R>;

    /// `target ⊖ actual` on the closure rows.
    fn closure_error<T: RealField + Copy>(
        target: &Self::Pose<T>,
        actual: &Self::Pose<T>,
    ) -> SVector<T, K>;

    /// Each leg's closed form ([`Leg::leg_inverse`](crate::Leg::leg_inverse)), in leg order.
    type LegInverses<T: RealField + Copy>: Copy;

    /// Each leg's closed form at `params`, built once for the evaluations
    /// of [`actuators_at`](Layout::actuators_at).
    fn leg_inverses<T: RealField + Copy>(params: &Self::Params<T>) -> Self::LegInverses<T>;

    /// Each leg's actuator at `pose` ([`Leg::actuator`](crate::Leg::actuator),
    /// with its closed form from `inverses`, built from `params`), the one
    /// nearest `q_a` in its working mode, with its derivatives
    /// ([`Actuator`]), into `out` at its place
    /// in `q_a`: `None` there when the pose is out of the leg's reach, or
    /// the leg has no distance joint.
    fn actuators_at<T: RealField + Copy>(
        pose: &Self::Pose<T>,
        q_a: &SVector<T, NA>,
        params: &Self::Params<T>,
        inverses: &Self::LegInverses<T>,
        out: &mut [Option<Actuator<T>>; NA],
    );

    /// `pose ⊕ step`, the step on the closure rows
    /// ([`TaskPose::moved`](crate::TaskPose::moved)).
    fn closure_moved<T: RealField + Copy>(
        pose: &Self::Pose<T>,
        step: &SVector<T, K>,
    ) -> Self::Pose<T>;

    /// The size of each closure row's coordinate of `pose`
    /// ([`TaskPose::magnitudes`](crate::TaskPose::magnitudes)): what a
    /// correction of the pose is measured against.
    fn closure_magnitudes<T: RealField + Copy>(pose: &Self::Pose<T>) -> SVector<T, K>;

    /// Whether every component of a pose is finite.
    fn pose_finite<T: RealField + Copy>(pose: &Self::Pose<T>) -> bool;

    /// Solves each leg for `target` from its joints in `q_c`, in place.
    fn solve_each_leg<T: RealField + Copy>(
        target: &Self::Pose<T>,
        q_c: &mut SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> LegsIk<T>;

    /// The first parameter that is NaN or infinite: its leg (from 0) and
    /// name.
    fn non_finite_parameter<T: RealField + Copy>(
        params: &Self::Params<T>,
    ) -> Option<(usize, &'static str)>;

    /// The worst-conditioned leg Jacobian (on the closure rows) at `q_c`.
    fn worst_leg<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> LegConditioning<T>;

    /// The sines and cosines of the legs' angles at `q_c`, which every leg
    /// function evaluated at `q_c` shares.
    #[inline]
    fn trig_at<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> JointTrig<T, NC> {
        JointTrig::of(&Self::leg_angles(q_c, params), &Self::REVOLUTE)
    }

    /// The name of joint `i` of `q_c` in its leg's declaration (`""` past
    /// the joints).
    fn joint_name(i: usize) -> &'static str {
        Self::JOINTS.get(i).map_or("", |j| j.name)
    }

    /// `q_c = S_aᵀ q_a + S_pᵀ q_p` (eq. 30).
    fn compose_joints<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        q_p: &SVector<T, NP>,
    ) -> SVector<T, NC> {
        let mut q_c = SVector::<T, NC>::zeros();
        for (&at, &v) in Self::ACTIVE.iter().zip(q_a.iter()) {
            debug_assert!(at < NC, "active joint {at} of {NC}");
            if let Some(slot) = q_c.get_mut(at) {
                *slot = v;
            }
        }
        for (&at, &v) in Self::PASSIVE.iter().zip(q_p.iter()) {
            debug_assert!(at < NC, "passive joint {at} of {NC}");
            if let Some(slot) = q_c.get_mut(at) {
                *slot = v;
            }
        }
        q_c
    }

    /// `∂q_c/∂q_a`: the identity rows at the active joints, `dqp_dqa` at
    /// the passive ones (`Q = S_aᵀ + S_pᵀ ∂q_p/∂q_a`).
    fn joint_columns<T: RealField + Copy>(dqp_dqa: &SMatrix<T, NP, NA>) -> SMatrix<T, NC, NA> {
        let mut q = SMatrix::<T, NC, NA>::zeros();
        for (a, column) in q.as_mut_slice().chunks_exact_mut(NC).enumerate() {
            if let Some(slot) = Self::ACTIVE.get(a).and_then(|&at| column.get_mut(at)) {
                *slot = T::one();
            }
            let passive = dqp_dqa.as_slice().chunks_exact(NP).nth(a).unwrap_or(&[]);
            for (&at, &v) in Self::PASSIVE.iter().zip(passive) {
                if let Some(slot) = column.get_mut(at) {
                    *slot = v;
                }
            }
        }
        q
    }

    /// The warm start of forward kinematics from a previous answer
    /// `previous_q_c` and its `∂q_p/∂q_a`: the first-order predictor
    /// `q_p + (∂q_p/∂q_a)(q_a − q_a,previous)` of the passive joints at
    /// `q_a`, a revolute joint's move taken within half a turn (a longer
    /// one is the same angle, and past what a first-order prediction means).
    #[inline]
    fn predict_passive<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        previous_q_c: &SVector<T, NC>,
        dqp_dqa: &SMatrix<T, NP, NA>,
    ) -> SVector<T, NP> {
        let mut moves = dqp_dqa * (q_a - select(previous_q_c, &Self::ACTIVE));
        Self::within_half_turns(&mut moves);
        select(previous_q_c, &Self::PASSIVE) + moves
    }

    /// Each passive revolute joint of `q_c` taken to its turn nearest its
    /// value in `reference` (within `π` of it): the same configuration, and
    /// never a joint wound up by whole turns. A joint already within half
    /// a turn stays bit for bit.
    #[inline]
    fn unwind<T: RealField + Copy>(q_c: &mut SVector<T, NC>, reference: &SVector<T, NC>) {
        let pi = T::pi();
        for &at in Self::PASSIVE.iter() {
            // The distance first: the joint's kind is looked up only for
            // the rare one that moved more than half a turn.
            if let (Some(q), Some(&r)) = (q_c.get_mut(at), reference.get(at))
                && (*q - r).abs() > pi
                && Self::REVOLUTE.get(at).copied().unwrap_or(false)
            {
                *q = r + wrap_angle(*q - r);
            }
        }
    }

    /// Each revolute joint's move of the passive joints `moves` taken
    /// within half a turn (`(−π, π]`); a move already within it stays bit
    /// for bit.
    #[inline]
    fn within_half_turns<T: RealField + Copy>(moves: &mut SVector<T, NP>) {
        let pi = T::pi();
        for (m, &at) in moves.iter_mut().zip(Self::PASSIVE.iter()) {
            if m.abs() > pi && Self::REVOLUTE.get(at).copied().unwrap_or(false) {
                *m = wrap_angle(*m);
            }
        }
    }

    /// `Ok` when every value the legs computed, `values`, is finite; else
    /// `Err(NonFinite)` naming the first parameter that is not finite, or
    /// [`Input::Kinematics`] when they all are (finite inputs the scalar
    /// type cannot hold the kinematics of).
    #[inline]
    fn check_kinematics<T: RealField + Copy>(
        values: &[T],
        params: &Self::Params<T>,
    ) -> Result<(), KinematicsError<T>> {
        if all_finite(values) {
            Ok(())
        } else {
            Err(Self::non_finite_kinematics(values, params))
        }
    }

    /// The error of [`check_kinematics`](Layout::check_kinematics) when a
    /// value is not finite. Out of line: the hot path only tests.
    #[cold]
    #[inline(never)]
    fn non_finite_kinematics<T: RealField + Copy>(
        values: &[T],
        params: &Self::Params<T>,
    ) -> KinematicsError<T> {
        match Self::non_finite_parameter(params) {
            Some((leg, name)) => KinematicsError::NonFinite {
                input: Input::Parameter { leg, name },
                index: 0,
            },
            None => KinematicsError::NonFinite {
                input: Input::Kinematics,
                index: values.iter().position(|v| !v.is_finite()).unwrap_or(0),
            },
        }
    }

    /// `Err(NonFinite)` naming `input` when a pose has a non-finite
    /// component.
    fn check_pose<T: RealField + Copy>(
        pose: &Self::Pose<T>,
        input: Input,
    ) -> Result<(), KinematicsError<T>> {
        if Self::pose_finite(pose) {
            Ok(())
        } else {
            Err(KinematicsError::NonFinite { input, index: 0 })
        }
    }

    /// [`Differential`] from the closure `c` at `q_c` and its factored
    /// `B_p` (`trig` the sines and cosines of the legs' angles at `q_c`;
    /// docs/math.md, "`J_c`", "`J̇_c`" and "Redundant actuation"), along
    /// `q̇_a` and, for the second-order closure of redundant actuators,
    /// `q̈_a` when given. Fails when `σ_min(B_p) < singular_threshold`:
    /// there `J_c` does not exist.
    #[allow(clippy::too_many_arguments)]
    fn differential_from<T: RealField + Copy>(
        c: &Closure<T, Self::Pose<T>, K, NA, NP, R>,
        qr: &BlockQr<T, Self, K, R, NP>,
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        q_a_dot: Option<&SVector<T, NA>>,
        q_a_ddot: Option<&SVector<T, NA>>,
        params: &Self::Params<T>,
        singular_threshold: T,
    ) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>> {
        if let Some(sigma_min) = gated_sigma_min(qr.min_abs_diagonal(), &c.b_p, singular_threshold)
            && sigma_min < singular_threshold
        {
            return Err(KinematicsError::Singular {
                sigma_min,
                threshold: singular_threshold,
            });
        }
        // M = B_p⁻¹ B_a (B_p⁺ B_a in least squares when B_p is tall);
        // ∂q_p/∂q_a = −M; J_c = W Q = W_a − W_p M.
        let m = qr.solve(&c.b_a);
        let mut out = Differential {
            dqp_dqa: -m,
            jacobian: c.w_a - c.w_p * m,
            jacobian_dot: SMatrix::zeros(),
            q_p_dot: SVector::zeros(),
            actuation: None,
        };
        // −(I − B_p B_p⁺) Ḃ Q q̇_a: what the closure's second order asks of
        // redundant actuators.
        let mut drift = SVector::<T, R>::zeros();
        if let Some(q_a_dot) = q_a_dot {
            let q_p_dot = -(m * q_a_dot);
            let q_c_dot = Self::compose_joints(q_a_dot, &q_p_dot);
            let dq_c = Self::joint_columns(&out.dqp_dqa);
            let rates = Self::fill_rates(q_c, trig, &q_c_dot, &dq_c, params);
            // B Q = 0 along the motion: B_p Ṁ = Ḃ Q for Q̇ = [0; −Ṁ], and
            // J̇_c = Ẇ Q − W_p Ṁ.
            let m_dot = qr.solve(&rates.b_q);
            out.jacobian_dot = rates.w_q - c.w_p * m_dot;
            out.q_p_dot = q_p_dot;
            if R > NP {
                drift = (c.b_p * m_dot - rates.b_q) * q_a_dot;
            }
        }
        if R > NP {
            out.actuation = Some(admissible(
                &c.b_a,
                &c.b_p,
                &m,
                &c.residual,
                &drift,
                q_a_ddot,
            ));
        }
        Self::check_kinematics(out.jacobian.as_slice(), params)?;
        Ok(out)
    }
}
