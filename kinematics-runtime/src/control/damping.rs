//! `J*`, the damped pseudo-inverse of `J_c` that N2 applies (docs/math.md,
//! "N2").

use nalgebra::{RealField, SMatrix};

use crate::error::{Input, KinematicsError, check_finite};
use crate::linalg::Svd;

/// How `J*` is formed from `J_c`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub enum Damping<T> {
    /// `λ = 0`: the pseudo-inverse `J_c†` (eq. 11); singular values at or
    /// under `tolerance` count as zero, so a rank-deficient `J_c` is handled.
    PseudoInverse {
        /// Singular values at or under this are treated as zero.
        tolerance: T,
    },
    /// Damped least squares with a fixed `λ` (eq. 19):
    /// `J* = J_cᵀ (J_c J_cᵀ + λ² I)⁻¹`, singular values `σ/(σ² + λ²)`.
    Fixed {
        /// The damping `λ`.
        lambda: T,
    },
    /// Damping that switches on near a singularity (Nakamura and Hanafusa;
    /// Chiaverini et al.): `λ² = (1 − (σ_min/ε)²) λ_max²` when `σ_min < ε`,
    /// else zero.
    Adaptive {
        /// The damping at `σ_min = 0`.
        lambda_max: T,
        /// The width `ε` of the damped region.
        epsilon: T,
    },
}

/// `J*` and the numbers that explain it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct DampedInverse<T, const K: usize, const NA: usize> {
    /// The damped pseudo-inverse `J*` (`NA × K`).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub inverse: SMatrix<T, NA, K>,
    /// The damping `λ` used.
    pub lambda: T,
    /// The smallest singular value of the matrix inverted.
    pub sigma_min: T,
}

/// `J*` of `j`, by SVD (bounded sweeps): `J* = V diag(σ/(σ² + λ²)) Uᵀ`,
/// which is eq. (19) for `λ > 0` and the pseudo-inverse for `λ = 0`. Errors
/// on non-finite input instead of iterating on it.
pub fn damped_inverse<T: RealField + Copy, const K: usize, const NA: usize>(
    j: &SMatrix<T, K, NA>,
    damping: Damping<T>,
) -> Result<DampedInverse<T, K, NA>, KinematicsError<T>> {
    check_finite(j.as_slice(), Input::Jacobian)?;
    damped_inverse_of(&Svd::new(*j), damping)
}

/// [`damped_inverse`] of the matrix whose SVD `svd` is.
pub(super) fn damped_inverse_of<T: RealField + Copy, const K: usize, const NA: usize>(
    svd: &Svd<T, K, NA>,
    damping: Damping<T>,
) -> Result<DampedInverse<T, K, NA>, KinematicsError<T>> {
    let rank_bound = K.min(NA);
    let sigma_min = if rank_bound == 0 {
        T::zero()
    } else {
        svd.singular_values[rank_bound - 1]
    };
    let (lambda, tolerance) = match damping {
        Damping::PseudoInverse { tolerance } => (T::zero(), tolerance),
        Damping::Fixed { lambda } => (lambda, T::zero()),
        Damping::Adaptive {
            lambda_max,
            epsilon,
        } => {
            let lambda = if sigma_min < epsilon {
                let r = sigma_min / epsilon;
                crate::scalar::sqrt((T::one() - r * r) * lambda_max * lambda_max)
            } else {
                T::zero()
            };
            (lambda, T::zero())
        }
    };
    let l2 = lambda * lambda;
    let mut inverse = SMatrix::<T, NA, K>::zeros();
    // A wide J (fewer rows than columns) has at most K singular values: the
    // SVD's others are zero up to rounding, and are not inverted.
    for (i, &s) in svd.singular_values.iter().enumerate().take(rank_bound) {
        let factor = if l2 > T::zero() {
            s / (s * s + l2)
        } else if s > tolerance && s > T::zero() {
            T::one() / s
        } else {
            T::zero()
        };
        if factor != T::zero() {
            inverse += svd.v.column(i) * svd.u.column(i).transpose() * factor;
        }
    }
    check_finite(inverse.as_slice(), Input::Jacobian)?;
    Ok(DampedInverse {
        inverse,
        lambda,
        sigma_min,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::TestRng;

    #[test]
    fn a_wide_jacobian_gets_its_pseudo_inverse() {
        let mut rng = TestRng::new(8);
        for _ in 0..200 {
            let j: SMatrix<f64, 2, 3> = rng.matrix();
            let expected = j.pseudo_inverse(1e-14).unwrap_or_default();
            for damping in [
                Damping::PseudoInverse { tolerance: 0.0 },
                Damping::Fixed { lambda: 0.0 },
                Damping::Adaptive {
                    lambda_max: 0.1,
                    epsilon: 1e-6,
                },
            ] {
                let result = damped_inverse(&j, damping);
                assert!(result.is_ok(), "{damping:?}: {result:?}");
                let Ok(j_star) = result else { continue };
                assert!(
                    (j_star.inverse - expected).amax() < 1e-9 * expected.amax().max(1.0),
                    "{damping:?}: {}{expected}",
                    j_star.inverse
                );
            }
        }
    }
}
