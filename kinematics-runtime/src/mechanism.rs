//! A parallel manipulator: legs on one platform, sized at compile time.
//!
//! The `mechanism!` macro implements [`Mechanism`] for a set of legs: it
//! lays their joints out in `q_c` and evaluates them into the [`Closure`].
//! Everything else — forward and inverse kinematics, `J_c`, `J̇_c`, the
//! singularity report — is written once here, on the trait's provided
//! methods, generic over the sizes:
//!
//! - `K`: task rows the mechanism closes on (and rows of `J_c`),
//! - `NC`, `NA`, `NP`: all, active and passive joints (`NC = NA + NP`),
//! - `R`: closure equations, `K · (legs − 1)`.

use core::fmt::Debug;

use nalgebra::{RealField, SMatrix, SVector};

use crate::closure::{Closure, ClosureRates, select};
use crate::error::{Input, KinematicsError};
use crate::leg::{JointTrig, SpaceKind};
use crate::linalg::{BlockQr, Conditioning, LegBlocks, conditioning};
use crate::solve::{self, FkOptions, ForwardKinematics, IkOptions, InverseKinematics, LegsIk};

/// Which leg is worst conditioned, and how badly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegConditioning<T> {
    /// Index of the leg (declaration order, from 0).
    pub leg: usize,
    /// Singular values of that leg's Jacobian on the task rows.
    pub conditioning: Conditioning<T>,
}

/// Distances to the two kinds of singularity at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityReport<T> {
    /// Type II ("parallel"): `B_p` loses rank and the platform gains freedom
    /// with the actuators locked.
    pub type_two: Conditioning<T>,
    /// Type I ("serial"): a leg Jacobian loses rank and an actuator loses
    /// effect on the platform. The worst leg.
    pub type_one: LegConditioning<T>,
}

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

/// A parallel manipulator of `NC` joints (`NA` active, `NP` passive) closing
/// on `K` task rows with `R` closure equations. Implemented by `mechanism!`.
pub trait Mechanism<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Sized + LegBlocks
{
    /// Each leg's parameters, in leg order.
    type Params<T: RealField + Copy>: Copy + Debug;
    /// The platform pose (the legs' pose type).
    type Pose<T: RealField + Copy>: Copy + Debug + Default;

    /// The mechanism's name in its declaration.
    const NAME: &'static str;
    /// Planar or spatial.
    const SPACE: SpaceKind;
    /// Number of legs.
    const N_LEGS: usize;
    /// Index in `q_c` of each active joint, in `q_a` order (the map `S_a`).
    const ACTIVE: [usize; NA];
    /// Index in `q_c` of each passive joint, in `q_p` order (the map `S_p`).
    const PASSIVE: [usize; NP];
    /// Which of the legs' task rows the mechanism closes on.
    const TASK: [usize; K];
    /// Index in `q_c` of each leg's first joint (the maps `S_j`).
    const LEG_OFFSETS: &'static [usize];

    /// Which joints of `q_c` are revolute (those at which the legs take
    /// sines and cosines, [`JointTrig`]).
    const REVOLUTE: [bool; NC];

    /// Each leg's [`angles`](crate::Leg::angles) at its joints of `q_c`:
    /// the angles whose sines and cosines the legs take.
    fn angles<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> SVector<T, NC>;

    /// The sines and cosines of the legs' angles at `q_c`, which every leg
    /// function evaluated at `q_c` shares.
    fn trig<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> JointTrig<T, NC> {
        JointTrig::of(&Self::angles(q_c, params), &Self::REVOLUTE)
    }

    /// Evaluates every leg at `q_c` and assembles the closure: `r`, `B_a`,
    /// `B_p`, `W_a`, `W_p`.
    fn closure<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> Closure<T, Self::Pose<T>, K, NA, NP, R> {
        let mut c = Closure::zeroed(Self::Pose::<T>::default());
        Self::closure_into(q_c, &Self::trig(q_c, params), params, &mut c);
        c
    }

    /// [`closure`](Mechanism::closure) in place, from `trig`, the
    /// [`trig`](Mechanism::trig) of `q_c`: fills the blocks that depend on
    /// `q_c` and leaves the structural zeros of `c` as they are (start from
    /// a closure this mechanism made).
    fn closure_into<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        params: &Self::Params<T>,
        c: &mut Closure<T, Self::Pose<T>, K, NA, NP, R>,
    );

    /// The closure's rates `Ḃ Q` and `Ẇ Q` along `q̇_c`, for
    /// `Q = dq_c = ∂q_c/∂q_a`, from each leg's `J̇` (`trig` the
    /// [`trig`](Mechanism::trig) of `q_c`).
    fn closure_rates<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        q_c_dot: &SVector<T, NC>,
        dq_c: &SMatrix<T, NC, NA>,
        params: &Self::Params<T>,
    ) -> ClosureRates<T, K, NA, R>;

    /// The block-structured QR of `B_p` (one row block per leg after the
    /// first; see [`BlockQr`]).
    fn factor<T: RealField + Copy>(b_p: &SMatrix<T, R, NP>) -> BlockQr<T, Self, K, R, NP> {
        BlockQr::new(b_p)
    }

    /// `B = B_a S_a + B_p S_p`, the whole `R × n_c` closure matrix, for
    /// inspection: the solvers use the two blocks.
    fn closure_matrix<T: RealField + Copy>(
        closure: &Closure<T, Self::Pose<T>, K, NA, NP, R>,
    ) -> SMatrix<T, R, NC> {
        closure.b_a * Self::selection_active::<T>() + closure.b_p * Self::selection_passive::<T>()
    }

    /// `target ⊖ actual` on the task rows.
    fn task_error<T: RealField + Copy>(
        target: &Self::Pose<T>,
        actual: &Self::Pose<T>,
    ) -> SVector<T, K>;

    /// Whether every component of a pose is finite.
    fn pose_is_finite<T: RealField + Copy>(pose: &Self::Pose<T>) -> bool;

    /// Solves each leg for `target` from the joints in `q_c`, in place.
    fn solve_legs<T: RealField + Copy>(
        target: &Self::Pose<T>,
        q_c: &mut SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> LegsIk<T>;

    /// The worst-conditioned leg Jacobian (on the task rows) at `q_c`.
    fn leg_conditioning<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> LegConditioning<T>;

    /// `q_c = S_aᵀ q_a + S_pᵀ q_p` (eq. 30).
    fn compose<T: RealField + Copy>(q_a: &SVector<T, NA>, q_p: &SVector<T, NP>) -> SVector<T, NC> {
        let mut q_c = SVector::<T, NC>::zeros();
        for (&at, &v) in Self::ACTIVE.iter().zip(q_a.iter()) {
            if let Some(slot) = q_c.get_mut(at) {
                *slot = v;
            }
        }
        for (&at, &v) in Self::PASSIVE.iter().zip(q_p.iter()) {
            if let Some(slot) = q_c.get_mut(at) {
                *slot = v;
            }
        }
        q_c
    }

    /// `q_a = S_a q_c` (eq. 26).
    fn active<T: RealField + Copy>(q_c: &SVector<T, NC>) -> SVector<T, NA> {
        select(q_c, &Self::ACTIVE)
    }

    /// `q_p = S_p q_c` (eq. 25).
    fn passive<T: RealField + Copy>(q_c: &SVector<T, NC>) -> SVector<T, NP> {
        select(q_c, &Self::PASSIVE)
    }

    /// `S_a` as a matrix, for inspection: the code uses the index map.
    fn selection_active<T: RealField + Copy>() -> SMatrix<T, NA, NC> {
        SMatrix::from_fn(|i, c| {
            if Self::ACTIVE[i] == c {
                T::one()
            } else {
                T::zero()
            }
        })
    }

    /// `S_p` as a matrix, for inspection.
    fn selection_passive<T: RealField + Copy>() -> SMatrix<T, NP, NC> {
        SMatrix::from_fn(|i, c| {
            if Self::PASSIVE[i] == c {
                T::one()
            } else {
                T::zero()
            }
        })
    }

    /// Forward kinematics `F_c` (SPEC §3): Newton on the closure from the
    /// passive guess `q_p`, with the exact `B_p`.
    fn forward_kinematics<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        q_p: &SVector<T, NP>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        crate::error::check_finite(q_a.as_slice(), Input::JointValues)?;
        crate::error::check_finite(q_p.as_slice(), Input::JointValues)?;
        let mut newton = solve::Newton::<Self, T, _, K, NC, NA, NP, R>::zeroed();
        newton.start(Self::compose(q_a, q_p), params);
        newton.run(params, options)
    }

    /// Forward kinematics warm-started from the previous cycle: the first
    /// guess is the predictor `q_p + (∂q_p/∂q_a) Δq_a`.
    fn forward_kinematics_warm<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        previous_q_c: &SVector<T, NC>,
        dqp_dqa: &SMatrix<T, NP, NA>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        let guess = Self::passive(previous_q_c) + dqp_dqa * (q_a - Self::active(previous_q_c));
        Self::forward_kinematics(q_a, &guess, params, options)
    }

    /// Warm-started forward kinematics that watches the assembly mode: when
    /// the answer's branch signature (the sign of `det B_p`) differs from
    /// `previous`'s, the status is `AssemblyModeChanged` instead of
    /// `Converged`, so that a controller does not silently follow the
    /// platform onto another mode.
    fn forward_kinematics_tracking<T: RealField + Copy>(
        q_a: &SVector<T, NA>,
        previous: &ForwardKinematics<T, Self::Pose<T>, NC>,
        dqp_dqa: &SMatrix<T, NP, NA>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, Self::Pose<T>, NC>, KinematicsError<T>> {
        let mut fk = Self::forward_kinematics_warm(q_a, &previous.q_c, dqp_dqa, params, options)?;
        if fk.status == crate::solve::FkStatus::Converged
            && previous.branch != 0
            && fk.branch != 0
            && fk.branch != previous.branch
        {
            fk.status = crate::solve::FkStatus::AssemblyModeChanged;
        }
        Ok(fk)
    }

    /// `∂q_p/∂q_a`, `J_c` (SPEC §4) and, given `q̇_a`, `J̇_c` (SPEC §5), at a
    /// closed configuration `q_c`. One QR factorisation of `B_p` serves both.
    /// Fails when `σ_min(B_p) < singular_threshold`: there `J_c` does not exist.
    fn differential<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        q_a_dot: Option<&SVector<T, NA>>,
        params: &Self::Params<T>,
        singular_threshold: T,
    ) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>> {
        crate::error::check_finite(q_c.as_slice(), Input::JointValues)?;
        if let Some(v) = q_a_dot {
            crate::error::check_finite(v.as_slice(), Input::JointRates)?;
        }
        let trig = Self::trig(q_c, params);
        let mut c = Closure::zeroed(Self::Pose::<T>::default());
        Self::closure_into(q_c, &trig, params, &mut c);
        crate::error::check_finite(c.b_a.as_slice(), Input::Parameters)?;
        crate::error::check_finite(c.b_p.as_slice(), Input::Parameters)?;
        let qr = Self::factor(&c.b_p);
        Self::differential_of(&c, &qr, q_c, &trig, q_a_dot, params, singular_threshold)
    }

    /// [`differential`](Mechanism::differential) from the closure at `q_c`
    /// and its factored `B_p`, already at hand after forward kinematics
    /// (with `trig`, the [`trig`](Mechanism::trig) of `q_c`).
    fn differential_of<T: RealField + Copy>(
        c: &Closure<T, Self::Pose<T>, K, NA, NP, R>,
        qr: &BlockQr<T, Self, K, R, NP>,
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        q_a_dot: Option<&SVector<T, NA>>,
        params: &Self::Params<T>,
        singular_threshold: T,
    ) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>> {
        // σ_min ≤ min |R_kk|: the SVD decides only when that bound is near
        // the threshold (the same gate as forward kinematics).
        let margin = singular_threshold * nalgebra::convert::<f64, T>(crate::solve::SVD_MARGIN);
        if qr.min_abs_diagonal() < margin {
            let sigma_min = conditioning(&c.b_p).sigma_min;
            if sigma_min < singular_threshold {
                return Err(KinematicsError::Singular {
                    sigma_min,
                    threshold: singular_threshold,
                });
            }
        }
        // M = B_p⁻¹ B_a; ∂q_p/∂q_a = −M; J_c = W Q = W_a − W_p M.
        let m = qr.solve(&c.b_a);
        let jacobian = c.w_a - c.w_p * m;
        let (jacobian_dot, q_p_dot) = match q_a_dot {
            None => (SMatrix::zeros(), SVector::zeros()),
            Some(q_a_dot) => {
                let q_p_dot = -(m * q_a_dot);
                let q_c_dot = Self::compose(q_a_dot, &q_p_dot);
                let dq_c = Self::compose_columns(&-m);
                let rates = Self::closure_rates(q_c, trig, &q_c_dot, &dq_c, params);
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
        crate::error::check_finite(out.jacobian.as_slice(), Input::Parameters)?;
        Ok(out)
    }

    /// `∂q_c/∂q_a`: the identity rows at the active joints, `dqp_dqa` at the
    /// passive ones (`Q = S_aᵀ + S_pᵀ ∂q_p/∂q_a`).
    fn compose_columns<T: RealField + Copy>(dqp_dqa: &SMatrix<T, NP, NA>) -> SMatrix<T, NC, NA> {
        let mut q = SMatrix::<T, NC, NA>::zeros();
        for (a, column) in q.as_mut_slice().chunks_exact_mut(NC).enumerate() {
            if let Some(slot) = Self::ACTIVE.get(a).and_then(|&at| column.get_mut(at)) {
                *slot = T::one();
            }
            let passive = dqp_dqa.as_slice().chunks_exact(NP).nth(a).unwrap_or(&[]);
            for (&at, &v) in Self::PASSIVE.iter().zip(passive) {
                if let Some(slot) = column.get_mut(at) {
                    *slot = v;
                }
            }
        }
        q
    }

    /// `∂J_c/∂q_a,i`: `J̇_c` along `q̇_a = e_i`.
    fn jacobian_partial<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        i: usize,
        params: &Self::Params<T>,
        singular_threshold: T,
    ) -> Result<SMatrix<T, K, NA>, KinematicsError<T>> {
        let mut e = SVector::<T, NA>::zeros();
        if let Some(slot) = e.get_mut(i) {
            *slot = T::one();
        }
        Ok(Self::differential(q_c, Some(&e), params, singular_threshold)?.jacobian_dot)
    }

    /// Position inverse kinematics (SPEC §9): each leg solved for `target`
    /// on its own, from the joints of `seed`.
    fn inverse_kinematics<T: RealField + Copy>(
        target: &Self::Pose<T>,
        seed: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> Result<InverseKinematics<T, NC, NA>, KinematicsError<T>> {
        solve::inverse_kinematics::<Self, T, K, NC, NA, NP, R>(target, seed, params, options)
    }

    /// Distances to Type I and Type II singularities at `q_c`.
    fn singularities<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> SingularityReport<T> {
        let c = Self::closure(q_c, params);
        SingularityReport {
            type_two: conditioning(&c.b_p),
            type_one: Self::leg_conditioning(q_c, params),
        }
    }
}
