//! The trait that every generated leg implements, and the task spaces.
//!
//! A leg is a serial chain from the base to the moving platform. Its sizes
//! are const generics (`M` task rows, `N` joints) so that everything it
//! returns is a fixed-size nalgebra matrix on the stack.

use core::fmt::Debug;

use nalgebra::{RealField, SMatrix, SVector};

use crate::pose::{PlanarPose, SpatialPose};

/// Whether a task space is the plane or space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SpaceKind {
    /// SE(2): pose `(x, y, φ)`, 3 task rows.
    Planar,
    /// SE(3): pose `(p, R)`, 6 task rows (3 linear, 3 angular).
    Spatial,
}

/// A task space of `M` rows and the pose type a leg in it returns.
pub trait TaskSpace<const M: usize> {
    /// The pose of a leg's end frame.
    type Pose<T: RealField + Copy>: Copy + Debug + PartialEq;
    /// Which space this is.
    const KIND: SpaceKind;
}

/// The plane: pose `(x, y, φ)`, Jacobian rows `∂(x, y, φ)/∂q`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Planar;

impl TaskSpace<3> for Planar {
    type Pose<T: RealField + Copy> = PlanarPose<T>;
    const KIND: SpaceKind = SpaceKind::Planar;
}

/// Space: pose `(p, R)`, Jacobian rows `∂p/∂q` over the world-frame angular
/// velocity columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Spatial;

impl TaskSpace<6> for Spatial {
    type Pose<T: RealField + Copy> = SpatialPose<T>;
    const KIND: SpaceKind = SpaceKind::Spatial;
}

/// The kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// A rotation by the joint value (radians) about a unit axis.
    Revolute,
    /// A translation by the joint value along a unit axis.
    Prismatic,
}

/// What the runtime knows of one joint of a leg.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Joint {
    /// The joint's name in the leg declaration.
    pub name: &'static str,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Whether the joint is actuated.
    pub active: bool,
}

/// The sines and cosines of the angles at a leg's (or a mechanism's)
/// revolute joints ([`Leg::angles`]: the joints' own values in space, the
/// frames' absolute angles in the plane): what the legs' `_with` functions
/// take. Computed once where a mechanism's legs are evaluated, they serve
/// every function evaluated there (the closure and its rates), and follow
/// the angles through a Newton step by [`shift`](JointTrig::shift) instead
/// of new `sin_cos` calls.
///
/// Entries of prismatic joints are `0` and `1` and are never read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTrig<T, const N: usize> {
    /// `sin φ_i` for each revolute joint `i`.
    pub sin: SVector<T, N>,
    /// `cos φ_i` for each revolute joint `i`.
    pub cos: SVector<T, N>,
}

/// Steps at most this long (radians) are taken by angle addition with
/// `sin δ ≈ δ − δ³/6 + δ⁵/120` and `1 − cos δ ≈ δ²/2 − δ⁴/24 + δ⁶/720`,
/// whose truncation (`δ⁷/5040` and `δ⁸/40320`, under `3·10⁻¹⁸`) is below
/// rounding in `f64`; longer ones by `sin_cos` of the new value. Newton's
/// steps, and a joint's motion over one cycle of a fast control loop, are
/// shorter.
pub(crate) const SERIES_STEP: f64 = 1e-2;

/// Steps at most this long take the series' first terms only,
/// `sin δ ≈ δ − δ³/6` and `1 − cos δ ≈ δ²/2` (truncation under `5·10⁻¹⁸`):
/// a Newton iteration's last steps, and most cycles' moves.
const SHORT_STEP: f64 = 1e-4;

impl<T: RealField + Copy, const N: usize> JointTrig<T, N> {
    /// The sines (`0`) and cosines (`1`) of zero angles.
    pub fn zeroed() -> Self {
        JointTrig {
            sin: SVector::zeros(),
            cos: SVector::repeat(T::one()),
        }
    }

    /// `sin φ_i`, `cos φ_i` of the angles `φ` at the joints flagged `revolute`.
    pub fn of(q: &SVector<T, N>, revolute: &[bool; N]) -> Self {
        let mut trig = Self::zeroed();
        trig.set(q, revolute);
        trig
    }

    /// [`of`](JointTrig::of) in place: the entries of the joints flagged
    /// `revolute` from `q`, the others left as they are.
    pub fn set(&mut self, q: &SVector<T, N>, revolute: &[bool; N]) {
        let slots = self.sin.iter_mut().zip(self.cos.iter_mut());
        for ((s, c), (&q, _)) in slots.zip(q.iter().zip(revolute)).filter(|(_, (_, r))| **r) {
            (*s, *c) = q.sin_cos();
        }
    }

    /// Joint `i` moved by `delta` to `to`: `sin(q + δ) = sin q + (cos q sin δ
    /// − sin q (1 − cos δ))` and `cos(q + δ) = cos q − (sin q sin δ + cos q
    /// (1 − cos δ))` for a short step (the corrections are small, so their
    /// rounding is too), `sin_cos(to)` for a long one. Accurate to a unit or
    /// two in the last place per step. `delta` should be `to` minus the
    /// value the entry is of, as stored (exact for short steps), so that the
    /// entry follows the stored joint value and not its rounding.
    pub fn shift(&mut self, i: usize, to: T, delta: T) {
        if let (Some(sin), Some(cos)) = (self.sin.get_mut(i), self.cos.get_mut(i)) {
            (*sin, *cos) = shifted(*sin, *cos, to, delta);
        }
    }

    /// [`shift`](JointTrig::shift) of every joint flagged `revolute`, from the
    /// values `from` the entries are of to `to`.
    #[inline]
    pub fn shift_all(&mut self, from: &SVector<T, N>, to: &SVector<T, N>, revolute: &[bool; N]) {
        let slots = self
            .sin
            .as_mut_slice()
            .iter_mut()
            .zip(self.cos.as_mut_slice());
        let moves = from.as_slice().iter().zip(to.as_slice()).zip(revolute);
        for ((s, c), ((&from, &to), &revolute)) in slots.zip(moves) {
            // Shifted whatever the joint, kept if revolute: the compiler
            // makes a select of it, not a branch around the shift.
            let moved = shifted(*s, *c, to, to - from);
            if revolute {
                (*s, *c) = moved;
            }
        }
    }
}

/// `(sin, cos)` of an angle whose sine and cosine are `(s, c)`, moved by
/// `delta` to `to` (see [`JointTrig::shift`]).
#[inline]
fn shifted<T: RealField + Copy>(s: T, c: T, to: T, delta: T) -> (T, T) {
    let k = |v: f64| nalgebra::convert::<f64, T>(v);
    let d2 = delta * delta;
    let (sin_d, versine) = if delta.abs() <= k(SHORT_STEP) {
        (delta - delta * d2 * k(1.0 / 6.0), d2 * k(0.5))
    } else if delta.abs() <= k(SERIES_STEP) {
        (
            delta - delta * d2 * (k(1.0 / 6.0) - d2 * k(1.0 / 120.0)),
            d2 * (k(0.5) - d2 * (k(1.0 / 24.0) - d2 * k(1.0 / 720.0))),
        )
    } else {
        return to.sin_cos();
    };
    (s + (c * sin_d - s * versine), c - (s * sin_d + c * versine))
}

/// Pose, Jacobian and Jacobian time derivative of a leg, computed together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegKinematics<T, P, const M: usize, const N: usize> {
    /// The pose `F_j(q)`.
    pub pose: P,
    /// The Jacobian `J_j(q)`.
    pub jacobian: SMatrix<T, M, N>,
    /// Its time derivative `J̇_j(q, q̇) = Σ_k ∂J_j/∂q_k q̇_k`.
    pub jacobian_dot: SMatrix<T, M, N>,
}

/// The pose type of leg `L` for scalar `T`.
pub type PoseOf<L, T, const M: usize, const N: usize> =
    <<L as Leg<M, N>>::Space as TaskSpace<M>>::Pose<T>;

/// A serial leg of `N` joints in a task space of `M` rows, with closed-form
/// kinematics generated by `leg!`.
///
/// Every method is allocation-free and cannot panic; the scalar is any
/// `T: RealField + Copy` (`f32`, `f64`).
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a leg of {N} joints with {M} task rows",
    label = "not a leg with {M} task rows",
    note = "a planar leg has 3 task rows and a spatial one 6; a planar mechanism takes planar legs, a spatial one spatial legs"
)]
pub trait Leg<const M: usize, const N: usize> {
    /// The task space: [`Planar`] (`M = 3`) or [`Spatial`] (`M = 6`).
    type Space: TaskSpace<M>;
    /// The run-time geometry of the leg (`()` when it has none).
    type Params<T: RealField + Copy>: Copy + Debug + PartialEq;

    /// The leg type's name in its declaration.
    const NAME: &'static str;
    /// The joints in chain order, base first.
    const JOINTS: [Joint; N];
    /// How many joints are active.
    const N_ACTIVE: usize;

    /// Forward kinematics `F_j(q)`.
    fn pose<T: RealField + Copy>(
        q: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> PoseOf<Self, T, M, N>;

    /// The Jacobian `J_j(q)`: planar `∂(x, y, φ)/∂q`; spatial `∂p/∂q` over
    /// the world-frame angular velocity columns.
    fn jacobian<T: RealField + Copy>(
        q: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> SMatrix<T, M, N>;

    /// Pose and `J_j` in one call that shares every subexpression.
    fn pose_and_jacobian<T: RealField + Copy>(
        q: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> (PoseOf<Self, T, M, N>, SMatrix<T, M, N>);

    /// The partial derivatives `∂J_j/∂q_k`, one matrix per joint `k`.
    fn jacobian_partials<T: RealField + Copy>(
        q: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> [SMatrix<T, M, N>; N];

    /// The time derivative `J̇_j(q, q̇) = Σ_k ∂J_j/∂q_k q̇_k`.
    fn jacobian_dot<T: RealField + Copy>(
        q: &SVector<T, N>,
        q_dot: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> SMatrix<T, M, N>;

    /// The angle at each revolute joint whose sine and cosine the leg's
    /// functions take (`0` at a prismatic joint): the joint's own value for
    /// a spatial leg, the absolute angle of the frame the joint turns for a
    /// planar one. This default is the joints' own values.
    fn angles<T: RealField + Copy>(q: &SVector<T, N>, params: &Self::Params<T>) -> SVector<T, N> {
        let _ = params;
        SVector::from_fn(|i, _| match (Self::JOINTS.get(i), q.get(i)) {
            (Some(j), Some(&v)) if j.kind == JointKind::Revolute => v,
            _ => T::zero(),
        })
    }

    /// The sines and cosines of the leg's [`angles`](Leg::angles) at `q`:
    /// what the `_with` functions take.
    fn trig<T: RealField + Copy>(q: &SVector<T, N>, params: &Self::Params<T>) -> JointTrig<T, N> {
        let revolute = Self::JOINTS.map(|j| j.kind == JointKind::Revolute);
        JointTrig::of(&Self::angles(q, params), &revolute)
    }

    /// [`pose_and_jacobian`](Leg::pose_and_jacobian) with the sines and
    /// cosines of the leg's [`angles`](Leg::angles) given (`trig` must be
    /// [`trig`](Leg::trig) of `q`): no `sin_cos` of them is called, and the
    /// result is the same to the last bit.
    fn pose_and_jacobian_with<T: RealField + Copy>(
        q: &SVector<T, N>,
        trig: &JointTrig<T, N>,
        params: &Self::Params<T>,
    ) -> (PoseOf<Self, T, M, N>, SMatrix<T, M, N>) {
        let _ = trig;
        Self::pose_and_jacobian(q, params)
    }

    /// [`jacobian_dot`](Leg::jacobian_dot) with the sines and cosines of the
    /// leg's [`angles`](Leg::angles) given (`trig` must be
    /// [`trig`](Leg::trig) of `q`).
    fn jacobian_dot_with<T: RealField + Copy>(
        q: &SVector<T, N>,
        trig: &JointTrig<T, N>,
        q_dot: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> SMatrix<T, M, N> {
        let _ = trig;
        Self::jacobian_dot(q, q_dot, params)
    }

    /// Pose, `J_j` and `J̇_j` in one call that shares every subexpression.
    fn kinematics<T: RealField + Copy>(
        q: &SVector<T, N>,
        q_dot: &SVector<T, N>,
        params: &Self::Params<T>,
    ) -> LegKinematics<T, PoseOf<Self, T, M, N>, M, N>;

    /// The joints that put the leg's end frame at `target` in closed form,
    /// when the generator recognised a chain it can invert (a U-P-S leg);
    /// `None` otherwise, or at a singular target. Inverse kinematics uses it
    /// before iterating.
    fn closed_form_inverse<T: RealField + Copy>(
        target: &PoseOf<Self, T, M, N>,
        params: &Self::Params<T>,
    ) -> Option<SVector<T, N>> {
        let _ = (target, params);
        None
    }
}
