//! The closure of a loop of legs (docs/math.md, "The closure"): residual
//! `r`, velocity-closure matrix `B` and its rate `Ḃ`, assembled from each
//! leg's pose and Jacobian.
//!
//! `B` is kept split by the selection maps, `B_a = B S_aᵀ` and
//! `B_p = B S_pᵀ`, because that is how every solve uses it: each leg's
//! Jacobian column goes straight into the active or the passive block, and
//! no `R × n_c` matrix (mostly zeros) is built, copied or sliced. Row block
//! `j − 1` closes leg 1 on leg `j` (`F_1 ⊖ F_j` on the task rows), so a leg
//! `j > 1` only has entries in its own row block: the structure
//! [`BlockQr`](crate::linalg::BlockQr) factors.

use nalgebra::{RealField, SMatrix, SVector};

use super::Mechanism;
use super::layout::{Layout, LegSlot};
use crate::leg::{JointTrig, Leg, PoseOf, slice, slice_trig, task_rows};
use crate::pose::TaskPose;

/// The assembled closure of a mechanism at `q_c`.
#[derive(Clone, Copy, Debug)]
pub struct Closure<T, P, const K: usize, const NA: usize, const NP: usize, const R: usize> {
    /// The platform pose, `F_1(q_1)`.
    pub pose: P,
    /// `r(q_c) = [F_1 ⊖ F_2; …; F_1 ⊖ F_n]` on the task rows.
    pub residual: SVector<T, R>,
    /// `B_a = ∂r/∂q_a` at closure.
    pub b_a: SMatrix<T, R, NA>,
    /// `B_p = ∂r/∂q_p` at closure.
    pub b_p: SMatrix<T, R, NP>,
    /// `W_a`: leg 1's Jacobian on the task rows, active columns (`ẋ = W_a q̇_a + W_p q̇_p`).
    pub w_a: SMatrix<T, K, NA>,
    /// `W_p`: the same, passive columns.
    pub w_p: SMatrix<T, K, NP>,
}

/// The closure's rates on the motions that keep it closed: with
/// `Q = ∂q_c/∂q_a` (the identity on the active joints, `∂q_p/∂q_a` on the
/// passive ones) and the legs' `J̇` along `q̇_c`, the products `Ḃ Q` and
/// `Ẇ Q`. They are all that `J̇_c = Ẇ Q − W_p B_p⁻¹ Ḃ Q` needs (docs/math.md, "`J̇_c`"), and
/// each leg computes its share as `J̇_j Q_j` on its own joints' rows of `Q`,
/// so no `R × n_c` rate matrix is formed.
#[derive(Clone, Copy, Debug)]
pub struct ClosureRates<T, const K: usize, const NA: usize, const R: usize> {
    /// `Ḃ Q`, `R × n_a`.
    pub b_q: SMatrix<T, R, NA>,
    /// `Ẇ Q`, `K × n_a`.
    pub w_q: SMatrix<T, K, NA>,
}

/// Writes the task rows of leg `L`'s Jacobian `jac` (negated when `negate`)
/// into rows `first_row..first_row + K` of the active and passive blocks,
/// each joint into its column. Slices and zipped iterators, with no
/// panicking path; the slot and rows come from the layout `mechanism!`
/// writes, which keeps them in range (checked in debug builds).
#[inline]
#[allow(clippy::too_many_arguments)]
fn place<
    L,
    T,
    const M: usize,
    const N: usize,
    const K: usize,
    const RA: usize,
    const NA: usize,
    const NP: usize,
>(
    active: &mut SMatrix<T, RA, NA>,
    passive: &mut SMatrix<T, RA, NP>,
    jac: &SMatrix<T, M, N>,
    slot: LegSlot,
    task: &[usize; K],
    first_row: usize,
    negate: bool,
) where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    debug_assert!(
        first_row + K <= RA
            && slot.active + L::N_ACTIVE <= NA
            && slot.passive + N.saturating_sub(L::N_ACTIVE) <= NP,
        "leg `{}` at {slot:?}, rows {first_row}..{} of {RA}, of {NA} active and {NP} passive joints",
        L::NAME,
        first_row + K,
    );
    let (mut a, mut p) = (slot.active, slot.passive);
    let columns = jac.as_slice().chunks_exact(M);
    for (joint, src) in L::JOINTS.iter().zip(columns) {
        let (block, col) = if joint.active {
            a += 1;
            (active.as_mut_slice(), a - 1)
        } else {
            p += 1;
            (passive.as_mut_slice(), p - 1)
        };
        let Some(dst) = block
            .chunks_exact_mut(RA)
            .nth(col)
            .and_then(|c| c.get_mut(first_row..))
        else {
            continue;
        };
        for (d, &row) in dst.iter_mut().zip(task) {
            let v = src.get(row).copied().unwrap_or_else(T::zero);
            *d = if negate { -v } else { v };
        }
    }
}

impl<T: RealField + Copy, P, const K: usize, const NA: usize, const NP: usize, const R: usize>
    Closure<T, P, K, NA, NP, R>
{
    /// All zeros at `pose`: what [`closure_first`] and [`closure_leg`] fill.
    /// The blocks that the closure's structure leaves zero stay so, so a
    /// closure can be filled again in place at the next configuration.
    pub fn zeroed(pose: P) -> Self {
        Closure {
            pose,
            residual: SVector::zeros(),
            b_a: SMatrix::zeros(),
            b_p: SMatrix::zeros(),
            w_a: SMatrix::zeros(),
            w_p: SMatrix::zeros(),
        }
    }
}

/// Leg 1 at its joints `q`: the platform pose, `W` from its Jacobian, and
/// its columns of `B` in every row block.
#[inline]
pub fn closure_first<
    L,
    T,
    const M: usize,
    const N: usize,
    const K: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    c: &mut Closure<T, PoseOf<L, T, M, N>, K, NA, NP, R>,
    q: &SVector<T, N>,
    trig: &JointTrig<T, N>,
    slot: LegSlot,
    params: &L::Params<T>,
    task: &[usize; K],
) where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let (pose, jac) = L::pose_and_jacobian_with(q, trig, params);
    c.pose = pose;
    place::<L, T, M, N, K, K, NA, NP>(&mut c.w_a, &mut c.w_p, &jac, slot, task, 0, false);
    let mut first_row = 0;
    while first_row + K <= R {
        place::<L, T, M, N, K, R, NA, NP>(
            &mut c.b_a, &mut c.b_p, &jac, slot, task, first_row, false,
        );
        first_row += K;
    }
}

/// Adds leg `leg` (from 1; leg 0 started the closure) at its joints `q`:
/// its row block of `r` and its columns of `B`.
#[inline]
pub fn closure_leg<
    L,
    T,
    const M: usize,
    const N: usize,
    const K: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    c: &mut Closure<T, PoseOf<L, T, M, N>, K, NA, NP, R>,
    leg: usize,
    q: &SVector<T, N>,
    trig: &JointTrig<T, N>,
    slot: LegSlot,
    params: &L::Params<T>,
    task: &[usize; K],
) where
    L: Leg<M, N>,
    T: RealField + Copy,
    PoseOf<L, T, M, N>: TaskPose<T, M>,
{
    let (pose, jac) = L::pose_and_jacobian_with(q, trig, params);
    let first_row = leg.saturating_sub(1) * K;
    let e = c.pose.error(&pose);
    if let Some(block) = c.residual.as_mut_slice().get_mut(first_row..) {
        for (r, &row) in block.iter_mut().zip(task) {
            *r = e.get(row).copied().unwrap_or_else(T::zero);
        }
    }
    place::<L, T, M, N, K, R, NA, NP>(&mut c.b_a, &mut c.b_p, &jac, slot, task, first_row, true);
}

/// Leg `L`'s share of the closure's rates: the task rows of `J̇_j Q_j`,
/// where `q_c[offset..offset + N]` are its joints (`q̇_c` their rates) and
/// `Q_j` its rows of `dq_c = ∂q_c/∂q_a`.
#[inline]
pub fn leg_rates<
    L,
    T,
    const M: usize,
    const N: usize,
    const K: usize,
    const NC: usize,
    const NA: usize,
>(
    q_c: &SVector<T, NC>,
    trig: &JointTrig<T, NC>,
    q_c_dot: &SVector<T, NC>,
    dq_c: &SMatrix<T, NC, NA>,
    offset: usize,
    params: &L::Params<T>,
    task: &[usize; K],
) -> SMatrix<T, K, NA>
where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let jac_dot = L::jacobian_dot_with(
        &slice::<T, N, NC>(q_c, offset),
        &slice_trig::<T, N, NC>(trig, offset),
        &slice::<T, N, NC>(q_c_dot, offset),
        params,
    );
    debug_assert!(offset + N <= NC, "joints {offset}..{} of {NC}", offset + N);
    let q_j = if offset + N <= NC {
        SMatrix::<T, N, NA>::from_fn(|i, a| dq_c[(offset + i, a)])
    } else {
        SMatrix::zeros()
    };
    task_rows(&jac_dot, task) * q_j
}

/// Assembles [`ClosureRates`] from leg 1's share and the other legs'
/// (row block `j − 1` of `Ḃ Q` is leg 1's minus leg `j`'s).
#[inline]
pub fn assemble_rates<
    T: RealField + Copy,
    const K: usize,
    const NA: usize,
    const R: usize,
    const L: usize,
>(
    first: &SMatrix<T, K, NA>,
    others: &[SMatrix<T, K, NA>; L],
) -> ClosureRates<T, K, NA, R> {
    let mut b_q = SMatrix::<T, R, NA>::zeros();
    for (a, column) in b_q.as_mut_slice().chunks_exact_mut(R).enumerate() {
        for (block, leg) in column.chunks_exact_mut(K).zip(others) {
            for (i, slot) in block.iter_mut().enumerate() {
                let (Some(&f), Some(&o)) = (first.get((i, a)), leg.get((i, a))) else {
                    continue;
                };
                *slot = f - o;
            }
        }
    }
    ClosureRates { b_q, w_q: *first }
}

/// The sines and cosines of the legs' angles at `q_c`, which every leg
/// function evaluated at `q_c` shares.
#[inline]
pub(crate) fn trig<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_c: &SVector<T, NC>,
    params: &M::Params<T>,
) -> JointTrig<T, NC>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    JointTrig::of(&M::leg_angles(q_c, params), &M::REVOLUTE)
}

/// `q_c = S_aᵀ q_a + S_pᵀ q_p` (eq. 30).
pub(crate) fn compose<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_a: &SVector<T, NA>,
    q_p: &SVector<T, NP>,
) -> SVector<T, NC>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    let mut q_c = SVector::<T, NC>::zeros();
    for (&at, &v) in M::ACTIVE.iter().zip(q_a.iter()) {
        debug_assert!(at < NC, "active joint {at} of {NC}");
        if let Some(slot) = q_c.get_mut(at) {
            *slot = v;
        }
    }
    for (&at, &v) in M::PASSIVE.iter().zip(q_p.iter()) {
        debug_assert!(at < NC, "passive joint {at} of {NC}");
        if let Some(slot) = q_c.get_mut(at) {
            *slot = v;
        }
    }
    q_c
}

/// `∂q_c/∂q_a`: the identity rows at the active joints, `dqp_dqa` at the
/// passive ones (`Q = S_aᵀ + S_pᵀ ∂q_p/∂q_a`).
pub(crate) fn compose_columns<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    dqp_dqa: &SMatrix<T, NP, NA>,
) -> SMatrix<T, NC, NA>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    let mut q = SMatrix::<T, NC, NA>::zeros();
    for (a, column) in q.as_mut_slice().chunks_exact_mut(NC).enumerate() {
        if let Some(slot) = M::ACTIVE.get(a).and_then(|&at| column.get_mut(at)) {
            *slot = T::one();
        }
        let passive = dqp_dqa.as_slice().chunks_exact(NP).nth(a).unwrap_or(&[]);
        for (&at, &v) in M::PASSIVE.iter().zip(passive) {
            if let Some(slot) = column.get_mut(at) {
                *slot = v;
            }
        }
    }
    q
}
