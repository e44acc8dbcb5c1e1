//! Closed-form inverses of the standard legs (docs/math.md, "Closed-form
//! leg inverses").
//!
//! `leg!` recognises the shape of a chain and writes it down as a
//! [`LegInverse`]: a [`Placement`] (the joints that put one point of the
//! leg, the centre of its wrist or its end, where the target puts it), a
//! [`Wrist`] (the revolute joints at that point that turn the end frame to
//! the target's orientation) and the constant transforms around them. This
//! module solves that description with three geometric subproblems:
//!
//! - [`turn_to`]: the rotation about an axis that takes one vector onto the
//!   direction of another;
//! - [`turn_to_distance`]: the rotations about an axis that put a point at
//!   a given distance from another (two, the two elbows);
//! - [`two_turns`]: the rotations about two axes through one point that take
//!   one vector onto another (two, the two ways a universal joint or the
//!   first two axes of a spherical one can do it);
//!
//! and [`slide_to_distance`], its prismatic counterpart. A [`Choice`]
//! ranks solutions: in the leg's declared working mode first, then within
//! its travel, then nearest the seed. Of the placements (up to four), the
//! best on the placement's own joints is kept; of its wrist's solutions
//! (two), the best on all joints.
//!
//! ```
//! use kinematics_runtime::closed_form::two_turns;
//! use nalgebra::Vector3;
//! // A universal joint (x then y) pointing the z axis at (1, 1, 1)/√3.
//! let q = Vector3::new(1.0, 1.0, 1.0).normalize();
//! for (a1, a2) in two_turns(&Vector3::x(), &Vector3::y(), &Vector3::z(), &q)
//!     .into_iter()
//!     .flatten()
//! {
//!     let r = a1.rotation(&Vector3::x()) * a2.rotation(&Vector3::y());
//!     assert!((r * Vector3::z() - q).norm() < 1e-15);
//! }
//! ```
//!
//! No trigonometric function of a joint is taken but the `atan2` that
//! gives each solution's angle (the closed forms' own, within two units in
//! the last place of the platform's, in about half its instructions): the
//! subproblems find cosines and sines, which build the rotations the next
//! one needs, and the solutions are told apart by their angles. Where
//! `leg!` writes a chain's inverse out and the second solution of a pair
//! is the first turned (`θ + π`, `π − θ`, `−θ`: a universal joint, a
//! spherical wrist of orthogonal axes), it has no `atan2` of its own
//! ([`turned`]).

mod actuator;

use nalgebra::{Matrix3, RealField, SVector, Vector3};

pub use actuator::{Actuator, on_seed_turn, pick, pick_length, task_space_leg};

use super::ik::within_turn;
use super::{Joint, JointKind, Leg, PoseOf};
use crate::pose::{PlanarPose, SpatialPose, wrap_angle};

/// A rigid transform `x ↦ R x + t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rigid<T: nalgebra::Scalar> {
    /// The rotation `R`.
    pub rotation: Matrix3<T>,
    /// The translation `t`.
    pub translation: Vector3<T>,
}

impl<T: RealField + Copy> Rigid<T> {
    /// The identity.
    pub fn identity() -> Self {
        Rigid {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// A translation by `(x, y, z)`.
    pub fn translate(x: T, y: T, z: T) -> Self {
        Rigid {
            rotation: Matrix3::identity(),
            translation: Vector3::new(x, y, z),
        }
    }

    /// A rotation by the matrix `rotation`.
    pub fn rotate(rotation: Matrix3<T>) -> Self {
        Rigid {
            rotation,
            translation: Vector3::zeros(),
        }
    }

    /// A rotation about the unit `axis` by `angle`.
    pub fn about(axis: [T; 3], angle: T) -> Self {
        let (sin, cos) = crate::scalar::sin_cos(angle);
        Self::rotate(Angle::new(cos, sin).rotation(&Vector3::from(axis)))
    }

    /// `self` then `next`, in `self`'s frame: `x ↦ R₁ (R₂ x + t₂) + t₁`.
    pub fn then(&self, next: &Rigid<T>) -> Self {
        Rigid {
            rotation: self.rotation * next.rotation,
            translation: self.rotation * next.translation + self.translation,
        }
    }
}

/// A joint angle, held as its cosine and sine, from which the rotations
/// the next subproblem needs are built; its value is one `atan2`
/// ([`value`](Angle::value)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle<T> {
    /// Its cosine.
    pub cos: T,
    /// Its sine.
    pub sin: T,
}

impl<T: RealField + Copy> Angle<T> {
    fn new(cos: T, sin: T) -> Self {
        Angle { cos, sin }
    }

    /// The angle whose cosine and sine are proportional to `x` and `y`;
    /// zero when both are (the angle is then free, and zero is as good as
    /// any).
    pub fn of(x: T, y: T) -> Self {
        let r = crate::scalar::sqrt(x * x + y * y);
        if r > T::zero() && r.is_finite() {
            Angle::new(x / r, y / r)
        } else {
            Angle::new(T::one(), T::zero())
        }
    }

    /// This angle with its cosine negated where `cos_flips` and its sine
    /// where `sin_flips` (see [`turned`]).
    #[inline(always)]
    pub fn turned(&self, cos_flips: bool, sin_flips: bool) -> Self {
        let flip = |x: T, flips: bool| if flips { -x } else { x };
        Angle::new(flip(self.cos, cos_flips), flip(self.sin, sin_flips))
    }

    /// The angle, in `(−π, π]`.
    pub fn value(&self) -> T {
        super::arctan::atan2(self.sin, self.cos)
    }

    /// The angle to within `2e-5` rad, without `atan2`: enough to tell
    /// solutions apart by their distance from a seed.
    #[inline]
    pub fn approximate(&self) -> T {
        let (x, y) = (self.cos, self.sin);
        let (ax, ay) = (x.abs(), y.abs());
        // (Plain comparisons: a value that is not a number gives one, which
        // the caller's distance ignores.)
        let (big, small) = if ay > ax { (ay, ax) } else { (ax, ay) };
        let some = big > T::zero();
        if !some {
            return T::zero();
        }
        // atan on [0, 1] by a minimax polynomial in t², then the octant.
        let t = small / big;
        let t2 = t * t;
        let c = |v: f64| nalgebra::convert::<f64, T>(v);
        let mut a = t
            * (c(0.999_866_0)
                + t2 * (c(-0.330_299_5)
                    + t2 * (c(0.180_141_0) + t2 * (c(-0.085_133_0) + t2 * c(0.020_835_1)))));
        if ay > ax {
            a = T::frac_pi_2() - a;
        }
        if x < T::zero() {
            a = T::pi() - a;
        }
        if y < T::zero() { -a } else { a }
    }

    /// The rotation by this angle about the unit `axis` (Rodrigues):
    /// `cos I + sin [k]× + (1 − cos) k kᵀ`.
    pub fn rotation(&self, axis: &Vector3<T>) -> Matrix3<T> {
        let k = axis;
        let (c, s) = (self.cos, self.sin);
        let v = T::one() - c;
        Matrix3::new(
            c + v * k.x * k.x,
            v * k.x * k.y - s * k.z,
            v * k.x * k.z + s * k.y,
            v * k.x * k.y + s * k.z,
            c + v * k.y * k.y,
            v * k.y * k.z - s * k.x,
            v * k.x * k.z - s * k.y,
            v * k.y * k.z + s * k.x,
            c + v * k.z * k.z,
        )
    }
}

/// `f` of each of a pair (straight-line code, where `[_; 2]::map` is not
/// inlined).
#[inline(always)]
fn both<X, Y>(pair: [Option<X>; 2], mut f: impl FnMut(X) -> Y) -> [Option<Y>; 2] {
    let [a, b] = pair;
    [a.map(&mut f), b.map(f)]
}

/// How far past the edge of reach (relative) a subproblem still counts as
/// on it, against rounding: `1000 ε`.
fn slack<T: RealField + Copy>() -> T {
    T::default_epsilon() * nalgebra::convert::<f64, T>(1000.0)
}

/// `√x` for `x ≥ −slack · scale`, zero between; `None` below: a
/// subproblem's square root, on the edge of reach against rounding.
pub fn sqrt_within<T: RealField + Copy>(x: T, scale: T) -> Option<T> {
    if x >= T::zero() {
        Some(crate::scalar::sqrt(x))
    } else if x >= -slack::<T>() * scale {
        Some(T::zero())
    } else {
        None
    }
}

/// The rotation about the unit axis `k` that takes `p`'s component across
/// `k` onto the direction of `q`'s (subproblem 1). Where either component
/// is zero every angle does it, and the answer is zero.
pub fn turn_to<T: RealField + Copy>(k: &Vector3<T>, p: &Vector3<T>, q: &Vector3<T>) -> Angle<T> {
    let (p, q) = (p - k * k.dot(p), q - k * k.dot(q));
    Angle::of(p.dot(&q), k.dot(&p.cross(&q)))
}

/// The rotations `θ` about the unit axis `k` (through the origin) that put
/// the point `p` at distance `d` from the point `q`: `‖Rot(k, θ) p − q‖ =
/// d` (subproblem 3). Two in general, one when `q` is at the edge of
/// reach, none beyond it or when `p` or `q` is on the axis.
pub fn turn_to_distance<T: RealField + Copy>(
    k: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    d: T,
) -> [Option<Angle<T>>; 2] {
    let (pp, qq) = (p - k * k.dot(p), q - k * k.dot(q));
    let across = Across {
        along: k.dot(&(p - q)),
        p_across: pp.norm_squared(),
        q_across: qq.norm_squared(),
        p: p.norm_squared(),
        q: q.norm_squared(),
        cos: pp.dot(&qq),
        sin: k.dot(&pp.cross(&qq)),
    };
    across.turns_to_distance(d * d)
}

/// Subproblem 3 ([`turn_to_distance`]) by the dot products it needs, as
/// `leg!` writes them out for a chain's own axis and offsets: for the axis
/// `k`, the point `p` and the target `q`, with `p⊥`, `q⊥` their components
/// across `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Across<T> {
    /// `k·(p − q)`.
    pub along: T,
    /// `‖p⊥‖²`.
    pub p_across: T,
    /// `‖q⊥‖²`.
    pub q_across: T,
    /// `‖p‖²`.
    pub p: T,
    /// `‖q‖²`.
    pub q: T,
    /// `p⊥·q⊥`.
    pub cos: T,
    /// `k·(p⊥ × q⊥)`.
    pub sin: T,
}

impl<T: RealField + Copy> Across<T> {
    /// The rotations that put `p` at distance `√d2` from `q`.
    pub fn turns_to_distance(&self, d2: T) -> [Option<Angle<T>>; 2] {
        let (np, nq) = (
            crate::scalar::sqrt(self.p_across),
            crate::scalar::sqrt(self.q_across),
        );
        // What is left of d across the axis, and the cosine of the angle
        // between Rot p and q that leaves it.
        let across = d2 - self.along * self.along;
        let eps = T::default_epsilon();
        if !(np > eps * crate::scalar::sqrt(self.p) && nq > eps * crate::scalar::sqrt(self.q)) {
            return [None, None];
        }
        let two = nalgebra::convert::<f64, T>(2.0);
        let c = (np * np + nq * nq - across) / (two * np * nq);
        let one = T::one();
        let reached = c.abs() <= one + slack::<T>();
        if !reached {
            return [None, None];
        }
        let c = c.max(-one).min(one);
        let s = crate::scalar::sqrt(one - c * c);
        let base = Angle::of(self.cos, self.sin);
        let turn = |s: T| Angle::new(base.cos * c - base.sin * s, base.sin * c + base.cos * s);
        [Some(turn(s)), Some(turn(-s))]
    }
}

/// The rotations `θ₁` about `k1` and `θ₂` about `k2` (unit axes through the
/// origin) with `Rot(k1, θ₁) Rot(k2, θ₂) p = q` (subproblem 2). Two in
/// general, one when they coincide; none when the axes are parallel or no
/// rotation does it (‖p‖ ≠ ‖q‖, or `q` out of the cone `p` sweeps).
pub fn two_turns<T: RealField + Copy>(
    k1: &Vector3<T>,
    k2: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
) -> [Option<(Angle<T>, Angle<T>)>; 2] {
    let c12 = k1.dot(k2);
    let cross = k1.cross(k2);
    let den = cross.norm_squared();
    let across = den > slack::<T>();
    if !across {
        return [None, None];
    }
    // The vector z = Rot(k2, θ₂) p = Rot(k1, −θ₁) q: its components along
    // k1 and k2 are q's and p's, its length p's.
    let (a1, a2) = (k1.dot(q), k2.dot(p));
    let alpha = (a1 - c12 * a2) / den;
    let beta = (a2 - c12 * a1) / den;
    let two = nalgebra::convert::<f64, T>(2.0);
    let pp = p.norm_squared();
    let left = pp - alpha * alpha - beta * beta - two * alpha * beta * c12;
    let Some(gamma) = sqrt_within(left / den, pp / den) else {
        return [None, None];
    };
    let solve = |gamma: T| {
        let z = k1 * alpha + k2 * beta + cross * gamma;
        (turn_to(k1, &z, q), turn_to(k2, p, &z))
    };
    [Some(solve(gamma)), Some(solve(-gamma))]
}

/// The values `s` with `‖s a + p‖ = d` for the unit direction `a`: where a
/// prismatic joint along `a` puts a point at distance `d`. Two in general,
/// none beyond reach.
pub fn slide_to_distance<T: RealField + Copy>(
    a: &Vector3<T>,
    p: &Vector3<T>,
    d: T,
) -> [Option<T>; 2] {
    let along = a.dot(p);
    slide_roots(along, p.norm_squared() - along * along, d * d)
}

/// [`slide_to_distance`] by the products it needs, as `leg!` writes them
/// out: `along = a·p`, `across = ‖p‖² − along²` and `d2 = d²`.
pub fn slide_roots<T: RealField + Copy>(along: T, across: T, d2: T) -> [Option<T>; 2] {
    match sqrt_within(d2 - across, d2 + across) {
        Some(root) => [Some(-along + root), Some(-along - root)],
        None => [None, None],
    }
}

/// The rotations with `Rot(k1, θ₁) Rot(k2, θ₂) Rot(k3, θ₃) = r` for unit
/// axes `k1 ∦ k2 ∦ k3` through one point: the three joints of a
/// spherical wrist (two solutions, the second axis's two signs).
pub fn three_turns<T: RealField + Copy>(
    k: &[Vector3<T>; 3],
    r: &Matrix3<T>,
) -> [Option<[Angle<T>; 3]>; 2] {
    let [k1, k2, k3] = k;
    // Any direction across k3, on which the third rotation is read.
    let basis = if k3.x.abs() < nalgebra::convert::<f64, T>(0.5) {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let across = k3.cross(&basis);
    both(
        two_turns(k1, k2, k3, &(r * k3)),
        |(a1, a2): (Angle<T>, Angle<T>)| {
            let first = a1.rotation(k1) * a2.rotation(k2);
            let a3 = turn_to(k3, &across, &(first.transpose() * r * across));
            [a1, a2, a3]
        },
    )
}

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
    fn turns(&self, p: &Vector3<T>, q: &Vector3<T>) -> [Option<[Angle<T>; 2]>; 2] {
        let [k1, k2] = &self.axes;
        let p = self.rotation * p;
        if self.joints == 1 {
            let a = turn_to(k1, &p, q);
            return [Some([a, a]), None];
        }
        both(two_turns(k1, k2, &p, q), |(a1, a2)| [a1, a2])
    }

    /// The rotation the group makes at `angles`.
    fn rotation_at(&self, angles: &[Angle<T>; 2]) -> Matrix3<T> {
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

/// A value of a swing's first joint, the frame it turns the group's in, and
/// where it puts the group's point.
type LeadValue<T> = (Angle<T>, Matrix3<T>, Vector3<T>);

/// A placement found: its joints' values, the rotation of the frame the
/// group turns in, and the group's angles.
type Placed<T> = (Values<T>, Matrix3<T>, [Angle<T>; 2]);

impl<T: RealField + Copy> LegInverse<T> {
    /// Solves for the end frame at (`position`, `rotation`): of the
    /// placements, the best by `choice` on the placement's joints; then of
    /// the wrist's solutions for it, the best on all joints, which
    /// `choice` keeps.
    pub fn solve<const N: usize>(
        &self,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        choice: &mut Choice<'_, T, N>,
    ) {
        // The placed point: the end frame's origin less the end's offset.
        let point = match self.wrist {
            Wrist::None => *position,
            _ => position - rotation * self.end.rotation.transpose() * self.end.translation,
        };
        let base_t = self.base.rotation.transpose();
        let u = base_t * (point - self.base.translation);
        let mut placed: [Option<Placed<T>>; 4] = [None; 4];
        let (group, count, tail) = match &self.placement {
            Placement::Swing {
                lead,
                offset,
                group,
                rod,
            } => {
                let rod_length = rod.translation.norm();
                // Each value of the first joint, the frame it turns the
                // group's in, and where it puts the group's point.
                let leads: [Option<LeadValue<T>>; 2] = match lead {
                    Lead::Revolute(k) => both(
                        turn_to_distance(k, &offset.translation, &u, rod_length),
                        |a| {
                            let r = a.rotation(k);
                            (a, r * offset.rotation, r * offset.translation)
                        },
                    ),
                    Lead::Prismatic(a) => both(
                        slide_to_distance(a, &(offset.translation - u), rod_length),
                        |s| (length(s), offset.rotation, a * s + offset.translation),
                    ),
                };
                let mut slot = placed.iter_mut();
                for (value, frame, at) in choice.in_mode(0, leads, |l| l.0).into_iter().flatten() {
                    let toward = frame.transpose() * (u - at);
                    let value = match lead {
                        Lead::Revolute(_) => value.value(),
                        Lead::Prismatic(_) => value.cos,
                    };
                    for angles in group.turns(&rod.translation, &toward).into_iter().flatten() {
                        let mut values = [T::zero(); 6];
                        values[0] = value;
                        values[1] = angles[0].value();
                        values[2] = angles[1].value();
                        if let Some(slot) = slot.next() {
                            *slot = Some((values, frame, angles));
                        }
                    }
                }
                (group, 1 + group.joints, rod.rotation)
            }
            Placement::Slide {
                group,
                between,
                axis,
                offset,
            } => {
                let lengths = both(
                    slide_to_distance(axis, &offset.translation, u.norm()),
                    length,
                );
                let mut slot = placed.iter_mut();
                for s in choice
                    .in_mode(group.joints, lengths, |v| *v)
                    .into_iter()
                    .flatten()
                {
                    let along = between * (axis * s.cos + offset.translation);
                    for angles in group.turns(&along, &u).into_iter().flatten() {
                        let mut values = [T::zero(); 6];
                        values[0] = angles[0].value();
                        values[1] = angles[1].value();
                        values[group.joints] = s.cos;
                        if let Some(slot) = slot.next() {
                            *slot = Some((values, Matrix3::identity(), angles));
                        }
                    }
                }
                (group, group.joints + 1, between * offset.rotation)
            }
        };
        // The best placement on its own joints, then its wrist.
        let mut best: Option<(Score<T>, Placed<T>)> = None;
        for candidate in placed.into_iter().flatten() {
            let score = choice.score(&candidate.0, 0, count);
            if best.as_ref().is_none_or(|(b, _)| score.better_than(b)) {
                best = Some((score, candidate));
            }
        }
        let Some((placement, (mut values, frame, angles))) = best else {
            return;
        };
        let left = (frame * group.rotation_at(&angles) * tail).transpose()
            * base_t
            * rotation
            * self.end.rotation.transpose();
        // The wrist's solutions, scored on its own joints with the
        // placement's score added.
        match &self.wrist {
            Wrist::None => choice.take_after(&values, &placement, count),
            Wrist::Planar => {
                if let Some(v) = values.get_mut(count) {
                    *v = Angle::of(left[(0, 0)], left[(1, 0)]).value();
                }
                choice.take_after(&values, &placement, count);
            }
            Wrist::Spherical { axes, rotation } => {
                for angles in three_turns(axes, &(left * rotation.transpose()))
                    .into_iter()
                    .flatten()
                {
                    for (slot, a) in values.iter_mut().skip(count).zip(angles) {
                        *slot = a.value();
                    }
                    choice.take_after(&values, &placement, count);
                }
            }
        }
    }
}

/// Whether `joint` at `value` (an angle's cosine and sine, or a length as
/// [`length`] holds it) is in its declared working mode (every value is,
/// for a joint with none): the sign of a revolute joint's sine, of a
/// prismatic joint's length.
fn in_declared_mode<T: RealField + Copy>(joint: &Joint, value: &Angle<T>) -> bool {
    joint.branch.is_none_or(|b| {
        b.has_sign(match joint.kind {
            JointKind::Revolute => value.sin,
            JointKind::Prismatic => value.cos,
        })
    })
}

/// Of two solutions, those that `hold`, when one does and the other not;
/// both otherwise.
#[inline(always)]
fn those_that<X: Copy>(pair: [Option<X>; 2], hold: impl Fn(&X) -> bool) -> [Option<X>; 2] {
    let keep = [
        pair[0].is_some_and(|x| hold(&x)),
        pair[1].is_some_and(|x| hold(&x)),
    ];
    if keep[0] == keep[1] {
        pair
    } else {
        [pair[0].filter(|_| keep[0]), pair[1].filter(|_| keep[1])]
    }
}

/// The end frame of a planar pose, as a point and rotation in space.
pub fn planar_frame<T: RealField + Copy>(pose: &PlanarPose<T>) -> (Vector3<T>, Matrix3<T>) {
    let (s, c) = crate::scalar::sin_cos(pose.phi);
    let z = T::zero();
    (
        Vector3::new(pose.x, pose.y, z),
        Matrix3::new(c, -s, z, s, c, z, z, z, T::one()),
    )
}

/// The end frame of a spatial pose.
pub fn spatial_frame<T: RealField + Copy>(pose: &SpatialPose<T>) -> (Vector3<T>, Matrix3<T>) {
    (pose.position, *pose.rotation.matrix())
}

/// The best of the solutions offered: in the declared working mode, then
/// within the travel, then nearest the seed (revolute joints by the
/// shorter way round).
#[derive(Clone, Copy, Debug)]
pub struct Choice<'a, T, const N: usize> {
    joints: &'a [Joint; N],
    /// The seed, revolute joints on any turn.
    seed: SVector<T, N>,
    best: Option<(Score<T>, Values<T>)>,
}

/// How a solution ranks ([`Choice`]): misses of the working mode, misses
/// of the travel, distance² from the seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score<T> {
    branch: usize,
    limits: usize,
    distance: T,
}

impl<T: RealField + Copy> Score<T> {
    /// Whether this ranks before `other`.
    pub fn better_than(&self, other: &Score<T>) -> bool {
        (self.branch, self.limits) < (other.branch, other.limits)
            || ((self.branch, self.limits) == (other.branch, other.limits)
                && self.distance < other.distance)
    }
}

impl<'a, T: RealField + Copy, const N: usize> Choice<'a, T, N> {
    /// A choice for the leg whose `joints` (as the mechanism has them,
    /// working modes included) start at `seed`; a seed value that is not
    /// finite is unknown, and counts for no solution over another.
    pub fn new(joints: &'a [Joint; N], seed: SVector<T, N>) -> Self {
        Choice {
            joints,
            seed,
            best: None,
        }
    }

    /// Whether joint `index` at `value` is in its declared working mode
    /// (every value is, for a joint with none): the sign of a revolute
    /// joint's sine, of a prismatic joint's length.
    fn holds(&self, index: usize, value: &Angle<T>) -> bool {
        self.joints
            .get(index)
            .is_none_or(|j| in_declared_mode(j, value))
    }

    /// Of two solutions for joint `index` (its value by `value`), the one
    /// in its declared mode when only one is; both otherwise.
    pub fn in_mode<X: Copy>(
        &self,
        index: usize,
        pair: [Option<X>; 2],
        value: impl Fn(&X) -> Angle<T>,
    ) -> [Option<X>; 2] {
        those_that(pair, |x| self.holds(index, &value(x)))
    }

    /// The score of `values[from..to]`.
    #[inline]
    pub fn score(&self, values: &Values<T>, from: usize, to: usize) -> Score<T> {
        let mut score = Score {
            branch: 0,
            limits: 0,
            distance: T::zero(),
        };
        // (Indices under `N` and six: for the constant bounds the written-out
        // inverses pass, the compiler unrolls the loop.)
        for i in from..to.min(N) {
            let (Some(joint), Some(&value), Some(&s)) =
                (self.joints.get(i), values.get(i), self.seed.get(i))
            else {
                break;
            };
            if joint.branch.is_some_and(|b| !b.holds(joint.kind, value)) {
                score.branch += 1;
            }
            let d = match joint.kind {
                // The shorter way round.
                JointKind::Revolute => wrap_angle(value - s),
                JointKind::Prismatic => value - s,
            };
            // (A seed that is not finite is unknown, and tells nothing.)
            if d.is_finite() {
                score.distance += d * d;
            }
            if let Some(limits) = joint.limits {
                let v = match joint.kind {
                    JointKind::Revolute => within_turn(value, limits),
                    JointKind::Prismatic => value,
                };
                if v < nalgebra::convert(limits.lower) || v > nalgebra::convert(limits.upper) {
                    score.limits += 1;
                }
            }
        }
        score
    }

    /// Offers a solution whose first `from` joints scored `before`: kept
    /// if every value is finite and it beats the best so far.
    #[inline]
    pub fn take_after(&mut self, values: &Values<T>, before: &Score<T>, from: usize) {
        // `0 v` is zero for every finite `v` and not a number otherwise.
        let zeros = values
            .iter()
            .take(N)
            .fold(T::zero(), |sum, &v| sum + T::zero() * v);
        if zeros != T::zero() {
            return;
        }
        let rest = self.score(values, from, N);
        let score = Score {
            branch: before.branch + rest.branch,
            limits: before.limits + rest.limits,
            distance: before.distance + rest.distance,
        };
        if self.best.as_ref().is_none_or(|(b, _)| score.better_than(b)) {
            self.best = Some((score, *values));
        }
    }

    /// Whether the best solution offered is in every joint's declared
    /// working mode and within every joint's travel.
    pub fn best_is_clean(&self) -> bool {
        self.best
            .as_ref()
            .is_some_and(|(score, _)| score.branch == 0 && score.limits == 0)
    }

    /// The best solution offered, if any.
    pub fn best(&self) -> Option<SVector<T, N>> {
        let (_, values) = self.best?;
        Some(SVector::from_fn(|i, _| {
            values.get(i).copied().unwrap_or_else(T::zero)
        }))
    }
}

/// Leg `L`'s closed-form inverse for `target`: of every solution, the one
/// in its declared working mode, within its travel and nearest `seed`;
/// `None` when the leg has no closed form or the target is out of its
/// reach.
pub fn inverse<L, T, const M: usize, const N: usize>(
    target: &PoseOf<L, T, M, N>,
    seed: &SVector<T, N>,
    params: &L::Params<T>,
) -> Option<SVector<T, N>>
where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let mut choice = Choice::new(&L::JOINTS, *seed);
    L::closed_form_inverse(target, params, &mut choice);
    choice.best()
}

#[cfg(test)]
mod tests {
    use super::{Angle, turned};

    #[test]
    fn a_turned_angle_is_the_angle_of_its_flipped_cosine_and_sine() {
        let mut worst: f64 = 0.0;
        for i in 0..=20_000 {
            // Every angle of (−π, π], its ends included.
            let v = core::f64::consts::PI * (f64::from(i) / 10_000.0 - 1.0);
            let v = if i == 0 { core::f64::consts::PI } else { v };
            let angle = Angle::of(v.cos(), v.sin());
            let v = angle.value();
            for (cos, sin) in [(false, false), (true, true), (true, false), (false, true)] {
                let t = turned(v, cos, sin);
                let flipped = angle.turned(cos, sin);
                assert!(
                    t > -core::f64::consts::PI && t <= core::f64::consts::PI,
                    "{v} {t}"
                );
                // The same angle as the flipped cosine and sine, to rounding.
                let gap = (t - flipped.value()).abs();
                let gap = gap.min(core::f64::consts::TAU - gap);
                worst = worst.max(gap);
            }
        }
        assert!(worst < 1e-15, "{worst:e}");
    }
}
