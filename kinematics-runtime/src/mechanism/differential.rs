//! The first-order kinematics of the closed loop: `∂q_p/∂q_a`, `J_c` and
//! `J̇_c` (docs/math.md, "`J_c`" and "`J̇_c`"), which
//! [`Layout::differential_from`](super::Layout::differential_from) computes
//! from the closure and one factorisation of `B_p`.

use nalgebra::{SMatrix, SVector};

/// The first-order kinematics of the closed loop at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Differential<T, const K: usize, const NA: usize, const NP: usize> {
    /// `∂q_p/∂q_a = −B_p⁻¹ B_a`.
    pub dqp_dqa: SMatrix<T, NP, NA>,
    /// `J_c`: `ẋ = J_c q̇_a` on the task rows.
    pub jacobian: SMatrix<T, K, NA>,
    /// `J̇_c(q, q̇_a)` (zero when no `q̇_a` was given).
    pub jacobian_dot: SMatrix<T, K, NA>,
    /// `q̇_p = ∂q_p/∂q_a q̇_a` (zero when no `q̇_a` was given).
    pub q_p_dot: SVector<T, NP>,
}
