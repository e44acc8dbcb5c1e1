//! Task redundancy (docs/math.md, "Task redundancy"): where a mechanism has
//! more degrees of freedom than its task rows, the joint motions the task's
//! Jacobian does not see, and a secondary objective moved along them.

use nalgebra::{RealField, SMatrix, SVector};

use crate::linalg::Svd;

/// A secondary objective's joint rates and accelerations, `q̇_0` and
/// `q̈_0`: what the control step takes the joints' free motion (in the null
/// space of the task) to, `q̇_a = J⁺ ẋ + (I − J⁺J) q̇_0`. Typically the
/// gradient of a joint-space objective times a gain, as
/// [`centring`](SecondaryMotion::centring) is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct SecondaryMotion<T, const NA: usize> {
    /// `q̇_0`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_dot: SVector<T, NA>,
    /// `q̈_0`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_ddot: SVector<T, NA>,
}

impl<T: RealField + Copy, const NA: usize> SecondaryMotion<T, NA> {
    /// Towards the middle of each actuator's travel `lower..upper`: the
    /// gradient of `h(q) = −½ Σ ((q_i − m_i) / r_i)²` (`m_i` the middle,
    /// `r_i` half the travel) times `gain`, so `q̇_0 = gain (m − q) / r²`;
    /// no acceleration.
    pub fn centring(
        q: &SVector<T, NA>,
        lower: &SVector<T, NA>,
        upper: &SVector<T, NA>,
        gain: T,
    ) -> Self {
        let half = nalgebra::convert::<f64, T>(0.5);
        let q_dot = SVector::from_fn(|i, _| {
            let middle = (lower[i] + upper[i]) * half;
            let reach = (upper[i] - lower[i]) * half;
            gain * (middle - q[i]) / (reach * reach)
        });
        SecondaryMotion {
            q_dot,
            q_ddot: SVector::zeros(),
        }
    }
}

/// `I − J⁺J`, the projector onto the joint motions `j` does not see (its
/// null space), from its SVD: the right singular vectors whose singular
/// values are at or under `tolerance` times the largest (and those past its
/// rank) span it. Zero when `j` has full column rank.
pub fn null_space_projector<T: RealField + Copy, const K: usize, const NA: usize>(
    j: &SMatrix<T, K, NA>,
    tolerance: T,
) -> SMatrix<T, NA, NA> {
    null_space_of(&Svd::new(*j), tolerance)
}

/// [`null_space_projector`] of the matrix whose SVD `svd` is.
pub(super) fn null_space_of<T: RealField + Copy, const K: usize, const NA: usize>(
    svd: &Svd<T, K, NA>,
    tolerance: T,
) -> SMatrix<T, NA, NA> {
    let cut = tolerance * svd.sigma_max();
    let mut projector = SMatrix::<T, NA, NA>::identity();
    for (i, &s) in svd.singular_values.iter().enumerate() {
        if i < K && s > cut {
            let v = svd.v.column(i);
            projector -= v * v.transpose();
        }
    }
    projector
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::TestRng;

    #[test]
    fn the_projector_sees_what_the_jacobian_does_not() {
        let mut rng = TestRng::new(5);
        for _ in 0..200 {
            let j: SMatrix<f64, 2, 4> = rng.matrix();
            let n = null_space_projector(&j, 1e-12);
            // J N = 0, N² = N, Nᵀ = N, and its trace is the null space's
            // dimension.
            assert!((j * n).amax() < 1e-12, "{}", j * n);
            assert!((n * n - n).amax() < 1e-12);
            assert!((n - n.transpose()).amax() < 1e-12);
            assert!((n.trace() - 2.0).abs() < 1e-12, "{}", n.trace());
            // Against the pseudo-inverse: N = I − J⁺J.
            let pinv = j.pseudo_inverse(1e-14).unwrap_or_default();
            let expected = SMatrix::<f64, 4, 4>::identity() - pinv * j;
            assert!((n - expected).amax() < 1e-10);
        }
        // Full column rank: nothing is left.
        let square: SMatrix<f64, 3, 3> = rng.matrix();
        assert!(null_space_projector(&square, 1e-12).amax() < 1e-12);
    }

    #[test]
    fn centring_points_to_the_middle_of_the_travel() {
        let lower = SVector::<f64, 2>::new(0.0, 1.0);
        let upper = SVector::<f64, 2>::new(2.0, 3.0);
        let q = SVector::<f64, 2>::new(1.5, 1.0);
        let s = SecondaryMotion::centring(&q, &lower, &upper, 2.0);
        assert_eq!(s.q_dot, SVector::<f64, 2>::new(-1.0, 2.0));
        assert_eq!(s.q_ddot, SVector::<f64, 2>::zeros());
    }
}
