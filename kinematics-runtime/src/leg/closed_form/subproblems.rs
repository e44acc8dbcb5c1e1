//! The geometric subproblems every closed form is made of: a turn that
//! takes one vector onto another's direction, turns and slides that put a
//! point at a distance, two turns about axes through one point.

use nalgebra::{Matrix3, RealField, Vector3};

use super::Angle;

/// `f` of each of a pair (straight-line code, where `[_; 2]::map` is not
/// inlined).
#[inline(always)]
pub(super) fn both<X, Y>(pair: [Option<X>; 2], mut f: impl FnMut(X) -> Y) -> [Option<Y>; 2] {
    let [a, b] = pair;
    [a.map(&mut f), b.map(f)]
}

/// How far past the edge of reach (relative) a subproblem still counts as
/// on it, against rounding: `1000 ε`.
pub(super) fn slack<T: RealField + Copy>() -> T {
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
