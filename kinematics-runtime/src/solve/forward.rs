//! Forward kinematics: Newton on the closure from a guess of the passive
//! joints (docs/math.md, "Forward kinematics"), Gauss-Newton in least
//! squares when the actuators are redundant, bounded, with a typed
//! outcome.

use nalgebra::{RealField, SMatrix, SVector};

use crate::error::KinematicsError;
use crate::leg::{JointTrig, outside_limits, select};
use crate::linalg::{BlockQr, Qr, gated_sigma_min};
use crate::mechanism::{Closure, Layout};
use crate::stopping::{Corrections, closes, reach, relative_size};

/// How forward kinematics iterates.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct FkOptions<T> {
    /// Newton iterations at most.
    pub max_iterations: usize,
    /// Converged when the Newton correction of each passive joint (of
    /// each coordinate of the pose, on the pose) is within `tolerance` of
    /// its value, relative (absolute under one: `|Δᵢ| ≤ tolerance ·
    /// max(|xᵢ|, 1)`), or where rounding keeps a correction within `√ε`
    /// from shrinking (docs/math.md, "When Newton stops"). The same in any
    /// unit of length.
    pub tolerance: T,
    /// Levenberg-Marquardt damping `μ` of the step `(B_pᵀB_p + μ²I)⁻¹ B_pᵀ r`;
    /// zero for the plain Newton step `B_p⁻¹ r`.
    pub damping: T,
    /// Singular when `σ_min(B_p)` is under this.
    pub singular_threshold: T,
    /// The largest change of any passive joint in one step (radians or
    /// lengths): a longer step is shortened to this, and a step that makes
    /// the residual larger is halved, up to four times. Far guesses then
    /// walk to the solution instead of jumping past it.
    pub max_step: T,
}

impl<T: RealField + Copy> Default for FkOptions<T> {
    /// 50 iterations, corrections within `4 ε` and at least `2·10⁻¹⁴`
    /// (`4.8·10⁻⁷` in `f32`, `2·10⁻¹⁴` in `f64`), no damping, `σ_min < √ε`
    /// singular, steps of at most 0.5.
    fn default() -> Self {
        let eps = T::default_epsilon();
        FkOptions {
            max_iterations: 50,
            tolerance: (eps * nalgebra::convert::<f64, T>(4.0))
                .max(nalgebra::convert::<f64, T>(2e-14)),
            damping: T::zero(),
            singular_threshold: crate::scalar::sqrt(eps),
            max_step: nalgebra::convert::<f64, T>(0.5),
        }
    }
}

/// How a forward kinematics solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum FkStatus {
    /// Newton's correction met the tolerance (or rounding stopped it
    /// shrinking: [`FkOptions::tolerance`]), away from any singularity.
    Converged,
    /// The iteration bound was reached first.
    DidNotConverge,
    /// `σ_min(B_p)` is under the threshold (a Type II singularity): the pose
    /// returned closes the loop but is not determined by `q_a` alone.
    Singular,
    /// Converged, but on another assembly mode than the previous cycle's:
    /// the sign of `det B_p` flipped (only from
    /// [`Kinematics::forward_kinematics_tracking`](crate::Kinematics::forward_kinematics_tracking)).
    AssemblyModeChanged,
    /// Converged, but a joint of the answer is outside its declared travel
    /// (`limits(…)` in `leg!`): a configuration the robot cannot be at.
    /// [`Kinematics::outside_limits`](crate::Kinematics::outside_limits)
    /// names the joint, its value and travel.
    OutsideLimits,
    /// The actuator values are inconsistent: with more actuators than
    /// degrees of freedom (closure equations outnumbering the passive
    /// joints), no passive joints close the loop at these `q_a`. The answer
    /// is the least-squares one, where the Gauss-Newton corrections have
    /// stopped with `‖r‖` more than `ε^¾` of the closure's reach
    /// (docs/math.md, "When Newton stops"), and `residual` is how far it is
    /// from closing.
    Inconsistent,
}

impl<T, P, const NC: usize> ForwardKinematics<T, P, NC> {
    /// Whether the loop closed in another assembly mode than `branch` (a
    /// sign of `det B_p`; `0`, unknown, is no other mode).
    pub fn changed_mode_from(&self, branch: i8) -> bool {
        self.status.closed() && branch != 0 && self.branch != 0 && self.branch != branch
    }
}

impl FkStatus {
    /// Whether the loop closed: converged, in the travel or not.
    pub fn closed(self) -> bool {
        matches!(self, FkStatus::Converged | FkStatus::OutsideLimits)
    }
}

/// The answer of forward kinematics, with how it was reached.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct ForwardKinematics<T, P, const NC: usize> {
    /// How the solve ended.
    pub status: FkStatus,
    /// The platform pose at `q_c`.
    pub pose: P,
    /// All joints: `q_a` as given, `q_p` as solved.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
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
    /// `σ_min`, under [`svd_margin`](crate::svd_margin) times the threshold). `None`: `B_p` is
    /// clearly regular, and the SVD was not paid for.
    pub sigma_min: Option<T>,
}

/// The answer of a homotopy, if it reached the end.
type Homotopy<T, P, const NC: usize> =
    Result<Option<ForwardKinematics<T, P, NC>>, KinematicsError<T>>;

/// Newton's iteration on the closure, in place: the joints, the closure
/// at them and its factored `B_p`. At the end it holds the closure at the
/// answer, factored, which is what `J_c` and `J̇_c` need next.
#[derive(Clone, Debug)]
pub(crate) struct Newton<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
> where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    pub(crate) q_c: SVector<T, NC>,
    /// The legs' angles at `q_c`, and their sines and cosines.
    pub(crate) angles: SVector<T, NC>,
    pub(crate) trig: JointTrig<T, NC>,
    pub(crate) closure: Closure<T, M::Pose<T>, K, NA, NP, R>,
    pub(crate) qr: BlockQr<T, M, K, R, NP>,
}

/// Newton on the closure for every mechanism, so that no call spells the
/// sizes: `Self::newton()` is [`Newton::zeroed`].
pub(crate) trait NewtonOf<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Layout<K, NC, NA, NP, R>
{
    /// A solver with everything zero, to be started from a guess.
    #[inline(always)]
    fn newton<T: RealField + Copy>() -> Newton<Self, T, K, NC, NA, NP, R> {
        Newton::zeroed()
    }
}

impl<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    NewtonOf<K, NC, NA, NP, R> for M
where
    M: Layout<K, NC, NA, NP, R>,
{
}

impl<M, T, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Newton<M, T, K, NC, NA, NP, R>
where
    M: Layout<K, NC, NA, NP, R>,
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

    /// Starts again from `q_c`: the closure there, evaluated and factored.
    pub(crate) fn start(&mut self, q_c: SVector<T, NC>, params: &M::Params<T>) {
        self.q_c = q_c;
        self.angles = M::leg_angles(&q_c, params);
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
        let angles = M::leg_angles(&self.q_c, params);
        self.trig.shift_all(&self.angles, &angles, &M::REVOLUTE);
        self.angles = angles;
    }

    /// The closure at the joints held, evaluated and factored.
    fn evaluate(&mut self, params: &M::Params<T>) {
        M::fill_closure(&self.q_c, &self.trig, params, &mut self.closure);
        self.qr.refactor(&self.closure.b_p);
    }

    /// The passive joints moved by `sign · step`, and the closure there.
    #[inline]
    fn move_passive(&mut self, step: &SVector<T, NP>, sign: T, params: &M::Params<T>) {
        for (&at, &d) in M::PASSIVE.iter().zip(step.iter()) {
            if let Some(slot) = self.q_c.get_mut(at) {
                *slot += sign * d;
            }
        }
        self.follow(params);
        self.evaluate(params);
    }

    /// A Newton homotopy from the joints `from` to the actuators `q_a`
    /// (docs/math.md, "Working modes, travel, and forward kinematics from
    /// a pose"): with `q_a⁰`, `r⁰` the actuators and closure at `from`,
    /// `r(q_a⁰ + t (q_a − q_a⁰), q_p) = (1 − t) r⁰` solved for `t` from 0 to
    /// 1, each step from the last two answers' secant, doubled after a success and
    /// halved after a failure or a change of assembly mode, down to
    /// `1/1024` of the way. The answer at `q_a` in `from`'s assembly mode,
    /// or `None`.
    pub(crate) fn homotopy(
        &mut self,
        from: SVector<T, NC>,
        q_a: &SVector<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Homotopy<T, M::Pose<T>, NC> {
        self.start(from, params);
        self.homotopy_from_here(q_a, params, options)
    }

    /// [`homotopy`](Newton::homotopy) from the joints the iteration was
    /// started at (and their closure, already evaluated and factored).
    pub(crate) fn homotopy_from_here(
        &mut self,
        q_a: &SVector<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Homotopy<T, M::Pose<T>, NC> {
        let from = self.q_c;
        let r_0 = self.closure.residual;
        let mut mode = self.qr.determinant_sign();
        let start = select(&from, &M::ACTIVE);
        let (mut done, mut step) = (T::zero(), nalgebra::convert::<f64, T>(0.25));
        let smallest = nalgebra::convert::<f64, T>(1.0 / 1024.0);
        // The last two answers on the path, for a secant prediction.
        let (mut last, mut before, mut last_t, mut before_t) = (from, from, T::zero(), T::zero());
        while step >= smallest {
            let t = (done + step).min(T::one());
            let at = start + (q_a - start) * t;
            let mut q_p = select(&last, &M::PASSIVE);
            if last_t > before_t {
                let slope = (t - last_t) / (last_t - before_t);
                let mut moved = q_p - select(&before, &M::PASSIVE);
                M::within_half_turns(&mut moved);
                q_p += moved * slope;
            }
            self.start(M::compose_joints(&at, &q_p), params);
            let offset = r_0 * (T::one() - t);
            let mut fk = self.run_to(params, options, (t < T::one()).then_some(&offset))?;
            if fk.status.closed() && !fk.changed_mode_from(mode) {
                if t >= T::one() {
                    // Each passive revolute joint on its turn nearest where
                    // the path started, however the steps turned it.
                    M::unwind(&mut self.q_c, &from);
                    fk.q_c = self.q_c;
                    return Ok(Some(fk));
                }
                (before, before_t) = (last, last_t);
                (done, last, last_t, mode) = (t, fk.q_c, t, fk.branch);
                step += step;
            } else {
                step *= nalgebra::convert::<f64, T>(0.5);
            }
        }
        Ok(None)
    }

    /// Iterates to the answer.
    pub(crate) fn run(
        &mut self,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<ForwardKinematics<T, M::Pose<T>, NC>, KinematicsError<T>> {
        self.run_to(params, options, None)
    }

    /// Iterates to where the closure is `offset` instead of zero (a step
    /// of a Newton homotopy), or zero with none.
    #[inline]
    pub(crate) fn run_to(
        &mut self,
        params: &M::Params<T>,
        options: &FkOptions<T>,
        offset: Option<&SVector<T, R>>,
    ) -> Result<ForwardKinematics<T, M::Pose<T>, NC>, KinematicsError<T>> {
        let left = |closure: &Closure<T, M::Pose<T>, K, NA, NP, R>| match offset {
            Some(o) => closure.residual - o,
            None => closure.residual,
        };
        let start = self.q_c;
        let mut iterations = 0;
        let mut corrections = Corrections::new();
        let mut norm = crate::scalar::norm(&left(&self.closure));
        let status = loop {
            let c = &self.closure;
            M::check_kinematics(c.residual.as_slice(), params)?;
            let residual = left(c);
            // The Newton correction (Gauss-Newton when R > NP), whose
            // size says how far the answer is.
            let correction = self.qr.solve(&residual);
            let q_p = select(&self.q_c, &M::PASSIVE);
            let size = relative_size(correction.as_slice(), q_p.as_slice());
            if !size.is_finite() {
                // Either B_p is not finite, or it is exactly singular and no
                // Newton step exists.
                M::check_kinematics(c.b_p.as_slice(), params)?;
                break FkStatus::Singular;
            }
            if corrections.stop(size, options.tolerance) {
                // With more equations than unknowns, the corrections stop
                // where the residual is orthogonal to the columns of B_p:
                // the least-squares answer, which closes the loop only if
                // the actuators agree.
                let reach = || reach(c.b_p.as_slice().chunks_exact(R), q_p.as_slice());
                break if R > NP && !closes(norm, reach()) {
                    FkStatus::Inconsistent
                } else {
                    FkStatus::Converged
                };
            }
            if self.qr.rank_lost() {
                // B_p is singular to rounding: the correction is noise
                // along the direction it lost, and no step is taken.
                break FkStatus::Singular;
            }
            if iterations >= options.max_iterations {
                break FkStatus::DidNotConverge;
            }
            let mut step = if options.damping == T::zero() {
                correction
            } else {
                damped_step(&c.b_p, &residual, options.damping)
            };
            let largest = step.amax();
            if largest > options.max_step {
                step *= options.max_step / largest;
            }
            self.move_passive(&step, -T::one(), params);
            iterations += 1;
            // A step that made the residual larger goes half as far (but
            // within rounding's reach, where the residual is noise).
            let mut halvings = 0;
            let mut moved = crate::scalar::norm(&left(&self.closure));
            while moved > norm && halvings < 4 && !corrections.in_rounding(size) {
                step *= nalgebra::convert::<f64, T>(0.5);
                self.move_passive(&step, T::one(), params);
                moved = crate::scalar::norm(&left(&self.closure));
                halvings += 1;
            }
            norm = moved;
        };
        // However far Newton turned a passive revolute joint, on its turn
        // nearest the start (the closure and sines and cosines held are
        // periodic in it; the next move takes fresh ones past a turn).
        M::unwind(&mut self.q_c, &start);
        // Singular only if σ_min(B_p) < threshold; the QR diagonal bounds
        // σ_min from above, so the SVD is needed only when that bound is small.
        let c = &self.closure;
        M::check_kinematics(c.b_p.as_slice(), params)?;
        let sigma_min = gated_sigma_min(
            self.qr.min_abs_diagonal(),
            &c.b_p,
            options.singular_threshold,
        );
        let status = match sigma_min {
            Some(sigma) if sigma < options.singular_threshold => FkStatus::Singular,
            _ if status == FkStatus::Converged
                && outside_limits(&M::JOINTS, self.q_c.as_slice()).is_some() =>
            {
                FkStatus::OutsideLimits
            }
            _ => status,
        };
        Ok(ForwardKinematics {
            branch: self.qr.determinant_sign(),
            status,
            pose: c.pose,
            q_c: self.q_c,
            iterations,
            residual: crate::scalar::norm(&left(c)),
            sigma_min,
        })
    }
}

/// The Levenberg-Marquardt step `(B_pᵀB_p + μ²I)⁻¹ B_pᵀ r`. Its own frame:
/// the normal matrix and its factorisation (`NP × NP` twice, 7 KB for the
/// Stewart platform in `f32`) are on the stack only while it runs, not
/// through every undamped Newton iteration.
#[inline(never)]
fn damped_step<T: RealField + Copy, const R: usize, const NP: usize>(
    b_p: &SMatrix<T, R, NP>,
    residual: &SVector<T, R>,
    damping: T,
) -> SVector<T, NP> {
    let bt = b_p.transpose();
    let normal = bt * b_p + SMatrix::<T, NP, NP>::identity() * (damping * damping);
    Qr::new(normal).solve(&(bt * residual))
}
