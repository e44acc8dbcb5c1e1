//! Poses returned by generated legs: planar `(x, y, φ)` and spatial `(p, R)`.

use nalgebra::{
    Isometry2, Isometry3, Matrix3, Matrix4, RealField, Rotation3, Scalar, Translation2,
    Translation3, UnitComplex, UnitQuaternion, Vector3,
};

/// A pose in SE(2): position `(x, y)` and orientation `phi` (radians);
/// frames, rows and units: [conventions](crate::conventions#poses-and-their-rows).
///
/// `phi` is the sum of the joint and constant angles along the leg, not wrapped:
/// it is the exact value whose derivative the leg Jacobian's third row gives.
/// The default is the base frame itself.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct PlanarPose<T> {
    /// Position along the base x axis.
    pub x: T,
    /// Position along the base y axis.
    pub y: T,
    /// Orientation about the base z axis, in radians.
    pub phi: T,
}

impl<T: RealField + Copy> PlanarPose<T> {
    /// Builds a pose from its three components.
    ///
    /// ```
    /// let pose = kinematics_runtime::PlanarPose::new(1.0, 2.0, 0.5);
    /// assert_eq!(pose.to_vector(), nalgebra::Vector3::new(1.0, 2.0, 0.5));
    /// ```
    pub const fn new(x: T, y: T, phi: T) -> Self {
        Self { x, y, phi }
    }

    /// The pose as the column `(x, y, φ)`, the rows of the planar Jacobian.
    pub fn to_vector(&self) -> Vector3<T> {
        Vector3::new(self.x, self.y, self.phi)
    }
}

/// A pose in SE(3): position `p` and orientation `R`, both in the base frame
/// ([conventions](crate::conventions#poses-and-their-rows)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct SpatialPose<T: Scalar> {
    /// Position of the leg's end frame in the base frame.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub position: Vector3<T>,
    /// Orientation of the leg's end frame in the base frame.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows::rotation"))]
    pub rotation: Rotation3<T>,
}

impl<T: RealField + Copy> SpatialPose<T> {
    /// Builds a pose from a position and a rotation matrix.
    ///
    /// The matrix is taken as it is: generated legs build it as a product of
    /// rotations, so it is orthonormal up to rounding.
    ///
    /// ```
    /// use nalgebra::{Matrix3, Vector3};
    /// let pose = kinematics_runtime::SpatialPose::new(Vector3::new(1.0, 2.0, 3.0), Matrix3::identity());
    /// assert_eq!(pose.rotation.matrix(), &Matrix3::identity());
    /// ```
    pub fn new(position: Vector3<T>, rotation: Matrix3<T>) -> Self {
        Self {
            position,
            rotation: Rotation3::from_matrix_unchecked(rotation),
        }
    }
}

impl<T: RealField + Copy> Default for PlanarPose<T> {
    /// The base frame itself.
    fn default() -> Self {
        Self::new(T::zero(), T::zero(), T::zero())
    }
}

impl<T: RealField + Copy> Default for SpatialPose<T> {
    /// The base frame itself: zero position, identity rotation.
    fn default() -> Self {
        Self::new(Vector3::zeros(), Matrix3::identity())
    }
}

impl<T: RealField + Copy> From<Isometry2<T>> for PlanarPose<T> {
    /// The isometry's translation and angle (in `(−π, π]`).
    fn from(iso: Isometry2<T>) -> Self {
        Self::new(
            iso.translation.vector.x,
            iso.translation.vector.y,
            iso.rotation.angle(),
        )
    }
}

impl<T: RealField + Copy> From<PlanarPose<T>> for Isometry2<T> {
    fn from(pose: PlanarPose<T>) -> Self {
        Isometry2::from_parts(
            Translation2::new(pose.x, pose.y),
            UnitComplex::new(pose.phi),
        )
    }
}

impl<T: RealField + Copy> SpatialPose<T> {
    /// The pose of a position and a unit quaternion.
    pub fn from_quaternion(position: Vector3<T>, rotation: &UnitQuaternion<T>) -> Self {
        Self {
            position,
            rotation: rotation.to_rotation_matrix(),
        }
    }

    /// The pose of a homogeneous transform `[R p; 0 1]` (its last row is
    /// not read), as CAD exports and URDF tools write them.
    pub fn from_homogeneous(m: &Matrix4<T>) -> Self {
        Self::new(
            m.fixed_view::<3, 1>(0, 3).into_owned(),
            m.fixed_view::<3, 3>(0, 0).into_owned(),
        )
    }

    /// The homogeneous transform `[R p; 0 1]`.
    pub fn to_homogeneous(&self) -> Matrix4<T> {
        let mut m = self.rotation.to_homogeneous();
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.position);
        m
    }
}

impl<T: RealField + Copy> From<Isometry3<T>> for SpatialPose<T> {
    fn from(iso: Isometry3<T>) -> Self {
        Self::from_quaternion(iso.translation.vector, &iso.rotation)
    }
}

impl<T: RealField + Copy> From<SpatialPose<T>> for Isometry3<T> {
    /// The rotation re-orthonormalised into a unit quaternion.
    fn from(pose: SpatialPose<T>) -> Self {
        Isometry3::from_parts(
            Translation3::from(pose.position),
            UnitQuaternion::from_rotation_matrix(&pose.rotation),
        )
    }
}

/// A pose whose difference closes a loop: `self ⊖ other` as `M` task rows
/// ([conventions](crate::conventions#differences-of-poses)).
pub trait TaskPose<T: RealField + Copy, const M: usize>: Copy {
    /// Planar `(Δx, Δy, wrap(Δφ))`; spatial `(Δp, vee(log(R_self R_otherᵀ)))`,
    /// the rotation error in the base frame.
    fn error(&self, other: &Self) -> nalgebra::SVector<T, M>;

    /// `self ⊕ step`, the inverse of [`error`](TaskPose::error): planar
    /// `(x + Δx, y + Δy, φ + Δφ)`; spatial `(p + Δp, exp([Δω]×) R)`, the
    /// rotation by `Δω` about the base axes.
    fn moved(&self, step: &nalgebra::SVector<T, M>) -> Self;

    /// Whether every component is finite.
    fn is_finite(&self) -> bool;

    /// The size of the coordinate on each row of [`error`](TaskPose::error),
    /// which a step on that row is measured against: planar `(|x|, |y|,
    /// |φ|)`; spatial `|p|` on each axis and zero on the rotation's rows,
    /// whose steps are angles in radians.
    fn magnitudes(&self) -> nalgebra::SVector<T, M>;
}

impl<T: RealField + Copy> TaskPose<T, 3> for PlanarPose<T> {
    fn error(&self, other: &Self) -> Vector3<T> {
        Vector3::new(
            self.x - other.x,
            self.y - other.y,
            wrap_angle(self.phi - other.phi),
        )
    }

    fn moved(&self, step: &Vector3<T>) -> Self {
        PlanarPose::new(self.x + step.x, self.y + step.y, self.phi + step.z)
    }

    fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.phi.is_finite()
    }

    fn magnitudes(&self) -> Vector3<T> {
        Vector3::new(self.x.abs(), self.y.abs(), self.phi.abs())
    }
}

impl<T: RealField + Copy> TaskPose<T, 6> for SpatialPose<T> {
    fn error(&self, other: &Self) -> nalgebra::SVector<T, 6> {
        let dp = self.position - other.position;
        let w = log_so3(&(self.rotation.matrix() * other.rotation.matrix().transpose()));
        nalgebra::SVector::<T, 6>::new(dp.x, dp.y, dp.z, w.x, w.y, w.z)
    }

    fn moved(&self, step: &nalgebra::SVector<T, 6>) -> Self {
        let turn = Rotation3::new(Vector3::new(step[3], step[4], step[5]));
        SpatialPose {
            position: self.position + Vector3::new(step[0], step[1], step[2]),
            rotation: turn * self.rotation,
        }
    }

    fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.rotation.matrix().iter().all(|v| v.is_finite())
    }

    fn magnitudes(&self) -> nalgebra::SVector<T, 6> {
        let p = self.position.abs();
        nalgebra::SVector::<T, 6>::new(p.x, p.y, p.z, T::zero(), T::zero(), T::zero())
    }
}

/// An angle wrapped to `(−π, π]`.
///
/// ```
/// use core::f64::consts::PI;
/// assert!((kinematics_runtime::wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// assert_eq!(kinematics_runtime::wrap_angle(-PI), PI);
/// ```
pub fn wrap_angle<T: RealField + Copy>(a: T) -> T {
    let pi = T::pi();
    // Already in (−π, π]: as it is (what the formula below gives too,
    // without its `floor`).
    if a > -pi && a <= pi {
        return a;
    }
    // One turn off (the difference of two wrapped angles): as below, by
    // one turn, without `floor` (a library call on many targets).
    let two_pi = T::two_pi();
    let one = if a > pi { a - two_pi } else { a + two_pi };
    if one > -pi && one <= pi {
        return one;
    }
    let w = a - two_pi * ((a + pi) / two_pi).floor();
    if w <= -pi { w + two_pi } else { w }
}

/// The rotation vector of a rotation matrix (the log map of SO(3)),
/// accurate near zero, where `acos` of the trace loses half the digits.
///
/// ```
/// use nalgebra::{Rotation3, Vector3};
/// let w = Vector3::new(1e-7, -2e-7, 3e-7);
/// let r = Rotation3::new(w);
/// assert!((kinematics_runtime::log_so3(r.matrix()) - w).norm() < 1e-20);
/// ```
pub fn log_so3<T: RealField + Copy>(m: &Matrix3<T>) -> Vector3<T> {
    let half = nalgebra::convert::<f64, T>(0.5);
    let v = Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * half;
    let s = v.norm();
    let c = (m.trace() - T::one()) * half;
    let theta = s.atan2(c);
    if theta > nalgebra::convert::<f64, T>(3.0) {
        // Near π the antisymmetric part vanishes: read the axis from the
        // symmetric part, `R + Rᵀ = 2 cos θ I + 2 (1 − cos θ) a aᵀ`.
        let one_minus_c = T::one() - c;
        let mut axis = Vector3::new(
            crate::scalar::sqrt(crate::scalar::larger(
                T::zero(),
                (m[(0, 0)] - c) / one_minus_c,
            )),
            crate::scalar::sqrt(crate::scalar::larger(
                T::zero(),
                (m[(1, 1)] - c) / one_minus_c,
            )),
            crate::scalar::sqrt(crate::scalar::larger(
                T::zero(),
                (m[(2, 2)] - c) / one_minus_c,
            )),
        );
        // Signs relative to the largest component, then along v.
        let k = axis.imax();
        for i in 0..3 {
            if i != k {
                let sym = m[(i, k)] + m[(k, i)];
                if sym < T::zero() {
                    axis[i] = -axis[i];
                }
            }
        }
        if axis.dot(&v) < T::zero() {
            axis = -axis;
        }
        let n = axis.norm();
        if n > T::zero() {
            axis * (theta / n)
        } else {
            axis
        }
    } else if s < nalgebra::convert::<f64, T>(1e-9) {
        v * (T::one() + theta * theta / nalgebra::convert::<f64, T>(6.0))
    } else {
        v * (theta / s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::TestRng;

    #[test]
    fn planar_poses_round_trip_through_isometries() {
        let mut rng = TestRng::new(31);
        for _ in 0..1000 {
            let pose = PlanarPose::new(
                rng.uniform(-5.0, 5.0),
                rng.uniform(-5.0, 5.0),
                rng.uniform(-3.1, 3.1),
            );
            let iso: Isometry2<f64> = pose.into();
            let back = PlanarPose::from(iso);
            assert!(
                (back.to_vector() - pose.to_vector()).amax() < 1e-12,
                "{back:?}"
            );
            // The isometry moves points as the pose does.
            let local = nalgebra::Point2::new(0.3, -0.7);
            let (s, c) = pose.phi.sin_cos();
            let moved = iso * local;
            assert!((moved.x - (pose.x + c * local.x - s * local.y)).abs() < 1e-12);
            assert!((moved.y - (pose.y + s * local.x + c * local.y)).abs() < 1e-12);
        }
        // φ outside (−π, π] comes back wrapped.
        let turned = PlanarPose::from(Isometry2::from(PlanarPose::new(0.0, 0.0, 7.0)));
        assert!((turned.phi - wrap_angle(7.0_f64)).abs() < 1e-12);
    }

    #[test]
    fn spatial_poses_round_trip_through_isometries_quaternions_and_matrices() {
        let mut rng = TestRng::new(32);
        for _ in 0..1000 {
            let axis = Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            );
            let rotation = Rotation3::new(axis * 2.5);
            let position = Vector3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), 0.5);
            let pose = SpatialPose::new(position, *rotation.matrix());
            let iso: Isometry3<f64> = pose.into();
            let back = SpatialPose::from(iso);
            assert!((back.position - position).amax() < 1e-12);
            assert!((back.rotation.matrix() - rotation.matrix()).amax() < 1e-12);
            let q = UnitQuaternion::from_rotation_matrix(&rotation);
            let from_q = SpatialPose::from_quaternion(position, &q);
            assert!((from_q.rotation.matrix() - rotation.matrix()).amax() < 1e-12);
            let m = pose.to_homogeneous();
            assert!((m - iso.to_homogeneous()).amax() < 1e-12);
            assert_eq!(m.row(3), nalgebra::RowVector4::new(0.0, 0.0, 0.0, 1.0));
            let from_m = SpatialPose::from_homogeneous(&m);
            assert_eq!(from_m, pose);
        }
    }
}
