//! Rigid frames in one statement: `frame(xyz = (…), rpy = (…))` as URDF
//! writes an origin (roll, pitch, yaw about the fixed axes), and
//! `frame(xyz = (…), quat = (w, x, y, z))`, against nalgebra's own
//! transforms; with literals and with parameters.

use kinematics::SpatialPose;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3, Vector6};

kinematics::leg! {
    /// A motor frame from a CAD export, then a crank.
    pub spatial leg Literal {
        frame(xyz = (0.1, -0.2, 0.3), rpy = (0.4, -0.5, 0.6));
        revolute crank about z, active;
        translate(0.25, 0.0, 0.0);
    }
}

kinematics::leg! {
    /// The same frame as a quaternion.
    pub spatial leg FromQuaternion {
        frame(xyz = (0.1, -0.2, 0.3), quat = (0.9, 0.1, -0.3, 0.2));
        revolute crank about z, active;
        translate(0.25, 0.0, 0.0);
    }
}

kinematics::leg! {
    /// The frame from parameters.
    pub spatial leg Parameterised {
        param x, y, z, roll, pitch, yaw;
        frame(xyz = (x, y, z), rpy = (roll, pitch, yaw));
        revolute crank about z, active;
        translate(0.25, 0.0, 0.0);
    }
}

kinematics::leg! {
    /// A planar leg's frame: in the plane, about z.
    pub planar leg PlanarFrame {
        frame(xyz = (1.0, 2.0, 0.0), rpy = (0.0, 0.0, 0.5));
        revolute crank about z, active;
        translate(0.25, 0.0);
    }
}

/// The crank's end, as nalgebra composes it.
fn expected(origin: Isometry3<f64>, crank: f64) -> Isometry3<f64> {
    origin * Isometry3::rotation(Vector3::z() * crank) * Isometry3::translation(0.25, 0.0, 0.0)
}

fn close(pose: &SpatialPose<f64>, iso: &Isometry3<f64>) {
    let m = pose.to_homogeneous() - iso.to_homogeneous();
    assert!(m.amax() < 1e-14, "{m}");
}

#[test]
fn rpy_frames_are_urdf_origins() {
    let origin = Isometry3::from_parts(
        Translation3::new(0.1, -0.2, 0.3),
        UnitQuaternion::from_euler_angles(0.4, -0.5, 0.6),
    );
    for crank in [-1.0, 0.0, 0.7, 2.5] {
        let q = nalgebra::Vector1::new(crank);
        close(&Literal::pose(&q, &()), &expected(origin, crank));
        let params = ParameterisedParams {
            x: 0.1,
            y: -0.2,
            z: 0.3,
            roll: 0.4,
            pitch: -0.5,
            yaw: 0.6,
        };
        close(&Parameterised::pose(&q, &params), &expected(origin, crank));
        // The Jacobian's columns are the world-frame twist of the crank.
        let j = Literal::jacobian(&q, &());
        let axis = origin.rotation * Vector3::z();
        let p = Literal::pose(&q, &()).position;
        let lever = axis.cross(&(p - origin.translation.vector));
        let twist = Vector6::new(lever.x, lever.y, lever.z, axis.x, axis.y, axis.z);
        assert!((j.column(0) - twist).amax() < 1e-14);
    }
}

#[test]
fn quaternion_frames_match_nalgebra() {
    let rotation = UnitQuaternion::from_quaternion(Quaternion::new(0.9, 0.1, -0.3, 0.2));
    let origin = Isometry3::from_parts(Translation3::new(0.1, -0.2, 0.3), rotation);
    for crank in [-1.0, 0.3, 2.0] {
        let q = nalgebra::Vector1::new(crank);
        close(&FromQuaternion::pose(&q, &()), &expected(origin, crank));
    }
}

#[test]
fn a_planar_frame_turns_about_z() {
    let pose = PlanarFrame::pose(&nalgebra::Vector1::new(0.25), &());
    let phi = 0.5f64 + 0.25;
    assert!((pose.x - (1.0 + 0.25 * phi.cos())).abs() < 1e-15);
    assert!((pose.y - (2.0 + 0.25 * phi.sin())).abs() < 1e-15);
    assert!((pose.phi - phi).abs() < 1e-15);
}
