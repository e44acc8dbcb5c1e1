//! Poses returned by generated legs: planar `(x, y, φ)` and spatial `(p, R)`.

use nalgebra::{Matrix3, RealField, Rotation3, Scalar, Vector3};

/// A pose in SE(2): position `(x, y)` and orientation `phi` (radians).
///
/// `phi` is the sum of the joint and constant angles along the leg, not wrapped:
/// it is the exact value whose derivative the leg Jacobian's third row gives.
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// A pose in SE(3): position `p` and orientation `R`, both in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialPose<T: Scalar> {
    /// Position of the leg's end frame in the base frame.
    pub position: Vector3<T>,
    /// Orientation of the leg's end frame in the base frame.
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
