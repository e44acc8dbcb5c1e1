//! A Householder QR of a closure matrix `B_p` that follows its block
//! structure (docs/math.md, "The closure"): row block `j − 1` closes leg 1
//! on leg `j`, so leg `j > 1`'s passive columns are zero outside their own
//! `K` rows, and only leg 1's columns are dense.
//!
//! Each leg `j > 1` is factored within its row block, `Q_jᵀ B_j = [R_j; 0]`,
//! and the same reflectors are applied to leg 1's columns in those rows.
//! The rows of every block below its leg's pivots then hold a reduced system
//! in leg 1's passive joints alone (a Schur complement, `p_1` unknowns),
//! which is factored last. Together this is an exact QR of `B_p` with its
//! rows and columns reordered, so everything the dense factorisation gives
//! still holds: `min |R_kk|` bounds `σ_min(B_p)` from above, the sign of
//! `det B_p` follows from the reflectors, the diagonal and the reordering,
//! and tall systems get their least-squares solution.
//!
//! For the Stewart platform (`B_p` 30 × 30) that is five 6 × 5 blocks and a
//! 5 × 5 reduced system instead of a dense 30 × 30 factorisation.

use core::marker::PhantomData;

use nalgebra::{RealField, SMatrix, SVector};

use super::block_plan::{Plan, plan};
use super::householder::{Gathered, Plain, Reflector, Tail};

/// The column blocks of a closure matrix: how many columns each block has,
/// in order. Block 0's columns are dense; block `b > 0`'s are zero outside
/// row block `b − 1`. A compile-time constant of each structure, so that
/// the factorisation and the solves are specialised to it (the loops over
/// blocks have constant bounds, and unroll). Every mechanism implements it
/// with its legs' passive joints.
pub trait BlockColumns {
    /// Columns of each block, in order.
    const COLUMNS: &'static [usize];
}

/// The block-structured QR of an `R × C` closure matrix `B_p` whose row
/// blocks have `K` rows and whose column blocks are `S`'s.
#[derive(Debug)]
pub struct BlockQr<T, S, const K: usize, const R: usize, const C: usize> {
    /// `R` (off its diagonal) and the Householder vectors, in `B_p`'s places.
    qr: SMatrix<T, R, C>,
    /// The diagonal of `R`, per column.
    diag: SVector<T, C>,
    /// The `β` of each column's reflector (zero: no reflector).
    beta: SVector<T, C>,
    structure: PhantomData<S>,
}

impl<T: Copy, S, const K: usize, const R: usize, const C: usize> Clone for BlockQr<T, S, K, R, C> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Copy, S, const K: usize, const R: usize, const C: usize> Copy for BlockQr<T, S, K, R, C> {}

/// Rows `K b..K b + K` of column `c` of a column-major `R`-row matrix.
#[inline]
fn block<T, const K: usize, const R: usize>(data: &[T], c: usize, b: usize) -> Option<&[T; K]> {
    let at = c * R + b * K;
    data.get(at..at + K)?.try_into().ok()
}

/// The same, to write.
#[inline]
fn block_mut<T, const K: usize, const R: usize>(
    data: &mut [T],
    c: usize,
    b: usize,
) -> Option<&mut [T; K]> {
    let at = c * R + b * K;
    data.get_mut(at..at + K)?.try_into().ok()
}

impl<T: RealField + Copy, S: BlockColumns, const K: usize, const R: usize, const C: usize>
    BlockQr<T, S, K, R, C>
{
    const PLAN: Plan<R, C> = plan::<K, R, C>(S::COLUMNS);

    /// Factors `b_p`, whose columns are `S::COLUMNS[j]` passive joints per
    /// leg and whose row block `j − 1` closes leg 1 on leg `j`. Never
    /// fails: a rank-deficient `B_p` (including a leg with more passive
    /// joints than its block has rows) shows as a zero or small diagonal
    /// entry.
    pub fn new(b_p: &SMatrix<T, R, C>) -> Self {
        let mut f = Self::zeroed();
        f.refactor(b_p);
        f
    }

    /// The factorisation of a zero `B_p` of this structure, to
    /// [`refactor`](BlockQr::refactor) in place.
    pub fn zeroed() -> Self {
        BlockQr {
            qr: SMatrix::zeros(),
            diag: SVector::zeros(),
            beta: SVector::zeros(),
            structure: PhantomData,
        }
    }

    /// Factors `b_p` in the place of the previous factorisation (the same
    /// structure): what a Newton iteration does at every step.
    pub fn refactor(&mut self, b_p: &SMatrix<T, R, C>) {
        self.qr.copy_from(b_p);
        self.diag.fill(T::zero());
        self.beta.fill(T::zero());
        self.factor();
    }

    /// Factors `self.qr` in place.
    fn factor(&mut self) {
        let first = self.first();
        let data = self.qr.as_mut_slice();
        let (diag, beta) = (&mut self.diag, &mut self.beta);
        let mut start = first;
        for (b, &count) in S::COLUMNS.iter().skip(1).enumerate() {
            for k in 0..count {
                let c = start + k;
                let Some(column) = block_mut::<T, K, R>(data, c, b) else {
                    continue;
                };
                // The block's entries from the pivot k on; those above it
                // hold R and stay.
                let mut v = [T::zero(); K];
                for (i, (vi, xi)) in v.iter_mut().zip(column.iter()).enumerate() {
                    if i >= k {
                        *vi = *xi;
                    }
                }
                let rows = Plain { head: k };
                let Some(h) = Reflector::form(&rows, &mut v) else {
                    continue;
                };
                for (i, (x, vi)) in column.iter_mut().zip(&v).enumerate() {
                    if i >= k {
                        *x = *vi;
                    }
                }
                if let (Some(d), Some(bt)) = (diag.get_mut(c), beta.get_mut(c)) {
                    (*d, *bt) = (h.alpha, h.beta);
                }
                // The later columns of this leg, and leg 1's, in this block
                // (two loops, not one over a chained range, which costs more:
                // kinematics-runtime/benches/README.md).
                for other in c + 1..start + count {
                    if let Some(x) = block_mut::<T, K, R>(data, other, b) {
                        Reflector::apply(h.beta, &rows, &v, x);
                    }
                }
                for other in 0..first {
                    if let Some(x) = block_mut::<T, K, R>(data, other, b) {
                        Reflector::apply(h.beta, &rows, &v, x);
                    }
                }
            }
            start += count;
        }
        // The reduced system in leg 1's columns, on the rows gathered above.
        let plan = &Self::PLAN;
        let rows = plan.reduced.get(..plan.n_reduced).unwrap_or(&[]);
        for k in 0..first {
            let Some(below) = rows.get(k..).filter(|b| !b.is_empty()) else {
                break;
            };
            let Some(column) = data.get_mut(k * R..(k + 1) * R) else {
                break;
            };
            let gathered = Gathered(below);
            let Some(h) = Reflector::form(&gathered, column) else {
                continue;
            };
            if let (Some(d), Some(bt)) = (diag.get_mut(k), beta.get_mut(k)) {
                (*d, *bt) = (h.alpha, h.beta);
            }
            if let Some((head, tail)) = data.split_at_mut_checked((k + 1) * R)
                && let Some(v) = head.get(k * R..)
            {
                for x in tail.chunks_exact_mut(R).take(first.saturating_sub(k + 1)) {
                    Reflector::apply(h.beta, &gathered, v, x);
                }
            }
        }
    }

    /// Leg 1's passive joints: the reduced system's unknowns.
    fn first(&self) -> usize {
        S::COLUMNS.first().copied().unwrap_or(C).min(C)
    }

    /// The smallest `|R_kk|`: zero when `B_p` is rank deficient, and an
    /// upper bound on its smallest singular value.
    pub fn min_abs_diagonal(&self) -> T {
        super::min_abs(self.diag.iter())
    }

    /// Whether `B_p` has lost rank to rounding: its smallest `|R_kk|`
    /// within `max(R, C) ε` of its largest.
    pub fn rank_lost(&self) -> bool {
        super::rank_lost(self.diag.iter(), R, C)
    }

    /// The sign of `det B_p` (square `B_p`): `+1`, `−1`, or `0` when a
    /// diagonal entry of `R` is zero. Each reflector has determinant `−1`,
    /// `R` contributes its diagonal's signs, and the reordering its parity.
    pub fn determinant_sign(&self) -> i8 {
        if R != C {
            return 0;
        }
        // Column c's diagonal sits in row pivot[c]: that permutation's parity.
        let (mut zero, mut odd) = (false, Self::PLAN.odd);
        for (d, b) in self.diag.iter().zip(self.beta.iter()) {
            zero |= *d == T::zero();
            odd ^= (*b != T::zero()) ^ (*d < T::zero());
        }
        match (zero, odd) {
            (true, _) => 0,
            (false, true) => -1,
            (false, false) => 1,
        }
    }

    /// The least-squares solution `X` of `B_p X = B` (the exact one for a
    /// square, invertible `B_p`).
    pub fn solve<const N: usize>(&self, b: &SMatrix<T, R, N>) -> SMatrix<T, C, N> {
        let mut y = *b;
        let mut x = SMatrix::<T, C, N>::zeros();
        let qr = self.qr.as_slice();
        let first = self.first();
        let plan = &Self::PLAN;
        let rows = plan.reduced.get(..plan.n_reduced).unwrap_or(&[]);
        // Qᵀ, each reflector on every right-hand side: each leg's in its
        // block, then the reduced system's.
        let mut start = first;
        for (b, &count) in S::COLUMNS.iter().skip(1).enumerate() {
            for k in 0..count.min(K) {
                let c = start + k;
                let (Some(&beta), Some(v)) = (self.beta.get(c), block::<T, K, R>(qr, c, b)) else {
                    continue;
                };
                if beta == T::zero() {
                    continue;
                }
                // v is zero above its pivot k; what is stored there is R.
                let rows = Tail { head: k };
                for column in y.as_mut_slice().chunks_exact_mut(R) {
                    if let Some(yb) = block_mut::<T, K, R>(column, 0, b) {
                        Reflector::apply(beta, &rows, v, yb);
                    }
                }
            }
            start += count;
        }
        for k in 0..first.min(rows.len()) {
            let (Some(&beta), Some(v), Some(below)) =
                (self.beta.get(k), qr.get(k * R..(k + 1) * R), rows.get(k..))
            else {
                continue;
            };
            if beta != T::zero() {
                for column in y.as_mut_slice().chunks_exact_mut(R) {
                    Reflector::apply(beta, &Gathered(below), v, column);
                }
            }
        }
        for (y, x) in y
            .as_mut_slice()
            .chunks_exact(R)
            .zip(x.as_mut_slice().chunks_exact_mut(C))
        {
            // Fixed-size columns: their bounds are known where they are indexed.
            if let (Ok(y), Ok(x)) = (<&[T; R]>::try_from(y), <&mut [T; C]>::try_from(x)) {
                self.back_substitute(y, x);
            }
        }
        x
    }

    /// `x = R⁻¹ y` for one right-hand side `y = Qᵀ b`.
    fn back_substitute(&self, y: &[T; R], x: &mut [T; C]) {
        let qr = self.qr.as_slice();
        let first = self.first();
        // Back-substitution, last eliminated first: leg 1's joints on the
        // reduced system's rows...
        for k in (0..first).rev() {
            let pivot = Self::PLAN.pivot.get(k).copied().unwrap_or(R);
            let mut s = y.get(pivot).copied().unwrap_or_else(T::zero);
            for l in k + 1..first {
                if let (Some(&a), Some(&xl)) = (qr.get(l * R + pivot), x.get(l)) {
                    s -= a * xl;
                }
            }
            if let Some(xk) = x.get_mut(k) {
                *xk = s / self.diag.get(k).copied().unwrap_or_else(T::zero);
            }
        }
        // ...then each other leg's in its block, given leg 1's.
        let (x0, rest) = x.split_at_mut(first.min(C));
        let mut start = 0;
        for (b, &count) in S::COLUMNS.iter().skip(1).enumerate() {
            let Some(yb) = block::<T, K, R>(y, 0, b) else {
                break;
            };
            let mut t = *yb;
            for (m, &xm) in x0.iter().enumerate() {
                if let Some(a) = block::<T, K, R>(qr, m, b) {
                    for (ti, ai) in t.iter_mut().zip(a) {
                        *ti -= *ai * xm;
                    }
                }
            }
            let Some(xs) = rest.get_mut(start..start + count.min(K)) else {
                break;
            };
            for k in (0..xs.len()).rev() {
                let mut s = t[k.min(K - 1)];
                for l in k + 1..xs.len() {
                    if let (Some(a), Some(&xl)) =
                        (block::<T, K, R>(qr, first + start + l, b), xs.get(l))
                    {
                        s -= a[k.min(K - 1)] * xl;
                    }
                }
                let d = self
                    .diag
                    .get(first + start + k)
                    .copied()
                    .unwrap_or_else(T::zero);
                if let Some(xk) = xs.get_mut(k) {
                    *xk = s / d;
                }
            }
            // Columns past the block's rows have no pivot: undetermined, NaN
            // (what a zero pivot gives anywhere else).
            for xc in rest
                .iter_mut()
                .skip(start + K)
                .take(count.saturating_sub(K))
            {
                *xc = nalgebra::convert::<f64, T>(f64::NAN);
            }
            start += count;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{Qr, TestRng as Rng, conditioning};

    /// A closure-structured matrix: leg 1's columns dense, leg j's only in
    /// row block j − 1.
    fn structured<const R: usize, const C: usize>(
        rng: &mut Rng,
        k: usize,
        counts: &[usize],
    ) -> SMatrix<f64, R, C> {
        let mut m = SMatrix::<f64, R, C>::zeros();
        let mut start = counts[0];
        for r in 0..R {
            for c in 0..counts[0] {
                m[(r, c)] = rng.uniform(-1.0, 1.0);
            }
        }
        for (block, &count) in counts.iter().skip(1).enumerate() {
            for r in block * k..(block + 1) * k {
                for c in start..start + count {
                    m[(r, c)] = rng.uniform(-1.0, 1.0);
                }
            }
            start += count;
        }
        m
    }

    macro_rules! structure {
        ($name:ident = $counts:expr) => {
            struct $name;
            impl BlockColumns for $name {
                const COLUMNS: &'static [usize] = &$counts;
            }
        };
    }

    fn check<S: BlockColumns, const K: usize, const R: usize, const C: usize>(seeds: u64) {
        let mut rng = Rng::new(seeds);
        for _ in 0..200 {
            let a = structured::<R, C>(&mut rng, K, S::COLUMNS);
            let b = SMatrix::<f64, R, 3>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let block = BlockQr::<f64, S, K, R, C>::new(&a);
            let dense = Qr::new(a);
            let x = block.solve(&b);
            let expected = dense.solve(&b);
            let scale = expected.amax().max(1.0);
            assert!((x - expected).amax() < 1e-9 * scale, "{x} vs {expected}");
            let sigma = conditioning(&a).sigma_min;
            assert!(block.min_abs_diagonal() >= sigma * (1.0 - 1e-12));
            if R == C {
                // The dense sign is tested against the determinant itself.
                assert_ne!(block.determinant_sign(), 0);
                assert_eq!(block.determinant_sign(), dense.determinant_sign());
            }
        }
    }

    #[test]
    fn agrees_with_the_dense_factorisation() {
        // 3-RPR: three legs of two passive joints, blocks of three rows.
        structure!(ThreeRpr = [2, 2, 2]);
        check::<ThreeRpr, 3, 6, 6>(1);
        // Stewart: six legs of five passive joints, blocks of six rows.
        structure!(Stewart = [5, 5, 5, 5, 5, 5]);
        check::<Stewart, 6, 30, 30>(2);
        // Uneven legs, and a leg with no passive joint.
        structure!(Uneven = [3, 1, 2]);
        check::<Uneven, 3, 6, 6>(3);
        structure!(NoPassive = [3, 3, 0]);
        check::<NoPassive, 3, 6, 6>(4);
        // Five-bar: two legs of one passive joint, blocks of two rows.
        structure!(FiveBar = [1, 1]);
        check::<FiveBar, 2, 2, 2>(5);
        // One leg: the dense factorisation itself.
        structure!(OneLeg = [4]);
        check::<OneLeg, 4, 4, 4>(6);
        // Tall (more closure equations than passive joints): least squares.
        structure!(Tall = [3, 2, 1, 1]);
        check::<Tall, 3, 9, 7>(7);
    }

    #[test]
    fn a_leg_with_more_passive_joints_than_rows_is_singular() {
        let mut rng = Rng::new(9);
        structure!(Crowded = [1, 4, 1]);
        let a = structured::<6, 6>(&mut rng, 3, Crowded::COLUMNS);
        let qr = BlockQr::<f64, Crowded, 3, 6, 6>::new(&a);
        assert_eq!(qr.min_abs_diagonal(), 0.0);
        assert_eq!(qr.determinant_sign(), 0);
        let x = qr.solve(&SMatrix::<f64, 6, 1>::from_element(1.0));
        assert!(x.iter().any(|v| !v.is_finite()));
    }
}
