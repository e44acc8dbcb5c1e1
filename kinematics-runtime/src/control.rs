//! The operational-space control blocks of the paper's Figures 2 and 3
//! (SPEC §6-8): the forward block N1, the inverse block N2 with its damped
//! pseudo-inverse `J*`, the clamp, the control step with the clamp taken out
//! of the loop, and the torque mapping.
//!
//! The paper's (13), (14) and (20) put `J_c` in the (3, 2) block of N2; the
//! time derivative of `Δẋ = J_c Δq̇_a` (eq. 9) gives `−J* J̇_c J*`, which is
//! what is implemented here.
//!
//! Rotational task rows are in radians and translational ones in metres; a
//! norm or a condition number over both means something only once the
//! rotational rows are scaled by a characteristic length ([`TaskWeights`]).

use nalgebra::{RealField, SMatrix, SVector};

use crate::error::{Input, KinematicsError, check_finite};
use crate::leg::SpaceKind;
use crate::linalg::Svd;
use crate::mechanism::{Differential, Mechanism};
use crate::solve::{FkOptions, ForwardKinematics, Newton};
use crate::tracker::Tracker;

/// How `J*` is formed from `J_c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Damping<T> {
    /// `λ = 0`: the pseudo-inverse `J_c†` (eq. 11); singular values at or
    /// under `tolerance` count as zero, so a rank-deficient `J_c` is handled.
    PseudoInverse {
        /// Singular values at or under this are treated as zero.
        tolerance: T,
    },
    /// Damped least squares with a fixed `λ` (eq. 19):
    /// `J* = J_cᵀ (J_c J_cᵀ + λ² I)⁻¹`, singular values `σ/(σ² + λ²)`.
    Fixed {
        /// The damping `λ`.
        lambda: T,
    },
    /// Damping that switches on near a singularity (Nakamura and Hanafusa;
    /// Chiaverini et al.): `λ² = (1 − (σ_min/ε)²) λ_max²` when `σ_min < ε`,
    /// else zero.
    Adaptive {
        /// The damping at `σ_min = 0`.
        lambda_max: T,
        /// The width `ε` of the damped region.
        epsilon: T,
    },
}

/// `J*` and the numbers that explain it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedInverse<T, const K: usize, const NA: usize> {
    /// The damped pseudo-inverse `J*` (`NA × K`).
    pub inverse: SMatrix<T, NA, K>,
    /// The damping `λ` used.
    pub lambda: T,
    /// The smallest singular value of the matrix inverted.
    pub sigma_min: T,
}

/// `J*` of `j`, by SVD (bounded sweeps): `J* = V diag(σ/(σ² + λ²)) Uᵀ`,
/// which is eq. (19) for `λ > 0` and the pseudo-inverse for `λ = 0`. Errors
/// on non-finite input instead of iterating on it.
pub fn damped_inverse<T: RealField + Copy, const K: usize, const NA: usize>(
    j: &SMatrix<T, K, NA>,
    damping: Damping<T>,
) -> Result<DampedInverse<T, K, NA>, KinematicsError<T>> {
    check_finite(j.as_slice(), Input::JointValues)?;
    let svd = Svd::new(*j);
    let rank_bound = K.min(NA);
    let sigma_min = if rank_bound == 0 {
        T::zero()
    } else {
        svd.singular_values[rank_bound - 1]
    };
    let (lambda, tolerance) = match damping {
        Damping::PseudoInverse { tolerance } => (T::zero(), tolerance),
        Damping::Fixed { lambda } => (lambda, T::zero()),
        Damping::Adaptive {
            lambda_max,
            epsilon,
        } => {
            let lambda = if sigma_min < epsilon {
                let r = sigma_min / epsilon;
                ((T::one() - r * r) * lambda_max * lambda_max).sqrt()
            } else {
                T::zero()
            };
            (lambda, T::zero())
        }
    };
    let l2 = lambda * lambda;
    let mut inverse = SMatrix::<T, NA, K>::zeros();
    for (i, &s) in svd.singular_values.iter().enumerate() {
        let factor = if l2 > T::zero() {
            s / (s * s + l2)
        } else if s > tolerance && s > T::zero() {
            T::one() / s
        } else {
            T::zero()
        };
        if factor != T::zero() {
            inverse += svd.v.column(i) * svd.u.column(i).transpose() * factor;
        }
    }
    check_finite(inverse.as_slice(), Input::JointValues)?;
    Ok(DampedInverse {
        inverse,
        lambda,
        sigma_min,
    })
}

/// Per-row weights of the task: 1 on translational rows, a characteristic
/// length `L` on rotational ones, so that `‖W Δx‖` is a length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskWeights<T, const K: usize> {
    /// The weight of each task row.
    pub weights: SVector<T, K>,
}

impl<T: RealField + Copy, const K: usize> TaskWeights<T, K> {
    /// Weights for a mechanism's task rows with characteristic length `length`.
    pub fn for_task(space: SpaceKind, task: &[usize; K], length: T) -> Self {
        let rotational = |row: usize| match space {
            SpaceKind::Planar => row == 2,
            SpaceKind::Spatial => row >= 3,
        };
        TaskWeights {
            weights: SVector::from_fn(|i, _| {
                if rotational(task[i]) {
                    length
                } else {
                    T::one()
                }
            }),
        }
    }

    /// Every row weighted 1.
    pub fn unit() -> Self {
        TaskWeights {
            weights: SVector::repeat(T::one()),
        }
    }

    /// `W v`.
    pub fn apply(&self, v: &SVector<T, K>) -> SVector<T, K> {
        v.component_mul(&self.weights)
    }

    /// `W⁻¹ v`.
    pub fn unapply(&self, v: &SVector<T, K>) -> SVector<T, K> {
        v.component_div(&self.weights)
    }

    /// `W J`.
    pub fn rows<const NA: usize>(&self, j: &SMatrix<T, K, NA>) -> SMatrix<T, K, NA> {
        SMatrix::from_fn(|r, c| j[(r, c)] * self.weights[r])
    }
}

/// `clamp(Δx, D_max)` (eq. 10): `Δx` itself when `‖W Δx‖ < D_max`, else
/// scaled back onto the sphere `‖W Δx‖ = D_max`.
pub fn clamp<T: RealField + Copy, const K: usize>(
    dx: &SVector<T, K>,
    d_max: T,
    weights: &TaskWeights<T, K>,
) -> SVector<T, K> {
    let norm = weights.apply(dx).norm();
    if norm < d_max {
        *dx
    } else {
        dx * (d_max / norm)
    }
}

/// The operational error `[Δx; Δẋ; Δẍ]` fed to N2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperationalError<T, const K: usize> {
    /// Pose error `Δx` (angles wrapped; spatial rotation as a rotation vector).
    pub dx: SVector<T, K>,
    /// Velocity error `Δẋ`.
    pub dx_dot: SVector<T, K>,
    /// Acceleration error `Δẍ`.
    pub dx_ddot: SVector<T, K>,
}

/// The joint correction `[Δq_a; Δq̇_a; Δq̈_a]` N2 returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCorrection<T, const NA: usize> {
    /// `Δq_a = J* Δx`.
    pub dq: SVector<T, NA>,
    /// `Δq̇_a = J* Δẋ`.
    pub dq_dot: SVector<T, NA>,
    /// `Δq̈_a = J* Δẍ − J* J̇_c J* Δẋ`.
    pub dq_ddot: SVector<T, NA>,
}

/// The inverse block N2 (eqs. 11-15, 20 corrected): operational error to
/// joint correction, through `J*` of the weighted `J_c`.
pub fn inverse_block<T: RealField + Copy, const K: usize, const NA: usize>(
    error: &OperationalError<T, K>,
    jacobian: &SMatrix<T, K, NA>,
    jacobian_dot: &SMatrix<T, K, NA>,
    damping: Damping<T>,
    weights: &TaskWeights<T, K>,
) -> Result<(JointCorrection<T, NA>, DampedInverse<T, K, NA>), KinematicsError<T>> {
    for v in [&error.dx, &error.dx_dot, &error.dx_ddot] {
        check_finite(v.as_slice(), Input::Target)?;
    }
    check_finite(jacobian_dot.as_slice(), Input::JointValues)?;
    // J* of W J applied to W Δx: the weights decide what "least" means.
    let j_star = damped_inverse(&weights.rows(jacobian), damping)?;
    let solve = |v: &SVector<T, K>| j_star.inverse * weights.apply(v);
    let dq = solve(&error.dx);
    let dq_dot = solve(&error.dx_dot);
    let dq_ddot = solve(&(error.dx_ddot - jacobian_dot * dq_dot));
    Ok((
        JointCorrection {
            dq,
            dq_dot,
            dq_ddot,
        },
        j_star,
    ))
}

/// The joint state `y = [q_a; q̇_a; q̈_a]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointState<T, const NA: usize> {
    /// Actuator positions.
    pub q: SVector<T, NA>,
    /// Actuator velocities.
    pub q_dot: SVector<T, NA>,
    /// Actuator accelerations.
    pub q_ddot: SVector<T, NA>,
}

/// The operational state N1 returns: pose, velocity and acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperationalState<T, P, const K: usize> {
    /// `x = F_c(q_a)`.
    pub pose: P,
    /// `ẋ = J_c q̇_a`.
    pub velocity: SVector<T, K>,
    /// `ẍ = J_c q̈_a + J̇_c q̇_a`.
    pub acceleration: SVector<T, K>,
}

/// The output of N1 with what it computed on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardBlock<T, P, const K: usize, const NC: usize, const NA: usize, const NP: usize> {
    /// `(x, ẋ, ẍ)`.
    pub state: OperationalState<T, P, K>,
    /// The forward kinematics solve (joints, status, iterations).
    pub fk: ForwardKinematics<T, P, NC>,
    /// `∂q_p/∂q_a`, `J_c` and `J̇_c` at the answer.
    pub differential: Differential<T, K, NA, NP>,
}

/// A reference `[x_ref; ẋ_ref; ẍ_ref]` in operational space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<T, P, const K: usize> {
    /// Pose to reach.
    pub pose: P,
    /// Velocity to follow.
    pub velocity: SVector<T, K>,
    /// Acceleration to follow.
    pub acceleration: SVector<T, K>,
}

/// Settings of the control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOptions<T, const K: usize> {
    /// `D_max` of the clamp, in weighted units (a length).
    pub d_max: T,
    /// How `J*` is damped.
    pub damping: Damping<T>,
    /// Row weights (rotational rows times a characteristic length).
    pub weights: TaskWeights<T, K>,
    /// Forward kinematics settings.
    pub fk: FkOptions<T>,
}

/// One control step (eq. 48): N1 at the joint state, the error to the
/// reference with the clamp taken out of the loop, and N2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlStep<T, P, const K: usize, const NC: usize, const NA: usize, const NP: usize> {
    /// The joint correction to apply.
    pub correction: JointCorrection<T, NA>,
    /// The operational error after the clamp.
    pub error: OperationalError<T, K>,
    /// `‖W Δx‖` before the clamp.
    pub unclamped_norm: T,
    /// N1's output and what it computed.
    pub forward: ForwardBlock<T, P, K, NC, NA, NP>,
    /// The `J*` used, with its damping and `σ_min`.
    pub inverse: DampedInverse<T, K, NA>,
}

/// N1, N2, the clamp, the control step and the torque mapping for every
/// mechanism.
pub trait Control<const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>:
    Mechanism<K, NC, NA, NP, R>
{
    /// The forward block N1 (eqs. 4-6): `(q_a, q̇_a, q̈_a) → (x, ẋ, ẍ)`,
    /// forward kinematics from the passive joints of `q_c_guess`. The
    /// closure at the answer and its factored `B_p` serve `J_c` and `J̇_c`
    /// too: one leg evaluation and one factorisation fewer than forward
    /// kinematics followed by [`differential`](Mechanism::differential).
    fn forward_block<T: RealField + Copy>(
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        forward_block_from::<Self, T, K, NC, NA, NP, R>(
            state,
            &Self::passive(q_c_guess),
            params,
            options,
        )
    }

    /// N1 warm-started from the previous cycle's output: the first guess of
    /// forward kinematics is the predictor `q_p + (∂q_p/∂q_a) Δq_a`. This is
    /// the call a control loop makes every cycle.
    fn forward_block_warm<T: RealField + Copy>(
        state: &JointState<T, NA>,
        previous: &ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_finite(state.q.as_slice(), Input::JointValues)?;
        let before = &previous.fk.q_c;
        let guess = Self::passive(before)
            + previous.differential.dqp_dqa * (state.q - Self::active(before));
        forward_block_from::<Self, T, K, NC, NA, NP, R>(state, &guess, params, options)
    }

    /// A [`Tracker`]: N1 for a control loop, which keeps the last cycle's
    /// closure and factorisation for the next (cheaper per cycle than
    /// [`forward_block_warm`](Control::forward_block_warm)). Starts with
    /// [`forward_block`](Control::forward_block) at `state`.
    fn tracker<T: RealField + Copy>(
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<Tracker<Self, T, K, NC, NA, NP, R>, KinematicsError<T>> {
        Tracker::new(state, q_c_guess, params, options)
    }

    /// One control step with the clamp out of the loop (eq. 48):
    /// `Δx = clamp(x_ref ⊖ x)`, `Δẋ = ẋ_ref − ẋ`, `Δẍ = ẍ_ref − ẍ`, then N2.
    /// N1 is [`forward_block`](Control::forward_block) from `q_c_guess`.
    fn control_step<T: RealField + Copy>(
        reference: &Reference<T, Self::Pose<T>, K>,
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &Self::Params<T>,
        options: &ControlOptions<T, K>,
    ) -> Result<ControlStep<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_reference::<Self, T, K, NC, NA, NP, R>(reference)?;
        let forward = Self::forward_block(state, q_c_guess, params, &options.fk)?;
        Self::control_step_after(reference, &forward, options)
    }

    /// The control step after N1, from its output `forward`: the clamp and
    /// N2 of [`control_step`](Control::control_step), for a loop whose N1 is
    /// a [`Tracker`].
    fn control_step_after<T: RealField + Copy>(
        reference: &Reference<T, Self::Pose<T>, K>,
        forward: &ForwardBlock<T, Self::Pose<T>, K, NC, NA, NP>,
        options: &ControlOptions<T, K>,
    ) -> Result<ControlStep<T, Self::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_reference::<Self, T, K, NC, NA, NP, R>(reference)?;
        let dx = Self::task_error(&reference.pose, &forward.state.pose);
        let unclamped_norm = options.weights.apply(&dx).norm();
        let error = OperationalError {
            dx: clamp(&dx, options.d_max, &options.weights),
            dx_dot: reference.velocity - forward.state.velocity,
            dx_ddot: reference.acceleration - forward.state.acceleration,
        };
        let d = &forward.differential;
        let (correction, inverse) = inverse_block(
            &error,
            &d.jacobian,
            &d.jacobian_dot,
            options.damping,
            &options.weights,
        )?;
        Ok(ControlStep {
            correction,
            error,
            unclamped_norm,
            forward: *forward,
            inverse,
        })
    }

    /// The row weights of this mechanism's task with characteristic length `length`.
    fn task_weights<T: RealField + Copy>(length: T) -> TaskWeights<T, K> {
        TaskWeights::for_task(Self::SPACE, &Self::TASK, length)
    }

    /// Torque mapping (eqs. 46-47): the torque measured at the active joints,
    /// `τ_c = τ_a + (∂q_p/∂q_a)ᵀ τ_p = τ_a − B_aᵀ (B_p⁻¹)ᵀ τ_p`.
    fn torques<T: RealField + Copy>(
        differential: &Differential<T, K, NA, NP>,
        tau_a: &SVector<T, NA>,
        tau_p: &SVector<T, NP>,
    ) -> SVector<T, NA> {
        tau_a + differential.dqp_dqa.transpose() * tau_p
    }
}

/// N1 from a passive guess: forward kinematics, then `J_c` and `J̇_c` from
/// the closure and factorisation it ended on.
#[inline]
/// A reference pose that is not finite is refused before any work.
fn check_reference<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    reference: &Reference<T, M::Pose<T>, K>,
) -> Result<(), KinematicsError<T>>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    if M::pose_is_finite(&reference.pose) {
        Ok(())
    } else {
        Err(KinematicsError::NonFinite {
            input: Input::Target,
            index: 0,
        })
    }
}

/// Joint values, rates and accelerations all finite.
pub(crate) fn check_state<T: RealField + Copy, const NA: usize>(
    state: &JointState<T, NA>,
) -> Result<(), KinematicsError<T>> {
    check_finite(state.q.as_slice(), Input::JointValues)?;
    check_finite(state.q_dot.as_slice(), Input::JointRates)?;
    check_finite(state.q_ddot.as_slice(), Input::JointRates)
}

fn forward_block_from<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    state: &JointState<T, NA>,
    q_p_guess: &SVector<T, NP>,
    params: &M::Params<T>,
    options: &FkOptions<T>,
) -> Result<ForwardBlock<T, M::Pose<T>, K, NC, NA, NP>, KinematicsError<T>>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    forward_block_in::<M, T, K, NC, NA, NP, R>(
        &mut Newton::zeroed(),
        state,
        q_p_guess,
        params,
        options,
    )
}

/// N1 from the passive guess `q_p_guess`, iterating in `newton`, which
/// holds the closure and factorisation at the answer afterwards.
pub(crate) fn forward_block_in<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    newton: &mut Newton<M, T, M::Pose<T>, K, NC, NA, NP, R>,
    state: &JointState<T, NA>,
    q_p_guess: &SVector<T, NP>,
    params: &M::Params<T>,
    options: &FkOptions<T>,
) -> Result<ForwardBlock<T, M::Pose<T>, K, NC, NA, NP>, KinematicsError<T>>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    check_state(state)?;
    check_finite(q_p_guess.as_slice(), Input::JointValues)?;
    newton.start(M::compose(&state.q, q_p_guess), params);
    let fk = newton.run(params, options)?;
    let differential = differential_at::<M, T, K, NC, NA, NP, R>(state, newton, params, options)?;
    Ok(ForwardBlock {
        state: operational(fk.pose, &differential, state),
        fk,
        differential,
    })
}

/// `∂q_p/∂q_a`, `J_c` and `J̇_c` from the closure and factorisation
/// `newton` ended on, along the joint rates of `state`.
pub(crate) fn differential_at<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    state: &JointState<T, NA>,
    newton: &Newton<M, T, M::Pose<T>, K, NC, NA, NP, R>,
    params: &M::Params<T>,
    options: &FkOptions<T>,
) -> Result<Differential<T, K, NA, NP>, KinematicsError<T>>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    M::differential_of(
        &newton.closure,
        &newton.qr,
        &newton.q_c,
        &newton.trig,
        Some(&state.q_dot),
        params,
        options.singular_threshold,
    )
}

/// `(x, ẋ, ẍ)` at `pose`: `ẋ = J_c q̇_a`, `ẍ = J_c q̈_a + J̇_c q̇_a`.
pub(crate) fn operational<
    T: RealField + Copy,
    P,
    const K: usize,
    const NA: usize,
    const NP: usize,
>(
    pose: P,
    d: &Differential<T, K, NA, NP>,
    state: &JointState<T, NA>,
) -> OperationalState<T, P, K> {
    OperationalState {
        pose,
        velocity: d.jacobian * state.q_dot,
        acceleration: d.jacobian * state.q_ddot + d.jacobian_dot * state.q_dot,
    }
}

impl<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Control<K, NC, NA, NP, R> for M
where
    M: Mechanism<K, NC, NA, NP, R>,
{
}
