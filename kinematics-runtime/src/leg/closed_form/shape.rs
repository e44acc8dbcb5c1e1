//! A recognised chain described for its solve: its placement, its wrist
//! and the constant transforms around them, and what it solves.

use nalgebra::{Matrix3, RealField, Vector3};

use super::{Angle, Rigid, both, turn_to, two_turns};

/// The joints that place one point of a leg: its wrist centre, or its end
/// where it has no wrist. Every vector is in the frame just before the
/// first of these joints; axes are unit vectors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Placement<T: nalgebra::Scalar> {
    /// A first joint (revolute or prismatic) carries a group of one or two
    /// revolute joints at one point, which swing a rod of constant length
    /// to the placed point: R-U-S, P-U-S, the Delta's R-U arm, planar R-R
    /// and P-R.
    Swing {
        /// The first joint.
        lead: Lead<T>,
        /// From the first joint to the group's point.
        offset: Rigid<T>,
        /// The group.
        group: Group<T>,
        /// From the group's last joint to the placed point: the rod.
        rod: Rigid<T>,
    },
    /// A group of one or two revolute joints at the frame's origin turns a
    /// prismatic joint: U-P-S, R-P-S, planar R-P.
    Slide {
        /// The group.
        group: Group<T>,
        /// The rotation from the group's last joint to the prismatic one.
        between: Matrix3<T>,
        /// The prismatic joint's axis, in its frame.
        axis: Vector3<T>,
        /// From the prismatic joint to the placed point.
        offset: Rigid<T>,
    },
}

/// The first joint of a [`Placement::Swing`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lead<T: nalgebra::Scalar> {
    /// Revolute about this unit axis.
    Revolute(Vector3<T>),
    /// Prismatic along this unit axis.
    Prismatic(Vector3<T>),
}

/// One or two revolute joints at one point, with constant rotations
/// between them. A rotation `Rot(k₁, θ₁) K Rot(k₂, θ₂)` is
/// `Rot(k₁, θ₁) Rot(K k₂, θ₂) K`: `axes` holds `k₁` and `K k₂`, both in the
/// group's first frame, and `rotation` the constant `K`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Group<T: nalgebra::Scalar> {
    /// The joints' axes, in the group's first frame (the second unused for
    /// a group of one).
    pub axes: [Vector3<T>; 2],
    /// One or two joints.
    pub joints: usize,
    /// The constant rotations between them, multiplied.
    pub rotation: Matrix3<T>,
}

impl<T: RealField + Copy> Group<T> {
    /// A group of one joint about `axis`.
    pub fn one(axis: Vector3<T>) -> Self {
        Group {
            axes: [axis, axis],
            joints: 1,
            rotation: Matrix3::identity(),
        }
    }

    /// Two joints about `first` and `second`, with `between` from the
    /// first's frame to the second's.
    pub fn two(first: Vector3<T>, between: Matrix3<T>, second: Vector3<T>) -> Self {
        Group {
            axes: [first, between * second],
            joints: 2,
            rotation: between,
        }
    }

    /// Every way the group turns `p` (in its last frame) onto `q` (in its
    /// first); for a group of one, the turn that points `p` at `q` as
    /// nearly as it can (the second angle unused).
    pub(super) fn turns(&self, p: &Vector3<T>, q: &Vector3<T>) -> [Option<[Angle<T>; 2]>; 2] {
        let [k1, k2] = &self.axes;
        let p = self.rotation * p;
        if self.joints == 1 {
            let a = turn_to(k1, &p, q);
            return [Some([a, a]), None];
        }
        both(two_turns(k1, k2, &p, q), |(a1, a2)| [a1, a2])
    }

    /// The rotation the group makes at `angles`.
    pub(super) fn rotation_at(&self, angles: &[Angle<T>; 2]) -> Matrix3<T> {
        let [k1, k2] = &self.axes;
        let first = angles[0].rotation(k1);
        if self.joints == 1 {
            first
        } else {
            first * angles[1].rotation(k2) * self.rotation
        }
    }
}

/// The joints at the placed point that turn the end frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wrist<T: nalgebra::Scalar> {
    /// None: the leg places a point and its end frame's orientation follows
    /// (a Delta's arm, a five-bar's).
    None,
    /// One revolute joint of a planar leg.
    Planar,
    /// Three revolute joints through the point (a spherical joint), axes as
    /// in [`Group`]: `Rot(k₁) K₁ Rot(k₂) K₂ Rot(k₃) = Rot(k₁) Rot(k₂') Rot(k₃') K₁K₂`.
    Spherical {
        /// `k₁`, `K₁ k₂`, `K₁ K₂ k₃`.
        axes: [Vector3<T>; 3],
        /// `K₁ K₂`.
        rotation: Matrix3<T>,
    },
}

impl<T: RealField + Copy> Wrist<T> {
    /// A spherical wrist about `first`, then `second` after the constant
    /// rotation `k1`, then `third` after `k2`.
    pub fn spherical(
        first: Vector3<T>,
        k1: Matrix3<T>,
        second: Vector3<T>,
        k2: Matrix3<T>,
        third: Vector3<T>,
    ) -> Self {
        let k12 = k1 * k2;
        Wrist::Spherical {
            axes: [first, k1 * second, k12 * third],
            rotation: k12,
        }
    }
}

/// A leg's closed-form inverse, as `leg!` recognised it: base, placement,
/// wrist, end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegInverse<T: nalgebra::Scalar> {
    /// From the leg's base frame to its first joint.
    pub base: Rigid<T>,
    /// The joints that place the point.
    pub placement: Placement<T>,
    /// The joints that turn the end frame.
    pub wrist: Wrist<T>,
    /// From the wrist's last joint to the end frame (with no wrist, the
    /// placement's `rod` or `offset` ends at the end frame and this is the
    /// identity).
    pub end: Rigid<T>,
}

/// What a closed form solves exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solves {
    /// Every task row of a reachable target: as many joints as rows.
    Pose,
    /// The position rows of a reachable target (x, y and in space z): a
    /// leg that places a point and no more.
    Position,
    /// Any reachable target, but with fewer joints than the rows it is
    /// solved for a target off the leg's reach is met only in part: its
    /// answer is to be checked.
    Reachable,
}

impl Solves {
    /// Whether the answer meets every row of `task` when it is found.
    pub fn rows(self, planar: bool, task: &[usize]) -> bool {
        let position = if planar { 2 } else { 3 };
        match self {
            Solves::Pose => true,
            Solves::Position => task.iter().all(|&r| r < position),
            Solves::Reachable => false,
        }
    }
}

/// A solution's joint values, the placement's first (six at most): a
/// revolute joint's angle (on any turn), a prismatic joint's length.
pub type Values<T> = [T; 6];

/// The angle `value` (in `(−π, π]`) with its cosine negated where
/// `cos_flips` and its sine where `sin_flips`: `θ + π`, `π − θ` or `−θ`,
/// in `(−π, π]`. The second solution of a pair whose products are even or
/// odd in the sign that tells them apart (the written-out inverses), with
/// no `atan2` of its own; [`Angle::turned`] its cosine and sine.
#[inline(always)]
pub fn turned<T: RealField + Copy>(value: T, cos_flips: bool, sin_flips: bool) -> T {
    let pi = T::pi();
    match (cos_flips, sin_flips) {
        (false, false) => value,
        (true, true) => {
            if value > T::zero() {
                value - pi
            } else {
                value + pi
            }
        }
        (true, false) => {
            let v = pi - value;
            if v > pi { v - T::two_pi() } else { v }
        }
        // (−π is π.)
        (false, true) => {
            if value < pi {
                -value
            } else {
                value
            }
        }
    }
}

/// A prismatic joint's length, held as an [`Angle`]'s `cos` (and `sin`
/// zero) where a pair of values is told apart by its working mode.
pub fn length<T: RealField + Copy>(s: T) -> Angle<T> {
    Angle::new(s, T::zero())
}
