// A 3-PRS parallel kinematic head, the spindle head of five-axis machining
// centres: three vertical actuated sliders on a circle, each carrying a
// revolute joint whose axis is tangent to the circle, a rigid link, and a
// spherical joint at the moving platform.
//
// The legs meet on the whole pose (six closure rows), but the head has only
// three degrees of freedom: the controller commands the height and the two
// tilts (task z, rx, ry), and x, y and rz follow as the parasitic motion
// the legs impose.

use kinematics::SpatialPose;
use nalgebra::{Rotation3, Vector3};

kinematics::leg! {
    /// One P-R-S leg at azimuth `azimuth`: the rail at `(bx, by)`, the
    /// actuated slider along `z`, the revolute joint about the rail circle's
    /// tangent, the link, the spherical joint (three revolute joints), then
    /// from the platform point `(px, py)` (platform frame) to the platform
    /// centre.
    pub spatial leg Prs {
        param bx, by, azimuth, link, px, py;
        translate(bx, by, 0);
        prismatic d along z, active;
        rotate(z, azimuth);
        revolute theta about y;
        translate(0, 0, link);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-px, -py, 0);
    }
}

kinematics::mechanism! {
    /// Rails on a circle of radius 0.3 m at 90°, 210° and 330°, links of
    /// 0.4 m, spherical joints on a circle of radius 0.15 m of the
    /// platform.
    pub spatial mechanism ThreePrs {
        legs: Prs, Prs, Prs;
        closure: x, y, z, rx, ry, rz;
        task: z, rx, ry;
    }
}

/// The rail circle's radius, the platform's and the links' length, in m.
pub(crate) const BASE_RADIUS: f64 = 0.3;
pub(crate) const PLATFORM_RADIUS: f64 = 0.15;
pub(crate) const LINK: f64 = 0.4;

/// Leg `j`'s azimuth: 90°, 210°, 330°.
pub(crate) fn azimuth(j: usize) -> f64 {
    (90.0 + 120.0 * j as f64).to_radians()
}

pub(crate) fn params() -> ThreePrsParams<f64> {
    let leg = |j: usize| {
        let a = azimuth(j);
        PrsParams {
            bx: BASE_RADIUS * a.cos(),
            by: BASE_RADIUS * a.sin(),
            azimuth: a,
            link: LINK,
            px: PLATFORM_RADIUS * a.cos(),
            py: PLATFORM_RADIUS * a.sin(),
        }
    };
    ThreePrsParams(leg(0), leg(1), leg(2))
}

/// The joints at the home pose: the platform level and centred, its
/// spherical joints `height` above the sliders (each link leaning inwards
/// in its leg's radial plane).
pub(crate) fn home(height: f64) -> ThreePrsJoints<f64> {
    let inward = PLATFORM_RADIUS - BASE_RADIUS;
    let rise = (LINK * LINK - inward * inward).sqrt();
    let theta = (inward / LINK).asin();
    let mut q = ThreePrsJoints::zeros();
    for j in 0..3 {
        // d, theta, then the spherical joint undoing theta and the azimuth.
        let r = (Rotation3::from_axis_angle(&Vector3::z_axis(), azimuth(j))
            * Rotation3::from_axis_angle(&Vector3::y_axis(), theta))
        .inverse();
        let (s1, s2, s3) = xyz_angles(&r);
        q.fixed_rows_mut::<{ Prs::N_JOINTS }>(Prs::N_JOINTS * j)
            .copy_from_slice(&[height - rise, theta, s1, s2, s3]);
    }
    q
}

/// Angles `(a, b, c)` with `R = Rx(a) Ry(b) Rz(c)`.
fn xyz_angles(r: &Rotation3<f64>) -> (f64, f64, f64) {
    let m = r.matrix();
    let b = m[(0, 2)].clamp(-1.0, 1.0).asin();
    let a = (-m[(1, 2)]).atan2(m[(2, 2)]);
    let c = (-m[(0, 1)]).atan2(m[(0, 0)]);
    (a, b, c)
}

/// The platform's spherical-joint centre of leg `j` at `pose`, and the
/// revolute joint's centre at slider position `d`: the two ends of the
/// link.
#[allow(dead_code)]
pub(crate) fn link_ends(pose: &SpatialPose<f64>, j: usize, d: f64) -> (Vector3<f64>, Vector3<f64>) {
    let a = azimuth(j);
    let platform = Vector3::new(PLATFORM_RADIUS * a.cos(), PLATFORM_RADIUS * a.sin(), 0.0);
    let sphere = pose.position + pose.rotation * platform;
    let revolute = Vector3::new(BASE_RADIUS * a.cos(), BASE_RADIUS * a.sin(), d);
    (sphere, revolute)
}
