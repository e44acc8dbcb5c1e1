//! A dense Householder QR.

use nalgebra::{RealField, SMatrix, SVector};

use super::householder::{Dense, Reflector};

/// A Householder QR factorisation of an `R × C` matrix, `R ≥ C`.
///
/// Factor once, then solve for as many right-hand sides as needed.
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
            let Some(h) = Reflector::form(&Dense, v) else {
                continue;
            };
            for column in tail.chunks_exact_mut(R) {
                Reflector::apply(h.beta, &Dense, v, &mut column[k..]);
            }
            diag[k] = h.alpha;
            beta[k] = h.beta;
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
        super::min_abs(self.diag.iter())
    }

    /// Whether the matrix has lost rank to rounding: its smallest `|R_kk|`
    /// within `max(R, C) ε` of its largest.
    pub fn rank_lost(&self) -> bool {
        super::rank_lost(self.diag.iter(), R, C)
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
                Reflector::apply(self.beta[k], &Dense, v, &mut column[k..]);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::TestRng;
    use nalgebra::{Matrix3, Matrix4x3, SMatrix};

    #[test]
    fn qr_solves_square_and_least_squares_systems() {
        for seed in 0..50 {
            let mut rng = TestRng::new(seed);
            let a: Matrix3<f64> = rng.matrix();
            let x: SMatrix<f64, 3, 2> = rng.matrix();
            let solved = Qr::new(a).solve(&(a * x));
            assert!(
                (solved - x).amax() < 1e-9 * a.try_inverse().map_or(1.0, |i| i.amax().max(1.0))
            );

            // Tall: the least-squares solution satisfies the normal equations.
            let tall: Matrix4x3<f64> = rng.matrix();
            let b: SMatrix<f64, 4, 1> = rng.matrix();
            let ls = Qr::new(tall).solve(&b);
            let normal = tall.transpose() * (tall * ls - b);
            assert!(normal.amax() < 1e-10, "{normal}");
        }
    }

    #[test]
    fn determinant_sign_matches_the_determinant() {
        let mut rng = TestRng::new(11);
        for _ in 0..200 {
            let a: SMatrix<f64, 5, 5> = rng.matrix();
            let expected = if a.determinant() > 0.0 { 1 } else { -1 };
            assert_eq!(Qr::new(a).determinant_sign(), expected);
        }
        let mut singular = SMatrix::<f64, 3, 3>::identity();
        singular.set_column(2, &nalgebra::Vector3::zeros());
        assert_eq!(Qr::new(singular).determinant_sign(), 0);
    }
}
