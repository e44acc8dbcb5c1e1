//! Inverse kinematics for the actuators alone (`inverse_actuators`)
//! against the whole of inverse kinematics: the same set points and the
//! same outcome on 2,000 poses per mechanism, in reach and out of it. Where
//! the mechanism is `TASK_SPACE`, the actuators come from the closed forms
//! at the pose, with no passive joint solved for; elsewhere (the 3-PRS)
//! from the whole.

use crate::common;
use fixtures::delta;
use fixtures::five_bar;
use fixtures::four_rrr;
use fixtures::six_rus;
use fixtures::stewart;
use fixtures::three_prs;
use fixtures::three_rpr;

use common::Rng;
use fixtures::three_rrr;
use kinematics::prelude::*;
use kinematics::{IkOptions, IkStatus, Input, KinematicsError, PlanarPose, SpatialPose};
use nalgebra::{SVector, Vector3};

const POSES: usize = 2_000;

/// `inverse_actuators` against `inverse_kinematics` from the same seed on
/// `POSES` targets `pose(u)`, `u` in `[0, 1]^U` (every tenth moved out of
/// reach by `far`): the same status, the same actuators where they
/// converge. Returns how many converged and the largest gap.
fn agree<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const U: usize,
>(
    pose: impl Fn([f64; U]) -> M::Pose<f64>,
    far: impl Fn(&M::Pose<f64>) -> M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
) -> (usize, f64)
where
    M: Kinematics<K, NC, NA, NP, R>,
{
    let mut rng = Rng::new(11);
    let options = IkOptions::default();
    let (mut converged, mut gap) = (0, 0.0f64);
    for i in 0..POSES {
        let mut x = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        if i % 10 == 9 {
            x = far(&x);
        }
        let whole = M::inverse_kinematics(&x, seed, params, &options).unwrap();
        let alone = M::inverse_actuators(&x, &M::active(seed), params, &options).unwrap();
        assert_eq!(alone.at_pose, M::TASK_SPACE, "{}", M::NAME);
        match whole.status {
            IkStatus::Converged => {
                assert_eq!(alone.status, IkStatus::Converged, "{}: {x:?}", M::NAME);
                converged += 1;
                let scale = whole.q_a.amax().max(1.0);
                gap = gap.max((alone.q_a - whole.q_a).amax() / scale);
            }
            IkStatus::DidNotConverge { leg } if M::TASK_SPACE => {
                // Out of a leg's reach: the first such leg, both ways.
                assert_eq!(
                    alone.status,
                    IkStatus::DidNotConverge { leg },
                    "{}",
                    M::NAME
                );
            }
            other => assert_eq!(alone.status, other, "{}: {x:?}", M::NAME),
        }
    }
    eprintln!(
        "{}: {converged} of {POSES} in reach, actuators within {gap:.1e}",
        M::NAME
    );
    (converged, gap)
}

/// Each of the closed-form mechanisms: the same actuators to 1e-12, and
/// most targets in reach; the far ones out of it where the legs' reach is
/// `bounded` (struts of any length reach every pose).
fn close(outcome: (usize, f64), bounded: bool) {
    let (converged, gap) = outcome;
    assert!(converged >= POSES * 8 / 10, "{converged}");
    assert_eq!(converged < POSES, bounded, "{converged}");
    assert!(gap < 1e-12, "{gap:e}");
}

fn spatial_far(x: &SpatialPose<f64>) -> SpatialPose<f64> {
    SpatialPose::new(x.position * 3.0, *x.rotation.matrix())
}

fn planar_far(x: &PlanarPose<f64>) -> PlanarPose<f64> {
    PlanarPose::new(x.x + 10.0, x.y, x.phi)
}

#[test]
fn spatial_platforms_give_the_actuators_of_the_whole_inverse_kinematics() {
    close(
        agree::<stewart::Stewart, _, _, _, _, _, 6>(
            stewart::pose,
            spatial_far,
            &stewart::seed(),
            &stewart::params(),
        ),
        false,
    );
    close(
        agree::<six_rus::SixRus, _, _, _, _, _, 6>(
            six_rus::pose,
            spatial_far,
            &six_rus::seed(),
            &six_rus::params(),
        ),
        true,
    );
    close(
        agree::<delta::Delta, _, _, _, _, _, 3>(
            delta::pose,
            spatial_far,
            &delta::seed(),
            &delta::params(),
        ),
        true,
    );
}

#[test]
fn planar_mechanisms_give_the_actuators_of_the_whole_inverse_kinematics() {
    let rpr = |u: [f64; 3]| {
        PlanarPose::new(
            1.5 + 0.3 * (2.0 * u[0] - 1.0),
            1.2 + 0.3 * (2.0 * u[1] - 1.0),
            0.3 + 0.3 * (2.0 * u[2] - 1.0),
        )
    };
    close(
        agree::<three_rpr::ThreeRpr, _, _, _, _, _, 3>(
            rpr,
            planar_far,
            &three_rpr::general_seed(),
            &three_rpr::general_params(),
        ),
        false,
    );
    close(
        agree::<three_rrr::ThreeRrr, _, _, _, _, _, 3>(
            three_rrr::pose,
            planar_far,
            &three_rrr::seed(),
            &three_rrr::params(),
        ),
        true,
    );
    close(
        agree::<five_bar::FiveBar, _, _, _, _, _, 2>(
            five_bar::pose,
            planar_far,
            &five_bar::seed(),
            &five_bar::params(),
        ),
        true,
    );
    // Redundant actuators: four legs, each its own actuator.
    close(
        agree::<four_rrr::FourRrr, _, _, _, _, _, 3>(
            four_rrr::pose,
            planar_far,
            &four_rrr::seed(),
            &four_rrr::params(),
        ),
        true,
    );
}

#[test]
fn a_mechanism_off_the_pose_method_solves_its_legs_whole() {
    // The 3-PRS's legs have fewer joints than the closure rows: no
    // actuator is a function of the pose alone, so the whole inverse
    // kinematics gives them, with its outcome.
    const { assert!(!three_prs::ThreePrs::TASK_SPACE) };
    let seed = three_prs::home(0.5);
    let params = three_prs::params();
    let fk = three_prs::ThreePrs::forward_kinematics(
        &three_prs::ThreePrs::active(&seed),
        &three_prs::ThreePrs::passive(&seed),
        &params,
        &Default::default(),
    )
    .unwrap();
    let options = IkOptions::default();
    let whole =
        three_prs::ThreePrs::inverse_kinematics(&fk.pose, &seed, &params, &options).unwrap();
    let alone = three_prs::ThreePrs::inverse_actuators(
        &fk.pose,
        &three_prs::ThreePrs::active(&seed),
        &params,
        &options,
    )
    .unwrap();
    assert!(!alone.at_pose);
    assert_eq!(alone.status, whole.status);
    assert!((alone.q_a - whole.q_a).amax() < 1e-9, "{alone:?} {whole:?}");
}

#[test]
fn a_singularity_report_takes_the_whole_inverse_kinematics() {
    // The report needs each leg's Jacobian at its joints: asked for, the
    // passive joints are solved too, and a leg at a Type I singularity is
    // reported as by inverse_kinematics.
    let options = IkOptions {
        singularity_report: true,
        ..IkOptions::default()
    };
    let x = stewart::pose([0.5; 6]);
    let params = stewart::params();
    let alone =
        stewart::Stewart::inverse_actuators(&x, &SVector::repeat(1.0), &params, &options).unwrap();
    let whole =
        stewart::Stewart::inverse_kinematics(&x, &stewart::seed(), &params, &options).unwrap();
    assert!(!alone.at_pose);
    assert_eq!(alone.status, whole.status);
    assert!((alone.q_a - whole.q_a).amax() < 1e-12);
}

#[test]
fn bad_input_is_named() {
    let params = stewart::params();
    let options = IkOptions::default();
    let mut seed = SVector::<f64, 6>::repeat(1.0);
    seed[3] = f64::NAN;
    let x = stewart::pose([0.5; 6]);
    assert!(matches!(
        stewart::Stewart::inverse_actuators(&x, &seed, &params, &options),
        Err(KinematicsError::NonFinite {
            input: Input::ActiveJoints,
            ..
        })
    ));
    let bad = SpatialPose::new(Vector3::new(0.0, f64::INFINITY, 1.0), *x.rotation.matrix());
    assert!(matches!(
        stewart::Stewart::inverse_actuators(&bad, &SVector::repeat(1.0), &params, &options),
        Err(KinematicsError::NonFinite {
            input: Input::TargetPose,
            ..
        })
    ));
}
