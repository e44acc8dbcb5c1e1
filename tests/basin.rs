//! The basin of forward kinematics: 10,000 (pose, seed) pairs per
//! mechanism, the seed a pose in reach up to 30° about a random axis and
//! 20% of the workspace away from the target (issue 15's measure). Each
//! method must land on the target: on the pose from the seed, from the
//! seed pose (`forward_kinematics_from_pose`, which picks the method), and
//! tracking from the seed's configuration (on the passive joints, in steps
//! where Newton alone fails). No answer has a joint wound up: every passive
//! revolute joint of a tracked answer is within half a turn of the seed
//! configuration's.

mod common;
#[path = "../examples/six_rus/mechanism.rs"]
#[allow(dead_code)]
mod six_rus;
#[path = "../examples/stewart/mechanism.rs"]
#[allow(dead_code)]
mod stewart;

use common::{Rng, around};
use kinematics::prelude::*;
use kinematics::{
    DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, JointKind, SpatialPose,
};
use nalgebra::SVector;

const PAIRS: usize = 10_000;

/// Misses of each method on `PAIRS` pairs: targets `pose(u)` for `u` drawn
/// in `[0, 1]⁶`, seeds `around` them by `reach` and `degrees`, both in reach
/// (inverse kinematics from `seed` converges). Returns the misses on the
/// pose, from the pose, tracking, and of Newton on the passive joints alone
/// from the seed's (a measure, not asserted), and how many seeds drawn were
/// out of reach.
fn basin<M, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>(
    pose: impl Fn([f64; 6]) -> SpatialPose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
    reach: f64,
    degrees: f64,
) -> [usize; 5]
where
    M: Kinematics<K, NC, NA, NP, R, Pose<f64> = SpatialPose<f64>>,
{
    let mut rng = Rng::new(7);
    let options = FkOptions::default();
    let (mut pairs, mut misses) = (0, [0; 5]);
    let revolute = |at: &usize| M::JOINTS[*at].kind == JointKind::Revolute;
    while pairs < PAIRS {
        let x = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik = M::inverse_kinematics(&x, seed, params, &IkOptions::default()).unwrap();
        if ik.status != IkStatus::Converged {
            continue;
        }
        let from = around(&x, reach, degrees, &mut rng);
        let at_seed = M::inverse_kinematics(&from, seed, params, &IkOptions::default()).unwrap();
        if at_seed.status != IkStatus::Converged {
            misses[4] += 1;
            continue;
        }
        pairs += 1;
        let lands = |pose: &SpatialPose<f64>, status: FkStatus| {
            status == FkStatus::Converged && M::pose_error::<f64>(pose, &x).amax() < 1e-9
        };
        let on_pose = M::forward_kinematics_task_space(&ik.q_a, &from, params, &options).unwrap();
        if !lands(&on_pose.pose, on_pose.status) {
            misses[0] += 1;
        }
        let from_pose = M::forward_kinematics_from_pose(&ik.q_a, &from, params, &options).unwrap();
        if !lands(&from_pose.pose, from_pose.status) {
            misses[1] += 1;
        }
        for at in M::PASSIVE.iter().filter(|at| revolute(at)) {
            let q = from_pose.q_c[*at];
            assert!(q.abs() < 2.0 * core::f64::consts::PI, "{}: {q}", M::NAME);
        }
        let previous =
            M::forward_kinematics(&at_seed.q_a, &M::passive(&at_seed.q_c), params, &options)
                .unwrap();
        let d =
            M::differential(&previous.q_c, None, params, &DifferentialOptions::default()).unwrap();
        let tracked =
            M::forward_kinematics_tracking(&ik.q_a, &previous, &d.dqp_dqa, params, &options)
                .unwrap();
        if !lands(&tracked.pose, tracked.status) {
            misses[2] += 1;
        }
        for at in M::PASSIVE.iter().filter(|at| revolute(at)) {
            let turned = tracked.q_c[*at] - previous.q_c[*at];
            assert!(
                turned.abs() <= core::f64::consts::PI,
                "{}: {turned}",
                M::NAME
            );
        }
        let alone =
            M::forward_kinematics(&ik.q_a, &M::passive(&at_seed.q_c), params, &options).unwrap();
        if !lands(&alone.pose, alone.status) {
            misses[3] += 1;
        }
    }
    eprintln!(
        "{}: {PAIRS} pairs {reach} and {degrees}° apart ({} seeds out of reach redrawn): \
         missed on the pose {}, from the pose {}, tracking {}; Newton alone on the passive \
         joints {}",
        M::NAME,
        misses[4],
        misses[0],
        misses[1],
        misses[2],
        misses[3]
    );
    // At least 99.99% for each method.
    for (what, &m) in ["on the pose", "from the pose", "tracking"]
        .iter()
        .zip(&misses)
    {
        assert!(m * 10_000 <= PAIRS, "{}: {what} missed {m}", M::NAME);
    }
    misses
}

#[test]
fn stewart_platform_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // The workspace: ±0.1 m each way, so a fifth of it is 0.04 m.
    // Measured: every method lands every time, and Newton alone too.
    basin::<stewart::Stewart, _, _, _, _, _>(
        stewart::pose,
        &stewart::seed(),
        &stewart::params(),
        0.04,
        30.0,
    );
}

#[test]
fn six_rus_head_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // The workspace: ±3 cm sideways, so a fifth of it is 1.2 cm. Its
    // rotations reach about ±0.1 rad, so seeds up to 30° away are in reach
    // only where they are within its workspace (6,474 of 16,474 drawn were
    // not, and were drawn again). Measured: every method lands every time;
    // Newton on the passive joints alone, without the steps, misses 1,532.
    let misses = basin::<six_rus::SixRus, _, _, _, _, _>(
        six_rus::pose,
        &six_rus::seed(),
        &six_rus::params(),
        0.012,
        30.0,
    );
    // The steps are what make the passive-joint method land: without them
    // it misses many.
    assert!(misses[3] > PAIRS / 100, "{misses:?}");
}
