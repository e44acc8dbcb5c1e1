//! The inverse block N2 (docs/math.md, "N2"): operational error to joint
//! correction through `J*`, with the paper's (3, 2) block corrected.

use nalgebra::{RealField, SMatrix, SVector};

use super::damping::{DampedInverse, Damping, damped_inverse, damped_inverse_of};
use super::weights::TaskWeights;
use crate::error::{Input, KinematicsError, check_finite};
use crate::linalg::Svd;

/// The operational error `[Δx; Δẋ; Δẍ]` fed to N2.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct OperationalError<T, const K: usize> {
    /// Pose error `Δx` (angles wrapped; spatial rotation as a rotation vector).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dx: SVector<T, K>,
    /// Velocity error `Δẋ`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dx_dot: SVector<T, K>,
    /// Acceleration error `Δẍ`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dx_ddot: SVector<T, K>,
}

/// The joint correction `[Δq_a; Δq̇_a; Δq̈_a]` N2 returns.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct JointCorrection<T, const NA: usize> {
    /// `Δq_a = J* Δx`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dq: SVector<T, NA>,
    /// `Δq̇_a = J* Δẋ`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dq_dot: SVector<T, NA>,
    /// `Δq̈_a = J* Δẍ − J* J̇_c J* Δẋ`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dq_ddot: SVector<T, NA>,
}

/// The inverse block N2 (eqs. 11-15, 20 corrected): operational error to
/// joint correction, through `J*` of the weighted `J_c`.
pub fn inverse_block<T: RealField + Copy, const K: usize, const NA: usize>(
    error: &OperationalError<T, K>,
    jacobian: &SMatrix<T, K, NA>,
    jacobian_dot: &SMatrix<T, K, NA>,
    damping: Damping<T>,
    weights: &TaskWeights<T, K>,
) -> Result<(JointCorrection<T, NA>, DampedInverse<T, K, NA>), KinematicsError<T>> {
    check_inputs(error, jacobian_dot)?;
    // J* of W J applied to W Δx: the weights decide what "least" means.
    let j_star = damped_inverse(&weights.rows(jacobian), damping)?;
    Ok((correct(error, jacobian_dot, weights, &j_star), j_star))
}

/// [`inverse_block`], and the SVD of the weighted `J_c` it inverted (whose
/// null space is `J_c`'s), for a caller that needs that too.
#[allow(clippy::type_complexity)]
pub(super) fn inverse_block_svd<T: RealField + Copy, const K: usize, const NA: usize>(
    error: &OperationalError<T, K>,
    jacobian: &SMatrix<T, K, NA>,
    jacobian_dot: &SMatrix<T, K, NA>,
    damping: Damping<T>,
    weights: &TaskWeights<T, K>,
) -> Result<
    (
        JointCorrection<T, NA>,
        DampedInverse<T, K, NA>,
        Svd<T, K, NA>,
    ),
    KinematicsError<T>,
> {
    check_inputs(error, jacobian_dot)?;
    let weighted = weights.rows(jacobian);
    check_finite(weighted.as_slice(), Input::Jacobian)?;
    let svd = Svd::new(weighted);
    let j_star = damped_inverse_of(&svd, damping)?;
    Ok((correct(error, jacobian_dot, weights, &j_star), j_star, svd))
}

/// The operational error and `J̇_c` finite.
fn check_inputs<T: RealField + Copy, const K: usize, const NA: usize>(
    error: &OperationalError<T, K>,
    jacobian_dot: &SMatrix<T, K, NA>,
) -> Result<(), KinematicsError<T>> {
    for v in [&error.dx, &error.dx_dot, &error.dx_ddot] {
        check_finite(v.as_slice(), Input::OperationalError)?;
    }
    check_finite(jacobian_dot.as_slice(), Input::Jacobian)
}

/// The joint correction through `J*`.
fn correct<T: RealField + Copy, const K: usize, const NA: usize>(
    error: &OperationalError<T, K>,
    jacobian_dot: &SMatrix<T, K, NA>,
    weights: &TaskWeights<T, K>,
    j_star: &DampedInverse<T, K, NA>,
) -> JointCorrection<T, NA> {
    let solve = |v: &SVector<T, K>| j_star.inverse * weights.apply(v);
    let dq = solve(&error.dx);
    let dq_dot = solve(&error.dx_dot);
    let dq_ddot = solve(&(error.dx_ddot - jacobian_dot * dq_dot));
    JointCorrection {
        dq,
        dq_dot,
        dq_ddot,
    }
}
