//! A leg's own inverse kinematics: damped least squares on its Jacobian's
//! task rows, after its closed form where it has one, and the conditioning
//! of that Jacobian (the distance to a Type I singularity).

use nalgebra::{RealField, SMatrix, SVector};

use super::closed_form::Choice;
use super::select::{slice, task_rows, task_rows_vector};
use super::{Joint, JointKind, Leg, PoseOf, SpaceKind, TaskSpace};
use crate::error::all_finite;
use crate::linalg::{Conditioning, Qr, conditioning};
use crate::pose::{TaskPose, wrap_angle};
use crate::scalar::{larger, smaller};
use crate::stopping::relative_size;

/// How inverse kinematics iterates, leg by leg.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct IkOptions<T> {
    /// Iterations per leg at most, besides as many as the way to the target
    /// takes in steps of `max_step` (`‖e‖ / max_step` at the start), so that
    /// a far target that is reachable is reached.
    pub max_iterations: usize,
    /// Converged when each task row of `target ⊖ F_j(q_j)` is within
    /// `tolerance` of the target's coordinate on it, relative (absolute
    /// under one: `|eᵢ| ≤ tolerance · max(|xᵢ|, 1)`), so the same in any
    /// unit of length.
    pub tolerance: T,
    /// Damping `λ` of the step `Jᵀ (J Jᵀ + λ² I)⁻¹ e`.
    pub damping: T,
    /// The largest change of any joint in one step (radians or lengths): a
    /// step through a near-singular Jacobian is shortened to this.
    pub max_step: T,
    /// Whether legs with a closed-form inverse ([`closed_form`](crate::closed_form))
    /// use it; off, every leg iterates from its seed.
    pub closed_form: bool,
    /// Whether each leg Jacobian's singular values are computed at the
    /// answer (an SVD per leg), for [`LegIk::conditioning`] and
    /// [`IkStatus::Singular`](crate::IkStatus::Singular). Off, inverse
    /// kinematics takes no SVD and reports neither.
    pub singularity_report: bool,
    /// Singular when the smallest singular value of a leg Jacobian (on the
    /// task rows) is under this: a Type I singularity (with
    /// `singularity_report`).
    pub singular_threshold: T,
}

impl<T: RealField + Copy> Default for IkOptions<T> {
    /// 50 iterations, errors within `100 ε`, `λ = √ε`, steps of at most 0.5, closed
    /// forms used, no singularity report (`σ_min < √ε` singular when it is asked for).
    fn default() -> Self {
        let eps = T::default_epsilon();
        IkOptions {
            max_iterations: 50,
            tolerance: eps * nalgebra::convert::<f64, T>(100.0),
            damping: crate::scalar::sqrt(eps),
            max_step: nalgebra::convert::<f64, T>(0.5),
            closed_form: true,
            singularity_report: false,
            singular_threshold: crate::scalar::sqrt(eps),
        }
    }
}

/// Which leg is worst conditioned, and how badly.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct LegConditioning<T> {
    /// Index of the leg (declaration order, from 0).
    pub leg: usize,
    /// Singular values of that leg's Jacobian on the task rows.
    pub conditioning: Conditioning<T>,
}

/// One leg's inverse kinematics.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::SerdeScalar",
        deserialize = "T: crate::SerdeScalar, 'de: 'static"
    ))
)]
pub struct LegIk<T> {
    /// Whether the leg reached the target.
    pub converged: bool,
    /// Iterations taken.
    pub iterations: usize,
    /// `‖target ⊖ F_j(q_j)‖` on the task rows at the end; zero, with no
    /// iteration, where the leg's closed form solved them exactly.
    pub residual: T,
    /// Singular values of the leg Jacobian on the task rows at the end,
    /// when [`IkOptions::singularity_report`] asks for them.
    pub conditioning: Option<Conditioning<T>>,
    /// The first joint (its index in `q_c`) whose declared working mode
    /// the answer is not in, after a second try from the mirrored joints.
    pub other_branch: Option<usize>,
    /// The first joint outside its declared travel.
    pub outside: Option<OutsideLimits<T>>,
}

/// A joint outside its declared travel (`limits(lower, upper)` in `leg!`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct OutsideLimits<T> {
    /// Its index in `q_c`.
    pub joint: usize,
    /// Its name in the leg's declaration.
    pub name: &'static str,
    /// Its value (for a revolute joint, the turn of it nearest the travel).
    pub value: T,
    /// The travel's lower end.
    pub lower: T,
    /// The travel's upper end.
    pub upper: T,
}

/// Every leg's inverse kinematics, summarised.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::SerdeScalar",
        deserialize = "T: crate::SerdeScalar, 'de: 'static"
    ))
)]
pub struct LegsIk<T> {
    /// The first leg that did not converge, if any.
    pub failed: Option<usize>,
    /// The most iterations any leg took.
    pub iterations: usize,
    /// The largest residual.
    pub residual: T,
    /// The worst-conditioned leg, when [`IkOptions::singularity_report`]
    /// asks for it.
    pub worst: Option<LegConditioning<T>>,
    /// The first leg not in its declared working mode, and the joint (in
    /// `q_c`) that says so.
    pub other_branch: Option<(usize, usize)>,
    /// The first leg with a joint outside its travel, and that joint.
    pub outside: Option<(usize, OutsideLimits<T>)>,
}

impl<T: RealField + Copy> LegsIk<T> {
    /// The summary of no leg yet.
    pub fn new() -> Self {
        LegsIk {
            failed: None,
            iterations: 0,
            residual: T::zero(),
            worst: None,
            other_branch: None,
            outside: None,
        }
    }

    /// Adds leg `leg`'s outcome.
    pub fn add(&mut self, leg: usize, ik: &LegIk<T>) {
        if !ik.converged && self.failed.is_none() {
            self.failed = Some(leg);
        }
        if let (Some(joint), None) = (ik.other_branch, self.other_branch) {
            self.other_branch = Some((leg, joint));
        }
        if let (Some(outside), None) = (ik.outside, self.outside) {
            self.outside = Some((leg, outside));
        }
        self.iterations = self.iterations.max(ik.iterations);
        self.residual = self.residual.max(ik.residual);
        if let Some(conditioning) = ik.conditioning
            && self
                .worst
                .is_none_or(|w| conditioning.sigma_min < w.conditioning.sigma_min)
        {
            self.worst = Some(LegConditioning { leg, conditioning });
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
    joints: &[Joint; NC],
    params: &L::Params<T>,
    task: &[usize; K],
    options: &IkOptions<T>,
) -> LegIk<T>
where
    L: Leg<M, N>,
    T: RealField + Copy,
    PoseOf<L, T, M, N>: TaskPose<T, M>,
{
    // The leg's joints as the mechanism has them: its declaration's, with
    // the working modes the mechanism sets.
    let leg: &[Joint; N] = joints
        .get(offset..offset + N)
        .and_then(|j| j.try_into().ok())
        .unwrap_or(&L::JOINTS);
    // A seed that is not finite is unknown (forward kinematics from a pose
    // knows the actuators, not the passive joints): a closed form's
    // solutions are not told apart by it, and an iteration starts it well
    // inside its joint's working mode, or at zero.
    let seed = slice::<T, N, NC>(q_c, offset);
    let mut start = seed;
    for (v, joint) in start.iter_mut().zip(leg) {
        if !v.is_finite() {
            *v = joint.branch.map_or(T::zero(), |b| b.inside(joint.kind));
        }
    }
    // A closed form, where the leg has one, offers every solution and the
    // best is taken: when it solves the task rows exactly it is the answer,
    // otherwise it is checked, and polished if need be, by the iteration.
    let mut choice = Choice::new(leg, seed);
    if options.closed_form {
        L::closed_form_inverse(target, params, &mut choice);
    }
    let planar = <L::Space as TaskSpace<M>>::KIND == SpaceKind::Planar;
    let answer = match (choice.best(), L::CLOSED_FORM) {
        (Some(q), Some(solves)) if solves.rows(planar, task) => Iterated {
            q,
            converged: true,
            iterations: 0,
            residual: T::zero(),
            jacobian: None,
            clean: choice.best_is_clean(),
        },
        (Some(q), _) => iterate::<L, T, M, N, K>(target, q, params, task, options),
        (None, _) => iterate_in_mode::<L, T, M, N, K>(target, start, leg, params, task, options),
    };
    let mut q = answer.q;
    // Revolute joints end within π of where they started, not wound up, or
    // on the turn that is within their travel.
    for (i, joint) in leg.iter().take(N).enumerate() {
        if joint.kind == JointKind::Revolute
            && let (Some(v), Some(&s)) = (q.get_mut(i), start.get(i))
        {
            *v = s + wrap_angle(*v - s);
            if let Some(limits) = joint.limits {
                *v = within_turn(*v, limits);
            }
        }
    }
    for (i, &v) in q.iter().enumerate() {
        if let Some(slot) = q_c.get_mut(offset + i) {
            *slot = v;
        }
    }
    LegIk {
        converged: answer.converged,
        iterations: answer.iterations,
        residual: answer.residual,
        conditioning: options.singularity_report.then(|| {
            let jacobian = answer
                .jacobian
                .unwrap_or_else(|| task_rows(&L::jacobian(&q, params), task));
            conditioning(&jacobian)
        }),
        // (Checked only where the closed form's choice has not already.)
        other_branch: (!answer.clean)
            .then(|| other_branch(leg, &q).map(|i| offset + i))
            .flatten(),
        outside: (!answer.clean)
            .then(|| outside_limits(leg, q.as_slice()))
            .flatten()
            .map(|mut o| {
                o.joint += offset;
                o
            }),
    }
}

/// The iteration from `first`, and when it ends on the other side of a
/// declared working mode, again from the joints that say so mirrored (an
/// elbow's angle negated, which starts the iteration bent the declared
/// way), then from those mirrored and the revolute joints before them half
/// a turn round (a strut's base joint, which then points the strut the
/// declared way). A start on the wrong side may also not converge at all:
/// then the same from the start.
fn iterate_in_mode<L, T, const M: usize, const N: usize, const K: usize>(
    target: &PoseOf<L, T, M, N>,
    first: SVector<T, N>,
    leg: &[Joint],
    params: &L::Params<T>,
    task: &[usize; K],
    options: &IkOptions<T>,
) -> Iterated<T, N, K>
where
    L: Leg<M, N>,
    T: RealField + Copy,
    PoseOf<L, T, M, N>: TaskPose<T, M>,
{
    let mut answer = iterate::<L, T, M, N, K>(target, first, params, task, options);
    let mut tries = 0;
    while tries < 2 && (!answer.converged || other_branch(leg, &answer.q).is_some()) {
        let base = if answer.converged { answer.q } else { first };
        let Some(first_wrong) = other_branch(leg, &base) else {
            break;
        };
        let mut restart = base;
        for (i, joint) in leg.iter().take(N).enumerate() {
            let Some(v) = restart.get_mut(i) else {
                continue;
            };
            if joint.branch.is_some_and(|b| !b.holds(joint.kind, *v)) {
                *v = -*v;
            } else if tries == 1 && i < first_wrong && joint.kind == JointKind::Revolute {
                *v += T::pi();
            }
        }
        tries += 1;
        let again = iterate::<L, T, M, N, K>(target, restart, params, task, options);
        let iterations = answer.iterations + again.iterations;
        if again.converged && other_branch(leg, &again.q).is_none() {
            answer = again;
        }
        answer.iterations = iterations;
    }
    answer
}

/// Where one run of the iteration ended.
struct Iterated<T, const N: usize, const K: usize> {
    q: SVector<T, N>,
    converged: bool,
    iterations: usize,
    residual: T,
    /// The Jacobian's task rows at `q`, where the iteration took it.
    jacobian: Option<SMatrix<T, K, N>>,
    /// Known to be in every declared working mode and within every
    /// travel (the closed form's choice scored it so).
    clean: bool,
}

/// Damped least squares from `q` on the task rows of leg `L`'s Jacobian,
/// each step scaled so that no joint moves more than the bound.
fn iterate<L, T, const M: usize, const N: usize, const K: usize>(
    target: &PoseOf<L, T, M, N>,
    mut q: SVector<T, N>,
    params: &L::Params<T>,
    task: &[usize; K],
    options: &IkOptions<T>,
) -> Iterated<T, N, K>
where
    L: Leg<M, N>,
    T: RealField + Copy,
    PoseOf<L, T, M, N>: TaskPose<T, M>,
{
    let mut iterations = 0;
    // The bound on iterations, and as many more as the way to the target
    // takes in steps of at most `max_step`: a far target is not cut short.
    // Counted in `T`, so that an `f32` target emulates no `f64`.
    let mut way = None;
    let mut beyond = T::zero();
    let lambda2 = options.damping * options.damping;
    let (converged, residual, jacobian) = loop {
        let (pose, full) = L::pose_and_jacobian(&q, params);
        let e_full = target.error(&pose);
        let e = task_rows_vector(&e_full, task);
        let jac = task_rows(&full, task);
        let residual = e.norm();
        if !residual.is_finite() {
            break (false, residual, jac);
        }
        let size = task_rows_vector(&target.magnitudes(), task);
        if relative_size(e.as_slice(), size.as_slice()) <= options.tolerance {
            break (true, residual, jac);
        }
        let way = *way.get_or_insert_with(|| {
            // Within 0 and a million steps; NaN is none.
            let steps = larger(T::zero(), residual / options.max_step);
            smaller(steps, nalgebra::convert::<f64, T>(1e6))
        });
        if iterations >= options.max_iterations {
            // `beyond` whole steps are `floor(way)` once `beyond + 1 > way`.
            if beyond + T::one() > way {
                break (false, residual, jac);
            }
            beyond += T::one();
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
    Iterated {
        q,
        converged,
        iterations,
        residual,
        jacobian: Some(jacobian),
        clean: false,
    }
}

/// The first of a leg's `joints` whose value in `q` is not in its declared
/// working mode.
fn other_branch<T: RealField + Copy, const N: usize>(
    joints: &[Joint],
    q: &SVector<T, N>,
) -> Option<usize> {
    joints
        .iter()
        .zip(q.iter())
        .position(|(joint, &v)| joint.branch.is_some_and(|b| !b.holds(joint.kind, v)))
}

/// The first of `joints` whose value in `q` is outside its declared
/// travel (a revolute joint's on the turn nearest it), with its index in
/// `q`.
pub(crate) fn outside_limits<T: RealField + Copy>(
    joints: &[Joint],
    q: &[T],
) -> Option<OutsideLimits<T>> {
    joints
        .iter()
        .zip(q.iter())
        .enumerate()
        .find_map(|(i, (joint, &value))| {
            let limits = joint.limits?;
            let value = match joint.kind {
                JointKind::Revolute => within_turn(value, limits),
                JointKind::Prismatic => value,
            };
            let (lower, upper) = (
                nalgebra::convert::<f64, T>(limits.lower),
                nalgebra::convert::<f64, T>(limits.upper),
            );
            (value < lower || value > upper).then_some(OutsideLimits {
                joint: i,
                name: joint.name,
                value,
                lower,
                upper,
            })
        })
}

/// The turn `v + 2πk` of a revolute joint's value that is within
/// `limits`, or, when none is, the one nearest them.
pub(crate) fn within_turn<T: RealField + Copy>(v: T, limits: super::Limits) -> T {
    let (lower, upper) = (
        nalgebra::convert::<f64, T>(limits.lower),
        nalgebra::convert::<f64, T>(limits.upper),
    );
    let middle = (lower + upper) * nalgebra::convert::<f64, T>(0.5);
    let near = middle + wrap_angle(v - middle);
    if near >= lower && near <= upper {
        near
    } else if v >= lower && v <= upper {
        v
    } else {
        near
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
