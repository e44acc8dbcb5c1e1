//! Task-row weights and the clamp: rotational task rows are in radians and
//! translational ones in metres, so a norm or a condition number over both
//! means something only once the rotational rows are scaled by a
//! characteristic length.

use nalgebra::{RealField, SMatrix, SVector};

use crate::leg::SpaceKind;

/// Per-row weights of the task: 1 on translational rows, a characteristic
/// length `L` on rotational ones, so that `‖W Δx‖` is a length.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct TaskWeights<T, const K: usize> {
    /// The weight of each task row.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub weights: SVector<T, K>,
}

impl<T: RealField + Copy, const K: usize> TaskWeights<T, K> {
    /// Weights for a mechanism's task rows with characteristic length `length`.
    pub fn for_task(space: SpaceKind, task: &[usize; K], length: T) -> Self {
        let rotational = |row: usize| match space {
            SpaceKind::Planar => row == 2,
            SpaceKind::Spatial => row >= 3,
        };
        TaskWeights {
            weights: SVector::from_fn(|i, _| {
                if rotational(task[i]) {
                    length
                } else {
                    T::one()
                }
            }),
        }
    }

    /// Every row weighted 1.
    pub fn unit() -> Self {
        TaskWeights {
            weights: SVector::repeat(T::one()),
        }
    }

    /// `W v`.
    pub fn apply(&self, v: &SVector<T, K>) -> SVector<T, K> {
        v.component_mul(&self.weights)
    }

    /// `W⁻¹ v`.
    pub fn unapply(&self, v: &SVector<T, K>) -> SVector<T, K> {
        v.component_div(&self.weights)
    }

    /// `W J`.
    pub fn rows<const NA: usize>(&self, j: &SMatrix<T, K, NA>) -> SMatrix<T, K, NA> {
        SMatrix::from_fn(|r, c| j[(r, c)] * self.weights[r])
    }
}

/// `clamp(Δx, D_max)` (eq. 10): `Δx` itself when `‖W Δx‖ < D_max`, else
/// scaled back onto the sphere `‖W Δx‖ = D_max`.
pub fn clamp<T: RealField + Copy, const K: usize>(
    dx: &SVector<T, K>,
    d_max: T,
    weights: &TaskWeights<T, K>,
) -> SVector<T, K> {
    let norm = crate::scalar::norm(&weights.apply(dx));
    if norm < d_max {
        *dx
    } else {
        dx * (d_max / norm)
    }
}
