//! The 6-RUS hexapod of the `six_rus` example: motor frames from CAD
//! transforms, the declared working mode kept, inverse kinematics back
//! through forward kinematics, `J_c` against finite differences (the
//! example's run is tested in `examples/six_rus/tests.rs`).

use crate::common;
use fixtures::six_rus as mechanism;

use common::Rng;
use kinematics::prelude::*;
use kinematics::{DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, SpatialPose};
use mechanism::*;
use nalgebra::{Rotation3, Vector3, Vector6};

const POSES: usize = 10_000;

fn random_pose(rng: &mut Rng) -> SpatialPose<f64> {
    pose([(); 6].map(|_| rng.uniform(0.0, 1.0)))
}

#[test]
fn each_crank_turns_about_its_cad_motor_axis() {
    // Column 0 of a leg's Jacobian is the crank's twist: its axis, the CAD
    // frame's x, and that axis crossed with the way to the platform.
    let params = params();
    let frames = motor_frames();
    let q_c =
        SixRus::inverse_kinematics(&level(HOME_HEIGHT), &seed(), &params, &IkOptions::default())
            .expect("finite")
            .q_c;
    let legs = [params.0, params.1, params.2, params.3, params.4, params.5];
    for (j, leg) in legs.iter().enumerate() {
        let q = q_c.fixed_rows::<6>(6 * j).into_owned();
        let jac = Rus::jacobian(&q, leg);
        let axis = frames[j].fixed_view::<3, 1>(0, 0).into_owned();
        let origin = frames[j].fixed_view::<3, 1>(0, 3).into_owned();
        let end = Rus::pose(&q, leg).position;
        let lever = axis.cross(&(end - origin));
        let twist = Vector6::new(lever.x, lever.y, lever.z, axis.x, axis.y, axis.z);
        assert!((jac.column(0) - twist).amax() < 1e-14, "leg {j}");
    }
}

#[test]
fn inverse_kinematics_keeps_the_declared_mode_and_forward_kinematics_returns() {
    // Inverse kinematics from the home seed: every answer in the declared
    // mode, and every leg it does not bring to the target out of reach
    // (checked here independently: the rod is shorter than the least
    // distance from its crank's circle to its platform joint; 3 of these
    // 1,000 poses). Forward kinematics from the joints of a pose 1 mm and
    // 0.01 rad away, as a tracking loop has them, returns the pose.
    let params = params();
    let mut rng = Rng::new(61);
    let mut failed = 0;
    for _ in 0..POSES / 10 {
        let x = random_pose(&mut rng);
        let ik = SixRus::inverse_kinematics(&x, &seed(), &params, &IkOptions::default())
            .expect("finite");
        match ik.status {
            IkStatus::Converged => {}
            IkStatus::DidNotConverge { leg } => {
                let (lo, hi) = rod_reach(&x, leg);
                assert!(!(lo..=hi).contains(&ROD), "leg {leg} at {x:?}: {lo}..{hi}");
                failed += 1;
                continue;
            }
            other => panic!("{x:?}: {other:?}"),
        }
        for j in 0..6 {
            assert!(ik.q_c[6 * j + 1].sin() > 0.0, "leg {j}: {}", ik.q_c);
        }
        // The R-U-S legs' closed form and their iteration agree.
        let gap = common::closed_form_gap::<SixRus, _, _, _, _, _>(&x, &seed(), &params);
        assert!(gap.is_none_or(|g| g < 1e-8), "{gap:?} at {x:?}");
        let near = SpatialPose::new(
            x.position + Vector3::new(0.001, -0.001, 0.001),
            *(Rotation3::new(Vector3::new(0.01, 0.0, -0.01)) * x.rotation).matrix(),
        );
        let start = SixRus::inverse_kinematics(&near, &ik.q_c, &params, &IkOptions::default())
            .expect("finite");
        let fk = SixRus::forward_kinematics(
            &ik.q_a,
            &SixRus::passive(&start.q_c),
            &params,
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged, "{x:?}");
        assert!(SixRus::pose_error(&fk.pose, &x).amax() < 1e-10, "{x:?}");
    }
    assert!(failed <= POSES / 100, "{failed} of {}", POSES / 10);
}

#[test]
fn forward_kinematics_from_a_pose_guess() {
    // From guesses 10% of the workspace (6 mm) and up to 15° about a
    // random axis away, on 10,000 poses in reach. The rotation workspace
    // is ±0.1 rad about each axis, so many guesses are poses the head
    // cannot take; from a guess in reach the actuators are taken from the
    // guess's to the given ones (continuation), from one out of reach the
    // closure from the legs' nearest joints (a Newton homotopy).
    let params = params();
    let mut rng = Rng::new(62);
    let (mut tried, mut missed, mut missed_in_reach) = (0, 0, 0);
    while tried < POSES {
        let x = random_pose(&mut rng);
        let ik = SixRus::inverse_kinematics(&x, &seed(), &params, &IkOptions::default())
            .expect("finite");
        if ik.status != IkStatus::Converged {
            continue;
        }
        tried += 1;
        let guess = common::around(&x, 0.006, 15.0, &mut rng);
        let fk =
            SixRus::forward_kinematics_from_pose(&ik.q_a, &guess, &params, &FkOptions::default())
                .expect("finite");
        if fk.status != FkStatus::Converged || SixRus::pose_error(&fk.pose, &x).amax() > 1e-9 {
            missed += 1;
            let at_guess =
                SixRus::inverse_kinematics(&guess, &seed(), &params, &IkOptions::default())
                    .expect("finite");
            if at_guess.status == IkStatus::Converged {
                missed_in_reach += 1;
            }
        }
    }
    // Measured: 68 of the 10,000, none from a guess in reach (forward
    // kinematics on the pose first; 115 and 47 on the passive joints
    // alone, 12% before the legs' closed forms and the continuation).
    eprintln!(
        "6-RUS from a pose 15° off: {missed} of {tried} missed, {missed_in_reach} from a guess in reach"
    );
    assert!(missed * 50 <= tried, "{missed} of {tried}");
    assert!(
        missed_in_reach * 1000 <= tried,
        "{missed_in_reach} of {tried}"
    );
}

/// The least and greatest distance from leg `leg`'s crank circle (its CAD
/// motor frame, the crank in the frame's y-z plane) to its platform joint
/// at `x`: the rod reaches only if its length is between.
fn rod_reach(x: &SpatialPose<f64>, leg: usize) -> (f64, f64) {
    let motor = SpatialPose::from_homogeneous(&motor_frames()[leg]);
    let (_, a) = azimuths(leg);
    let joint = x.position + x.rotation * Vector3::new(0.15 * a.cos(), 0.15 * a.sin(), 0.0);
    (0..3600).fold((f64::INFINITY, 0.0f64), |(lo, hi), k| {
        let t = k as f64 * core::f64::consts::TAU / 3600.0;
        let tip =
            motor.position + motor.rotation * Vector3::new(0.0, CRANK * t.cos(), CRANK * t.sin());
        let d = (joint - tip).norm();
        (lo.min(d), hi.max(d))
    })
}

#[test]
fn the_jacobian_is_that_of_forward_kinematics() {
    let params = params();
    let mut rng = Rng::new(63);
    let h = 1e-6;
    let d = DifferentialOptions::default();
    for _ in 0..POSES / 10 {
        let x = random_pose(&mut rng);
        let ik = SixRus::inverse_kinematics(&x, &seed(), &params, &IkOptions::default())
            .expect("finite");
        if ik.status != IkStatus::Converged {
            continue;
        }
        let q_c = ik.q_c;
        let diff = SixRus::differential(&q_c, None, &params, &d).expect("regular");
        let dir = Vector6::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let at = |s: f64| {
            SixRus::forward_kinematics(
                &(SixRus::active(&q_c) + dir * s),
                &SixRus::passive(&q_c),
                &params,
                &FkOptions::default(),
            )
            .expect("finite")
            .pose
        };
        let fd = SixRus::pose_error(&at(h), &at(-h)) / (2.0 * h);
        assert!((fd - diff.jacobian * dir).amax() < 1e-6, "{x:?}");
    }
}
