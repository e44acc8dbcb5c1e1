//! The rigid transforms and angles the subproblems work in, and a pose's
//! end frame as a point and a rotation.

use nalgebra::{Matrix3, RealField, Vector3};

use crate::pose::{PlanarPose, SpatialPose};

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
    pub(super) fn new(cos: T, sin: T) -> Self {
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
    /// where `sin_flips` (see [`turned`](super::turned)).
    #[inline(always)]
    pub fn turned(&self, cos_flips: bool, sin_flips: bool) -> Self {
        let flip = |x: T, flips: bool| if flips { -x } else { x };
        Angle::new(flip(self.cos, cos_flips), flip(self.sin, sin_flips))
    }

    /// The angle, in `(−π, π]`.
    pub fn value(&self) -> T {
        crate::leg::arctan::atan2(self.sin, self.cos)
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
