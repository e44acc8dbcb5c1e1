//! Forward kinematics far from its start: tracking, warm-started from the
//! previous pose, trajectories that jump across the workspace (the 6-RUS
//! head and the Stewart platform), on the passive joints and on the pose
//! (`PoseTracker`). Newton from the prediction alone is counted beside the
//! answers, which must all be the pose.

use crate::common;
use fixtures::six_rus;
use fixtures::stewart;

use common::{Rng, around};
use kinematics::control::JointState;
use kinematics::prelude::*;
use kinematics::{DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, SpatialPose};
use nalgebra::SVector;

/// Tracks `jumps` poses in reach drawn by `draw`, each from the last:
/// returns how many Newton alone, from the prediction, did not land on.
fn jumpy<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>(
    start: &SpatialPose<f64>,
    seed: &nalgebra::SVector<f64, NC>,
    params: &M::Params<f64>,
    jumps: usize,
    options: &FkOptions<f64>,
    mut draw: impl FnMut(&mut Rng) -> SpatialPose<f64>,
) -> usize
where
    M: Kinematics<K, NC, NA, NP, R, Pose<f64> = SpatialPose<f64>>,
{
    let mut rng = Rng::new(91);
    let first = M::inverse_kinematics(start, seed, params, &IkOptions::default()).expect("finite");
    let mut previous = M::forward_kinematics(
        &first.q_a,
        &M::passive(&first.q_c),
        params,
        &FkOptions::default(),
    )
    .expect("finite");
    let (mut done, mut alone_missed) = (0, 0);
    while done < jumps {
        let x = draw(&mut rng);
        let ik = M::inverse_kinematics(&x, &previous.q_c, params, &IkOptions::default())
            .expect("finite");
        if ik.status != IkStatus::Converged {
            continue;
        }
        done += 1;
        let d = M::differential(&previous.q_c, None, params, &DifferentialOptions::default())
            .expect("regular");
        let guess = M::passive(&previous.q_c) + d.dqp_dqa * (ik.q_a - M::active(&previous.q_c));
        let alone = M::forward_kinematics(&ik.q_a, &guess, params, options).expect("finite");
        if alone.status != FkStatus::Converged
            || M::pose_error::<f64>(&alone.pose, &x).amax() > 1e-9
        {
            alone_missed += 1;
        }
        let fk = M::forward_kinematics_tracking(&ik.q_a, &previous, &d.dqp_dqa, params, options)
            .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged, "{}: {x:?}", M::NAME);
        assert!(
            M::pose_error::<f64>(&fk.pose, &x).amax() < 1e-9,
            "{}: {x:?}",
            M::NAME
        );
        previous = fk;
    }
    alone_missed
}

#[test]
fn a_jumpy_trajectory_of_the_6rus_head() {
    let home = six_rus::level(six_rus::HOME_HEIGHT);
    let params = six_rus::params();
    let missed = jumpy::<six_rus::SixRus, _, _, _, _, _>(
        &home,
        &six_rus::seed(),
        &params,
        1_000,
        &FkOptions::default(),
        |rng| around(&home, 0.03, 40.0, rng),
    );
    // Measured: Newton alone (bounded, backtracked steps) misses none.
    eprintln!("6-RUS, jumps within 3 cm and 40° of home: Newton alone missed {missed} of 1,000");
}

#[test]
fn a_jumpy_trajectory_of_the_stewart_platform() {
    let params = stewart::params();
    let home = stewart::pose([0.5; 6]);
    let missed = jumpy::<stewart::Stewart, _, _, _, _, _>(
        &home,
        &stewart::seed(),
        &params,
        1_000,
        &FkOptions::default(),
        |rng| around(&home, 0.1, 25.0, rng),
    );
    // Measured: Newton alone (bounded, backtracked steps) misses none of
    // these either. Jumps of 20 cm and 40° land on other assembly modes
    // with the same sign of det B_p, which a local method cannot tell
    // from the platform's own.
    eprintln!("Stewart, jumps within 10 cm and 25° of home: Newton alone missed {missed} of 1,000");
}

#[test]
fn jumps_too_far_for_a_few_newton_steps_are_taken_in_several() {
    // With at most 3 Newton steps per solve, a jump of up to 25° is mostly
    // more than one solve can make (measured: 818 of the 1,000); the
    // homotopy makes every one in several, each within 3 steps.
    let params = stewart::params();
    let home = stewart::pose([0.5; 6]);
    let few = FkOptions {
        max_iterations: 3,
        ..FkOptions::default()
    };
    let missed = jumpy::<stewart::Stewart, _, _, _, _, _>(
        &home,
        &stewart::seed(),
        &params,
        1_000,
        &few,
        |rng| around(&home, 0.1, 25.0, rng),
    );
    eprintln!("Stewart, 3 Newton steps a solve: Newton alone missed {missed} of 1,000");
    assert!(
        missed > 100,
        "{missed}: the jumps are not too far for one solve"
    );
}

/// [`jumpy`] with a `PoseTracker`: each jump one cycle of N1 on the pose,
/// at rest. Returns how many forward kinematics on the pose alone, from the
/// tracker's prediction `x ⊕ J_c Δq_a`, did not land on.
fn jumpy_on_pose<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    start: &SpatialPose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
    jumps: usize,
    options: &FkOptions<f64>,
    mut draw: impl FnMut(&mut Rng) -> SpatialPose<f64>,
) -> usize
where
    M: Control<K, NC, NA, NP, R, NT, Pose<f64> = SpatialPose<f64>>,
{
    let mut rng = Rng::new(92);
    let at_rest = |q: SVector<f64, NA>| JointState {
        q,
        q_dot: SVector::zeros(),
        q_ddot: SVector::zeros(),
    };
    let first = M::inverse_kinematics(start, seed, params, &IkOptions::default()).expect("finite");
    let mut tracker =
        M::pose_tracker(&at_rest(first.q_a), start, params, options).expect("regular");
    let (mut q_c, mut q_a, mut done, mut alone_missed) = (first.q_c, first.q_a, 0, 0);
    while done < jumps {
        let x = draw(&mut rng);
        let ik = M::inverse_kinematics(&x, &q_c, params, &IkOptions::default()).expect("finite");
        if ik.status != IkStatus::Converged {
            continue;
        }
        done += 1;
        let last = tracker.block();
        let guess = M::pose_moved(
            &last.state.pose,
            &(last.differential.jacobian * (ik.q_a - q_a)),
        );
        (q_c, q_a) = (ik.q_c, ik.q_a);
        let alone =
            M::forward_kinematics_task_space(&ik.q_a, &guess, params, options).expect("finite");
        if alone.status != FkStatus::Converged
            || M::pose_error::<f64>(&alone.pose, &x).amax() > 1e-9
        {
            alone_missed += 1;
        }
        let block = tracker
            .step(&at_rest(ik.q_a), params, options)
            .expect("regular");
        assert_eq!(block.fk.status, FkStatus::Converged, "{}: {x:?}", M::NAME);
        assert!(
            M::pose_error::<f64>(&block.state.pose, &x).amax() < 1e-9,
            "{}: {x:?}",
            M::NAME
        );
    }
    alone_missed
}

#[test]
fn a_jumpy_trajectory_of_the_6rus_head_on_the_pose() {
    let home = six_rus::level(six_rus::HOME_HEIGHT);
    let missed = jumpy_on_pose::<six_rus::SixRus, _, _, _, _, _, _>(
        &home,
        &six_rus::seed(),
        &six_rus::params(),
        1_000,
        &FkOptions::default(),
        |rng| around(&home, 0.03, 40.0, rng),
    );
    eprintln!(
        "6-RUS on the pose, jumps within 3 cm and 40° of home: alone missed {missed} of 1,000"
    );
}

#[test]
fn a_jumpy_trajectory_of_the_stewart_platform_on_the_pose() {
    let home = stewart::pose([0.5; 6]);
    let missed = jumpy_on_pose::<stewart::Stewart, _, _, _, _, _, _>(
        &home,
        &stewart::seed(),
        &stewart::params(),
        1_000,
        &FkOptions::default(),
        |rng| around(&home, 0.1, 25.0, rng),
    );
    eprintln!(
        "Stewart on the pose, jumps within 10 cm and 25° of home: alone missed {missed} of 1,000"
    );
}

#[test]
fn jumps_too_far_for_a_few_steps_on_the_pose_are_taken_in_several() {
    // With at most 2 Newton steps per solve on the pose, most of these
    // jumps are more than one solve can make; the tracker makes every one
    // in several.
    let home = stewart::pose([0.5; 6]);
    let few = FkOptions {
        max_iterations: 2,
        ..FkOptions::default()
    };
    let missed = jumpy_on_pose::<stewart::Stewart, _, _, _, _, _, _>(
        &home,
        &stewart::seed(),
        &stewart::params(),
        1_000,
        &few,
        |rng| around(&home, 0.1, 25.0, rng),
    );
    eprintln!("Stewart on the pose, 2 Newton steps a solve: alone missed {missed} of 1,000");
    assert!(
        missed > 100,
        "{missed}: the jumps are not too far for one solve"
    );
}
