// A 4-RRR planar parallel robot: four actuated base joints for the
// platform's three degrees of freedom. The fourth actuator is redundant:
// it is there to push the Type II singularities of a 3-RRR out of the
// workspace and to preload the structure, and it makes the actuators'
// values consistent only on a three-dimensional subset.
//
// The legs meet on the whole planar pose (x, y, φ): 9 closure equations
// for 8 passive joints, one more than a 3-RRR, so forward kinematics is a
// least-squares problem whose residual says how consistent the four motor
// angles are.

use kinematics::PlanarPose;
use nalgebra::{Vector2, Vector4};

// The 3-RRR's leg: the actuated base joint at `(bx, by)`, links of 0.6 m,
// the elbow (its working mode declared), the platform joint.
#[path = "../three_rrr/mechanism.rs"]
#[allow(dead_code)]
pub(crate) mod three_rrr;
pub(crate) use three_rrr::{Rrr, RrrParams};

kinematics::mechanism! {
    /// Base joints at the corners of a square (on a circle of radius
    /// 1 m at 45°, 135°, 225° and 315°), platform joints on a circle of
    /// radius 0.25 m at the same angles.
    pub planar mechanism FourRrr {
        legs: Rrr, Rrr, Rrr, Rrr;
        task: x, y, phi;
    }
}

/// The base circle's radius, the platform's and each link's length, in m.
pub(crate) const BASE_RADIUS: f64 = 1.0;
pub(crate) const PLATFORM_RADIUS: f64 = 0.25;
pub(crate) const LINK: f64 = 0.6;

/// Leg `j`'s angle on the base and platform circles: 45°, 135°, 225°, 315°.
pub(crate) fn corner(j: usize) -> f64 {
    (45.0 + 90.0 * j as f64).to_radians()
}

pub(crate) fn params() -> FourRrrParams<f64> {
    let leg = |j: usize| {
        let a = corner(j);
        RrrParams {
            bx: BASE_RADIUS * a.cos(),
            by: BASE_RADIUS * a.sin(),
            px: PLATFORM_RADIUS * a.cos(),
            py: PLATFORM_RADIUS * a.sin(),
        }
    };
    FourRrrParams(leg(0), leg(1), leg(2), leg(3))
}

/// A pose in the workspace for each point of `[0, 1]³`: `x, y` within
/// ±0.15 m, `φ` within ±0.3 rad.
#[allow(dead_code)]
pub(crate) fn pose(u: [f64; 3]) -> PlanarPose<f64> {
    PlanarPose::new(
        0.15 * (2.0 * u[0] - 1.0),
        0.15 * (2.0 * u[1] - 1.0),
        0.3 * (2.0 * u[2] - 1.0),
    )
}

/// Elbows bent to the same side: each shoulder aims left of its platform
/// joint. A seed for inverse kinematics in this working mode.
pub(crate) fn seed() -> FourRrrJoints<f64> {
    let mut s = FourRrrJoints::zeros();
    for j in 0..4 {
        let inward = corner(j) + core::f64::consts::PI;
        s[3 * j] = inward - 1.0;
        s[3 * j + 1] = 2.0;
        s[3 * j + 2] = -(inward + 1.0);
    }
    s
}

/// The motor angles of the four legs at `pose` in the working mode of
/// [`seed`], in closed form, written independently of the generated legs
/// (for the tests and the example): the elbow is where the two link
/// circles meet, on the side the seed bends to.
#[allow(dead_code)]
pub(crate) fn motor_angles(pose: &PlanarPose<f64>) -> Option<Vector4<f64>> {
    let mut out = Vector4::zeros();
    for j in 0..4 {
        let a = corner(j);
        let base = Vector2::new(BASE_RADIUS * a.cos(), BASE_RADIUS * a.sin());
        let (s, c) = pose.phi.sin_cos();
        let local = Vector2::new(PLATFORM_RADIUS * a.cos(), PLATFORM_RADIUS * a.sin());
        let joint = Vector2::new(pose.x, pose.y)
            + Vector2::new(c * local.x - s * local.y, s * local.x + c * local.y);
        let d = joint - base;
        let dist = d.norm();
        // Both links are LINK long: the elbow is off the base-joint line by
        // the half-angle whose cosine is dist / (2 LINK).
        let half = (dist / (2.0 * LINK)).acos();
        if !half.is_finite() || dist == 0.0 {
            return None;
        }
        out[j] = d.y.atan2(d.x) - half;
    }
    Some(out)
}

kinematics::mechanism! {
    /// The same robot without its fourth leg: the 3-RRR the fourth
    /// actuator is added to, for comparison.
    pub planar mechanism ThreeOfFour {
        legs: Rrr, Rrr, Rrr;
        task: x, y, phi;
    }
}

/// The first three legs' parameters.
#[allow(dead_code)]
pub(crate) fn three_params() -> ThreeOfFourParams<f64> {
    let p = params();
    ThreeOfFourParams(p.0, p.1, p.2)
}
