//! The first-order kinematics of the closed loop: `∂q_p/∂q_a`, `J_c` and
//! `J̇_c` from the closure and one factorisation of `B_p` (docs/math.md,
//! "`J_c`" and "`J̇_c`").

use nalgebra::{RealField, SMatrix, SVector};

use super::closure::{compose, compose_columns};
use super::{Closure, Layout};
use crate::error::{Input, KinematicsError, check_finite};
use crate::leg::JointTrig;
use crate::linalg::{BlockQr, gated_sigma_min};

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

/// [`Differential`] from the closure `c` at `q_c` and its factored `B_p`
/// (`trig` the sines and cosines of the legs' angles at `q_c`). Fails when
/// `σ_min(B_p) < singular_threshold`: there `J_c` does not exist.
#[allow(clippy::too_many_arguments)]
pub(crate) fn differential_of<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    c: &Closure<T, M::Pose<T>, K, NA, NP, R>,
    qr: &BlockQr<T, M, K, R, NP>,
    q_c: &SVector<T, NC>,
    trig: &JointTrig<T, NC>,
    q_a_dot: Option<&SVector<T, NA>>,
    params: &M::Params<T>,
    singular_threshold: T,
) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    if let Some(sigma_min) = gated_sigma_min(qr.min_abs_diagonal(), &c.b_p, singular_threshold)
        && sigma_min < singular_threshold
    {
        return Err(KinematicsError::Singular {
            sigma_min,
            threshold: singular_threshold,
        });
    }
    // M = B_p⁻¹ B_a; ∂q_p/∂q_a = −M; J_c = W Q = W_a − W_p M.
    let m = qr.solve(&c.b_a);
    let jacobian = c.w_a - c.w_p * m;
    let (jacobian_dot, q_p_dot) = match q_a_dot {
        None => (SMatrix::zeros(), SVector::zeros()),
        Some(q_a_dot) => {
            let q_p_dot = -(m * q_a_dot);
            let q_c_dot = compose::<M, T, K, NC, NA, NP, R>(q_a_dot, &q_p_dot);
            let dq_c = compose_columns::<M, T, K, NC, NA, NP, R>(&-m);
            let rates = M::fill_rates(q_c, trig, &q_c_dot, &dq_c, params);
            // B Q = 0 along the motion: B_p Ṁ = Ḃ Q for Q̇ = [0; −Ṁ], and
            // J̇_c = Ẇ Q − W_p Ṁ.
            let m_dot = qr.solve(&rates.b_q);
            (rates.w_q - c.w_p * m_dot, q_p_dot)
        }
    };
    let out = Differential {
        dqp_dqa: -m,
        jacobian,
        jacobian_dot,
        q_p_dot,
    };
    check_finite(out.jacobian.as_slice(), Input::Parameters)?;
    Ok(out)
}
