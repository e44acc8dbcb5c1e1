//! Dense linear algebra on fixed-size matrices of any const size: a
//! Householder QR for (least-squares) solves and a one-sided Jacobi SVD for
//! singular values. Both are allocation-free, bounded, and written for
//! generic `const` sizes, which nalgebra's decompositions (bounded through
//! typenum) cannot be in generic code.

use nalgebra::{RealField, SMatrix, SVector};

pub use crate::block_qr::{BlockQr, LegBlocks};

/// A Householder QR factorisation of an `R × C` matrix, `R ≥ C`.
///
/// Factor once, then solve for as many right-hand sides as needed: the
/// closed-loop Jacobian and its derivative share one factorisation of `B_p`.
#[derive(Clone, Copy, Debug)]
pub struct Qr<T, const R: usize, const C: usize> {
    /// `R` above the diagonal, Householder vectors below it.
    qr: SMatrix<T, R, C>,
    /// The diagonal of `R`.
    diag: SVector<T, C>,
    /// The `β` of each reflector.
    beta: SVector<T, C>,
}

impl<T: RealField + Copy, const R: usize, const C: usize> Qr<T, R, C> {
    /// Factors `a`. Never fails: rank deficiency shows as a small diagonal
    /// of `R` (see [`Qr::min_abs_diagonal`]), and solving then returns
    /// non-finite values only if a diagonal entry is exactly zero.
    pub fn new(mut a: SMatrix<T, R, C>) -> Self {
        let mut diag = SVector::<T, C>::zeros();
        let mut beta = SVector::<T, C>::zeros();
        // Column-major storage: every inner loop runs down one contiguous
        // column, with no index arithmetic or bounds check per entry.
        let data = a.as_mut_slice();
        for k in 0..C.min(R) {
            let (head, tail) = data.split_at_mut((k + 1) * R);
            let v = &mut head[k * R + k..];
            let norm = dot(v, v).sqrt();
            if norm == T::zero() {
                continue;
            }
            let alpha = if v[0] > T::zero() { -norm } else { norm };
            // v = x − α e_k, stored in place; β = 2 / vᵀv.
            v[0] -= alpha;
            let b = (T::one() + T::one()) / dot(v, v);
            for column in tail.chunks_exact_mut(R) {
                let x = &mut column[k..];
                let f = b * dot(v, x);
                axpy(-f, v, x);
            }
            diag[k] = alpha;
            beta[k] = b;
        }
        Qr { qr: a, diag, beta }
    }

    /// The sign of the determinant of a square factored matrix: `+1`, `−1`,
    /// or `0` when a diagonal entry of `R` is zero. Each Householder
    /// reflector has determinant `−1`; `R` contributes its diagonal's signs.
    pub fn determinant_sign(&self) -> i8 {
        let mut sign = 1i8;
        for k in 0..C.min(R) {
            // A zero column below the diagonal left R_kk = 0 and no reflector.
            if self.diag[k] == T::zero() {
                return 0;
            }
            if self.beta[k] != T::zero() {
                sign = -sign;
            }
            if self.diag[k] < T::zero() {
                sign = -sign;
            }
        }
        sign
    }

    /// The smallest `|R_kk|`: zero when the matrix is rank deficient, and a
    /// cheap upper bound on the smallest singular value.
    pub fn min_abs_diagonal(&self) -> T {
        self.diag
            .iter()
            .fold(T::max_value().unwrap_or(T::one()), |m, d| m.min(d.abs()))
    }

    /// The least-squares solution `X` of `A X = B` (the exact one for square,
    /// invertible `A`).
    pub fn solve<const K: usize>(&self, b: &SMatrix<T, R, K>) -> SMatrix<T, C, K> {
        let mut y = *b;
        let qr = self.qr.as_slice();
        // Apply Qᵀ, reflector by reflector, to every column of y.
        for k in 0..C.min(R) {
            if self.beta[k] == T::zero() {
                continue;
            }
            let v = &qr[k * R + k..(k + 1) * R];
            for column in y.as_mut_slice().chunks_exact_mut(R) {
                let x = &mut column[k..];
                let f = self.beta[k] * dot(v, x);
                axpy(-f, v, x);
            }
        }
        // Back-substitute with the upper triangle.
        let mut x = SMatrix::<T, C, K>::zeros();
        for col in 0..K {
            for k in (0..C.min(R)).rev() {
                let mut s = y[(k, col)];
                for j in k + 1..C {
                    s -= qr[j * R + k] * x[(j, col)];
                }
                x[(k, col)] = s / self.diag[k];
            }
        }
        x
    }
}

/// `Σ aᵢ bᵢ` over the shorter of the two, in four independent partial sums
/// so that the additions pipeline instead of waiting on each other.
fn dot<T: RealField + Copy>(a: &[T], b: &[T]) -> T {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [T::zero(); 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            acc[i] += x[i] * y[i];
        }
    }
    let tail = ra.iter().zip(rb).fold(T::zero(), |s, (x, y)| s + *x * *y);
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `y += f x`.
fn axpy<T: RealField + Copy>(f: T, x: &[T], y: &mut [T]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += f * *xi;
    }
}

/// Singular values and vectors of an `R × C` matrix, `R ≥ C`, by one-sided
/// Jacobi rotations: `A = U Σ Vᵀ` with `U` `R × C`.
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
                    if gamma.abs() <= eps * (alpha * beta).sqrt() || gamma == T::zero() {
                        continue;
                    }
                    rotated = true;
                    let zeta = (beta - alpha) / (two * gamma);
                    let sign = if zeta >= T::zero() {
                        T::one()
                    } else {
                        -T::one()
                    };
                    let t = sign / (zeta.abs() + (T::one() + zeta * zeta).sqrt());
                    let c = T::one() / (T::one() + t * t).sqrt();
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
            sigma[j] = n2.sqrt();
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Matrix4x3, SMatrix};

    fn pseudo_random<const R: usize, const C: usize>(seed: u64) -> SMatrix<f64, R, C> {
        let mut s = seed;
        SMatrix::from_fn(|_, _| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
    }

    #[test]
    fn qr_solves_square_and_least_squares_systems() {
        for seed in 0..50 {
            let a: Matrix3<f64> = pseudo_random(seed);
            let x: SMatrix<f64, 3, 2> = pseudo_random(seed + 100);
            let solved = Qr::new(a).solve(&(a * x));
            assert!(
                (solved - x).amax() < 1e-9 * a.try_inverse().map_or(1.0, |i| i.amax().max(1.0))
            );

            // Tall: the least-squares solution satisfies the normal equations.
            let tall: Matrix4x3<f64> = pseudo_random(seed + 200);
            let b: SMatrix<f64, 4, 1> = pseudo_random(seed + 300);
            let ls = Qr::new(tall).solve(&b);
            let normal = tall.transpose() * (tall * ls - b);
            assert!(normal.amax() < 1e-10, "{normal}");
        }
    }

    #[test]
    fn jacobi_svd_matches_nalgebra() {
        for seed in 0..50 {
            let a: SMatrix<f64, 6, 4> = pseudo_random(seed);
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
        let mut a: Matrix3<f64> = pseudo_random(7);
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
        let mut a: Matrix3<f64> = pseudo_random(3);
        a[(1, 1)] = f64::NAN;
        let s = Svd::new(a);
        assert!(s.singular_values.iter().any(|v| !v.is_finite()) || !s.converged);
    }
}

#[cfg(test)]
mod determinant_tests {
    use super::*;
    use nalgebra::SMatrix;

    #[test]
    fn determinant_sign_matches_the_determinant() {
        let mut s = 11u64;
        for _ in 0..200 {
            let a = SMatrix::<f64, 5, 5>::from_fn(|_, _| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
            });
            let expected = if a.determinant() > 0.0 { 1 } else { -1 };
            assert_eq!(Qr::new(a).determinant_sign(), expected);
        }
        let mut singular = SMatrix::<f64, 3, 3>::identity();
        singular.set_column(2, &nalgebra::Vector3::zeros());
        assert_eq!(Qr::new(singular).determinant_sign(), 0);
    }
}
