// A 3-RRR planar parallel robot actuated at the base: the declaration and
// geometry shared by the example and its tests.

use kinematics::PlanarPose;
use nalgebra::SVector;

kinematics::leg! {
    /// An R-R-R leg: actuated base joint, two links, platform joint, then
    /// from the platform attachment point to the platform origin.
    pub planar leg Rrr {
        param bx, by, px, py;
        translate(bx, by);
        revolute shoulder about z, active;
        translate(0.6, 0.0);
        revolute elbow about z, branch(positive);
        translate(0.6, 0.0);
        revolute wrist about z;
        translate(-px, -py);
    }
}

kinematics::mechanism! {
    /// A symmetric 3-RRR: base joints on a circle of radius 1, platform
    /// joints on a circle of radius 0.25, links of 0.6.
    pub planar mechanism ThreeRrr {
        legs: Rrr, Rrr, Rrr;
        task: x, y, phi;
    }
}

pub(crate) fn params() -> ThreeRrrParams<f64> {
    let leg = |deg: f64| {
        let a = deg.to_radians();
        RrrParams {
            bx: a.cos(),
            by: a.sin(),
            px: 0.25 * a.cos(),
            py: 0.25 * a.sin(),
        }
    };
    ThreeRrrParams(leg(90.0), leg(210.0), leg(330.0))
}

/// The home pose and a pose in the workspace for each point of `[0, 1]³`.
pub(crate) fn pose(u: [f64; 3]) -> PlanarPose<f64> {
    PlanarPose::new(
        0.15 * (2.0 * u[0] - 1.0),
        0.15 * (2.0 * u[1] - 1.0),
        0.3 * (2.0 * u[2] - 1.0),
    )
}

/// Elbows bent to the same side: shoulders aim left of the platform joint.
pub(crate) fn seed() -> ThreeRrrJoints<f64> {
    let mut s = SVector::zeros();
    for (j, deg) in [90.0f64, 210.0, 330.0].iter().enumerate() {
        let inward = (deg + 180.0).to_radians();
        s[3 * j] = inward - 1.0;
        s[3 * j + 1] = 2.0;
        s[3 * j + 2] = -(inward + 1.0);
    }
    s
}
