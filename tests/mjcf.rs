//! Mechanisms read from MJCF files (`mechanism! { … from mjcf(…) }`): the
//! legs are the body tree's paths from the base to the bodies the
//! `<equality>` constraints join to the platform, the closure comes from
//! the constraints, the active joints from the `<actuator>`s. Each is
//! checked against the same robot written in the leg language.

#[path = "../examples/stewart/mechanism.rs"]
#[allow(dead_code)]
mod stewart;

mod common;
use common::Rng;
use kinematics::prelude::*;
use kinematics::{DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, SpatialPose};
use nalgebra::{SVector, Vector3};

kinematics::mechanism! {
    /// The Stewart platform of `examples/stewart`, as MuJoCo writes it
    /// (`tests/fixtures/robots/stewart.xml`): struts drawn turned towards
    /// the platform at its home pose, connect constraints for the ball
    /// joints, the platform on a free joint.
    pub spatial mechanism StewartFile from mjcf("tests/fixtures/robots/stewart.xml") {
        task: x, y, z, rx, ry, rz;
    }
}

/// The larger of the largest difference of `a` and `b` and of `a`'s
/// largest entry, for relative comparisons.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn the_stewart_platform_from_its_file_is_the_written_one() {
    let params = stewart::params();
    let mut rng = Rng::new(1702);
    let (mut actuators, mut pose, mut jacobian, mut jacobian_dot) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    // The file's joints at its home pose: every hinge and slide at its
    // reference value, every ball joint at zero.
    let file_seed = StewartFile::home();
    for _ in 0..100 {
        let target = stewart::pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik = stewart::Stewart::inverse_kinematics(
            &target,
            &stewart::seed(),
            &params,
            &IkOptions::default(),
        )
        .expect("finite");
        let file_ik = StewartFile::inverse_kinematics(
            &target,
            &file_seed,
            &Default::default(),
            &IkOptions::default(),
        )
        .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged);
        assert_eq!(file_ik.status, IkStatus::Converged, "{target:?}");
        let q_a = stewart::Stewart::active(&ik.q_c);
        let file_q_a = StewartFile::active(&file_ik.q_c);
        actuators = actuators.max(relative(q_a.as_slice(), file_q_a.as_slice()));
        // Forward kinematics from a guess off the pose, on the file's
        // mechanism: the target again.
        let guess = SpatialPose::new(
            target.position + Vector3::new(0.02, -0.01, 0.015),
            *target.rotation.matrix(),
        );
        let fk = StewartFile::forward_kinematics_from_pose(
            &q_a,
            &guess,
            &Default::default(),
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged);
        pose = pose.max(StewartFile::pose_error(&fk.pose, &target).amax());
        let rates = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-0.1, 0.1));
        let options = DifferentialOptions::default();
        let d = stewart::Stewart::differential(&ik.q_c, Some(&rates), &params, &options)
            .expect("regular");
        let file_d =
            StewartFile::differential(&file_ik.q_c, Some(&rates), &Default::default(), &options)
                .expect("regular");
        jacobian = jacobian.max(relative(d.jacobian.as_slice(), file_d.jacobian.as_slice()));
        jacobian_dot = jacobian_dot.max(relative(
            d.jacobian_dot.as_slice(),
            file_d.jacobian_dot.as_slice(),
        ));
    }
    eprintln!("actuators {actuators:e}, pose {pose:e}, J_c {jacobian:e}, J̇_c {jacobian_dot:e}");
    assert!(actuators < 1e-14 && pose < 1e-14 && jacobian < 1e-14 && jacobian_dot < 1e-14);
}
