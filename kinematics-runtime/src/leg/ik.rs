//! A leg's own inverse kinematics: damped least squares on its Jacobian's
//! task rows, after its closed form where it has one, and the conditioning
//! of that Jacobian (the distance to a Type I singularity).

use nalgebra::{RealField, SMatrix, SVector};

use super::select::{slice, task_rows, task_rows_vector};
use super::{JointKind, Leg, PoseOf};
use crate::error::all_finite;
use crate::linalg::{Conditioning, Qr, conditioning};
use crate::pose::{TaskPose, wrap_angle};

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

/// Which leg is worst conditioned, and how badly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegConditioning<T> {
    /// Index of the leg (declaration order, from 0).
    pub leg: usize,
    /// Singular values of that leg's Jacobian on the task rows.
    pub conditioning: Conditioning<T>,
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
