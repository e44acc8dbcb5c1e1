//! The basin of forward kinematics: 10,000 (pose, seed) pairs per
//! mechanism, the seed a pose in reach up to 30° (about a random axis, in
//! space) and 20% of the workspace away from the target (issue 15's
//! measure). Each method is to land on the target: on the pose from the
//! seed, from the seed pose (`forward_kinematics_from_pose`, which picks
//! the method), and tracking from the seed's configuration (on the passive
//! joints, in steps where Newton alone fails). No answer has a joint wound
//! up: every passive revolute joint of a tracked answer is within half a
//! turn of the seed configuration's.

use crate::common;
use fixtures::delta;
use fixtures::five_bar;
use fixtures::four_rrr;
use fixtures::six_rus;
use fixtures::stewart;

use common::{Rng, around};
use fixtures::three_rrr;
use kinematics::prelude::*;
use kinematics::{
    DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, JointKind, PlanarPose,
};
use nalgebra::SVector;

const PAIRS: usize = 10_000;

/// Misses of each method on `PAIRS` pairs: targets `pose(u)` for `u` drawn
/// in `[0, 1]^U`, seeds `away` from them, both in reach (inverse
/// kinematics from `seed` converges). Returns the misses on the pose, from
/// the pose, tracking, and of Newton on the passive joints alone from the
/// seed's (a measure), and how many seeds drawn were out of reach or in
/// another assembly mode.
fn basin<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const U: usize,
>(
    pose: impl Fn([f64; U]) -> M::Pose<f64>,
    away: impl Fn(&M::Pose<f64>, &mut Rng) -> M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
) -> [usize; 6]
where
    M: Kinematics<K, NC, NA, NP, R>,
{
    let mut rng = Rng::new(7);
    let options = FkOptions::default();
    let (mut pairs, mut misses) = (0, [0; 6]);
    let revolute = |at: &usize| M::JOINTS[*at].kind == JointKind::Revolute;
    while pairs < PAIRS {
        let x = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik = M::inverse_kinematics(&x, seed, params, &IkOptions::default()).unwrap();
        if ik.status != IkStatus::Converged {
            continue;
        }
        let from = away(&x, &mut rng);
        let at_seed = M::inverse_kinematics(&from, seed, params, &IkOptions::default()).unwrap();
        if at_seed.status != IkStatus::Converged {
            misses[4] += 1;
            continue;
        }
        // A pair across a Type II singularity is in two assembly modes, and
        // the answer from the seed is its own mode's pose: redrawn (the
        // sign of det J_inv at each; the 3-RRR's modes are close).
        let branch = |q_a: &SVector<f64, NA>, x: &M::Pose<f64>| {
            M::forward_kinematics_task_space(q_a, x, params, &options)
                .unwrap()
                .branch
        };
        if branch(&ik.q_a, &x) != branch(&at_seed.q_a, &from) {
            misses[5] += 1;
            continue;
        }
        pairs += 1;
        let lands = |pose: &M::Pose<f64>, status: FkStatus| {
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
        "{}: {PAIRS} pairs ({} seeds out of reach and {} in another assembly mode redrawn): \
         missed on the pose {}, from the pose {}, tracking {}; Newton alone on the passive \
         joints {}",
        M::NAME,
        misses[4],
        misses[5],
        misses[0],
        misses[1],
        misses[2],
        misses[3]
    );
    misses
}

/// At least 99.99% by each method.
fn every_method_lands(misses: [usize; 6]) {
    for (what, &m) in ["on the pose", "from the pose", "tracking"]
        .iter()
        .zip(&misses)
    {
        assert!(m * 10_000 <= PAIRS, "{what} missed {m}: {misses:?}");
    }
}

/// A planar pose `reach` (each way) and up to 30° from `x`.
fn planar_away(reach: f64) -> impl Fn(&PlanarPose<f64>, &mut Rng) -> PlanarPose<f64> {
    move |x, rng| {
        PlanarPose::new(
            x.x + rng.uniform(-reach, reach),
            x.y + rng.uniform(-reach, reach),
            x.phi + rng.uniform(-30.0f64, 30.0).to_radians(),
        )
    }
}

#[test]
fn stewart_platform_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // The workspace: ±0.1 m each way, so a fifth of it is 0.04 m.
    // Measured: every method lands every time, and Newton alone too.
    every_method_lands(basin::<stewart::Stewart, _, _, _, _, _, 6>(
        stewart::pose,
        |x, rng| around(x, 0.04, 30.0, rng),
        &stewart::seed(),
        &stewart::params(),
    ));
}

#[test]
fn six_rus_head_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // The workspace: ±3 cm sideways, so a fifth of it is 1.2 cm. Its
    // rotations reach about ±0.1 rad, so seeds up to 30° away are in reach
    // only where they are within its workspace (6,474 of 16,474 drawn were
    // not, and were drawn again). Measured: every method lands every time;
    // Newton on the passive joints alone, without the steps, misses 1,532.
    let misses = basin::<six_rus::SixRus, _, _, _, _, _, 6>(
        six_rus::pose,
        |x, rng| around(x, 0.012, 30.0, rng),
        &six_rus::seed(),
        &six_rus::params(),
    );
    every_method_lands(misses);
    // The steps are what make the passive-joint method land: without them
    // it misses many.
    assert!(misses[3] > PAIRS / 100, "{misses:?}");
}

#[test]
fn delta_from_seeds_a_fifth_of_the_workspace_away() {
    // A position: ±0.2 m sideways, so a fifth of it is 0.08 m.
    every_method_lands(basin::<delta::Delta, _, _, _, _, _, 3>(
        delta::pose,
        |x, rng| around(x, 0.08, 0.0, rng),
        &delta::seed(),
        &delta::params(),
    ));
}

#[test]
fn planar_mechanisms_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // The 3-RRR: ±0.15 m each way, a fifth of it 0.06 m; the five-bar:
    // 0.6 m wide, a fifth of it 0.12 m (its orientation is not a closure
    // row). Measured: every method lands every time; on the 3-RRR 309 seeds
    // of 10,309 drawn were in another assembly mode than their target.
    every_method_lands(basin::<three_rrr::ThreeRrr, _, _, _, _, _, 3>(
        three_rrr::pose,
        planar_away(0.06),
        &three_rrr::seed(),
        &three_rrr::params(),
    ));
    every_method_lands(basin::<five_bar::FiveBar, _, _, _, _, _, 2>(
        five_bar::pose,
        planar_away(0.12),
        &five_bar::seed(),
        &five_bar::params(),
    ));
}

#[test]
fn four_rrr_from_seeds_30_degrees_and_a_fifth_of_the_workspace_away() {
    // Four actuators for three degrees of freedom: forward kinematics is a
    // least-squares problem, and from seeds 30° away (its rotations span
    // ±0.3 rad) Gauss-Newton may stop at a minimum of ‖g‖ that is not zero.
    // Leaving each actuator out in turn recovers some of them. Measured:
    // 236 of 10,000 missed on the pose and from the pose, 347 tracking on
    // the passive joints; bounds 3% and 4%.
    let misses = basin::<four_rrr::FourRrr, _, _, _, _, _, 3>(
        four_rrr::pose,
        planar_away(0.06),
        &four_rrr::seed(),
        &four_rrr::params(),
    );
    assert!(misses[0] * 100 <= 3 * PAIRS, "{misses:?}");
    assert!(misses[1] * 100 <= 3 * PAIRS, "{misses:?}");
    assert!(misses[2] * 100 <= 4 * PAIRS, "{misses:?}");
}
