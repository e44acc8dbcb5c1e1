// A Stewart-Gough 6-UPS platform: six legs of six joints, 30 passive joints,
// closing on the full spatial pose.

use kinematics::SpatialPose;
use nalgebra::{ComplexField, Rotation3, SVector, Vector3};

kinematics::leg! {
    /// A U-P-S leg: base point, universal joint, actuated prismatic joint,
    /// spherical joint, then from the platform point to the platform origin.
    pub spatial leg Ups {
        param bx, by, px, py;
        translate(bx, by, 0);
        revolute u1 about x;
        revolute u2 about y;
        prismatic d along z, active, branch(positive);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-px, -py, 0);
    }
}

kinematics::mechanism! {
    /// A 6-6 platform: base points on a circle of radius 1 in pairs at 0°,
    /// 120°, 240° ± 15°, platform points on radius 0.5 at 60°, 180°, 300°
    /// ∓ 45°, so that neighbouring legs cross.
    pub spatial mechanism Stewart {
        legs: Ups, Ups, Ups, Ups, Ups, Ups;
        task: x, y, z, rx, ry, rz;
    }
}

pub(crate) fn params() -> StewartParams<f64> {
    let leg = |j: usize| {
        let pair = (j / 2) as f64;
        let sign = if j.is_multiple_of(2) { -1.0 } else { 1.0 };
        let b = (120.0 * pair + 15.0 * sign).to_radians();
        let p = (120.0 * pair + 60.0 * sign).to_radians();
        // (`ComplexField`'s, so that this file builds without `std` too.)
        let ((by, bx), (py, px)) = (ComplexField::sin_cos(b), ComplexField::sin_cos(p));
        UpsParams {
            bx,
            by,
            px: 0.5 * px,
            py: 0.5 * py,
        }
    };
    StewartParams(leg(0), leg(1), leg(2), leg(3), leg(4), leg(5))
}

/// A pose of the workspace for each point of `[0, 1]⁶`: ±0.1 sideways,
/// 0.9-1.1 high, rotations up to 0.15 rad about each axis.
pub(crate) fn pose(u: [f64; 6]) -> SpatialPose<f64> {
    let s = |i: usize, a: f64| a * (2.0 * u[i] - 1.0);
    let p = Vector3::new(s(0, 0.1), s(1, 0.1), 1.0 + s(2, 0.1));
    let w = Vector3::new(s(3, 0.15), s(4, 0.15), s(5, 0.15));
    SpatialPose::new(p, *Rotation3::new(w).matrix())
}

/// Every leg straight up at unit length.
pub(crate) fn seed() -> StewartJoints<f64> {
    SVector::from_fn(|i, _| if i % 6 == 2 { 1.0 } else { 0.0 })
}
