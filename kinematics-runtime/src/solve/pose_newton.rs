//! Newton on the platform pose (docs/math.md, "Task-space forward
//! kinematics"): `g(x) = IK_a(x) − q_a` with `J_inv = ∂q_a/∂x` from the
//! legs' closed forms, written once over any mechanism's [`Layout`] as the
//! provided methods of [`PoseNewton`], so that no call spells the sizes.

use nalgebra::{RealField, SMatrix, SVector};

use super::task_space::{TaskSpaceFk, branch_of, on_rows};
use super::{FkOptions, FkStatus};
use crate::closed_form::Actuator;
use crate::error::KinematicsError;
use crate::linalg::{Qr, gated_sigma_min};
use crate::mechanism::Layout;
use crate::stopping::{Corrections, closes, reach, relative_size};

/// An answer on the pose, if one was found.
pub(crate) type Maybe<T, P, const K: usize, const NA: usize> =
    Result<Option<TaskSpaceFk<T, P, K, NA>>, KinematicsError<T>>;

/// What one solve on the pose holds fixed: the actuators sought, the
/// parameters and the legs' closed forms at them, the actuator left out
/// (if any) and the options.
pub(crate) struct Sought<
    'a,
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
    q_a: &'a SVector<T, NA>,
    params: &'a M::Params<T>,
    inverses: &'a M::LegInverses<T>,
    left_out: Option<usize>,
    options: &'a FkOptions<T>,
}

/// Newton on the platform pose, for every mechanism.
pub(crate) trait PoseNewton<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Layout<K, NC, NA, NP, R>
{
    /// Newton on the pose from `guess`; with redundant actuators that it
    /// leaves `Inconsistent`, each actuator left out in turn
    /// ([`without_one`](Self::without_one)).
    fn pose_newton<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        guess: &Self::Pose<T>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<TaskSpaceFk<T, Self::Pose<T>, K, NA>, KinematicsError<T>> {
        if !Self::TASK_SPACE {
            return Err(KinematicsError::NotTaskSpace {
                mechanism: Self::NAME,
            });
        }
        let inverses = Self::leg_inverses(params);
        let sought = Sought {
            q_a,
            params,
            inverses: &inverses,
            left_out: None,
            options,
        };
        let solved = Self::pose_newton_from(&sought, guess);
        // (Returned as it is, not taken out of its `Result` and put back.)
        match &solved {
            Ok(fk) if NA > K && fk.status == FkStatus::Inconsistent => {
                Ok(Self::without_one(&sought, guess)?.unwrap_or(*fk))
            }
            _ => solved,
        }
    }

    /// Redundant actuators that Gauss-Newton leaves `Inconsistent`: each
    /// actuator left out in turn, Newton on the others (square) from
    /// `guess`, then Gauss-Newton on all from there. A least-squares
    /// minimum of `‖g‖` that is not zero may be a local one, where the
    /// actuators do agree elsewhere; the first answer that closes on all of
    /// them, or `None`.
    #[cold]
    #[inline(never)]
    fn without_one<T: RealField + Copy>(
        all: &Sought<'_, Self, T, K, NC, NA, NP, R>,
        guess: &Self::Pose<T>,
    ) -> Maybe<T, Self::Pose<T>, K, NA> {
        for left_out in 0..NA {
            let fewer = Sought {
                left_out: Some(left_out),
                ..*all
            };
            let fewer = Self::pose_newton_from(&fewer, guess)?;
            if fewer.status != FkStatus::Converged {
                continue;
            }
            let all = Self::pose_newton_from(all, &fewer.pose)?;
            if all.status == FkStatus::Converged {
                return Ok(Some(all));
            }
        }
        Ok(None)
    }

    /// Newton (Gauss-Newton) on the pose from `guess`, on every actuator
    /// but the one `sought` leaves out.
    #[inline(always)]
    fn pose_newton_from<T: RealField + Copy>(
        sought: &Sought<'_, Self, T, K, NC, NA, NP, R>,
        guess: &Self::Pose<T>,
    ) -> Result<TaskSpaceFk<T, Self::Pose<T>, K, NA>, KinematicsError<T>> {
        let (q_a, params, options) = (sought.q_a, sought.params, sought.options);
        let mut actuators = [None; NA];
        let mut pose = *guess;
        let Some((mut g, mut j)) = Self::pose_residual(sought, &pose, &mut actuators) else {
            Self::check_kinematics(q_a.as_slice(), params)?;
            return Ok(unreached(pose, actuators));
        };
        let mut norm = crate::scalar::norm(&g);
        let mut iterations = 0;
        let mut qr = Qr::new(j);
        let guess_branch = branch_of(&qr);
        let mut corrections = Corrections::new();
        // What each correction is measured against: the pose's coordinates
        // at the guess (a solve moves them by far less than their size).
        let x = Self::closure_magnitudes(&pose);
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
            let in_rounding = corrections.in_rounding(size);
            let Some((next, g2, j2)) =
                Self::pose_step(sought, &pose, step, norm, in_rounding, &mut actuators)
            else {
                // Out of reach every way it was tried: the last pose in
                // reach is the answer, and its actuators are those at it.
                Self::pose_residual(sought, &pose, &mut actuators);
                break FkStatus::DidNotConverge;
            };
            (pose, g, j) = (next, g2, j2);
            norm = crate::scalar::norm(&g);
            qr = Qr::new(j);
        };
        Self::check_kinematics(j.as_slice(), params)?;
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

    /// The pose Newton's correction `step` leads to from `pose`, with `g`
    /// and `J_inv` there: a step that makes `‖g‖` (now `norm`) larger goes
    /// half as far, up to four times (but not `in_rounding`, where `‖g‖`
    /// is noise); one that leaves a leg's reach, up to ten. `None` when
    /// every step tried left the reach.
    #[allow(clippy::type_complexity)]
    #[inline(always)]
    fn pose_step<T: RealField + Copy>(
        sought: &Sought<'_, Self, T, K, NC, NA, NP, R>,
        pose: &Self::Pose<T>,
        mut step: SVector<T, K>,
        norm: T,
        in_rounding: bool,
        actuators: &mut [Option<Actuator<T>>; NA],
    ) -> Option<(Self::Pose<T>, SVector<T, NA>, SMatrix<T, NA, K>)> {
        let half = nalgebra::convert::<f64, T>(0.5);
        let mut halvings = 0;
        loop {
            let next = Self::closure_moved(pose, &(-step));
            match Self::pose_residual(sought, &next, actuators) {
                Some((g2, j2))
                    if crate::scalar::norm(&g2) <= norm || halvings >= 4 || in_rounding =>
                {
                    return Some((next, g2, j2));
                }
                _ if halvings >= 10 => return None,
                _ => {}
            }
            step *= half;
            halvings += 1;
        }
    }

    /// `g(x) = IK_a(x) − q_a` and `J_inv(x)` at `pose`, the actuators into
    /// `actuators`, with the row of the actuator `sought` leaves out zero
    /// in both; `None` when a leg cannot reach it.
    #[inline(always)]
    fn pose_residual<T: RealField + Copy>(
        sought: &Sought<'_, Self, T, K, NC, NA, NP, R>,
        pose: &Self::Pose<T>,
        actuators: &mut [Option<Actuator<T>>; NA],
    ) -> Option<(SVector<T, NA>, SMatrix<T, NA, K>)> {
        Self::actuators_at(pose, sought.q_a, sought.params, sought.inverses, actuators);
        let mut g = SVector::<T, NA>::zeros();
        // J_inv by its columns' transposes, its rows.
        let mut rows = SMatrix::<T, K, NA>::zeros();
        let each = actuators.iter().zip(sought.q_a.iter());
        let rows_of = g.iter_mut().zip(rows.column_iter_mut());
        for (i, ((a, &q), (g, mut row))) in each.zip(rows_of).enumerate() {
            let a = a.as_ref()?;
            if sought.left_out == Some(i) {
                continue;
            }
            *g = a.value - q;
            row.copy_from(&on_rows(
                Self::SPACE,
                &Self::CLOSURE,
                &a.gradient,
                &a.lever.cross(&a.gradient),
            ));
        }
        Some((g, rows.transpose()))
    }
}

impl<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    PoseNewton<K, NC, NA, NP, R> for M
where
    M: Layout<K, NC, NA, NP, R>,
{
}

/// The answer when the guess itself is out of a leg's reach: not
/// converged, at the guess, with an infinite residual.
fn unreached<T: RealField + Copy, P, const K: usize, const NA: usize>(
    pose: P,
    actuators: [Option<Actuator<T>>; NA],
) -> TaskSpaceFk<T, P, K, NA> {
    let unreached = T::one() / T::zero();
    TaskSpaceFk {
        status: FkStatus::DidNotConverge,
        pose,
        iterations: 0,
        residual: unreached,
        branch: 0,
        sigma_min: None,
        inverse_jacobian: SMatrix::zeros(),
        actuators,
        gap: SVector::repeat(unreached),
        qr: Qr::new(SMatrix::zeros()),
        guess_branch: 0,
    }
}
