// A 6-RUS hexapod, as flight and driving simulators build them: six rotary
// motors on the base, each turning a crank; a rod with a universal joint at
// the crank and a spherical joint at the platform. The motor frames come
// from the CAD model as 4 × 4 transforms and enter each leg as its first
// statement, `frame(xyz = …, rpy = …)`, with the numbers as parameters.
//
// Each leg has two working modes, the rod leaning one way or the other of
// its crank (the angle `u1` between crank and rod, in the plane the crank
// turns in, is positive or negative); the one this hexapod is assembled in
// is declared with `branch(positive)`.

use kinematics::SpatialPose;
use nalgebra::{Matrix4, Rotation3, Vector3};

/// Crank and rod lengths, m.
pub(crate) const CRANK: f64 = 0.06;
pub(crate) const ROD: f64 = 0.30;

kinematics::leg! {
    /// One R-U-S leg: the motor frame (from the CAD model), the motor
    /// turning the crank about its x axis, the crank along y, the universal
    /// joint (`u1` about the crank's axis: the elbow; `u2` across), the rod
    /// along y, the spherical joint, then from the platform point (platform
    /// frame) to the platform centre.
    pub spatial leg Rus {
        param bx, by, bz, roll, pitch, yaw, px, py, pz;
        frame(xyz = (bx, by, bz), rpy = (roll, pitch, yaw));
        revolute crank about x, active;
        translate(0, 0.06, 0);
        revolute u1 about x, branch(positive);
        revolute u2 about z;
        translate(0, 0.30, 0);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-px, -py, -pz);
    }
}

kinematics::mechanism! {
    /// Motors in pairs on a circle of radius 0.25 m at 120° · k ± 20°, their
    /// axes tangent to it and cranks pointing inwards; spherical joints on a
    /// circle of radius 0.15 m of the platform at 120° · k ± 40°.
    pub spatial mechanism SixRus {
        legs: Rus, Rus, Rus, Rus, Rus, Rus;
        task: x, y, z, rx, ry, rz;
    }
}

/// Motor `j`'s azimuth on the base circle and its platform joint's, rad.
pub(crate) fn azimuths(j: usize) -> (f64, f64) {
    let pair = (j / 2) as f64 * 120.0;
    let side = if j.is_multiple_of(2) { -1.0 } else { 1.0 };
    (
        (pair + 20.0 * side).to_radians(),
        (pair + 40.0 * side).to_radians(),
    )
}

/// The motor frames as the CAD model exports them: `[R p; 0 1]`, the
/// crank's axis along the frame's x (tangent to the base circle), the crank
/// at zero along its y (pointing inwards).
pub(crate) fn motor_frames() -> [Matrix4<f64>; 6] {
    core::array::from_fn(|j| {
        let (a, _) = azimuths(j);
        let r = Rotation3::from_axis_angle(&Vector3::z_axis(), a + core::f64::consts::FRAC_PI_2);
        SpatialPose::new(
            Vector3::new(0.25 * a.cos(), 0.25 * a.sin(), 0.0),
            *r.matrix(),
        )
        .to_homogeneous()
    })
}

/// The legs' parameters from the motor frames: each frame's origin and its
/// roll, pitch and yaw (`R = R_z(yaw) R_y(pitch) R_x(roll)`, as `frame(…)`
/// reads them), and the platform joints.
pub(crate) fn params() -> SixRusParams<f64> {
    let frames = motor_frames();
    let leg = |j: usize| {
        let motor = SpatialPose::from_homogeneous(&frames[j]);
        let (roll, pitch, yaw) = motor.rotation.euler_angles();
        let (_, p) = azimuths(j);
        RusParams {
            bx: motor.position.x,
            by: motor.position.y,
            bz: motor.position.z,
            roll,
            pitch,
            yaw,
            px: 0.15 * p.cos(),
            py: 0.15 * p.sin(),
            pz: 0.0,
        }
    };
    SixRusParams(leg(0), leg(1), leg(2), leg(3), leg(4), leg(5))
}

/// The platform's height above the motors with every crank level.
pub(crate) const HOME_HEIGHT: f64 = 0.2915;

/// The level platform at `height`.
pub(crate) fn level(height: f64) -> SpatialPose<f64> {
    SpatialPose::new(
        Vector3::new(0.0, 0.0, height),
        nalgebra::Matrix3::identity(),
    )
}

/// A seed for inverse kinematics in the declared mode: cranks level, rods
/// up (the elbow `u1` a right angle), the spherical joints undoing the
/// rod's turn.
pub(crate) fn seed() -> SixRusJoints<f64> {
    let mut q = SixRusJoints::zeros();
    for j in 0..6 {
        let (a, _) = azimuths(j);
        let half = core::f64::consts::FRAC_PI_2;
        q.fixed_rows_mut::<6>(6 * j)
            .copy_from_slice(&[0.0, half, 0.0, -half, 0.0, -(a + half)]);
    }
    q
}

/// A pose of the workspace for each point of `[0, 1]⁶`: ±3 cm sideways,
/// ±2 cm in height about home, up to 0.1 rad about each axis.
#[allow(dead_code)]
pub(crate) fn pose(u: [f64; 6]) -> SpatialPose<f64> {
    let s = |i: usize, a: f64| a * (2.0 * u[i] - 1.0);
    let p = Vector3::new(s(0, 0.03), s(1, 0.03), HOME_HEIGHT + s(2, 0.02));
    let w = Vector3::new(s(3, 0.1), s(4, 0.1), s(5, 0.1));
    SpatialPose::new(p, *Rotation3::new(w).matrix())
}
