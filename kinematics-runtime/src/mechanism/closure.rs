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

use super::slot::LegSlot;
use crate::leg::{JointTrig, Leg, TaskSpace, slice, slice_trig, task_rows};
use crate::pose::TaskPose;

/// The assembled closure of a mechanism at `q_c`.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct Closure<T, P, const K: usize, const NA: usize, const NP: usize, const R: usize> {
    /// The platform pose, `F_1(q_1)`.
    pub pose: P,
    /// `r(q_c) = [F_1 ⊖ F_2; …; F_1 ⊖ F_n]` on the task rows.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub residual: SVector<T, R>,
    /// `B_a = ∂r/∂q_a` at closure.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub b_a: SMatrix<T, R, NA>,
    /// `B_p = ∂r/∂q_p` at closure.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub b_p: SMatrix<T, R, NP>,
    /// `W_a`: leg 1's Jacobian on the task rows, active columns (`ẋ = W_a q̇_a + W_p q̇_p`).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub w_a: SMatrix<T, K, NA>,
    /// `W_p`: the same, passive columns.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub w_p: SMatrix<T, K, NP>,
}

/// The closure's rates on the motions that keep it closed: with
/// `Q = ∂q_c/∂q_a` (the identity on the active joints, `∂q_p/∂q_a` on the
/// passive ones) and the legs' `J̇` along `q̇_c`, the products `Ḃ Q` and
/// `Ẇ Q`. They are all that `J̇_c = Ẇ Q − W_p B_p⁻¹ Ḃ Q` needs (docs/math.md, "`J̇_c`"), and
/// each leg computes its share as `J̇_j Q_j` on its own joints' rows of `Q`,
/// so no `R × n_c` rate matrix is formed.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct ClosureRates<T, const K: usize, const NA: usize, const R: usize> {
    /// `Ḃ Q`, `R × n_a`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub b_q: SMatrix<T, R, NA>,
    /// `Ẇ Q`, `K × n_a`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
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
    /// All zeros at `pose`: what [`add_leg`](Closure::add_leg) fills.
    /// The blocks that the closure's structure leaves zero stay so, so a
    /// closure can be filled again in place at the next configuration.
    #[inline]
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

    /// Adds leg `leg` (from 0, in declaration order) at its joints `q`.
    /// Leg 0 gives the platform pose, `W` from its Jacobian, and its columns
    /// of `B` in every row block; leg `j > 0` gives its row block `j − 1` of
    /// `r` and its columns of `B` there, negated.
    #[inline(always)]
    pub fn add_leg<L, const M: usize, const N: usize>(
        &mut self,
        leg: usize,
        q: &SVector<T, N>,
        trig: &JointTrig<T, N>,
        slot: LegSlot,
        params: &L::Params<T>,
        task: &[usize; K],
    ) where
        L: Leg<M, N>,
        L::Space: TaskSpace<M, Pose<T> = P>,
        P: TaskPose<T, M>,
    {
        let (pose, jac) = L::pose_and_jacobian_with(q, trig, params);
        let (b_a, b_p) = (&mut self.b_a, &mut self.b_p);
        if leg == 0 {
            self.pose = pose;
            place::<L, T, M, N, K, K, NA, NP>(
                &mut self.w_a,
                &mut self.w_p,
                &jac,
                slot,
                task,
                0,
                false,
            );
            let mut first_row = 0;
            while first_row + K <= R {
                place::<L, T, M, N, K, R, NA, NP>(b_a, b_p, &jac, slot, task, first_row, false);
                first_row += K;
            }
        } else {
            let first_row = (leg - 1) * K;
            debug_assert!(first_row + K <= R, "leg {leg}'s rows {first_row}.. of {R}");
            let e = self.pose.error(&pose);
            if let Some(block) = self.residual.as_mut_slice().get_mut(first_row..) {
                for (r, &row) in block.iter_mut().zip(task) {
                    *r = e.get(row).copied().unwrap_or_else(T::zero);
                }
            }
            place::<L, T, M, N, K, R, NA, NP>(b_a, b_p, &jac, slot, task, first_row, true);
        }
    }
}

impl<T: RealField + Copy, const K: usize, const NA: usize, const R: usize>
    ClosureRates<T, K, NA, R>
{
    /// Leg `L`'s share of the closure's rates: the task rows of `J̇_j Q_j`,
    /// where `q_c[offset..offset + N]` are its joints (`q̇_c` their rates)
    /// and `Q_j` its rows of `dq_c = ∂q_c/∂q_a`.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn leg_share<L, const M: usize, const N: usize, const NC: usize>(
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

    /// The rates from leg 1's share and the other legs' (row block `j − 1`
    /// of `Ḃ Q` is leg 1's minus leg `j`'s).
    #[inline]
    pub fn assemble<const OTHERS: usize>(
        first: &SMatrix<T, K, NA>,
        others: &[SMatrix<T, K, NA>; OTHERS],
    ) -> Self {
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
}
