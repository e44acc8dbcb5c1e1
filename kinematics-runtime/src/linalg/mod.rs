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
pub use svd::{Conditioning, Svd, conditioning, gated_sigma_min, svd_margin};

use nalgebra::RealField;

/// The smallest `|d|` of a factorisation's diagonal (`T::max_value()` when
/// it is empty): zero when the factored matrix is rank deficient, and an
/// upper bound on its smallest singular value.
fn min_abs<'a, T: RealField + Copy>(diagonal: impl IntoIterator<Item = &'a T>) -> T {
    diagonal
        .into_iter()
        .fold(T::max_value().unwrap_or(T::one()), |m, d| {
            crate::scalar::smaller(m, d.abs())
        })
}

/// Whether a factorisation's diagonal says its matrix has lost rank to
/// rounding: its smallest `|d|` within `max(R, C) ε` of its largest, the
/// usual cut of numerical rank. A solve with it is noise in the lost
/// direction.
fn rank_lost<'a, T: RealField + Copy>(
    diagonal: impl IntoIterator<Item = &'a T> + Clone,
    rows: usize,
    columns: usize,
) -> bool {
    let largest = diagonal
        .clone()
        .into_iter()
        .fold(T::zero(), |m, d| crate::scalar::larger(m, d.abs()));
    let cut = T::default_epsilon() * nalgebra::convert::<f64, T>(rows.max(columns) as f64);
    min_abs(diagonal) <= cut * largest
}

/// The project's seeded test generator, for the unit tests of this module.
#[cfg(test)]
#[path = "../../../tests/suite/common/rng.rs"]
#[allow(unreachable_pub, missing_docs)]
mod rng;
#[cfg(test)]
pub(crate) use rng::Rng as TestRng;
