//! Singular values: a one-sided Jacobi SVD, the extreme singular values of
//! any matrix, and the gate that pays for an SVD only near a singularity.

use crate::scalar::sqrt;
use nalgebra::{RealField, SMatrix, SVector};

/// Singular values and vectors of an `R × C` matrix by one-sided Jacobi
/// rotations of its columns: `A V = U Σ`, `V` orthogonal. For `R ≥ C`,
/// `A = U Σ Vᵀ` with `U` `R × C`. For a wide matrix (`R < C`) only the
/// first `R` singular values can be non-zero (the others are zero to
/// rounding, with meaningless columns of `U`), and the last `C − R` columns
/// of `V` span its null space.
#[derive(Clone, Copy, Debug)]
pub struct Svd<T, const R: usize, const C: usize> {
    /// Left singular vectors (columns), paired with `singular_values`.
    pub u: SMatrix<T, R, C>,
    /// Singular values, largest first.
    pub singular_values: SVector<T, C>,
    /// Right singular vectors (columns).
    pub v: SMatrix<T, C, C>,
    /// Whether the sweeps met the tolerance within their bound.
    pub converged: bool,
}

/// At most this many Jacobi sweeps; a handful suffice in practice.
const MAX_SWEEPS: usize = 60;

impl<T: RealField + Copy, const R: usize, const C: usize> Svd<T, R, C> {
    /// Decomposes `a`. Bounded: after 60 sweeps it stops and
    /// says so in `converged`. Non-finite input gives non-finite output.
    pub fn new(a: SMatrix<T, R, C>) -> Self {
        let mut u = a;
        let mut v = SMatrix::<T, C, C>::identity();
        let eps = T::default_epsilon();
        let two = T::one() + T::one();
        let mut converged = false;
        for _ in 0..MAX_SWEEPS {
            let mut rotated = false;
            for p in 0..C {
                for q in p + 1..C {
                    let (mut alpha, mut beta, mut gamma) = (T::zero(), T::zero(), T::zero());
                    for i in 0..R {
                        alpha += u[(i, p)] * u[(i, p)];
                        beta += u[(i, q)] * u[(i, q)];
                        gamma += u[(i, p)] * u[(i, q)];
                    }
                    if gamma.abs() <= eps * sqrt(alpha * beta) || gamma == T::zero() {
                        continue;
                    }
                    rotated = true;
                    let zeta = (beta - alpha) / (two * gamma);
                    let sign = if zeta >= T::zero() {
                        T::one()
                    } else {
                        -T::one()
                    };
                    let t = sign / (zeta.abs() + sqrt(T::one() + zeta * zeta));
                    let c = T::one() / sqrt(T::one() + t * t);
                    let s = c * t;
                    for i in 0..R {
                        let (up, uq) = (u[(i, p)], u[(i, q)]);
                        u[(i, p)] = c * up - s * uq;
                        u[(i, q)] = s * up + c * uq;
                    }
                    for i in 0..C {
                        let (vp, vq) = (v[(i, p)], v[(i, q)]);
                        v[(i, p)] = c * vp - s * vq;
                        v[(i, q)] = s * vp + c * vq;
                    }
                }
            }
            if !rotated {
                converged = true;
                break;
            }
        }
        let mut sigma = SVector::<T, C>::zeros();
        for j in 0..C {
            let mut n2 = T::zero();
            for i in 0..R {
                n2 += u[(i, j)] * u[(i, j)];
            }
            sigma[j] = sqrt(n2);
            if sigma[j] > T::zero() {
                for i in 0..R {
                    u[(i, j)] /= sigma[j];
                }
            }
        }
        // Sort, largest first (selection sort: C is small).
        for j in 0..C {
            let mut best = j;
            for k in j + 1..C {
                if sigma[k] > sigma[best] {
                    best = k;
                }
            }
            if best != j {
                sigma.swap_rows(j, best);
                u.swap_columns(j, best);
                v.swap_columns(j, best);
            }
        }
        Svd {
            u,
            singular_values: sigma,
            v,
            converged,
        }
    }

    /// The smallest singular value.
    pub fn sigma_min(&self) -> T {
        if C == 0 {
            T::zero()
        } else {
            self.singular_values[C - 1]
        }
    }

    /// The largest singular value.
    pub fn sigma_max(&self) -> T {
        if C == 0 {
            T::zero()
        } else {
            self.singular_values[0]
        }
    }

    /// How many singular values, of the first `bound`, are over
    /// `tolerance` times the largest: the numerical rank, at most `bound`.
    pub fn rank(&self, bound: usize, tolerance: T) -> usize {
        let cut = tolerance * self.sigma_max();
        self.singular_values
            .iter()
            .take(bound)
            .take_while(|&&s| s > cut && s > T::zero())
            .count()
    }

    /// The pseudo-inverse of the matrix cut to its first `rank` singular
    /// triplets, `Σ v_i u_iᵀ / σ_i`.
    pub fn pseudo_inverse(&self, rank: usize) -> SMatrix<T, C, R> {
        let mut inverse = SMatrix::<T, C, R>::zeros();
        for (i, &s) in self.singular_values.iter().enumerate().take(rank) {
            inverse += self.v.column(i) * (self.u.column(i).transpose() / s);
        }
        inverse
    }

    /// The orthogonal projector onto the span of the first `rank` right
    /// singular vectors, `Σ v_i v_iᵀ`: the row space of the matrix cut to
    /// that rank.
    pub fn row_space(&self, rank: usize) -> SMatrix<T, C, C> {
        let mut projector = SMatrix::<T, C, C>::zeros();
        for i in 0..rank.min(C) {
            let v = self.v.column(i);
            projector += v * v.transpose();
        }
        projector
    }

    /// `σ_max / σ_min` (infinite when `σ_min` is zero).
    pub fn condition_number(&self) -> T {
        let min = self.sigma_min();
        if min == T::zero() {
            T::max_value().unwrap_or(T::one())
        } else {
            self.sigma_max() / min
        }
    }
}

/// Singular values of any `R × C` matrix (through its transpose when it is
/// wide), smallest last, with the condition number.
pub fn conditioning<T: RealField + Copy, const R: usize, const C: usize>(
    a: &SMatrix<T, R, C>,
) -> Conditioning<T> {
    if R >= C {
        let s = Svd::new(*a);
        Conditioning {
            sigma_min: s.sigma_min(),
            sigma_max: s.sigma_max(),
            converged: s.converged,
        }
    } else {
        let s = Svd::new(a.transpose());
        Conditioning {
            sigma_min: s.sigma_min(),
            sigma_max: s.sigma_max(),
            converged: s.converged,
        }
    }
}

/// The extreme singular values of a matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct Conditioning<T> {
    /// Smallest singular value: zero at a singularity.
    pub sigma_min: T,
    /// Largest singular value.
    pub sigma_max: T,
    /// Whether the SVD met its tolerance within its sweep bound.
    pub converged: bool,
}

impl<T: RealField + Copy> Conditioning<T> {
    /// `σ_max / σ_min`, or `T::max_value()` at a singularity.
    pub fn condition_number(&self) -> T {
        if self.sigma_min == T::zero() {
            T::max_value().unwrap_or(T::one())
        } else {
            self.sigma_max / self.sigma_min
        }
    }
}

/// The exact `σ_min(a)` is computed (by SVD) only when `bound`, an upper
/// bound on it, is under this many times the singular threshold: `ε^(−1/4)`
/// of the scalar type, 8192 in `f64` and 54 in `f32`. The bound is the
/// smallest `|R_kk|` of a QR of `a`: `σ_min ≤ min |R_kk|` always, and for
/// the closure matrices of real mechanisms the two stay within a small
/// factor, so a singular matrix is never missed in practice while a
/// regular one costs one QR instead of an SVD. With the default threshold
/// `√ε` the SVD is paid for under `ε^(1/4)`: `1.2·10⁻⁴` in `f64`, `0.019`
/// in `f32`, whose `√ε` is so much larger that a margin of `10⁴` would put
/// every closure matrix of a real mechanism under it.
pub fn svd_margin<T: RealField + Copy>() -> T {
    crate::scalar::sqrt(crate::scalar::sqrt(T::default_epsilon())).recip()
}

/// `Some(σ_min(a))`, by SVD, when `bound` (an upper bound on `σ_min(a)`,
/// such as a QR's [`min_abs_diagonal`](super::Qr::min_abs_diagonal)) is
/// under [`svd_margin`] × `threshold`; `None` when `a` is clearly regular
/// and the SVD is not paid for.
#[inline]
pub fn gated_sigma_min<T: RealField + Copy, const R: usize, const C: usize>(
    bound: T,
    a: &SMatrix<T, R, C>,
    threshold: T,
) -> Option<T> {
    // bound < ε^(−1/4) threshold, without the roots: (bound / threshold)⁴ ε < 1.
    let r = bound / threshold;
    let r2 = r * r;
    (r2 * r2 * T::default_epsilon() < T::one()).then(|| conditioning(a).sigma_min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::TestRng;
    use nalgebra::Matrix3;

    #[test]
    fn jacobi_svd_matches_nalgebra() {
        let mut rng = TestRng::new(1);
        for _ in 0..50 {
            let a: SMatrix<f64, 6, 4> = rng.matrix();
            let ours = Svd::new(a);
            assert!(ours.converged);
            let mut theirs: Vec<f64> = a
                .svd(false, false)
                .singular_values
                .iter()
                .copied()
                .collect();
            theirs.sort_by(|x, y| y.total_cmp(x));
            for (o, t) in ours.singular_values.iter().zip(&theirs) {
                assert!((o - t).abs() < 1e-12, "{o} vs {t}");
            }
            let rebuilt =
                ours.u * SMatrix::from_diagonal(&ours.singular_values) * ours.v.transpose();
            assert!((rebuilt - a).amax() < 1e-12);
        }
    }

    #[test]
    fn rank_deficiency_shows_as_a_zero_singular_value() {
        let mut a: Matrix3<f64> = TestRng::new(7).matrix();
        let c = a.column(0) * 2.0 - a.column(1);
        a.set_column(2, &c);
        let c = conditioning(&a);
        assert!(c.sigma_min < 1e-14, "{c:?}");
        assert!(c.condition_number() > 1e14);
        let wide = conditioning(&a.fixed_rows::<2>(0).into_owned());
        assert!(wide.sigma_min > 0.0 && wide.sigma_max >= wide.sigma_min);
    }

    #[test]
    fn non_finite_input_stops_within_the_sweep_bound() {
        let mut a: Matrix3<f64> = TestRng::new(3).matrix();
        a[(1, 1)] = f64::NAN;
        let s = Svd::new(a);
        assert!(s.singular_values.iter().any(|v| !v.is_finite()) || !s.converged);
    }

    #[test]
    fn the_gate_pays_for_an_svd_only_under_its_margin() {
        let a = Matrix3::<f64>::from_diagonal(&nalgebra::Vector3::new(3.0, 2.0, 1e-3));
        assert_eq!(gated_sigma_min(1.0, &a, 1e-8), None);
        let sigma = gated_sigma_min(1e-5, &a, 1e-8).unwrap_or(f64::NAN);
        assert!((sigma - 1e-3).abs() < 1e-15, "{sigma}");
        // At the margin, either side of it.
        let margin: f64 = svd_margin();
        assert_eq!(margin, 8192.0);
        assert!(gated_sigma_min(0.99 * margin * 1e-8, &a, 1e-8).is_some());
        assert!(gated_sigma_min(1.01 * margin * 1e-8, &a, 1e-8).is_none());
        assert!(gated_sigma_min(f64::NAN, &a, 1e-8).is_none());
    }

    #[test]
    fn in_f32_a_regular_matrix_takes_no_svd_with_the_default_threshold() {
        let margin: f32 = svd_margin();
        assert!((margin - 53.8).abs() < 0.1, "{margin}");
        let threshold = f32::EPSILON.sqrt();
        let a = Matrix3::<f32>::from_diagonal(&nalgebra::Vector3::new(3.0, 2.0, 0.05));
        // A closure matrix whose smallest |R_kk| is 0.05 is clearly regular.
        assert_eq!(gated_sigma_min(0.05, &a, threshold), None);
        assert!(gated_sigma_min(0.01, &a, threshold).is_some());
    }
}
