//! Forward kinematics on the platform pose itself (docs/math.md,
//! "Task-space forward kinematics"), for mechanisms whose every actuator is
//! a function of the pose alone ([`Mechanism::TASK_SPACE`](crate::Mechanism::TASK_SPACE)): Newton on
//! `g(x) = IK_a(x) − q_a` with the inverse Jacobian `J_inv = ∂q_a/∂x` from
//! the legs, then `J_c = J_inv⁺` and `J̇_c` from the same legs.

use nalgebra::{RealField, SMatrix, SVector, Vector3};

use super::FkStatus;
use crate::closed_form::Actuator;
use crate::error::KinematicsError;
use crate::leg::SpaceKind;
use crate::linalg::{Qr, gated_sigma_min};
use crate::mechanism::Actuation;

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
    pub(super) actuators: [Option<Actuator<T>>; NA],
    /// `g = IK_a(x) − q_a` there.
    pub(super) gap: SVector<T, NA>,
    /// `J_inv`, factored.
    pub(super) qr: Qr<T, NA, K>,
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
    pub(super) actuators: [Option<Actuator<T>>; NA],
    #[serde(with = "crate::serde_rows")]
    pub(super) gap: SVector<T, NA>,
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
pub(super) fn on_rows<T: RealField + Copy, const K: usize>(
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

/// The sign of `det J_inv` from its QR; `0` when it is not square.
pub(super) fn branch_of<T: RealField + Copy, const NA: usize, const K: usize>(
    qr: &Qr<T, NA, K>,
) -> i8 {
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
