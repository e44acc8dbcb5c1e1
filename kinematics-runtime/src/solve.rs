//! The iterative solvers: forward kinematics by Newton on the closure, and
//! inverse kinematics leg by leg by damped least squares. Both bounded,
//! both with a typed outcome.

use nalgebra::{RealField, SMatrix, SVector};

use crate::closure::{Closure, slice};
use crate::error::{Input, KinematicsError, all_finite, check_finite};
use crate::leg::{JointKind, JointTrig, Leg, PoseOf};
use crate::linalg::{BlockQr, Conditioning, Qr, conditioning};
use crate::mechanism::{LegConditioning, Mechanism};
use crate::pose::{TaskPose, wrap_angle};

/// Forward kinematics computes `σ_min(B_p)` exactly (by SVD) only when the
/// smallest `|R_kk|` of the QR of `B_p` is under this many times the
/// singular threshold. `σ_min ≤ min |R_kk|` always, and for the closure
/// matrices of real mechanisms the two stay within a small factor, so a
/// singular `B_p` is never missed in practice while a regular one costs
/// one QR instead of an SVD.
pub const SVD_MARGIN: f64 = 1e4;

/// How forward kinematics iterates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FkOptions<T> {
    /// Newton iterations at most.
    pub max_iterations: usize,
    /// Converged when `‖r‖ ≤ tolerance`.
    pub tolerance: T,
    /// Levenberg-Marquardt damping `μ` of the step `(B_pᵀB_p + μ²I)⁻¹ B_pᵀ r`;
    /// zero for the plain Newton step `B_p⁻¹ r`.
    pub damping: T,
    /// Singular when `σ_min(B_p)` is under this.
    pub singular_threshold: T,
}

impl<T: RealField + Copy> Default for FkOptions<T> {
    /// 50 iterations, `‖r‖ ≤ 100 ε`, no damping, `σ_min < √ε` singular.
    fn default() -> Self {
        let eps = T::default_epsilon();
        FkOptions {
            max_iterations: 50,
            tolerance: eps * nalgebra::convert::<f64, T>(100.0),
            damping: T::zero(),
            singular_threshold: eps.sqrt(),
        }
    }
}

/// How a forward kinematics solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FkStatus {
    /// The closure residual met the tolerance, away from any singularity.
    Converged,
    /// The iteration bound was reached first.
    DidNotConverge,
    /// `σ_min(B_p)` is under the threshold (a Type II singularity): the pose
    /// returned closes the loop but is not determined by `q_a` alone.
    Singular,
    /// Converged, but on another assembly mode than the previous cycle's:
    /// the sign of `det B_p` flipped (only from
    /// [`Mechanism::forward_kinematics_tracking`](crate::Mechanism::forward_kinematics_tracking)).
    AssemblyModeChanged,
}

/// The answer of forward kinematics, with how it was reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardKinematics<T, P, const NC: usize> {
    /// How the solve ended.
    pub status: FkStatus,
    /// The platform pose at `q_c`.
    pub pose: P,
    /// All joints: `q_a` as given, `q_p` as solved.
    pub q_c: SVector<T, NC>,
    /// Newton steps taken.
    pub iterations: usize,
    /// `‖r(q_c)‖` at the answer.
    pub residual: T,
    /// The branch signature: the sign of `det B_p` at the answer (`0` when
    /// `B_p` is exactly singular or not square). Assembly modes are separated
    /// by Type II singularities, where it changes sign.
    pub branch: i8,
    /// `σ_min(B_p)` at the answer, computed by SVD when the QR of `B_p`
    /// puts it near the threshold (its smallest `|R_kk|`, an upper bound on
    /// `σ_min`, under [`SVD_MARGIN`] times the threshold). `None`: `B_p` is
    /// clearly regular, and the SVD was not paid for.
    pub sigma_min: Option<T>,
}

/// Newton's iteration on the closure, in place: the joints, the closure
/// at them and its factored `B_p`. At the end it holds the closure at the
/// answer, factored, which is what `J_c` and `J̇_c` need next.
#[derive(Clone, Debug)]
pub(crate) struct Newton<
    M,
    T,
    P,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
> where
    T: RealField + Copy,
{
    pub(crate) q_c: SVector<T, NC>,
    /// The legs' angles at `q_c` ([`Mechanism::angles`]), and their sines
    /// and cosines.
    pub(crate) angles: SVector<T, NC>,
    pub(crate) trig: JointTrig<T, NC>,
    pub(crate) closure: Closure<T, P, K, NA, NP, R>,
    pub(crate) qr: BlockQr<T, M, K, R, NP>,
}

impl<M, T, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Newton<M, T, M::Pose<T>, K, NC, NA, NP, R>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    /// An iteration at nothing yet, all zeros, for
    /// [`start`](Newton::start). Declared where it is used and started
    /// there: the closure and factorisation of a Stewart platform are
    /// 16 KB, not to be returned by value.
    #[inline]
    pub(crate) fn zeroed() -> Self {
        Newton {
            q_c: SVector::zeros(),
            angles: SVector::zeros(),
            trig: JointTrig::zeroed(),
            closure: Closure::zeroed(M::Pose::<T>::default()),
            qr: BlockQr::zeroed(),
        }
    }
}

impl<M, T, P, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Newton<M, T, P, K, NC, NA, NP, R>
where
    M: Mechanism<K, NC, NA, NP, R, Pose<T> = P>,
    T: RealField + Copy,
    P: Copy,
{
    /// Starts again from `q_c`: the closure there, evaluated and factored.
    pub(crate) fn start(&mut self, q_c: SVector<T, NC>, params: &M::Params<T>) {
        self.q_c = q_c;
        self.angles = M::angles(&q_c, params);
        self.trig.set(&self.angles, &M::REVOLUTE);
        self.evaluate(params);
    }

    /// [`start`](Newton::start) from the joints it holds, moved to `q_c`:
    /// the sines and cosines follow by [`JointTrig::shift`] (angle addition
    /// for short moves) instead of `sin_cos`. Each move adds a unit or two
    /// in the last place to them, so a caller that moves on many times
    /// starts afresh now and then.
    pub(crate) fn move_to(&mut self, q_c: SVector<T, NC>, params: &M::Params<T>) {
        self.q_c = q_c;
        self.follow(params);
        self.evaluate(params);
    }

    /// The angles, and by [`JointTrig::shift`] their sines and cosines, moved
    /// to the joints held.
    #[inline]
    fn follow(&mut self, params: &M::Params<T>) {
        let angles = M::angles(&self.q_c, params);
        self.trig.shift_all(&self.angles, &angles, &M::REVOLUTE);
        self.angles = angles;
    }

    /// The closure at the joints held, evaluated and factored.
    fn evaluate(&mut self, params: &M::Params<T>) {
        M::closure_into(&self.q_c, &self.trig, params, &mut self.closure);
        self.qr.refactor(&self.closure.b_p);
    }

    /// Iterates to the answer (SPEC §3).
    pub(crate) fn run(
        &mut self,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, P, NC>, KinematicsError<T>> {
        let mut iterations = 0;
        let status = loop {
            let c = &self.closure;
            check_finite(c.residual.as_slice(), Input::Parameters)?;
            if c.residual.norm() <= options.tolerance {
                break FkStatus::Converged;
            }
            if iterations >= options.max_iterations {
                break FkStatus::DidNotConverge;
            }
            let step = if options.damping == T::zero() {
                // The Newton step (Gauss-Newton when R > NP).
                self.qr.solve(&c.residual)
            } else {
                let bt = c.b_p.transpose();
                let normal = bt * c.b_p
                    + SMatrix::<T, NP, NP>::identity() * (options.damping * options.damping);
                Qr::new(normal).solve(&(bt * c.residual))
            };
            if !all_finite(step.as_slice()) {
                // Either B_p is not finite, or it is exactly singular and no
                // Newton step exists.
                check_finite(c.b_p.as_slice(), Input::Parameters)?;
                break FkStatus::Singular;
            }
            for (&at, &d) in M::PASSIVE.iter().zip(step.iter()) {
                if let Some(slot) = self.q_c.get_mut(at) {
                    *slot -= d;
                }
            }
            iterations += 1;
            self.follow(params);
            self.evaluate(params);
        };
        // Singular only if σ_min(B_p) < threshold; the QR diagonal bounds
        // σ_min from above, so the SVD is needed only when that bound is small.
        let c = &self.closure;
        check_finite(c.b_p.as_slice(), Input::Parameters)?;
        let margin = options.singular_threshold * nalgebra::convert::<f64, T>(SVD_MARGIN);
        let mut status = status;
        let sigma_min = if self.qr.min_abs_diagonal() < margin {
            let sigma = conditioning(&c.b_p).sigma_min;
            if sigma < options.singular_threshold {
                status = FkStatus::Singular;
            }
            Some(sigma)
        } else {
            None
        };
        Ok(ForwardKinematics {
            branch: self.qr.determinant_sign(),
            status,
            pose: c.pose,
            q_c: self.q_c,
            iterations,
            residual: c.residual.norm(),
            sigma_min,
        })
    }
}

/// How inverse kinematics iterates, leg by leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions<T> {
    /// Iterations per leg at most.
    pub max_iterations: usize,
    /// Converged when `‖target ⊖ F_j(q_j)‖ ≤ tolerance` on the task rows.
    pub tolerance: T,
    /// Damping `λ` of the step `Jᵀ (J Jᵀ + λ² I)⁻¹ e`.
    pub damping: T,
    /// The largest change of any joint in one step (radians or lengths): a
    /// step through a near-singular Jacobian is shortened to this.
    pub max_step: T,
    /// Singular when the smallest singular value of a leg Jacobian (on the
    /// task rows) is under this: a Type I singularity.
    pub singular_threshold: T,
}

impl<T: RealField + Copy> Default for IkOptions<T> {
    /// 50 iterations, `‖e‖ ≤ 100 ε`, `λ = √ε`, steps of at most 0.5,
    /// `σ_min < √ε` singular.
    fn default() -> Self {
        let eps = T::default_epsilon();
        IkOptions {
            max_iterations: 50,
            tolerance: eps * nalgebra::convert::<f64, T>(100.0),
            damping: eps.sqrt(),
            max_step: nalgebra::convert::<f64, T>(0.5),
            singular_threshold: eps.sqrt(),
        }
    }
}

/// How an inverse kinematics solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IkStatus {
    /// Every leg reached the target.
    Converged,
    /// Leg `leg` did not within the iteration bound (the target may be out
    /// of its reach).
    DidNotConverge {
        /// The first leg that did not converge.
        leg: usize,
    },
    /// Every leg reached the target, but leg `leg`'s Jacobian is singular
    /// there (a Type I singularity).
    Singular {
        /// The worst leg.
        leg: usize,
    },
}

/// One leg's inverse kinematics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegIk<T> {
    /// Whether the leg reached the target.
    pub converged: bool,
    /// Iterations taken.
    pub iterations: usize,
    /// `‖target ⊖ F_j(q_j)‖` on the task rows at the end.
    pub residual: T,
    /// Singular values of the leg Jacobian on the task rows at the end.
    pub conditioning: Conditioning<T>,
}

/// Every leg's inverse kinematics, summarised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegsIk<T> {
    /// The first leg that did not converge, if any.
    pub failed: Option<usize>,
    /// The most iterations any leg took.
    pub iterations: usize,
    /// The largest residual.
    pub residual: T,
    /// The worst-conditioned leg.
    pub worst: LegConditioning<T>,
}

impl<T: RealField + Copy> LegsIk<T> {
    /// The summary of no leg yet.
    pub fn new() -> Self {
        LegsIk {
            failed: None,
            iterations: 0,
            residual: T::zero(),
            worst: LegConditioning {
                leg: 0,
                conditioning: Conditioning {
                    sigma_min: T::max_value().unwrap_or(T::one()),
                    sigma_max: T::zero(),
                    converged: true,
                },
            },
        }
    }

    /// Adds leg `leg`'s outcome.
    pub fn add(&mut self, leg: usize, ik: &LegIk<T>) {
        if !ik.converged && self.failed.is_none() {
            self.failed = Some(leg);
        }
        self.iterations = self.iterations.max(ik.iterations);
        self.residual = self.residual.max(ik.residual);
        if ik.conditioning.sigma_min < self.worst.conditioning.sigma_min {
            self.worst = LegConditioning {
                leg,
                conditioning: ik.conditioning,
            };
        }
    }
}

impl<T: RealField + Copy> Default for LegsIk<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// The answer of inverse kinematics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseKinematics<T, const NC: usize, const NA: usize> {
    /// How the solve ended.
    pub status: IkStatus,
    /// All joints, leg by leg.
    pub q_c: SVector<T, NC>,
    /// The actuator set points, `S_a q_c`.
    pub q_a: SVector<T, NA>,
    /// Per-leg summary.
    pub legs: LegsIk<T>,
}

pub(crate) fn inverse_kinematics<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    target: &M::Pose<T>,
    seed: &SVector<T, NC>,
    params: &M::Params<T>,
    options: &IkOptions<T>,
) -> Result<InverseKinematics<T, NC, NA>, KinematicsError<T>>
where
    M: Mechanism<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    if !M::pose_is_finite(target) {
        return Err(KinematicsError::NonFinite {
            input: Input::Target,
            index: 0,
        });
    }
    check_finite(seed.as_slice(), Input::JointValues)?;
    let mut q_c = *seed;
    let legs = M::solve_legs(target, &mut q_c, params, options);
    check_finite(q_c.as_slice(), Input::Parameters)?;
    let status = match legs.failed {
        Some(leg) => IkStatus::DidNotConverge { leg },
        None if legs.worst.conditioning.sigma_min < options.singular_threshold => {
            IkStatus::Singular {
                leg: legs.worst.leg,
            }
        }
        None => IkStatus::Converged,
    };
    Ok(InverseKinematics {
        status,
        q_c,
        q_a: M::active(&q_c),
        legs,
    })
}

/// Solves leg `L` (joints `q_c[offset..offset + N]`) for `target` on the
/// task rows, in place, by damped least squares on its Jacobian.
pub fn leg_ik<L, T, const M: usize, const N: usize, const NC: usize, const K: usize>(
    target: &PoseOf<L, T, M, N>,
    q_c: &mut SVector<T, NC>,
    offset: usize,
    params: &L::Params<T>,
    task: &[usize; K],
    options: &IkOptions<T>,
) -> LegIk<T>
where
    L: Leg<M, N>,
    T: RealField + Copy,
    PoseOf<L, T, M, N>: TaskPose<T, M>,
{
    let start = slice::<T, N, NC>(q_c, offset);
    // A closed form, where the leg has one, replaces the seed (and is then
    // checked, and polished if need be, by the iteration).
    let mut q = match L::closed_form_inverse(target, params) {
        Some(q) if q.iter().all(|v| v.is_finite()) => q,
        _ => start,
    };
    let mut iterations = 0;
    let lambda2 = options.damping * options.damping;
    let (converged, residual, jac) = loop {
        let (pose, full) = L::pose_and_jacobian(&q, params);
        let e_full = target.error(&pose);
        let e = task_rows_vector(&e_full, task);
        let jac = task_rows(&full, task);
        let residual = e.norm();
        if !residual.is_finite() {
            break (false, residual, jac);
        }
        if residual <= options.tolerance {
            break (true, residual, jac);
        }
        if iterations >= options.max_iterations {
            break (false, residual, jac);
        }
        let jjt = jac * jac.transpose() + SMatrix::<T, K, K>::identity() * lambda2;
        let mut step = jac.transpose() * Qr::new(jjt).solve(&e);
        if !all_finite(step.as_slice()) {
            break (false, residual, jac);
        }
        let largest = step.amax();
        if largest > options.max_step {
            step *= options.max_step / largest;
        }
        q += step;
        iterations += 1;
    };
    // Revolute joints end within π of where they started, not wound up.
    for (i, joint) in L::JOINTS.iter().enumerate() {
        if joint.kind == JointKind::Revolute
            && let (Some(v), Some(&s)) = (q.get_mut(i), start.get(i))
        {
            *v = s + wrap_angle(*v - s);
        }
    }
    for (i, &v) in q.iter().enumerate() {
        if let Some(slot) = q_c.get_mut(offset + i) {
            *slot = v;
        }
    }
    LegIk {
        converged,
        iterations,
        residual,
        conditioning: conditioning(&jac),
    }
}

/// The singular values of leg `L`'s Jacobian on the task rows.
pub fn leg_jacobian_conditioning<
    L,
    T,
    const M: usize,
    const N: usize,
    const NC: usize,
    const K: usize,
>(
    q_c: &SVector<T, NC>,
    offset: usize,
    params: &L::Params<T>,
    task: &[usize; K],
) -> Conditioning<T>
where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let full = L::jacobian(&slice::<T, N, NC>(q_c, offset), params);
    conditioning(&task_rows(&full, task))
}

/// The rows `task` of a leg Jacobian (zeros for rows out of range).
pub(crate) fn task_rows<T: RealField + Copy, const M: usize, const N: usize, const K: usize>(
    full: &SMatrix<T, M, N>,
    task: &[usize; K],
) -> SMatrix<T, K, N> {
    SMatrix::from_fn(|i, k| {
        task.get(i)
            .and_then(|&r| full.get((r, k)))
            .copied()
            .unwrap_or_else(T::zero)
    })
}

/// The entries `task` of a task-space vector.
fn task_rows_vector<T: RealField + Copy, const M: usize, const K: usize>(
    full: &SVector<T, M>,
    task: &[usize; K],
) -> SVector<T, K> {
    SVector::from_fn(|i, _| {
        task.get(i)
            .and_then(|&r| full.get(r))
            .copied()
            .unwrap_or_else(T::zero)
    })
}
