// A planar five-bar: two arms actuated at their shoulders, closing on the
// position of their common distal joint.

use kinematics::PlanarPose;

kinematics::leg! {
    /// One arm: shoulder on the base line, upper arm, elbow, forearm.
    pub planar leg Arm {
        param shoulder, upper, fore;
        translate(shoulder, 0.0);
        revolute a about z, active;
        translate(upper, 0.0);
        revolute b about z;
        translate(fore, 0.0);
    }
}

kinematics::mechanism! {
    /// Shoulders 0.5 apart, upper arms 0.4, forearms 0.6; elbows out (the
    /// left arm's elbow to the left, the right one's to the right).
    pub planar mechanism FiveBar {
        legs: Arm(b: negative), Arm(b: positive);
        task: x, y;
    }
}

pub(crate) fn params() -> FiveBarParams<f64> {
    FiveBarParams(
        ArmParams {
            shoulder: -0.25,
            upper: 0.4,
            fore: 0.6,
        },
        ArmParams {
            shoulder: 0.25,
            upper: 0.4,
            fore: 0.6,
        },
    )
}

/// A point of the workspace above the base line for each point of `[0, 1]²`.
pub(crate) fn pose(u: [f64; 2]) -> PlanarPose<f64> {
    PlanarPose::new(0.3 * (2.0 * u[0] - 1.0), 0.55 + 0.25 * u[1], 0.0)
}

/// Elbows out: the left arm's elbow to the left, the right one's to the right.
pub(crate) fn seed() -> FiveBarJoints<f64> {
    FiveBarJoints::new(2.0, -1.2, 1.1, 1.2)
}
