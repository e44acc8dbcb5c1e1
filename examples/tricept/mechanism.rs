// A Tricept: three actuated U-P-S struts and a passive central column, a
// universal joint at the base and a prismatic joint along it, fixed to the
// platform. The column leaves the platform three degrees of freedom (its
// two swings and its length); the struts drive them. The legs meet on the
// whole pose; the controller commands the position.

use kinematics::SpatialPose;
use nalgebra::{Matrix3, Vector3};

#[path = "../stewart/mechanism.rs"]
#[allow(dead_code)]
pub(crate) mod stewart;

kinematics::leg! {
    /// The passive central column: a universal joint at the base origin and
    /// a prismatic joint along its axis, its end the platform frame.
    pub spatial leg Column {
        revolute swing_x about x;
        revolute swing_y about y;
        prismatic length along z;
    }
}

kinematics::mechanism! {
    /// Struts from a base circle of radius 0.4 m to a platform circle of
    /// radius 0.15 m, at 90°, 210° and 330°.
    pub spatial mechanism Tricept {
        legs: Column, stewart::Ups, stewart::Ups, stewart::Ups;
        closure: x, y, z, rx, ry, rz;
        task: x, y, z;
    }
}

pub(crate) const BASE_RADIUS: f64 = 0.4;
pub(crate) const PLATFORM_RADIUS: f64 = 0.15;

/// Strut `j`'s azimuth: 90°, 210°, 330°.
pub(crate) fn azimuth(j: usize) -> f64 {
    (90.0 + 120.0 * j as f64).to_radians()
}

/// Strut `j`'s base point and its platform point (platform frame).
pub(crate) fn strut_points(j: usize) -> (Vector3<f64>, Vector3<f64>) {
    let (s, c) = azimuth(j).sin_cos();
    (
        Vector3::new(BASE_RADIUS * c, BASE_RADIUS * s, 0.0),
        Vector3::new(PLATFORM_RADIUS * c, PLATFORM_RADIUS * s, 0.0),
    )
}

pub(crate) fn params() -> TriceptParams<f64> {
    let strut = |j: usize| {
        let (b, p) = strut_points(j);
        stewart::UpsParams {
            bx: b.x,
            by: b.y,
            px: p.x,
            py: p.y,
        }
    };
    TriceptParams((), strut(0), strut(1), strut(2))
}

/// The platform level at `height` above the base centre.
pub(crate) fn level(height: f64) -> SpatialPose<f64> {
    SpatialPose::new(Vector3::new(0.0, 0.0, height), Matrix3::identity())
}

/// Every joint near the home pose: the column upright at 0.8 m, each strut
/// straight (inverse kinematics refines it).
pub(crate) fn seed() -> TriceptJoints<f64> {
    TriceptJoints::from_fn(|i, _| match i {
        2 => 0.8,
        i if i >= 3 && (i - 3) % 6 == 2 => 0.84,
        _ => 0.0,
    })
}
