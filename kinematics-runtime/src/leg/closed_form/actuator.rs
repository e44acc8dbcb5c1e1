//! The actuator of a leg as a function of the platform pose alone
//! (docs/math.md, "Task-space forward kinematics"): the one joint whose
//! value sets the distance the leg's placement reaches, with its first and
//! second derivatives by the placed point.
//!
//! Every placement the closed forms know ties its distance joint `v` to the
//! placed point `u` (in the placement's frame) by one equation,
//!
//! ```text
//! f(v, u) = ‖u − C(v)‖² − ‖D(v)‖² = 0
//! ```
//!
//! - a swing turning its first joint about `k`: `C(θ) = Rot(k, θ) o`, the
//!   group's point, and `D = ℓ`, the rod;
//! - a swing sliding its first joint along `a`: `C(s) = o + s a`, `D = ℓ`;
//! - a slide along `a`: `C = 0` and `D(s) = s a + o`.
//!
//! so one implicit differentiation serves all three: with `d = u − C`,
//! `m = d·C' + D·D'`, the gradient is `∂v/∂u = d / m` and the Hessian
//! `(I − C' gᵀ − g C'ᵀ + (‖C'‖² − d·C'' − ‖D'‖² − D·D'') g gᵀ) / m`.

use nalgebra::{Matrix3, RealField, Vector3};

use super::{
    Angle, Group, Lead, LegInverse, Placement, Solves, Wrist, in_declared_mode, length,
    slide_to_distance, those_that, turn_to_distance,
};
use crate::leg::Joint;
use crate::pose::wrap_angle;

/// A leg's distance joint at a platform pose: its value and its first and
/// second derivatives by the placed point, all in the leg's base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct Actuator<T: nalgebra::Scalar> {
    /// The joint's value: a revolute joint's angle on the turn nearest the
    /// seed, a prismatic joint's length.
    pub value: T,
    /// `∂v/∂P = d / m`, by the placed point `P`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub gradient: Vector3<T>,
    /// `P − p`: from the end frame's origin to the placed point.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub lever: Vector3<T>,
    /// `C'`, the way the first joint moves the group's point.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    sweep: Vector3<T>,
    /// `(‖C'‖² − d·C'' − ‖D'‖²) / m`.
    curvature: T,
    /// `1 / m`.
    inverse_scale: T,
}

impl<T: RealField + Copy> Actuator<T> {
    /// `(∂²v/∂P²) x`, the Hessian by the placed point applied to `x`, in
    /// dot products: `(x − C' (g·x) − g (C'·x)) / m + κ g (g·x)`.
    pub fn hessian_times(&self, x: &Vector3<T>) -> Vector3<T> {
        let (g, c) = (&self.gradient, &self.sweep);
        let gx = g.dot(x);
        (x - c * gx - g * c.dot(x)) * self.inverse_scale + g * (self.curvature * gx)
    }

    /// `∂²v/∂P²`.
    pub fn hessian(&self) -> Matrix3<T> {
        Matrix3::from_columns(&[
            self.hessian_times(&Vector3::x()),
            self.hessian_times(&Vector3::y()),
            self.hessian_times(&Vector3::z()),
        ])
    }
}

impl<T: RealField + Copy> LegInverse<T> {
    /// The joint whose value alone sets the distance the placement
    /// reaches: a swing's first joint, a slide's prismatic one.
    pub fn distance_joint(&self) -> usize {
        match &self.placement {
            Placement::Swing { .. } => 0,
            Placement::Slide { group, .. } => group.joints,
        }
    }

    /// The [`distance_joint`](LegInverse::distance_joint) for the end frame
    /// at (`position`, `rotation`), `joints` the leg's (as the mechanism has
    /// them, working modes included): of its two values, the one in its
    /// working mode and, for a swing, with the group's joints in theirs
    /// (the elbow of an R-R-R arm, the lift of a Delta's), then the one
    /// nearest `seed`. `None` out of reach, or where the distance does not
    /// fix it (a straight elbow, a Type I singularity of the leg).
    pub fn actuator(
        &self,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        joints: &[Joint],
        seed: T,
    ) -> Option<Actuator<T>> {
        let joint = joints.get(self.distance_joint())?;
        let point = match self.wrist {
            Wrist::None => *position,
            _ => position - rotation * (self.end.rotation.transpose() * self.end.translation),
        };
        let base = &self.base.rotation;
        let u = base.transpose() * (point - self.base.translation);
        let zero = Vector3::zeros();
        // v, C(v), C'(v), C''(v), D(v), D'(v) (D'' is zero in all three).
        let (value, c, c1, c2, d, d1) = match &self.placement {
            Placement::Swing {
                lead, offset, rod, ..
            } => {
                let o = &offset.translation;
                // The group's joint that tells the first joint's two values
                // apart by its declared mode, if it has one.
                let telling = self.telling(joints);
                let rod = Vector3::new(rod.translation.norm(), T::zero(), T::zero());
                match lead {
                    Lead::Revolute(k) => {
                        let mut pair = turn_to_distance(k, o, &u, rod.x);
                        if let Some(j) = telling {
                            pair = self.turns_in_group_mode(&u, j, pair);
                        }
                        let a = pick(pair, joint, seed)?;
                        let c = a.rotation(k) * o;
                        let c1 = k.cross(&c);
                        (on_seed_turn(a, seed), c, c1, k.cross(&c1), rod, zero)
                    }
                    Lead::Prismatic(axis) => {
                        let mut pair = slide_to_distance(axis, &(o - u), rod.x);
                        if let Some(j) = telling {
                            pair = self.slides_in_group_mode(&u, j, pair);
                        }
                        let s = pick_length(pair, joint, seed)?;
                        (s, o + axis * s, *axis, zero, rod, zero)
                    }
                }
            }
            Placement::Slide { axis, offset, .. } => {
                let o = &offset.translation;
                let s = pick_length(slide_to_distance(axis, o, u.norm()), joint, seed)?;
                (s, zero, zero, zero, axis * s + o, *axis)
            }
        };
        let to = u - c;
        let m = to.dot(&c1) + d.dot(&d1);
        let inverse_scale = T::one() / m;
        // The Hessian is B (I − C' gᵀ − g C'ᵀ + κ m g gᵀ) Bᵀ / m with g in
        // the placement's frame: with g and C' turned to the base frame,
        // B I Bᵀ = I leaves dot products only.
        let curvature = (c1.norm_squared() - to.dot(&c2) - d1.norm_squared()) * inverse_scale;
        Actuator::from_parts(
            value,
            base * (to * inverse_scale),
            point - position,
            base * c1,
            curvature,
            inverse_scale,
        )
    }

    /// Of a swing's group, the joint that tells its first joint's two
    /// values apart by its declared mode (in `joints`, the leg's as the
    /// mechanism has them), if it has one: of a group of one, its joint; of
    /// two, the second, the first taking either sign with either value.
    pub fn telling<'j>(&self, joints: &'j [Joint]) -> Option<&'j Joint> {
        match &self.placement {
            Placement::Swing { group, .. } => {
                joints.get(group.joints).filter(|j| j.branch.is_some())
            }
            Placement::Slide { .. } => None,
        }
    }

    /// Of a swing's first (revolute) joint's two values for the placed
    /// point `u`, those with the group's joint `telling` in its declared
    /// mode, when one is and the other not (`those_that`).
    pub fn turns_in_group_mode(
        &self,
        u: &Vector3<T>,
        telling: &Joint,
        pair: [Option<Angle<T>>; 2],
    ) -> [Option<Angle<T>>; 2] {
        match &self.placement {
            Placement::Swing {
                lead: Lead::Revolute(k),
                offset,
                group,
                rod,
            } => {
                let place = |a: &Angle<T>| {
                    let r = a.rotation(k);
                    (r * offset.rotation, r * offset.translation)
                };
                in_group_mode(group, &rod.translation, u, telling, pair, place)
            }
            _ => pair,
        }
    }

    /// [`turns_in_group_mode`](LegInverse::turns_in_group_mode) for a
    /// swing whose first joint slides.
    pub fn slides_in_group_mode(
        &self,
        u: &Vector3<T>,
        telling: &Joint,
        pair: [Option<T>; 2],
    ) -> [Option<T>; 2] {
        match &self.placement {
            Placement::Swing {
                lead: Lead::Prismatic(axis),
                offset,
                group,
                rod,
            } => {
                let place = |s: &T| (offset.rotation, axis * *s + offset.translation);
                in_group_mode(group, &rod.translation, u, telling, pair, place)
            }
            _ => pair,
        }
    }
}

impl<T: RealField + Copy> Actuator<T> {
    /// The actuator of value `value`, `gradient = ∂v/∂P`, `lever = P − p`,
    /// `sweep = C'` (both turned to the leg's base frame), `curvature = κ / m`
    /// and `inverse_scale = 1 / m`; `None` where `m` is zero or the
    /// gradient is not finite (a straight elbow, a Type I singularity of
    /// the leg).
    pub fn from_parts(
        value: T,
        gradient: Vector3<T>,
        lever: Vector3<T>,
        sweep: Vector3<T>,
        curvature: T,
        inverse_scale: T,
    ) -> Option<Self> {
        let ok = inverse_scale.is_finite() && gradient.iter().all(|v| v.is_finite());
        ok.then_some(Actuator {
            value,
            gradient,
            lever,
            sweep,
            curvature,
            inverse_scale,
        })
    }
}

/// A revolute joint's value at `angle`, on the turn nearest `seed` when
/// there is one.
#[inline(always)]
pub fn on_seed_turn<T: RealField + Copy>(angle: Angle<T>, seed: T) -> T {
    let exact = angle.value();
    if seed.is_finite() {
        seed + wrap_angle(exact - seed)
    } else {
        exact
    }
}

/// Of a swing's first joint's two values, those with which the group's
/// joint `telling` is in its declared mode, when one is and the other not
/// ([`those_that`]). `place` gives, for a value, the frame the group turns in
/// and where it puts the group's point; `u` is the placed point, `rod` the
/// group's reach to it. Out of line: only legs with such a mode pay for it.
#[inline(never)]
fn in_group_mode<T: RealField + Copy, X: Copy>(
    group: &Group<T>,
    rod: &Vector3<T>,
    u: &Vector3<T>,
    telling: &Joint,
    pair: [Option<X>; 2],
    place: impl Fn(&X) -> (Matrix3<T>, Vector3<T>),
) -> [Option<X>; 2] {
    let holds = |x: &X| {
        let (frame, at) = place(x);
        let toward = frame.transpose() * (u - at);
        group.turns(rod, &toward).iter().flatten().any(|angles| {
            angles
                .get(group.joints.wrapping_sub(1))
                .is_some_and(|a| in_declared_mode(telling, a))
        })
    };
    those_that(pair, holds)
}

#[inline(always)]
/// Of a revolute joint's two values, the one in `joint`'s working mode,
/// then the one nearest `seed`.
pub fn pick<T: RealField + Copy>(
    pair: [Option<Angle<T>>; 2],
    joint: &Joint,
    seed: T,
) -> Option<Angle<T>> {
    let distance = |a: &Angle<T>| {
        let d = wrap_angle(a.approximate() - seed).abs();
        if d.is_finite() { d } else { T::zero() }
    };
    best(pair, |a| in_declared_mode(joint, a), distance)
}

#[inline(always)]
/// Of a prismatic joint's two lengths, the one in `joint`'s working mode,
/// then the one nearest `seed`.
pub fn pick_length<T: RealField + Copy>(pair: [Option<T>; 2], joint: &Joint, seed: T) -> Option<T> {
    let distance = |s: &T| {
        let d = (*s - seed).abs();
        if d.is_finite() { d } else { T::zero() }
    };
    best(pair, |s| in_declared_mode(joint, &length(*s)), distance)
}

#[inline(always)]
/// The better of two: in mode first, then nearer.
fn best<X: Copy, T: RealField + Copy>(
    pair: [Option<X>; 2],
    in_mode: impl Fn(&X) -> bool,
    distance: impl Fn(&X) -> T,
) -> Option<X> {
    match pair {
        [Some(a), Some(b)] => {
            let (a_in, b_in) = (in_mode(&a), in_mode(&b));
            let second = if a_in == b_in {
                distance(&b) < distance(&a)
            } else {
                b_in
            };
            Some(if second { b } else { a })
        }
        [a, b] => a.or(b),
    }
}

/// Whether forward kinematics can be solved on the platform pose for a
/// leg of `joints` whose closed form solves `solves` with `distance` its
/// distance joint, on `rows` closure rows (`position_rows` when they are
/// all position rows): as many joints as rows, a closed form that meets
/// them exactly, and one actuator, its distance joint. Evaluated at
/// compile time for each leg of a mechanism.
pub const fn task_space_leg(
    joints: &[Joint],
    solves: Option<Solves>,
    distance: Option<usize>,
    rows: usize,
    position_rows: bool,
) -> bool {
    let exact = match solves {
        Some(Solves::Pose) => true,
        Some(Solves::Position) => position_rows,
        _ => false,
    };
    let Some(d) = distance else {
        return false;
    };
    if !exact || joints.len() != rows || d >= joints.len() || !joints[d].active {
        return false;
    }
    let mut active = 0;
    let mut i = 0;
    while i < joints.len() {
        if joints[i].active {
            active += 1;
        }
        i += 1;
    }
    active == 1
}
