//! N1 on the pose (`PoseTracker`) against N1 on the passive joints
//! (`Tracker`), cycle by cycle along smooth paths: the same operational
//! state, `J_c` and `J̇_c`, the same control step after them, and the
//! joints on demand closing the loop at the same pose. The Stewart
//! platform, the 6-RUS head, a general 3-RPR and the redundantly actuated
//! 4-RRR; a mechanism it does not apply to says so.

use fixtures::four_rrr;
use fixtures::six_rus;
use fixtures::stewart;
use fixtures::three_prs;
use fixtures::three_rpr;

use kinematics::control::{ControlOptions, Damping, ForwardOutput, JointState, Reference};
use kinematics::prelude::*;
use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, KinematicsError, PlanarPose};
use nalgebra::{SMatrix, SVector};

const CYCLES: usize = 500;

/// `max |a − b|` over `max(1, max |b|)`.
fn gap<const A: usize, const B: usize>(a: &SMatrix<f64, A, B>, b: &SMatrix<f64, A, B>) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}

/// Follows `path(t)`, `t` from 0 to 1 in `CYCLES` cycles, with a `Tracker`
/// and a `PoseTracker` side by side: the joint state each cycle is the
/// inverse kinematics of the path's pose, its rates `J_inv ẋ` (consistent
/// with the closure, also for redundant actuators) and some acceleration.
/// Returns the largest gaps between the two: pose, `(ẋ, ẍ)`, `J_c` and
/// `J̇_c` (where the actuators are not redundant: otherwise each method's
/// `J_c` is another left inverse of `J_inv`), the control step's
/// corrections, and the pose the joints on demand close the loop at.
fn follow<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    path: impl Fn(f64) -> M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
) -> [f64; 6]
where
    M: Control<K, NC, NA, NP, R, NT>,
{
    let options = FkOptions::default();
    let control = ControlOptions {
        d_max: 0.05,
        damping: Damping::Fixed { lambda: 1e-3 },
        weights: M::task_weights(0.5),
        fk: options,
    };
    let h = 1e-6;
    let mut q_c = *seed;
    let mut state_at = |t: f64| {
        let x = path(t);
        let ik = M::inverse_kinematics(&x, &q_c, params, &IkOptions::default()).unwrap();
        assert_eq!(ik.status, IkStatus::Converged, "{}: t = {t}", M::NAME);
        q_c = ik.q_c;
        let on_pose = M::forward_kinematics_task_space(&ik.q_a, &x, params, &options).unwrap();
        let x_dot = M::pose_error(&path(t + h), &path(t - h)) / (2.0 * h);
        let state = JointState {
            q: ik.q_a,
            q_dot: on_pose.inverse_jacobian * x_dot,
            q_ddot: SVector::from_fn(|i, _| 0.3 * (3.0 * t + i as f64).cos()),
        };
        (state, ik.q_c, x)
    };
    let (state, q_c0, x0) = state_at(0.0);
    let mut tracker = M::tracker(&state, &q_c0, params, &options).unwrap();
    let mut on_pose = M::pose_tracker(&state, &x0, params, &options).unwrap();
    let mut worst = [0.0f64; 6];
    for cycle in 1..=CYCLES {
        let t = cycle as f64 / CYCLES as f64;
        let (state, _, x) = state_at(t);
        let joints = *tracker.step(&state, params, &options).unwrap();
        let pose = *on_pose.step(&state, params, &options).unwrap();
        assert_eq!(
            joints.fk.status,
            FkStatus::Converged,
            "{}: t = {t}",
            M::NAME
        );
        assert_eq!(pose.fk.status, FkStatus::Converged, "{}: t = {t}", M::NAME);
        let (a, b) = (&pose.state, &joints.state);
        worst[0] = worst[0].max(M::pose_error(&a.pose, &b.pose).amax());
        // With redundant actuators, ẍ = J_c q̈_a + J̇_c q̇_a is the same
        // either way only for an admissible q̈_a: q̈_a with the actuation's
        // correction added.
        worst[1] = worst[1].max(gap(&a.velocity, &b.velocity)).max(gap(
            &admissible_acceleration(&pose, &state),
            &admissible_acceleration(&joints, &state),
        ));
        if NA == K {
            worst[2] = worst[2]
                .max(gap(
                    &pose.differential.jacobian,
                    &joints.differential.jacobian,
                ))
                .max(gap(
                    &pose.differential.jacobian_dot,
                    &joints.differential.jacobian_dot,
                ));
        }
        // The same control step after either, toward a reference a little
        // off the path.
        let reference = Reference {
            pose: M::pose_moved(&x, &SVector::repeat(0.01)),
            velocity: SVector::repeat(0.05),
            acceleration: SVector::repeat(-0.1),
        };
        let after_pose = M::control_step_after(&reference, &pose, &control).unwrap();
        let after_joints = M::control_step_after(&reference, &joints, &control).unwrap();
        let (p, j) = (&after_pose.correction, &after_joints.correction);
        worst[3] = worst[3]
            .max(gap(&p.dq, &j.dq))
            .max(gap(&p.dq_dot, &j.dq_dot));
        if NA == K {
            // (With redundant actuators N2's J̇_c Δq̇_a differs: on
            // admissible rates each method's J̇_c is that of another left
            // inverse of J_inv, and N2 takes it as it is.)
            worst[3] = worst[3].max(gap(&p.dq_ddot, &j.dq_ddot));
        }
        if let (Some(p), Some(j)) = (pose.differential.actuation, joints.differential.actuation) {
            worst[4] = worst[4]
                .max(gap(&p.forbidden, &j.forbidden))
                .max(gap(&p.acceleration_correction, &j.acceleration_correction));
            assert_eq!(p.degrees_of_freedom, j.degrees_of_freedom);
        }
        if cycle % 50 == 0 {
            let all = on_pose.joints(params, &options).unwrap();
            assert_eq!(all.status, FkStatus::Converged, "{}: t = {t}", M::NAME);
            assert_eq!(M::active(&all.q_c), state.q);
            worst[5] = worst[5].max(M::pose_error(&all.pose, &a.pose).amax());
        }
    }
    eprintln!("{}: {worst:?}", M::NAME);
    assert!(worst[0] <= 1e-12, "{}: pose {worst:?}", M::NAME);
    assert!(worst[1] <= 1e-10, "{}: rates {worst:?}", M::NAME);
    assert!(worst[2] <= 1e-10, "{}: J_c, J̇_c {worst:?}", M::NAME);
    assert!(worst[3] <= 1e-9, "{}: control step {worst:?}", M::NAME);
    assert!(worst[4] <= 1e-9, "{}: actuation {worst:?}", M::NAME);
    assert!(worst[5] <= 1e-12, "{}: joints {worst:?}", M::NAME);
    worst
}

/// `ẍ` of N1's output at `state` with the actuation's acceleration
/// correction, if any, added to `q̈_a`.
fn admissible_acceleration<P, const K: usize, const NA: usize>(
    block: &impl ForwardOutput<f64, P, K, NA>,
    state: &JointState<f64, NA>,
) -> SVector<f64, K> {
    let correction = block.actuation().map(|a| a.acceleration_correction);
    block.jacobian() * (state.q_ddot + correction.unwrap_or_else(SVector::zeros))
        + block.jacobian_dot() * state.q_dot
}

/// The pose of `pose(u)` for `u` swinging about the middle of its range,
/// each component at its own phase.
fn swing<P, const U: usize>(pose: impl Fn([f64; U]) -> P, reach: f64) -> impl Fn(f64) -> P {
    move |t| {
        pose(core::array::from_fn(|i| {
            0.5 + reach * (6.0 * t + i as f64).sin()
        }))
    }
}

#[test]
fn stewart_platform_on_the_pose_as_on_the_joints() {
    use stewart::*;
    follow::<Stewart, _, _, _, _, _, _>(swing(pose, 0.3), &seed(), &params());
}

#[test]
fn six_rus_head_on_the_pose_as_on_the_joints() {
    use six_rus::*;
    follow::<SixRus, _, _, _, _, _, _>(swing(pose, 0.3), &seed(), &params());
}

#[test]
fn three_rpr_on_the_pose_as_on_the_joints() {
    use three_rpr::*;
    let (params, seed) = (general_params(), general_seed());
    let home = ThreeRpr::forward_kinematics(
        &ThreeRpr::active(&seed),
        &ThreeRpr::passive(&seed),
        &params,
        &FkOptions::default(),
    )
    .unwrap();
    let c = home.pose;
    let pose = move |u: [f64; 3]| {
        let s = |i: usize| 0.2 * (2.0 * u[i] - 1.0);
        PlanarPose::new(c.x + s(0), c.y + s(1), c.phi + s(2))
    };
    follow::<ThreeRpr, _, _, _, _, _, _>(swing(pose, 0.4), &home.q_c, &params);
}

#[test]
fn four_rrr_on_the_pose_as_on_the_joints_with_redundant_actuators() {
    use four_rrr::*;
    follow::<FourRrr, _, _, _, _, _, _>(swing(pose, 0.3), &seed(), &params());
}

#[test]
fn a_mechanism_with_a_leg_it_does_not_fit_has_no_pose_tracker() {
    use three_prs::*;
    let state = JointState {
        q: ThreePrs::active(&home(0.3)),
        q_dot: SVector::zeros(),
        q_ddot: SVector::zeros(),
    };
    let err = ThreePrs::pose_tracker(
        &state,
        &Default::default(),
        &params(),
        &FkOptions::default(),
    )
    .unwrap_err();
    assert_eq!(
        err,
        KinematicsError::NotTaskSpace {
            mechanism: "ThreePrs"
        }
    );
}

#[test]
fn in_single_precision_the_second_order_predictor_leaves_most_cycles_no_step() {
    // The 3-RPR along a circle of radius 0.1 in 1,000 cycles, its joint
    // state measured in `f32` (the `f64` inverse kinematics of the path,
    // rounded). The predictor to second order along the last rates
    // (docs/math.md, "N1 on the pose") lands within `f32`'s tolerance but
    // for its rounding, so most cycles stop at the guess (measured: 178 of
    // 1,000 take a step, and 602 with the first-order predictor); each
    // answer is within a few units of `f32` of the path.
    use three_rpr::*;
    let params64 = general_params();
    let leg = |l: RprParams<f64>| RprParams {
        bx: l.bx as f32,
        by: l.by as f32,
        px: l.px as f32,
        py: l.py as f32,
    };
    let params = ThreeRprParams(leg(params64.0), leg(params64.1), leg(params64.2));
    let options = FkOptions::<f32>::default();
    let cycles = 1000;
    let path = |t: f64| {
        let (s, c) = (std::f64::consts::TAU * t).sin_cos();
        PlanarPose::new(1.4 + 0.1 * c, 1.2 + 0.1 * s, 0.3 + 0.05 * s)
    };
    let mut q_c = general_seed();
    let mut state_at = |k: usize| {
        let t = k as f64 / cycles as f64;
        let x = path(t);
        let ik = ThreeRpr::inverse_kinematics(&x, &q_c, &params64, &IkOptions::default()).unwrap();
        q_c = ik.q_c;
        let fk =
            ThreeRpr::forward_kinematics_task_space(&ik.q_a, &x, &params64, &FkOptions::default())
                .unwrap();
        let h = 1e-6;
        let x_dot = ThreeRpr::pose_error(&path(t + h), &path(t - h)) / (2.0 * h);
        let state = JointState {
            q: ik.q_a.cast::<f32>(),
            q_dot: (fk.inverse_jacobian * x_dot).cast::<f32>(),
            q_ddot: SVector::zeros(),
        };
        (state, x)
    };
    let (state, x) = state_at(0);
    let start = PlanarPose::new(x.x as f32, x.y as f32, x.phi as f32);
    let mut tracker = ThreeRpr::pose_tracker(&state, &start, &params, &options).unwrap();
    let (mut stepped, mut worst) = (0, 0.0f64);
    for k in 1..=cycles {
        let (state, x) = state_at(k);
        let block = tracker.step(&state, &params, &options).unwrap();
        assert_eq!(block.fk.status, FkStatus::Converged, "cycle {k}");
        stepped += usize::from(block.fk.iterations > 0);
        let p = block.state.pose;
        let off = [p.x as f64 - x.x, p.y as f64 - x.y, p.phi as f64 - x.phi];
        worst = off.iter().fold(worst, |w, v| w.max(v.abs()));
    }
    eprintln!("{stepped} of {cycles} cycles took a Newton step; pose within {worst:e}");
    assert!(
        stepped * 4 <= cycles,
        "{stepped} of {cycles} cycles stepped"
    );
    assert!(worst < 2e-6, "{worst:e}");
}
