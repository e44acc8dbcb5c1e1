//! The trait that every generated leg implements, and the task spaces.
//!
//! A leg is a serial chain from the base to the moving platform. Its sizes
//! are const generics (`M` task rows, `N` joints) so that everything it
//! returns is a fixed-size nalgebra matrix on the stack.

use core::fmt::Debug;

use nalgebra::{Matrix3, RealField, SMatrix, SVector, Vector3};

use crate::pose::{PlanarPose, SpatialPose};

mod arctan;
pub mod closed_form;
mod ik;
mod select;
mod trig;

pub use ik::{
    IkOptions, LegConditioning, LegIk, LegsIk, OutsideLimits, leg_ik, leg_jacobian_conditioning,
};
pub(crate) use ik::{outside_limits, within_turn};
pub use select::{put, slice, slice_trig};
pub(crate) use select::{select, task_rows};
pub use trig::JointTrig;

/// Whether a task space is the plane or space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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

    /// A pose's end frame as a point and a rotation in space (a planar
    /// pose in the plane `z = 0`).
    fn frame<T: RealField + Copy>(pose: &Self::Pose<T>) -> (Vector3<T>, Matrix3<T>);
}

/// The plane: pose `(x, y, φ)`, Jacobian rows `∂(x, y, φ)/∂q`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Planar;

impl TaskSpace<3> for Planar {
    type Pose<T: RealField + Copy> = PlanarPose<T>;
    const KIND: SpaceKind = SpaceKind::Planar;

    fn frame<T: RealField + Copy>(pose: &PlanarPose<T>) -> (Vector3<T>, Matrix3<T>) {
        closed_form::planar_frame(pose)
    }
}

/// Space: pose `(p, R)`, Jacobian rows `(ṗ; ω)`
/// ([conventions](crate::conventions#poses-and-their-rows)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Spatial;

impl TaskSpace<6> for Spatial {
    type Pose<T: RealField + Copy> = SpatialPose<T>;
    const KIND: SpaceKind = SpaceKind::Spatial;

    fn frame<T: RealField + Copy>(pose: &SpatialPose<T>) -> (Vector3<T>, Matrix3<T>) {
        closed_form::spatial_frame(pose)
    }
}

/// The kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum JointKind {
    /// A rotation by the joint value (radians) about a unit axis.
    Revolute,
    /// A translation by the joint value along a unit axis.
    Prismatic,
}

/// What the runtime knows of one joint of a leg.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Joint {
    /// The joint's name in the leg declaration.
    pub name: &'static str,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Whether the joint is actuated.
    pub active: bool,
    /// The working mode the joint keeps, when declared
    /// (`branch(positive)`): inverse kinematics returns that branch or says
    /// it could not.
    pub branch: Option<Branch>,
    /// The joint's travel, when declared (`limits(lower, upper)`).
    pub limits: Option<Limits>,
}

/// A declared working mode: the sign that a revolute joint's sine, or a
/// prismatic joint's value, keeps. An elbow bent one way has `sin` of its
/// angle positive, bent the other way negative; a strut has a positive
/// length.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Branch {
    /// Positive.
    Positive,
    /// Negative.
    Negative,
}

impl Branch {
    /// Whether a joint of `kind` at `value` is on this branch. Zero, the
    /// boundary between the two (a straight elbow, a strut of no length:
    /// a Type I singularity), is on both.
    pub fn holds<T: RealField + Copy>(self, kind: JointKind, value: T) -> bool {
        match kind {
            // The sign of the sine, by the angle's turn: that of the
            // wrapped angle, and `π` on both (no `sin`, which the compiler
            // would compute for prismatic joints too).
            JointKind::Revolute => {
                let a = crate::pose::wrap_angle(value);
                self.has_sign(a) || a >= T::pi()
            }
            JointKind::Prismatic => self.has_sign(value),
        }
    }

    /// Whether `s` has this branch's sign (zero has both).
    pub fn has_sign<T: RealField + Copy>(self, s: T) -> bool {
        match self {
            Branch::Positive => s >= T::zero(),
            Branch::Negative => s <= T::zero(),
        }
    }

    /// A value of a joint of `kind` well inside this branch: `±π/2` for a
    /// revolute joint, `±1` for a prismatic one.
    pub fn inside<T: RealField + Copy>(self, kind: JointKind) -> T {
        let magnitude = match kind {
            JointKind::Revolute => T::frac_pi_2(),
            JointKind::Prismatic => T::one(),
        };
        match self {
            Branch::Positive => magnitude,
            Branch::Negative => -magnitude,
        }
    }
}

/// A joint's travel: radians for a revolute joint, lengths for a prismatic
/// one.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Limits {
    /// The least value.
    pub lower: f64,
    /// The greatest value.
    pub upper: f64,
}

/// Pose, Jacobian and Jacobian time derivative of a leg, computed together.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct LegKinematics<T, P, const M: usize, const N: usize> {
    /// The pose `F_j(q)`.
    pub pose: P,
    /// The Jacobian `J_j(q)`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub jacobian: SMatrix<T, M, N>,
    /// Its time derivative `J̇_j(q, q̇) = Σ_k ∂J_j/∂q_k q̇_k`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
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

    /// The Jacobian `J_j(q)`: planar `∂(x, y, φ)/∂q`; spatial `(ṗ; ω)` per
    /// joint rate ([conventions](crate::conventions#jacobians-and-their-derivatives)).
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

    /// The name of the first of `params` that is NaN or infinite, in
    /// declaration order; `None` when all are finite.
    fn non_finite_parameter<T: RealField + Copy>(params: &Self::Params<T>) -> Option<&'static str>;

    /// What the leg's closed-form inverse solves, when `leg!` recognised
    /// its chain as one it can invert ([`closed_form`]); `None` otherwise.
    const CLOSED_FORM: Option<closed_form::Solves> = None;

    /// The joint of the closed form whose value alone sets the distance
    /// its placement reaches, a swing's first joint or a slide's prismatic
    /// one ([`LegInverse::distance_joint`](closed_form::LegInverse::distance_joint));
    /// `None` without a closed form. Where it is the leg's one actuator,
    /// the actuator is a function of the platform pose alone
    /// ([`LegInverse::actuator`](closed_form::LegInverse::actuator)).
    const DISTANCE_JOINT: Option<usize> = None;

    /// The leg's chain as a closed-form inverse describes it, when `leg!`
    /// recognised its shape ([`closed_form`]); `None` otherwise.
    fn leg_inverse<T: RealField + Copy>(
        params: &Self::Params<T>,
    ) -> Option<closed_form::LegInverse<T>> {
        let _ = params;
        None
    }

    /// The leg's distance joint ([`DISTANCE_JOINT`](Leg::DISTANCE_JOINT))
    /// for the end frame at (`position`, `rotation`), with its derivatives
    /// by the placed point: [`LegInverse::actuator`](closed_form::LegInverse::actuator)
    /// of `inverse`, the leg's [`leg_inverse`](Leg::leg_inverse) at
    /// `params`. `leg!` writes it out for the chain, its literal constants
    /// folded (docs/math.md, "Task-space forward kinematics"); it reads
    /// `inverse` for what takes a sine or cosine of a parameter, and for a
    /// group's declared mode.
    #[inline]
    fn actuator<T: RealField + Copy>(
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        params: &Self::Params<T>,
        inverse: &closed_form::LegInverse<T>,
        joints: &[Joint],
        seed: T,
    ) -> Option<closed_form::Actuator<T>> {
        let _ = params;
        inverse.actuator(position, rotation, joints, seed)
    }

    /// Offers every solution for `target` in closed form to `choice`
    /// (nothing when the leg has none, or the target is out of reach).
    /// Inverse kinematics takes the best of them before iterating.
    #[inline]
    fn closed_form_inverse<T: RealField + Copy>(
        target: &PoseOf<Self, T, M, N>,
        params: &Self::Params<T>,
        choice: &mut closed_form::Choice<'_, T, N>,
    ) {
        if let Some(inverse) = Self::leg_inverse(params) {
            let (position, rotation) = Self::Space::frame(target);
            inverse.solve(&position, &rotation, choice);
        }
    }
}
