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
            w.fixed_view_mut::<M, N>(0, offset).copy_from(&k.jacobian);
            w_dot
                .fixed_view_mut::<M, N>(0, offset)
                .copy_from(&k.jacobian_dot);
            k.pose
        }
        None => {
            w.fixed_view_mut::<M, N>(0, offset)
                .copy_from(&L::jacobian(&q, params));
            L::pose(&q, params)
        }
    };
    LegEval { pose, w, w_dot }
}

/// `v[offset..offset + N]` as a fixed-size vector.
pub(crate) fn slice<T: RealField + Copy, const N: usize, const NC: usize>(
    v: &SVector<T, NC>,
    offset: usize,
) -> SVector<T, N> {
    v.fixed_rows::<N>(offset).into_owned()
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
        c.w.set_row(i, &first.w.row(row));
        if with_rates {
            c.w_dot.set_row(i, &first.w_dot.row(row));
        }
    }
    for (j, leg) in legs.iter().enumerate().skip(1) {
        let e = first.pose.error(&leg.pose);
        for (i, &row) in task.iter().enumerate() {
            let r = (j - 1) * K + i;
            c.residual[r] = e[row];
            c.b.set_row(r, &(first.w.row(row) - leg.w.row(row)));
            if with_rates {
                c.b_dot
                    .set_row(r, &(first.w_dot.row(row) - leg.w_dot.row(row)));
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
    SMatrix::from_fn(|r, k| m[(r, idx[k])])
}

/// The entries `idx` of `v`: `S_idx v`.
pub(crate) fn select<T: RealField + Copy, const C: usize, const K: usize>(
    v: &SVector<T, C>,
    idx: &[usize; K],
) -> SVector<T, K> {
    SVector::from_fn(|k, _| v[idx[k]])
}
