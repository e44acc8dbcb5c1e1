//! The closure of a loop of legs (SPEC §2): residual `r`, velocity-closure
//! matrix `B` and its rate `Ḃ`, assembled from each leg's pose and Jacobian.
//!
//! A leg's Jacobian is placed in the columns of its joints in `q_c` (`J_j S_j`
//! without any multiplication by selection matrices). Rows block `j − 1`
//! closes leg 1 on leg `j`: `F_1 ⊖ F_j` on the mechanism's task rows.

use nalgebra::{RealField, SMatrix, SVector};

use crate::leg::{Leg, PoseOf};
use crate::pose::TaskPose;

/// One leg evaluated at `q_c`, its Jacobian widened to all `NC` joints.
#[derive(Clone, Copy, Debug)]
pub struct LegEval<T, P, const M: usize, const NC: usize> {
    /// The leg's pose.
    pub pose: P,
    /// `J_j S_j`: the leg Jacobian in the columns of its joints.
    pub w: SMatrix<T, M, NC>,
    /// `J̇_j S_j` (zero when no rates were given).
    pub w_dot: SMatrix<T, M, NC>,
}

/// Evaluates leg `L`, whose joints are `q_c[offset..offset + N]`.
pub fn leg_eval<L, T, const M: usize, const N: usize, const NC: usize>(
    q_c: &SVector<T, NC>,
    q_c_dot: Option<&SVector<T, NC>>,
    offset: usize,
    params: &L::Params<T>,
) -> LegEval<T, PoseOf<L, T, M, N>, M, NC>
where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let q = slice::<T, N, NC>(q_c, offset);
    let mut w = SMatrix::<T, M, NC>::zeros();
    let mut w_dot = SMatrix::<T, M, NC>::zeros();
    let pose = match q_c_dot {
        Some(rates) => {
            let k = L::kinematics(&q, &slice::<T, N, NC>(rates, offset), params);
            place(&mut w, &k.jacobian, offset);
            place(&mut w_dot, &k.jacobian_dot, offset);
            k.pose
        }
        None => {
            let (pose, jacobian) = L::pose_and_jacobian(&q, params);
            place(&mut w, &jacobian, offset);
            pose
        }
    };
    LegEval { pose, w, w_dot }
}

/// Writes `m` into the columns `offset..offset + N` of `wide`. Column-major
/// slices and zipped iterators: nothing past the edge is written, and there
/// is no panicking path.
fn place<T: RealField + Copy, const M: usize, const N: usize, const NC: usize>(
    wide: &mut SMatrix<T, M, NC>,
    m: &SMatrix<T, M, N>,
    offset: usize,
) {
    let columns = wide.as_mut_slice().chunks_exact_mut(M).skip(offset);
    for (dst, src) in columns.zip(m.as_slice().chunks_exact(M)) {
        for (d, s) in dst.iter_mut().zip(src) {
            *d = *s;
        }
    }
}

/// `v[offset..offset + N]` as a fixed-size vector (zeros past the end).
pub(crate) fn slice<T: RealField + Copy, const N: usize, const NC: usize>(
    v: &SVector<T, NC>,
    offset: usize,
) -> SVector<T, N> {
    if offset + N <= NC {
        SVector::from_fn(|i, _| v[offset + i])
    } else {
        SVector::zeros()
    }
}

/// Copies row `from` of `src` into row `to` of `dst`, minus row `from` of
/// `minus` when given; rows out of range are skipped.
fn copy_row<T: RealField + Copy, const A: usize, const B: usize, const C: usize>(
    dst: &mut SMatrix<T, A, C>,
    to: usize,
    src: &SMatrix<T, B, C>,
    minus: Option<&SMatrix<T, B, C>>,
    from: usize,
) {
    for col in 0..C {
        let value = src.get((from, col)).copied().unwrap_or_else(T::zero)
            - minus
                .and_then(|m| m.get((from, col)))
                .copied()
                .unwrap_or_else(T::zero);
        if let Some(d) = dst.get_mut((to, col)) {
            *d = value;
        }
    }
}

/// The assembled closure of a mechanism at `q_c`.
#[derive(Clone, Copy, Debug)]
pub struct Closure<T, P, const K: usize, const NC: usize, const R: usize> {
    /// The platform pose, `F_1(q_1)`.
    pub pose: P,
    /// `r(q_c) = [F_1 ⊖ F_2; …; F_1 ⊖ F_n]` on the task rows.
    pub residual: SVector<T, R>,
    /// `B = ∂r/∂q_c` at closure.
    pub b: SMatrix<T, R, NC>,
    /// `Ḃ`, from the legs' `J̇` (zero when no rates were given).
    pub b_dot: SMatrix<T, R, NC>,
    /// `J_1 S_1` on the task rows: `ẋ = w q̇_c`.
    pub w: SMatrix<T, K, NC>,
    /// `J̇_1 S_1` on the task rows.
    pub w_dot: SMatrix<T, K, NC>,
}

/// Assembles the closure from the evaluated legs; `task` picks the rows of
/// the legs' `M` rows that the mechanism closes on. Without rates, `Ḃ` and
/// `Ẇ` stay zero and are not computed.
pub fn assemble<
    T,
    P,
    const M: usize,
    const K: usize,
    const NC: usize,
    const R: usize,
    const NL: usize,
>(
    legs: &[LegEval<T, P, M, NC>; NL],
    task: &[usize; K],
    with_rates: bool,
) -> Closure<T, P, K, NC, R>
where
    T: RealField + Copy,
    P: TaskPose<T, M>,
{
    let mut c = Closure {
        pose: legs[0].pose,
        residual: SVector::<T, R>::zeros(),
        b: SMatrix::<T, R, NC>::zeros(),
        b_dot: SMatrix::<T, R, NC>::zeros(),
        w: SMatrix::<T, K, NC>::zeros(),
        w_dot: SMatrix::<T, K, NC>::zeros(),
    };
    let first = &legs[0];
    for (i, &row) in task.iter().enumerate() {
        copy_row(&mut c.w, i, &first.w, None, row);
        if with_rates {
            copy_row(&mut c.w_dot, i, &first.w_dot, None, row);
        }
    }
    for (j, leg) in legs.iter().enumerate().skip(1) {
        let e = first.pose.error(&leg.pose);
        for (i, &row) in task.iter().enumerate() {
            let r = (j - 1) * K + i;
            if let Some(slot) = c.residual.get_mut(r) {
                *slot = e.get(row).copied().unwrap_or_else(T::zero);
            }
            copy_row(&mut c.b, r, &first.w, Some(&leg.w), row);
            if with_rates {
                copy_row(&mut c.b_dot, r, &first.w_dot, Some(&leg.w_dot), row);
            }
        }
    }
    c
}

/// The columns `idx` of `m`: `m S_idxᵀ` as an index map.
pub(crate) fn columns<T: RealField + Copy, const R: usize, const C: usize, const K: usize>(
    m: &SMatrix<T, R, C>,
    idx: &[usize; K],
) -> SMatrix<T, R, K> {
    SMatrix::from_fn(|r, k| {
        let c = idx[k];
        if r < R && c < C { m[(r, c)] } else { T::zero() }
    })
}

/// The entries `idx` of `v`: `S_idx v`.
pub(crate) fn select<T: RealField + Copy, const C: usize, const K: usize>(
    v: &SVector<T, C>,
    idx: &[usize; K],
) -> SVector<T, K> {
    SVector::from_fn(|k, _| {
        let i = idx[k];
        if i < C { v[i] } else { T::zero() }
    })
}
