// A Delta robot of commercial size: three legs of an actuated shoulder, an
// upper arm and a forearm, closing on the position of the travelling plate.
//
// The forearm parallelograms keep the plate parallel to the base, so the
// plate's attachment offset is a constant translation in the base frame; it
// is folded into the shoulder offset (`base − plate` radius) and each leg
// ends at the plate's centre.

use kinematics::SpatialPose;
use nalgebra::{Matrix3, SVector, Vector3};

kinematics::leg! {
    /// One Delta leg in its own vertical plane at azimuth `azimuth`.
    pub spatial leg DeltaLeg {
        param azimuth;
        rotate(z, azimuth);
        translate(0.2 - 0.05, 0, 0);
        revolute shoulder about y, active;
        translate(0.35, 0, 0);
        revolute swing about z;
        revolute lift about y, branch(positive);
        translate(0.8, 0, 0);
    }
}

kinematics::mechanism! {
    /// Base radius 0.2 m, plate radius 0.05 m, upper arms 0.35 m, forearms
    /// 0.8 m: the size of a commercial picking Delta.
    pub spatial mechanism Delta {
        legs: DeltaLeg, DeltaLeg, DeltaLeg;
        task: x, y, z;
    }
}

pub(crate) fn params() -> DeltaParams<f64> {
    let leg = |deg: f64| DeltaLegParams {
        azimuth: deg.to_radians(),
    };
    DeltaParams(leg(0.0), leg(120.0), leg(240.0))
}

/// A plate position in the working cylinder for each point of `[0, 1]³`.
pub(crate) fn pose(u: [f64; 3]) -> SpatialPose<f64> {
    let p = Vector3::new(
        0.2 * (2.0 * u[0] - 1.0),
        0.2 * (2.0 * u[1] - 1.0),
        -0.75 + 0.2 * (2.0 * u[2] - 1.0),
    );
    SpatialPose::new(p, Matrix3::identity())
}

/// Arms down-and-out (shoulder 0.5 rad), forearms down-and-in (bent a
/// further 1.7 rad in the leg's plane).
pub(crate) fn seed() -> DeltaJoints<f64> {
    SVector::from_fn(|i, _| match i % 3 {
        0 => 0.5,
        1 => 0.0,
        _ => 1.7,
    })
}
