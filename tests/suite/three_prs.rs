//! A lower-mobility mechanism: the 3-PRS head closes on the whole pose
//! (six closure rows) with three actuators, and its controller commands
//! `(z, rx, ry)`. Forward kinematics against the legs' own constraints
//! written independently here (each link's length, and its spherical joint
//! in the plane its revolute joint turns in), `J_c` (6 × 3, parasitic rows
//! included) and `J̇_c` against finite differences of forward kinematics,
//! inverse kinematics back from forward kinematics' poses, and the control
//! step on the task rows.

use crate::common;
use fixtures::three_prs;

use common::{Rng, TestPose};
use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, Reference};
use kinematics::{
    Control, FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, Mechanism, SpatialPose, Task,
};
use nalgebra::Vector3;
use three_prs::*;

const POSES: usize = 10_000;

/// Slider positions within ±4 cm of the home pose's.
fn random_sliders(rng: &mut Rng) -> Vector3<f64> {
    let home = ThreePrs::active(&home(0.6));
    home + Vector3::from_fn(|_, _| rng.uniform(-0.04, 0.04))
}

fn fk(q_a: &Vector3<f64>) -> ThreePrsForwardKinematics<f64> {
    let fk = ThreePrs::forward_kinematics(
        q_a,
        &ThreePrs::passive(&home(0.6)),
        &params(),
        &FkOptions::default(),
    )
    .expect("finite");
    assert_eq!(fk.status, FkStatus::Converged, "{q_a}");
    fk
}

#[test]
fn the_declaration_closes_on_six_rows_and_commands_three() {
    assert_eq!(ThreePrs::CLOSURE, [0, 1, 2, 3, 4, 5]);
    assert_eq!(ThreePrs::TASK, [2, 3, 4]);
    assert_eq!(
        (
            ThreePrs::N_ACTIVE,
            ThreePrs::N_PASSIVE,
            ThreePrs::CLOSURE_EQUATIONS,
            ThreePrs::TASK_ROWS
        ),
        (3, 12, 12, 3)
    );
}

#[test]
fn forward_kinematics_meets_each_legs_own_constraints() {
    let mut rng = Rng::new(71);
    for _ in 0..POSES / 10 {
        let q_a = random_sliders(&mut rng);
        let fk = fk(&q_a);
        for j in 0..3 {
            let (sphere, revolute) = link_ends(&fk.pose, j, q_a[j]);
            // The link keeps its length...
            let length = (sphere - revolute).norm();
            assert!((length - LINK).abs() < 1e-12, "leg {j}: link {length}");
            // ...and turns in the plane normal to the revolute joint's axis,
            // the rail circle's tangent.
            let a = azimuth(j);
            let tangent = Vector3::new(-a.sin(), a.cos(), 0.0);
            let off_plane = (sphere - revolute).dot(&tangent);
            assert!(
                off_plane.abs() < 1e-12,
                "leg {j}: {off_plane} off its plane"
            );
        }
    }
}

#[test]
fn the_head_moves_parasitically_when_it_tilts() {
    // A tilt moves the centre sideways: the x and y rows of J_c are not zero
    // away from the home pose, and forward kinematics shows the offset.
    let fk = fk(&Vector3::new(0.26, 0.22, 0.21));
    assert!(fk.pose.position.xy().norm() > 1e-4, "{}", fk.pose.position);
    let d =
        ThreePrs::differential(&fk.q_c, None, &params(), &DifferentialOptions::default()).unwrap();
    assert!(
        d.jacobian.fixed_rows::<2>(0).amax() > 1e-2,
        "{}",
        d.jacobian
    );
    // At home, by symmetry, there is none.
    let level = self::fk(&ThreePrs::active(&home(0.6)));
    assert!(level.pose.position.xy().norm() < 1e-12);
}

#[test]
fn jacobian_against_finite_differences_of_forward_kinematics() {
    let mut rng = Rng::new(72);
    let (h, p) = (1e-6, params());
    for _ in 0..POSES {
        let q_a = random_sliders(&mut rng);
        let at = fk(&q_a);
        let d = ThreePrs::differential(&at.q_c, None, &p, &DifferentialOptions::default()).unwrap();
        let mut fd = d.jacobian.map(|_| 0.0);
        for i in 0..3 {
            let e = Vector3::ith(i, h);
            let (plus, minus_) = (fk(&(q_a + e)), fk(&(q_a - e)));
            fd.set_column(i, &(plus.pose.minus(&minus_.pose) / (2.0 * h)));
        }
        let err = (d.jacobian - fd).amax();
        assert!(
            err < 1e-6 * d.jacobian.amax().max(1.0),
            "{err}: {}{fd}",
            d.jacobian
        );
    }
}

#[test]
fn jacobian_rate_against_finite_differences_of_the_jacobian() {
    let mut rng = Rng::new(73);
    let (h, p) = (1e-6, params());
    for _ in 0..POSES {
        let q_a = random_sliders(&mut rng);
        let rates = Vector3::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let at = fk(&q_a);
        let d = ThreePrs::differential(&at.q_c, Some(&rates), &p, &DifferentialOptions::default())
            .unwrap();
        let j = |q: &Vector3<f64>| {
            ThreePrs::differential(&fk(q).q_c, None, &p, &DifferentialOptions::default())
                .unwrap()
                .jacobian
        };
        let fd = (j(&(q_a + rates * h)) - j(&(q_a - rates * h))) / (2.0 * h);
        let err = (d.jacobian_dot - fd).amax();
        assert!(
            err < 1e-5 * d.jacobian_dot.amax().max(1.0),
            "{err}: {}{fd}",
            d.jacobian_dot
        );
    }
}

#[test]
fn inverse_kinematics_returns_the_sliders_of_forward_kinematics_poses() {
    let mut rng = Rng::new(74);
    let p = params();
    for _ in 0..POSES / 10 {
        let q_a = random_sliders(&mut rng);
        let at = fk(&q_a);
        let ik =
            ThreePrs::inverse_kinematics(&at.pose, &home(0.6), &p, &IkOptions::default()).unwrap();
        assert_eq!(ik.status, IkStatus::Converged);
        assert!((ik.q_a - q_a).amax() < 1e-10, "{} vs {q_a}", ik.q_a);
        // The P-R-S legs' closed form (five joints, checked by one
        // iteration) and their iteration alone agree.
        let gap = common::closed_form_gap::<ThreePrs, _, _, _, _, _>(&at.pose, &home(0.6), &p);
        assert!(gap.is_some_and(|g| g < 1e-8), "{gap:?}");
    }
    // A pose off the head's three-dimensional set (a sideways shift it
    // cannot make with this tilt) is out of every leg's reach.
    let mut off = fk(&Vector3::new(0.24, 0.22, 0.23)).pose;
    off.position.x += 0.01;
    let ik = ThreePrs::inverse_kinematics(&off, &home(0.6), &p, &IkOptions::default()).unwrap();
    assert!(
        matches!(ik.status, IkStatus::DidNotConverge { .. }),
        "{:?}",
        ik.status
    );
}

#[test]
fn the_control_step_drives_the_task_rows_and_lets_the_parasitic_ones_follow() {
    let p = params();
    // The task: 0.61 m high, tilted 0.1 rad about x and −0.05 about y.
    let tilt = nalgebra::Rotation3::new(Vector3::new(0.1, -0.05, 0.0));
    let target = SpatialPose::new(Vector3::new(0.0, 0.0, 0.61), *tilt.matrix());
    let reference = Reference {
        pose: target,
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::PseudoInverse { tolerance: 1e-9 },
        weights: ThreePrs::task_weights(0.2),
        fk: FkOptions::default(),
    };
    let (q_a, _, last) =
        common::drive::<ThreePrs, _, _, _, _, _, _>(&reference, home(0.6), &p, &options, 20);
    assert!(last < 1e-10, "task error {last}");
    // Where it ended: the task rows on target, x, y and rz wherever the
    // legs put them (not the target's zeros), consistent with the closure.
    let end = fk(&q_a);
    let e = target.minus(&end.pose);
    assert!(e.fixed_rows::<3>(2).amax() < 1e-9, "{e}");
    assert!(e.fixed_rows::<2>(0).amax() > 1e-4, "parasitic x, y: {e}");
}

#[test]
fn forward_kinematics_from_a_pose_guess() {
    // From guesses 10% of the sliders' ±4 cm away and up to 15° off, on
    // 10,000 poses: a guess off the head's three-dimensional set of poses
    // is out of the legs' reach, and the homotopy from the legs' nearest
    // joints there finds the pose.
    let mut rng = Rng::new(75);
    let p = params();
    let mut missed = 0;
    for _ in 0..POSES {
        let q_a = random_sliders(&mut rng);
        let at = fk(&q_a);
        let guess = common::around(&at.pose, 0.008, 15.0, &mut rng);
        let found = ThreePrs::forward_kinematics_from_pose(&q_a, &guess, &p, &FkOptions::default())
            .expect("finite");
        if found.status != FkStatus::Converged
            || ThreePrs::pose_error(&found.pose, &at.pose).amax() > 1e-9
        {
            missed += 1;
        }
    }
    eprintln!("3-PRS from a pose 15° off: {missed} of {POSES} missed");
    assert_eq!(missed, 0, "{missed} of {POSES}");
}
