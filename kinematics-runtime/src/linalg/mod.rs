//! Dense linear algebra on fixed-size matrices of any const size, written
//! for generic `const` sizes (which nalgebra's decompositions, bounded
//! through typenum, cannot be in generic code), allocation-free and bounded:
//!
//! - `householder`: the one Householder reflector every QR here is made of;
//! - [`Qr`]: a dense Householder QR, for (least-squares) solves;
//! - [`BlockQr`]: the QR of a closure matrix, following its leg blocks;
//! - [`Svd`]: a one-sided Jacobi SVD, for singular values and the
//!   singularity gate ([`gated_sigma_min`]).
//!
//! Nothing here knows of legs or mechanisms: a closure matrix's structure
//! comes in as [`BlockColumns`].

mod block_plan;
mod block_qr;
mod householder;
mod qr;
mod svd;

pub use block_qr::{BlockColumns, BlockQr};
pub use qr::Qr;
pub use svd::{Conditioning, SVD_MARGIN, Svd, conditioning, gated_sigma_min};

use nalgebra::RealField;

/// The smallest `|d|` of a factorisation's diagonal (`T::max_value()` when
/// it is empty): zero when the factored matrix is rank deficient, and an
/// upper bound on its smallest singular value.
fn min_abs<'a, T: RealField + Copy>(diagonal: impl IntoIterator<Item = &'a T>) -> T {
    diagonal
        .into_iter()
        .fold(T::max_value().unwrap_or(T::one()), |m, d| m.min(d.abs()))
}

/// A seeded pseudo-random generator for the unit tests of this module.
#[cfg(test)]
pub(crate) struct TestRng(pub(crate) u64);

#[cfg(test)]
impl TestRng {
    /// Uniform in `[−1, 1)`.
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// A matrix of such entries, column by column.
    pub(crate) fn matrix<const R: usize, const C: usize>(
        &mut self,
    ) -> nalgebra::SMatrix<f64, R, C> {
        nalgebra::SMatrix::from_fn(|_, _| self.next())
    }
}
