//! Forward kinematics on the platform pose itself (docs/math.md,
//! "Task-space forward kinematics"), for mechanisms whose every actuator is
//! a function of the pose alone ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE)): Newton on
//! `g(x) = IK_a(x) − q_a` with the inverse Jacobian `J_inv = ∂q_a/∂x` from
//! the legs, then `J_c = J_inv⁺` and `J̇_c` from the same legs.

use nalgebra::{RealField, SMatrix, SVector, Vector3};

use super::{FkOptions, FkStatus};
use crate::closed_form::Actuator;
use crate::error::KinematicsError;
use crate::leg::SpaceKind;
use crate::linalg::{Qr, gated_sigma_min};
use crate::mechanism::{Actuation, Layout};
use crate::stopping::{Corrections, closes, reach, relative_size};

/// The answer of forward kinematics on the pose
/// ([`Kinematics::forward_kinematics_task_space`](crate::Kinematics::forward_kinematics_task_space)).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        bound = "T: crate::SerdeScalar, P: crate::SerdeValue + Copy",
        from = "TaskSpaceFkWire<T, P, K, NA>",
        into = "TaskSpaceFkWire<T, P, K, NA>"
    )
)]
pub struct TaskSpaceFk<T: RealField + Copy, P, const K: usize, const NA: usize> {
    /// How the solve ended: `Converged`, `DidNotConverge` (also when the
    /// guess is out of a leg's reach), `Singular` (`σ_min(J_inv)` under the
    /// threshold), or `Inconsistent` (redundant actuators that disagree).
    pub status: FkStatus,
    /// The platform pose.
    pub pose: P,
    /// Newton steps taken.
    pub iterations: usize,
    /// `‖IK_a(x) − q_a‖` at the answer (infinite out of reach).
    pub residual: T,
    /// The sign of `det J_inv` at the answer (`0` when it is exactly
    /// singular or not square): the assembly mode, which changes only
    /// across a Type II singularity. (Not the sign of `det B_p` that
    /// [`ForwardKinematics::branch`](crate::ForwardKinematics::branch)
    /// holds: compare it only with answers of this method.)
    pub branch: i8,
    /// `σ_min(J_inv)` when the QR of `J_inv` puts it near the threshold
    /// (as [`ForwardKinematics::sigma_min`](crate::ForwardKinematics::sigma_min));
    /// `None`: clearly regular.
    pub sigma_min: Option<T>,
    /// `J_inv = ∂q_a/∂x` on the closure rows at the answer.
    pub inverse_jacobian: SMatrix<T, NA, K>,
    /// Each leg's actuator there, with the derivatives `J̇_inv` needs.
    actuators: [Option<Actuator<T>>; NA],
    /// `g = IK_a(x) − q_a` there.
    gap: SVector<T, NA>,
    /// `J_inv`, factored.
    qr: Qr<T, NA, K>,
    /// The sign of `det J_inv` at the guess (`0` out of reach).
    pub(crate) guess_branch: i8,
}

/// [`TaskSpaceFk`] as `serde` writes it: every field but the QR of `J_inv`,
/// which reading it back factors again (the solve's own is `Qr::new` of
/// the same matrix).
#[cfg(feature = "serde")]
#[derive(Clone, Copy, serde::Serialize, serde::Deserialize)]
#[serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")]
struct TaskSpaceFkWire<T: RealField + Copy, P, const K: usize, const NA: usize> {
    status: FkStatus,
    pose: P,
    iterations: usize,
    residual: T,
    branch: i8,
    sigma_min: Option<T>,
    #[serde(with = "crate::serde_rows")]
    inverse_jacobian: SMatrix<T, NA, K>,
    #[serde(with = "crate::serde_rows::options")]
    actuators: [Option<Actuator<T>>; NA],
    #[serde(with = "crate::serde_rows")]
    gap: SVector<T, NA>,
    guess_branch: i8,
}

#[cfg(feature = "serde")]
impl<T: RealField + Copy, P, const K: usize, const NA: usize> From<TaskSpaceFk<T, P, K, NA>>
    for TaskSpaceFkWire<T, P, K, NA>
{
    fn from(fk: TaskSpaceFk<T, P, K, NA>) -> Self {
        TaskSpaceFkWire {
            status: fk.status,
            pose: fk.pose,
            iterations: fk.iterations,
            residual: fk.residual,
            branch: fk.branch,
            sigma_min: fk.sigma_min,
            inverse_jacobian: fk.inverse_jacobian,
            actuators: fk.actuators,
            gap: fk.gap,
            guess_branch: fk.guess_branch,
        }
    }
}

#[cfg(feature = "serde")]
impl<T: RealField + Copy, P, const K: usize, const NA: usize> From<TaskSpaceFkWire<T, P, K, NA>>
    for TaskSpaceFk<T, P, K, NA>
{
    fn from(w: TaskSpaceFkWire<T, P, K, NA>) -> Self {
        TaskSpaceFk {
            status: w.status,
            pose: w.pose,
            iterations: w.iterations,
            residual: w.residual,
            branch: w.branch,
            sigma_min: w.sigma_min,
            inverse_jacobian: w.inverse_jacobian,
            actuators: w.actuators,
            gap: w.gap,
            qr: Qr::new(w.inverse_jacobian),
            guess_branch: w.guess_branch,
        }
    }
}

/// `J_c` and `J̇_c` from forward kinematics on the pose
/// ([`Kinematics::task_space_differential`](crate::Kinematics::task_space_differential)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct TaskSpaceDifferential<T, const K: usize, const NA: usize> {
    /// `J_c = J_inv⁻¹` (`J_inv⁺` with redundant actuators): `ẋ = J_c q̇_a`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub jacobian: SMatrix<T, K, NA>,
    /// `J̇_c = −J_c J̇_inv J_c` along `q̇_a` (with redundant actuators, plus
    /// the term of the pseudo-inverse's derivative across `J_inv`'s range);
    /// zero when no `q̇_a` was given.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub jacobian_dot: SMatrix<T, K, NA>,
    /// Which actuator motions keep the loop closed, when the actuators are
    /// redundant (as [`Differential::actuation`](crate::Differential::actuation),
    /// from `J_inv`: docs/math.md, "Task-space forward kinematics");
    /// `None` when every actuator motion does.
    pub actuation: Option<Actuation<T, NA>>,
}

/// The closure rows of a velocity of the end frame given by its linear and
/// angular parts (planar: `(ẋ, ẏ, φ̇)` from the first two and the third).
#[inline(always)]
fn on_rows<T: RealField + Copy, const K: usize>(
    space: SpaceKind,
    closure: &[usize; K],
    linear: &Vector3<T>,
    angular: &Vector3<T>,
) -> SVector<T, K> {
    let full = match space {
        SpaceKind::Planar => [
            linear.x,
            linear.y,
            angular.z,
            T::zero(),
            T::zero(),
            T::zero(),
        ],
        SpaceKind::Spatial => [
            linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
        ],
    };
    SVector::from_fn(|i, _| {
        closure
            .get(i)
            .and_then(|&r| full.get(r))
            .copied()
            .unwrap_or(T::zero())
    })
}

/// The linear and angular parts of a velocity on the closure rows.
#[inline(always)]
fn from_rows<T: RealField + Copy, const K: usize>(
    space: SpaceKind,
    closure: &[usize; K],
    x_dot: &SVector<T, K>,
) -> (Vector3<T>, Vector3<T>) {
    let mut full = [T::zero(); 6];
    for (&r, &v) in closure.iter().zip(x_dot.iter()) {
        let at = match (space, r) {
            (SpaceKind::Planar, 2) => 5,
            _ => r,
        };
        if let Some(slot) = full.get_mut(at) {
            *slot = v;
        }
    }
    (
        Vector3::new(full[0], full[1], full[2]),
        Vector3::new(full[3], full[4], full[5]),
    )
}

/// `g(x) = IK_a(x) − q_a` and `J_inv(x)` at `pose`, the actuators into
/// `actuators`, with the actuator `left_out`'s row of both zero; `None`
/// when a leg cannot reach it.
#[inline(always)]
fn evaluate<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    pose: &M::Pose<T>,
    q_a: &SVector<T, NA>,
    params: &M::Params<T>,
    inverses: &M::LegInverses<T>,
    actuators: &mut [Option<Actuator<T>>; NA],
    left_out: Option<usize>,
) -> Option<(SVector<T, NA>, SMatrix<T, NA, K>)>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    M::actuators_at(pose, q_a, params, inverses, actuators);
    let mut g = SVector::<T, NA>::zeros();
    // J_inv by its columns' transposes, its rows.
    let mut rows = SMatrix::<T, K, NA>::zeros();
    let each = actuators.iter().zip(q_a.iter());
    let rows_of = g.iter_mut().zip(rows.column_iter_mut());
    for (i, ((a, &q), (g, mut row))) in each.zip(rows_of).enumerate() {
        let a = a.as_ref()?;
        if left_out == Some(i) {
            continue;
        }
        *g = a.value - q;
        row.copy_from(&on_rows(
            M::SPACE,
            &M::CLOSURE,
            &a.gradient,
            &a.lever.cross(&a.gradient),
        ));
    }
    Some((g, rows.transpose()))
}

/// Newton on the pose from `guess` (docs/math.md, "Task-space forward
/// kinematics").
pub(crate) fn solve<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_a: &SVector<T, NA>,
    guess: &M::Pose<T>,
    params: &M::Params<T>,
    options: &FkOptions<T>,
) -> Result<TaskSpaceFk<T, M::Pose<T>, K, NA>, KinematicsError<T>>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    if !M::TASK_SPACE {
        return Err(KinematicsError::NotTaskSpace { mechanism: M::NAME });
    }
    let inverses = M::leg_inverses(params);
    let solved = solve_from::<M, T, K, NC, NA, NP, R>(q_a, guess, params, &inverses, None, options);
    // (Returned as it is, not taken out of its `Result` and put back.)
    match &solved {
        Ok(fk) if NA > K && fk.status == FkStatus::Inconsistent => {
            Ok(
                without_one::<M, T, K, NC, NA, NP, R>(q_a, guess, params, &inverses, options)?
                    .unwrap_or(*fk),
            )
        }
        _ => solved,
    }
}

/// An answer on the pose, if one was found.
pub(crate) type Maybe<T, P, const K: usize, const NA: usize> =
    Result<Option<TaskSpaceFk<T, P, K, NA>>, KinematicsError<T>>;

/// Redundant actuators that Gauss-Newton leaves `Inconsistent`: each
/// actuator left out in turn, Newton on the others (square) from `guess`,
/// then Gauss-Newton on all from there. A least-squares minimum of `‖g‖`
/// that is not zero may be a local one, where the actuators do agree
/// elsewhere; the first answer that closes on all of them, or `None`.
#[cold]
#[inline(never)]
fn without_one<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_a: &SVector<T, NA>,
    guess: &M::Pose<T>,
    params: &M::Params<T>,
    inverses: &M::LegInverses<T>,
    options: &FkOptions<T>,
) -> Maybe<T, M::Pose<T>, K, NA>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    for left_out in 0..NA {
        let fewer = solve_from::<M, T, K, NC, NA, NP, R>(
            q_a,
            guess,
            params,
            inverses,
            Some(left_out),
            options,
        )?;
        if fewer.status != FkStatus::Converged {
            continue;
        }
        let all = solve_from::<M, T, K, NC, NA, NP, R>(
            q_a,
            &fewer.pose,
            params,
            inverses,
            None,
            options,
        )?;
        if all.status == FkStatus::Converged {
            return Ok(Some(all));
        }
    }
    Ok(None)
}

/// Newton (Gauss-Newton) on the pose from `guess` with the legs' closed
/// forms `inverses`, on every actuator but `left_out`.
#[inline(always)]
fn solve_from<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_a: &SVector<T, NA>,
    guess: &M::Pose<T>,
    params: &M::Params<T>,
    inverses: &M::LegInverses<T>,
    left_out: Option<usize>,
    options: &FkOptions<T>,
) -> Result<TaskSpaceFk<T, M::Pose<T>, K, NA>, KinematicsError<T>>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    let mut actuators = [None; NA];
    let mut pose = *guess;
    let Some((mut g, mut j)) =
        evaluate::<M, T, K, NC, NA, NP, R>(&pose, q_a, params, inverses, &mut actuators, left_out)
    else {
        M::check_kinematics(q_a.as_slice(), params)?;
        let unreached = T::one() / T::zero();
        let qr = Qr::new(SMatrix::zeros());
        return Ok(TaskSpaceFk {
            status: FkStatus::DidNotConverge,
            pose,
            iterations: 0,
            residual: unreached,
            branch: 0,
            sigma_min: None,
            inverse_jacobian: SMatrix::zeros(),
            actuators,
            gap: SVector::repeat(unreached),
            qr,
            guess_branch: 0,
        });
    };
    let half = nalgebra::convert::<f64, T>(0.5);
    let mut norm = crate::scalar::norm(&g);
    let mut iterations = 0;
    let mut qr = Qr::new(j);
    let guess_branch = branch_of(&qr);
    let mut corrections = Corrections::new();
    // What each correction is measured against: the pose's coordinates at
    // the guess (a solve moves them by far less than their size).
    let x = M::closure_magnitudes(&pose);
    let status = loop {
        let mut step = qr.solve(&g);
        let size = relative_size(step.as_slice(), x.as_slice());
        if !size.is_finite() {
            // A correction that is not finite (`relative_size` keeps NaN).
            break FkStatus::Singular;
        }
        if corrections.stop(size, options.tolerance) {
            // Redundant actuators: the corrections stop at the
            // least-squares pose, which meets them all only if they agree.
            let reach = || reach(j.as_slice().chunks_exact(NA), x.as_slice());
            break if NA > K && !closes(norm, reach()) {
                FkStatus::Inconsistent
            } else {
                FkStatus::Converged
            };
        }
        if qr.rank_lost() {
            // `J_inv` is singular to rounding: the correction is noise
            // along the direction it lost, and no step is taken.
            break FkStatus::Singular;
        }
        if iterations >= options.max_iterations {
            break FkStatus::DidNotConverge;
        }
        let largest = step.amax();
        if largest > options.max_step {
            step *= options.max_step / largest;
        }
        iterations += 1;
        // A step that makes ‖g‖ larger goes half as far, up to four times
        // (but not within rounding's reach, where ‖g‖ is noise); one that
        // leaves a leg's reach, up to ten.
        let mut halvings = 0;
        let moved = loop {
            let next = M::closure_moved(&pose, &(-step));
            let at = evaluate::<M, T, K, NC, NA, NP, R>(
                &next,
                q_a,
                params,
                inverses,
                &mut actuators,
                left_out,
            );
            match at {
                Some((g2, j2))
                    if crate::scalar::norm(&g2) <= norm
                        || halvings >= 4
                        || corrections.in_rounding(size) =>
                {
                    break Some((next, g2, j2));
                }
                _ if halvings >= 10 => break None,
                _ => {}
            }
            step *= half;
            halvings += 1;
        };
        let Some((next, g2, j2)) = moved else {
            // Out of reach every way it was tried: the last pose in reach
            // is the answer, and its actuators are those at it.
            evaluate::<M, T, K, NC, NA, NP, R>(
                &pose,
                q_a,
                params,
                inverses,
                &mut actuators,
                left_out,
            );
            break FkStatus::DidNotConverge;
        };
        (pose, g, j) = (next, g2, j2);
        norm = crate::scalar::norm(&g);
        qr = Qr::new(j);
    };
    M::check_kinematics(j.as_slice(), params)?;
    let sigma_min = gated_sigma_min(qr.min_abs_diagonal(), &j, options.singular_threshold);
    let status = match sigma_min {
        Some(sigma) if sigma < options.singular_threshold => FkStatus::Singular,
        _ => status,
    };
    Ok(TaskSpaceFk {
        status,
        pose,
        iterations,
        residual: norm,
        branch: branch_of(&qr),
        sigma_min,
        inverse_jacobian: j,
        actuators,
        gap: g,
        qr,
        guess_branch,
    })
}

/// The sign of `det J_inv` from its QR; `0` when it is not square.
fn branch_of<T: RealField + Copy, const NA: usize, const K: usize>(qr: &Qr<T, NA, K>) -> i8 {
    if NA == K { qr.determinant_sign() } else { 0 }
}

impl<T: RealField + Copy, P, const K: usize, const NA: usize> TaskSpaceFk<T, P, K, NA> {
    /// `J_c` and, along `q_a_dot`, `J̇_c` at the answer, for the mechanism
    /// `space` with closure rows `closure`.
    /// With redundant actuators, also which actuator motions keep the loop
    /// closed, to second order along `q_a_dot` and `q_a_ddot`.
    pub(crate) fn differential(
        &self,
        space: SpaceKind,
        closure: &[usize; K],
        q_a_dot: Option<&SVector<T, NA>>,
        q_a_ddot: Option<&SVector<T, NA>>,
        singular_threshold: T,
    ) -> Result<TaskSpaceDifferential<T, K, NA>, KinematicsError<T>> {
        let j = &self.inverse_jacobian;
        if let Some(sigma_min) = gated_sigma_min(self.qr.min_abs_diagonal(), j, singular_threshold)
            && sigma_min < singular_threshold
        {
            return Err(KinematicsError::PoseSingular {
                sigma_min,
                threshold: singular_threshold,
            });
        }
        let jacobian = self.qr.solve(&SMatrix::<T, NA, NA>::identity());
        let mut out = TaskSpaceDifferential {
            jacobian,
            jacobian_dot: SMatrix::zeros(),
            actuation: None,
        };
        // With redundant actuators, the rates that keep the loop closed are
        // J_inv's range, q̇_a = J_inv ẋ: P = I − J_inv J_c is the projector
        // onto the others. The least-squares answer leaves g in them, and
        // q_a + g agrees. Along q̇_a, P q̈_a = P J̇_inv ẋ is what keeps the
        // loop closed to second order.
        let forbidden = if NA > K {
            SMatrix::<T, NA, NA>::identity() - j * jacobian
        } else {
            SMatrix::zeros()
        };
        let redundant = |drift: SVector<T, NA>| Actuation {
            forbidden,
            position_correction: self.gap,
            acceleration_correction: match q_a_ddot {
                Some(q_a_ddot) => drift - forbidden * q_a_ddot,
                None => drift,
            },
            degrees_of_freedom: K,
        };
        let Some(q_a_dot) = q_a_dot else {
            if NA > K {
                out.actuation = Some(redundant(SVector::zeros()));
            }
            return Ok(out);
        };
        // J̇_inv, row by row: q̇_a,i = gᵀ Ṗ with Ṗ = ṗ + ω × r, so its rate
        // is (ġ; ṙ × g + r × ġ) with ġ = H Ṗ and ṙ = ω × r.
        let (v, w) = from_rows(space, closure, &(jacobian * q_a_dot));
        let mut rows = SMatrix::<T, K, NA>::zeros();
        for (a, mut row) in self.actuators.iter().zip(rows.column_iter_mut()) {
            let Some(a) = a else {
                continue;
            };
            let lever_dot = w.cross(&a.lever);
            let g_dot = a.hessian_times(&(v + lever_dot));
            let angular = lever_dot.cross(&a.gradient) + a.lever.cross(&g_dot);
            row.copy_from(&on_rows(space, closure, &g_dot, &angular));
        }
        let j_dot = rows.transpose();
        out.jacobian_dot = -(jacobian * j_dot * jacobian);
        if NA > K {
            // d(A⁺) = −A⁺ Ȧ A⁺ + (AᵀA)⁻¹ Ȧᵀ (I − A A⁺) for A of full column rank.
            out.jacobian_dot += jacobian * jacobian.transpose() * j_dot.transpose() * forbidden;
            let x_dot = jacobian * q_a_dot;
            out.actuation = Some(redundant(forbidden * (j_dot * x_dot)));
        }
        Ok(out)
    }
}
