//! A passive constraining leg: the Tricept's central column (no actuated
//! joint) leaves the platform three degrees of freedom, which three struts
//! drive. Forward kinematics against the mechanism's constraints written
//! independently here, `J_c` (6 × 3) and `J̇_c` against finite differences
//! of forward kinematics, inverse kinematics back from forward kinematics'
//! poses, and the control step on the task rows `x, y, z`.

use crate::common;
use fixtures::tricept;

use common::{Rng, TestPose, log_map};
use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, Reference};
use kinematics::{
    Control, FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, Mechanism, SpatialPose, Task,
};
use nalgebra::Vector3;
use tricept::*;

const POSES: usize = 10_000;

fn home() -> TriceptJoints<f64> {
    let ik = Tricept::inverse_kinematics(&level(0.8), &seed(), &params(), &IkOptions::default())
        .unwrap();
    assert_eq!(ik.status, IkStatus::Converged);
    ik.q_c
}

/// Strut lengths within ±3 cm of the home pose's.
fn random_struts(rng: &mut Rng, home: &TriceptJoints<f64>) -> Vector3<f64> {
    Tricept::active(home) + Vector3::from_fn(|_, _| rng.uniform(-0.03, 0.03))
}

fn fk(q_a: &Vector3<f64>, home: &TriceptJoints<f64>) -> TriceptForwardKinematics<f64> {
    let fk = Tricept::forward_kinematics(
        q_a,
        &Tricept::passive(home),
        &params(),
        &FkOptions::default(),
    )
    .expect("finite");
    assert_eq!(fk.status, FkStatus::Converged, "{q_a}");
    fk
}

#[test]
fn a_leg_without_actuators_counts_as_constraints() {
    assert_eq!(
        (Tricept::N_LEGS, Tricept::N_ACTIVE, Tricept::N_PASSIVE),
        (4, 3, 18)
    );
    assert_eq!((Tricept::CLOSURE_EQUATIONS, Tricept::TASK_ROWS), (18, 3));
    assert_eq!(Tricept::TASK, [0, 1, 2]);
    // The column's three joints are all passive: q_a is the struts'.
    assert_eq!(Tricept::ACTIVE, [5, 11, 17]);
}

#[test]
fn forward_kinematics_meets_the_struts_and_the_column() {
    let (home, mut rng) = (home(), Rng::new(81));
    for _ in 0..POSES / 10 {
        let q_a = random_struts(&mut rng, &home);
        let pose = fk(&q_a, &home).pose;
        // Each strut is as long as its actuator says.
        for j in 0..3 {
            let (b, p) = strut_points(j);
            let length = (pose.position + pose.rotation * p - b).norm();
            assert!(
                (length - q_a[j]).abs() < 1e-12,
                "strut {j}: {length} vs {}",
                q_a[j]
            );
        }
        // The column runs from the base origin along the platform's z axis,
        // and its universal joint lets the platform swing but not twist:
        // R = Rx(a) Ry(b), whose (1, 2) entry is zero.
        let axis = pose.rotation * Vector3::z();
        assert!(
            pose.position.cross(&axis).norm() < 1e-12,
            "{}",
            pose.position
        );
        assert!(pose.rotation.matrix()[(0, 1)].abs() < 1e-12);
    }
}

#[test]
fn jacobian_and_its_rate_against_finite_differences() {
    let (home, mut rng, p) = (home(), Rng::new(82), params());
    let h = 1e-6;
    for _ in 0..POSES {
        let q_a = random_struts(&mut rng, &home);
        let rates = Vector3::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let at = fk(&q_a, &home);
        let d = Tricept::differential(&at.q_c, Some(&rates), &p, &DifferentialOptions::default())
            .unwrap();
        let mut fd = d.jacobian.map(|_| 0.0);
        for i in 0..3 {
            let e = Vector3::ith(i, h);
            let (plus, minus_) = (fk(&(q_a + e), &home), fk(&(q_a - e), &home));
            fd.set_column(i, &(plus.pose.minus(&minus_.pose) / (2.0 * h)));
        }
        let err = (d.jacobian - fd).amax();
        assert!(
            err < 1e-6 * d.jacobian.amax().max(1.0),
            "J_c {err}: {}{fd}",
            d.jacobian
        );
        let j = |q: &Vector3<f64>| {
            Tricept::differential(&fk(q, &home).q_c, None, &p, &DifferentialOptions::default())
                .unwrap()
                .jacobian
        };
        let fd_dot = (j(&(q_a + rates * h)) - j(&(q_a - rates * h))) / (2.0 * h);
        let err = (d.jacobian_dot - fd_dot).amax();
        assert!(err < 1e-5 * d.jacobian_dot.amax().max(1.0), "J̇_c {err}");
    }
}

#[test]
fn inverse_kinematics_returns_the_struts() {
    let (home, mut rng, p) = (home(), Rng::new(83), params());
    for _ in 0..POSES / 10 {
        let q_a = random_struts(&mut rng, &home);
        let at = fk(&q_a, &home);
        let ik = Tricept::inverse_kinematics(&at.pose, &home, &p, &IkOptions::default()).unwrap();
        assert_eq!(ik.status, IkStatus::Converged);
        assert!((ik.q_a - q_a).amax() < 1e-10, "{} vs {q_a}", ik.q_a);
        // The column's and struts' closed forms and their iteration agree.
        let gap = common::closed_form_gap::<Tricept, _, _, _, _, _>(&at.pose, &home, &p);
        assert!(gap.is_some_and(|g| g < 1e-8), "{gap:?}");
    }
    // A twisted platform is out of the column's reach.
    let mut twisted = level(0.8);
    twisted.rotation = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 0.1);
    let ik = Tricept::inverse_kinematics(&twisted, &home, &p, &IkOptions::default()).unwrap();
    assert_eq!(ik.status, IkStatus::DidNotConverge { leg: 0 });
}

#[test]
fn the_control_step_brings_the_tool_to_a_position() {
    let (q_c, p) = (home(), params());
    let target = SpatialPose::new(
        Vector3::new(0.03, -0.02, 0.82),
        *level(0.0).rotation.matrix(),
    );
    let reference = Reference {
        pose: target,
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::PseudoInverse { tolerance: 1e-9 },
        weights: Tricept::task_weights(0.2),
        fk: FkOptions::default(),
    };
    let (q_a, q_c, last) =
        common::drive::<Tricept, _, _, _, _, _, _>(&reference, q_c, &p, &options, 20);
    assert!(last < 1e-10, "task error {last}");
    // On position; tilted as the column must be to get there.
    let end = fk(&q_a, &q_c).pose;
    assert!((end.position - target.position).amax() < 1e-9);
    assert!(log_map(&end.rotation).norm() > 1e-3);
}

#[test]
fn forward_kinematics_from_a_pose_guess() {
    // From guesses 10% of the struts' ±3 cm away and up to 15° off, on
    // 10,000 poses (the guess off the tricept's poses: the column holds
    // the platform's twist).
    let (home, mut rng, p) = (home(), Rng::new(84), params());
    let mut missed = 0;
    for _ in 0..POSES {
        let q_a = random_struts(&mut rng, &home);
        let at = fk(&q_a, &home);
        let guess = common::around(&at.pose, 0.006, 15.0, &mut rng);
        let found = Tricept::forward_kinematics_from_pose(&q_a, &guess, &p, &FkOptions::default())
            .expect("finite");
        if found.status != FkStatus::Converged
            || Tricept::pose_error(&found.pose, &at.pose).amax() > 1e-9
        {
            missed += 1;
        }
    }
    eprintln!("tricept from a pose 15° off: {missed} of {POSES} missed");
    assert_eq!(missed, 0, "{missed} of {POSES}");
}
