//! Fixtures at known singular configurations: the rank and `σ_min` the
//! runtime reports are asserted, and every output stays finite.
//!
//! - the Stewart-Gough platform rotated ±90° about the vertical at its
//!   central height (Type II, the classic singularity of symmetric designs);
//! - a Type II pose of the general 3-RPR, found by bisection on the sign of
//!   `det B_p` between two regular poses;
//! - a 3-RRR with one leg stretched straight (Type I).

use fixtures::stewart;
use fixtures::three_rpr as legs;
use fixtures::three_rrr;

use kinematics::DifferentialOptions;
use kinematics::linalg::Svd;
use kinematics::{
    FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, KinematicsError, PlanarPose, SpatialPose,
};
use nalgebra::{Rotation3, SMatrix, SVector, Vector3};

/// Singular values of `B_p` at `q_c` above `tol`: its numerical rank.
fn rank<const R: usize, const NP: usize>(b_p: SMatrix<f64, R, NP>, tol: f64) -> (usize, f64) {
    let s = Svd::new(b_p);
    (
        s.singular_values.iter().filter(|v| **v > tol).count(),
        s.sigma_min(),
    )
}

#[test]
fn stewart_platform_rotated_90_degrees_is_type_two_singular() {
    use stewart::*;
    let params = params();
    for degrees in [90.0f64, -90.0] {
        let rotation = Rotation3::from_axis_angle(&Vector3::z_axis(), degrees.to_radians());
        let pose = SpatialPose::new(Vector3::new(0.0, 0.0, 1.0), *rotation.matrix());
        let ik =
            Stewart::inverse_kinematics(&pose, &seed(), &params, &IkOptions::default()).unwrap();
        // The legs themselves are fine: the singularity is the platform's.
        assert_eq!(ik.status, IkStatus::Converged);
        let report = Stewart::singularities(&ik.q_c, &params);
        assert!(
            report.type_two.sigma_min < 1e-12,
            "σ_min(B_p) = {:e}",
            report.type_two.sigma_min
        );
        assert!(report.type_one.conditioning.sigma_min > 0.2);
        let b_p = Stewart::closure(&ik.q_c, &params).b_p;
        let (r, _) = rank(b_p, 1e-8);
        assert_eq!(r, 29, "B_p loses one rank at ±90°");
        let fk = Stewart::forward_kinematics(
            &ik.q_a,
            &Stewart::passive(&ik.q_c),
            &params,
            &FkOptions::default(),
        )
        .unwrap();
        assert_eq!(fk.status, FkStatus::Singular);
        assert!(fk.sigma_min.is_some_and(|s| s < 1e-12));
        assert!(
            fk.q_c.iter().all(|v| v.is_finite()) && fk.pose.position.iter().all(|v| v.is_finite())
        );
        assert!(matches!(
            Stewart::differential(&ik.q_c, None, &params, &DifferentialOptions::default()),
            Err(KinematicsError::Singular { sigma_min, .. }) if sigma_min < 1e-12
        ));
    }
    // A degree away it is regular again, though close.
    let pose = SpatialPose::new(
        Vector3::new(0.0, 0.0, 1.0),
        *Rotation3::from_axis_angle(&Vector3::z_axis(), 89f64.to_radians()).matrix(),
    );
    let ik = Stewart::inverse_kinematics(&pose, &seed(), &params, &IkOptions::default()).unwrap();
    let sigma = Stewart::singularities(&ik.q_c, &params).type_two.sigma_min;
    assert!((1e-3..1e-2).contains(&sigma), "σ_min at 89° = {sigma:e}");
    assert!(Stewart::differential(&ik.q_c, None, &params, &DifferentialOptions::default()).is_ok());
}

#[test]
fn three_rpr_type_two_pose_by_bisection() {
    use legs::*;
    let params = legs::general_params();
    let seed = legs::general_seed();
    let at = |t: f64, seed: &SVector<f64, 9>| {
        // From the regular (1.5, 1.2) towards (3.2, 1.2), across a singular curve.
        let pose = PlanarPose::new(1.5 + 1.7 * t, 1.2, 0.3);
        let ik = ThreeRpr::inverse_kinematics(&pose, seed, &params, &IkOptions::default()).unwrap();
        assert_eq!(ik.status, IkStatus::Converged);
        let b_p = ThreeRpr::closure(&ik.q_c, &params).b_p;
        (b_p.determinant(), ik.q_c)
    };
    // Walk the segment, each IK seeded from the last, to the first sign change.
    let (d0, mut q_c) = at(0.0, &seed);
    let (mut lo, mut hi) = (0.0, 0.0);
    for k in 1..=40 {
        let t = k as f64 / 40.0;
        let (d, q) = at(t, &q_c);
        if d * d0 < 0.0 {
            hi = t;
            break;
        }
        (lo, q_c) = (t, q);
    }
    assert!(hi > 0.0, "det B_p changes sign along the segment");
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let (d, q) = at(mid, &q_c);
        q_c = q;
        if d * d0 > 0.0 { lo = mid } else { hi = mid }
    }
    let report = ThreeRpr::singularities(&q_c, &params);
    assert!(
        report.type_two.sigma_min < 1e-9,
        "σ_min(B_p) = {:e}",
        report.type_two.sigma_min
    );
    let closure = ThreeRpr::closure(&q_c, &params);
    let (r, _) = rank(closure.b_p, 1e-6);
    assert_eq!(r, 5);
    assert!(matches!(
        ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default()),
        Err(KinematicsError::Singular { .. })
    ));
    let fk = ThreeRpr::forward_kinematics(
        &ThreeRpr::active(&q_c),
        &ThreeRpr::passive(&q_c),
        &params,
        &FkOptions::default(),
    )
    .unwrap();
    assert_eq!(fk.status, FkStatus::Singular);
    assert!(fk.pose.to_vector().iter().all(|v| v.is_finite()));
}

#[test]
fn three_rrr_with_a_straight_leg_is_type_one_singular() {
    use three_rrr::*;
    let params = params();
    // Leg 0 stretched: elbow at zero, so shoulder and elbow axes line up
    // with the platform joint.
    let q0 = nalgebra::Vector3::new(
        -core::f64::consts::FRAC_PI_2,
        0.0,
        core::f64::consts::FRAC_PI_2,
    );
    let pose = Rrr::pose(&q0, &params.0);
    let ik = ThreeRrr::inverse_kinematics(&pose, &seed(), &params, &IkOptions::default()).unwrap();
    let mut q_c = ik.q_c;
    q_c.fixed_rows_mut::<3>(0).copy_from(&q0);
    let report = ThreeRrr::singularities(&q_c, &params);
    assert_eq!(report.type_one.leg, 0);
    assert!(
        report.type_one.conditioning.sigma_min < 1e-12,
        "{:?}",
        report.type_one
    );
    assert!(report.type_two.sigma_min.is_finite());
    // Solved for that pose, the leg reports the singularity, with finite joints.
    let report = IkOptions {
        singularity_report: true,
        ..IkOptions::default()
    };
    let solved = ThreeRrr::inverse_kinematics(&pose, &q_c, &params, &report).unwrap();
    assert!(
        matches!(
            solved.status,
            IkStatus::Singular { leg: 0 } | IkStatus::DidNotConverge { leg: 0 }
        ),
        "{:?}",
        solved.status
    );
    assert!(solved.q_c.iter().all(|v| v.is_finite()));
}

#[test]
fn crossing_a_type_two_singularity_is_reported_as_an_assembly_mode_change() {
    use legs::*;
    let params = legs::general_params();
    let opts = FkOptions::default();
    // Poses along the segment of the bisection test, and their joints by IK
    // (which follows the poses across the singular curve near t ≈ 0.78).
    let pose = |t: f64| PlanarPose::new(1.5 + 1.7 * t, 1.2, 0.3);
    let mut seed = legs::general_seed();
    let mut joints = Vec::new();
    for k in 0..=100 {
        let t = k as f64 / 100.0;
        seed = ThreeRpr::inverse_kinematics(&pose(t), &seed, &params, &IkOptions::default())
            .unwrap()
            .q_c;
        joints.push((t, seed));
    }
    let fk_at = |q_c: &SVector<f64, 9>| {
        ThreeRpr::forward_kinematics(
            &ThreeRpr::active(q_c),
            &ThreeRpr::passive(q_c),
            &params,
            &opts,
        )
        .unwrap()
    };
    let (first, last) = (fk_at(&joints[0].1), fk_at(&joints[100].1));
    assert!(
        first.branch != 0 && last.branch != 0 && first.branch != last.branch,
        "the segment crosses a Type II singularity"
    );

    // Small steps: FK tracks the platform on its own mode, never jumping
    // silently (its pose parts from the IK poses once those cross over).
    let mut fk = first;
    for (_, q_c) in &joints[1..] {
        let Ok(d) = ThreeRpr::differential(
            &fk.q_c,
            None,
            &params,
            &DifferentialOptions {
                singular_threshold: 1e-12,
            },
        ) else {
            break;
        };
        let next = ThreeRpr::forward_kinematics_tracking(
            &ThreeRpr::active(q_c),
            &fk,
            &d.dqp_dqa,
            &params,
            &opts,
        )
        .unwrap();
        assert!(next.pose.to_vector().iter().all(|v| v.is_finite()));
        match next.status {
            FkStatus::AssemblyModeChanged => assert_ne!(next.branch, fk.branch),
            FkStatus::Converged => assert_eq!(
                next.branch, fk.branch,
                "a branch change must not pass silently"
            ),
            _ => {}
        }
        fk = next;
    }

    // A cycle whose joints were last seen on the far side (say, after a
    // fast move between two cycles) while the previous answer was on the
    // near mode: Newton lands on the far mode, and says so.
    for (lo, hi) in [(60, 90), (70, 95), (75, 100)] {
        let near = fk_at(&joints[lo].1);
        let previous = kinematics::ForwardKinematics {
            q_c: joints[hi].1,
            ..near
        };
        let no_prediction = SMatrix::<f64, 6, 3>::zeros();
        let next = ThreeRpr::forward_kinematics_tracking(
            &ThreeRpr::active(&joints[hi].1),
            &previous,
            &no_prediction,
            &params,
            &opts,
        )
        .unwrap();
        assert_eq!(next.status, FkStatus::AssemblyModeChanged, "{next:?}");
        assert_ne!(next.branch, near.branch);
    }
}
