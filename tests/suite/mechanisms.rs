//! The closed-loop runtime on mechanisms other than the 3-RPR: legs of
//! different types closing on a subset of the task rows (a five-bar), and a
//! spatial mechanism (a Stewart-Gough 6-UPS platform).

use crate::common;
use fixtures::stewart;

use common::Rng;
use kinematics::DifferentialOptions;
use kinematics::{
    FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, Mechanism, PlanarPose, Task,
};
use nalgebra::{SMatrix, SVector, Vector2};
use stewart::{Stewart, params as stewart_params, seed as stewart_seed};

kinematics::leg! {
    /// The left arm of a five-bar: shoulder at (−0.5, 0).
    planar leg LeftArm {
        translate(-0.5, 0.0);
        revolute a1 about z, active;
        translate(1.0, 0.0);
        revolute a2 about z;
        translate(1.2, 0.0);
    }
}

kinematics::leg! {
    /// The right arm, of other lengths: shoulder at (0.5, 0).
    planar leg RightArm {
        translate(0.5, 0.0);
        revolute b1 about z, active;
        translate(0.9, 0.0);
        revolute b2 about z;
        translate(1.3, 0.0);
    }
}

kinematics::mechanism! {
    /// A planar five-bar closing on the position of the common joint.
    planar mechanism FiveBar {
        legs: LeftArm, RightArm;
        task: x, y;
    }
}

#[test]
fn five_bar_of_two_leg_types_closes_on_x_and_y() {
    assert_eq!(FiveBar::CLOSURE, [0, 1]);
    assert_eq!(FiveBar::TASK, [0, 1]);
    assert_eq!(
        (
            FiveBar::N_JOINTS,
            FiveBar::N_ACTIVE,
            FiveBar::CLOSURE_ROWS,
            FiveBar::CLOSURE_EQUATIONS,
            FiveBar::TASK_ROWS
        ),
        (4, 2, 2, 2, 2)
    );
    let target = PlanarPose::new(0.1, 1.5, 0.0);
    let seed = SVector::<f64, 4>::new(1.2, 1.0, 1.8, -1.0);
    let ik = FiveBar::inverse_kinematics(
        &target,
        &seed,
        &FiveBarParams((), ()),
        &IkOptions::default(),
    )
    .unwrap();
    assert_eq!(ik.status, IkStatus::Converged, "{ik:?}");
    let fk = FiveBar::forward_kinematics(
        &ik.q_a,
        &(FiveBar::passive(&ik.q_c) + Vector2::repeat(0.05)),
        &FiveBarParams((), ()),
        &FkOptions::default(),
    )
    .unwrap();
    assert_eq!(fk.status, FkStatus::Converged);
    assert!(
        (fk.pose.x - 0.1).abs() < 1e-10 && (fk.pose.y - 1.5).abs() < 1e-10,
        "{fk:?}"
    );

    let d = FiveBar::differential(
        &fk.q_c,
        None,
        &FiveBarParams((), ()),
        &DifferentialOptions::default(),
    )
    .unwrap();
    let h = 1e-6;
    let mut fd = SMatrix::<f64, 2, 2>::zeros();
    for i in 0..2 {
        let mut e = Vector2::zeros();
        e[i] = h;
        let at = |q_a: &Vector2<f64>| {
            let fk = FiveBar::forward_kinematics(
                q_a,
                &FiveBar::passive(&fk.q_c),
                &FiveBarParams((), ()),
                &FkOptions::default(),
            )
            .unwrap();
            Vector2::new(fk.pose.x, fk.pose.y)
        };
        fd.set_column(i, &((at(&(ik.q_a + e)) - at(&(ik.q_a - e))) / (2.0 * h)));
    }
    assert!((d.jacobian - fd).amax() < 1e-7, "{}{}", d.jacobian, fd);
}

#[test]
fn stewart_platform_ik_fk_round_trip_and_jacobian() {
    let params = stewart_params();
    let mut rng = Rng::new(41);
    let h = 1e-6;
    for _ in 0..50 {
        let target = stewart::pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik =
            Stewart::inverse_kinematics(&target, &stewart_seed(), &params, &IkOptions::default())
                .unwrap();
        assert_eq!(ik.status, IkStatus::Converged, "{ik:?}");
        let fk = Stewart::forward_kinematics(
            &ik.q_a,
            &(Stewart::passive(&ik.q_c) + SVector::repeat(0.02)),
            &params,
            &FkOptions::default(),
        )
        .unwrap();
        assert_eq!(fk.status, FkStatus::Converged, "{fk:?}");
        let err = Stewart::pose_error(&target, &fk.pose);
        assert!(err.amax() < 1e-10, "pose error {err}");

        // J_c against central differences of the FK solve, angular rows
        // through the log map of the rotation.
        let d =
            Stewart::differential(&fk.q_c, None, &params, &DifferentialOptions::default()).unwrap();
        let mut fd = SMatrix::<f64, 6, 6>::zeros();
        for i in 0..6 {
            let mut e = SVector::<f64, 6>::zeros();
            e[i] = h;
            let solve = |q_a: &SVector<f64, 6>| {
                Stewart::forward_kinematics(
                    q_a,
                    &Stewart::passive(&fk.q_c),
                    &params,
                    &FkOptions::default(),
                )
                .unwrap()
                .pose
            };
            let (plus, minus) = (solve(&(ik.q_a + e)), solve(&(ik.q_a - e)));
            fd.set_column(i, &(Stewart::pose_error(&plus, &minus) / (2.0 * h)));
        }
        assert!(
            (d.jacobian - fd).amax() < 1e-6 * d.jacobian.amax().max(1.0),
            "{}{}",
            d.jacobian,
            fd
        );
    }
}
