//! The parts of a mechanism-wide vector that belong to one leg, and the
//! task rows of a leg's matrices.
//!
//! The offsets and rows come from the constants `mechanism!` lays out, so
//! they are always in range; a slip in that layout is caught by the
//! `debug_assert!`s here (free in a release build, which keeps its
//! no-panic paths: there an out-of-range entry reads as zero and a write
//! past the end is dropped).

use nalgebra::{RealField, SMatrix, SVector};

use super::trig::JointTrig;

/// `v[offset..offset + N]` as a fixed-size vector.
pub fn slice<T: RealField + Copy, const N: usize, const NC: usize>(
    v: &SVector<T, NC>,
    offset: usize,
) -> SVector<T, N> {
    debug_assert!(offset + N <= NC, "joints {offset}..{} of {NC}", offset + N);
    if offset + N <= NC {
        SVector::from_fn(|i, _| v[offset + i])
    } else {
        SVector::zeros()
    }
}

/// Writes `v` into `out[offset..offset + N]`.
pub fn put<T: RealField + Copy, const N: usize, const NC: usize>(
    out: &mut SVector<T, NC>,
    offset: usize,
    v: &SVector<T, N>,
) {
    debug_assert!(offset + N <= NC, "joints {offset}..{} of {NC}", offset + N);
    if let Some(dst) = out.as_mut_slice().get_mut(offset..) {
        for (d, s) in dst.iter_mut().zip(v.iter()) {
            *d = *s;
        }
    }
}

/// The entries of `trig` at `q_c[offset..offset + N]`.
pub fn slice_trig<T: RealField + Copy, const N: usize, const NC: usize>(
    trig: &JointTrig<T, NC>,
    offset: usize,
) -> JointTrig<T, N> {
    debug_assert!(offset + N <= NC, "joints {offset}..{} of {NC}", offset + N);
    if offset + N <= NC {
        JointTrig {
            sin: SVector::from_fn(|i, _| trig.sin[offset + i]),
            cos: SVector::from_fn(|i, _| trig.cos[offset + i]),
        }
    } else {
        JointTrig::zeroed()
    }
}

/// The entries `idx` of `v`: `S_idx v`.
pub(crate) fn select<T: RealField + Copy, const C: usize, const K: usize>(
    v: &SVector<T, C>,
    idx: &[usize; K],
) -> SVector<T, K> {
    debug_assert!(idx.iter().all(|&i| i < C), "{idx:?} of {C} entries");
    SVector::from_fn(|k, _| {
        let i = idx[k];
        if i < C { v[i] } else { T::zero() }
    })
}

/// The rows `task` of a leg's `M × N` matrix.
pub(crate) fn task_rows<T: RealField + Copy, const M: usize, const N: usize, const K: usize>(
    full: &SMatrix<T, M, N>,
    task: &[usize; K],
) -> SMatrix<T, K, N> {
    debug_assert!(task.iter().all(|&r| r < M), "rows {task:?} of {M}");
    SMatrix::from_fn(|i, k| {
        task.get(i)
            .and_then(|&r| full.get((r, k)))
            .copied()
            .unwrap_or_else(T::zero)
    })
}

/// The entries `task` of a task-space vector.
pub(crate) fn task_rows_vector<T: RealField + Copy, const M: usize, const K: usize>(
    full: &SVector<T, M>,
    task: &[usize; K],
) -> SVector<T, K> {
    debug_assert!(task.iter().all(|&r| r < M), "rows {task:?} of {M}");
    SVector::from_fn(|i, _| {
        task.get(i)
            .and_then(|&r| full.get(r))
            .copied()
            .unwrap_or_else(T::zero)
    })
}
