//! The control blocks: N2 ∘ N1, the damping bound, the corrected (3, 2)
//! block of N2 against the paper's, the clamp, the control step, and the
//! torque mapping's virtual-work identity.

use crate::common;

use common::Rng;
use kinematics::DifferentialOptions;
use kinematics::control::{
    ControlOptions, Damping, JointState, OperationalError, Reference, TaskWeights, clamp,
    damped_inverse, inverse_block,
};
use kinematics::{
    Control, FkOptions, IkOptions, IkStatus, Kinematics, KinematicsError, PlanarPose,
};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use fixtures::three_rpr as legs;

use legs::{
    ThreeRpr, ThreeRprForwardBlock, ThreeRprJointState, ThreeRprJoints, ThreeRprTracker,
    general_params as params, general_seed,
};

type V3 = Vector3<f64>;

fn q_c_at(pose: &PlanarPose<f64>) -> ThreeRprJoints<f64> {
    let seed = general_seed();
    let ik = ThreeRpr::inverse_kinematics(pose, &seed, &params(), &IkOptions::default()).unwrap();
    assert_eq!(ik.status, IkStatus::Converged);
    ik.q_c
}

fn random_v3(rng: &mut Rng, scale: f64) -> V3 {
    V3::new(
        rng.uniform(-scale, scale),
        rng.uniform(-scale, scale),
        rng.uniform(-scale, scale),
    )
}

#[test]
fn n2_after_n1_returns_the_joint_errors() {
    let mut rng = Rng::new(51);
    let weights = ThreeRpr::task_weights(0.5);
    for _ in 0..500 {
        let pose = PlanarPose::new(
            rng.uniform(1.3, 1.7),
            rng.uniform(1.0, 1.4),
            rng.uniform(0.2, 0.5),
        );
        let q_c = q_c_at(&pose);
        let d = ThreeRpr::differential(
            &q_c,
            Some(&random_v3(&mut rng, 1.0)),
            &params(),
            &DifferentialOptions::default(),
        )
        .unwrap();
        let (dq, dq_dot, dq_ddot) = (
            random_v3(&mut rng, 0.1),
            random_v3(&mut rng, 0.1),
            random_v3(&mut rng, 0.1),
        );
        // The linear part of N1 (eqs. 8-9) on the joint errors...
        let error = OperationalError {
            dx: d.jacobian * dq,
            dx_dot: d.jacobian * dq_dot,
            dx_ddot: d.jacobian * dq_ddot + d.jacobian_dot * dq_dot,
        };
        // ...and N2 with λ = 0 gives them back.
        let (c, _) = inverse_block(
            &error,
            &d.jacobian,
            &d.jacobian_dot,
            Damping::PseudoInverse { tolerance: 1e-12 },
            &weights,
        )
        .unwrap();
        assert!((c.dq - dq).amax() < 1e-10, "{}", c.dq - dq);
        assert!((c.dq_dot - dq_dot).amax() < 1e-10);
        assert!((c.dq_ddot - dq_ddot).amax() < 1e-10);
    }
}

#[test]
fn damping_bounds_the_joint_rates() {
    let mut rng = Rng::new(52);
    for lambda in [1e-3, 1e-2, 0.1, 1.0] {
        for _ in 0..200 {
            // Include nearly singular matrices, where the bound matters.
            let mut j = SMatrix::<f64, 3, 3>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let c = j.column(0) * 0.7 + j.column(1) * 1e-9;
            j.set_column(2, &c);
            let dx = random_v3(&mut rng, 1.0);
            let inv = damped_inverse(&j, Damping::Fixed { lambda }).unwrap();
            let dq = inv.inverse * dx;
            assert!(
                dq.norm() <= dx.norm() / (2.0 * lambda) * (1.0 + 1e-12),
                "λ = {lambda}: ‖Δq̇‖ = {}",
                dq.norm()
            );
            // Eq. (19) itself: J_cᵀ (J_c J_cᵀ + λ² I)⁻¹.
            let direct = j.transpose()
                * (j * j.transpose() + Matrix3::identity() * lambda * lambda)
                    .try_inverse()
                    .unwrap();
            assert!((inv.inverse - direct).amax() < 1e-8 * direct.amax().max(1.0));
        }
    }
}

#[test]
fn pseudo_inverse_handles_rank_deficiency() {
    // Rank 2: the pseudo-inverse is finite and satisfies the Penrose conditions.
    let j = Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
    let p = damped_inverse(&j, Damping::PseudoInverse { tolerance: 1e-10 })
        .unwrap()
        .inverse;
    assert!((j * p * j - j).amax() < 1e-12);
    assert!((p * j * p - p).amax() < 1e-12);
    assert!(((j * p).transpose() - j * p).amax() < 1e-12);
    assert!(((p * j).transpose() - p * j).amax() < 1e-12);
    let mut bad = j;
    bad[(0, 0)] = f64::NAN;
    assert!(matches!(
        damped_inverse(&bad, Damping::Fixed { lambda: 0.1 }),
        Err(KinematicsError::NonFinite { .. })
    ));
}

#[test]
fn adaptive_damping_switches_on_near_singularities() {
    let far = Matrix3::identity();
    let a = damped_inverse(
        &far,
        Damping::Adaptive {
            lambda_max: 0.1,
            epsilon: 0.05,
        },
    )
    .unwrap();
    assert_eq!(a.lambda, 0.0);
    let near = Matrix3::from_diagonal(&V3::new(1.0, 1.0, 0.01));
    let a = damped_inverse(
        &near,
        Damping::Adaptive {
            lambda_max: 0.1,
            epsilon: 0.05,
        },
    )
    .unwrap();
    assert!(
        (a.lambda - 0.1 * (1.0f64 - 0.04).sqrt()).abs() < 1e-12,
        "λ = {}",
        a.lambda
    );
    assert!((a.sigma_min - 0.01).abs() < 1e-12);
}

/// Differentiating `Δẋ = J_c Δq̇_a` along a joint motion gives
/// `Δẍ = J̇_c Δq̇_a + J_c Δq̈_a` (eq. 9): N2 must recover `Δq̈_a` from it. The
/// paper's (3, 2) block `−J* J_c J*` does not.
#[test]
fn the_papers_3_2_block_is_wrong_and_the_corrected_one_is_right() {
    let params = params();
    let q_c0 = q_c_at(&PlanarPose::new(1.5, 1.2, 0.3));
    let q_a0 = ThreeRpr::active(&q_c0);
    let (v, a, b) = (
        V3::new(0.3, -0.2, 0.25),
        V3::new(0.5, 0.4, -0.3),
        V3::new(-0.2, 0.1, 0.3),
    );
    // q_a(t) = q_a0 + v t; Δq̇_a(t) = a + b t, so Δq̈_a = b.
    let at = |t: f64| {
        let fk = ThreeRpr::forward_kinematics(
            &(q_a0 + v * t),
            &ThreeRpr::passive(&q_c0),
            &params,
            &FkOptions::default(),
        )
        .unwrap();
        ThreeRpr::differential(&fk.q_c, Some(&v), &params, &DifferentialOptions::default()).unwrap()
    };
    let h = 1e-5;
    let dx_dot = |t: f64| at(t).jacobian * (a + b * t);
    let dx_ddot = (dx_dot(h) - dx_dot(-h)) / (2.0 * h);
    let d = at(0.0);
    let error = OperationalError {
        dx: V3::zeros(),
        dx_dot: d.jacobian * a,
        dx_ddot,
    };
    let weights = TaskWeights::unit();
    let (c, j_star) = inverse_block(
        &error,
        &d.jacobian,
        &d.jacobian_dot,
        Damping::PseudoInverse { tolerance: 1e-12 },
        &weights,
    )
    .unwrap();
    assert!(
        (c.dq_ddot - b).amax() < 1e-6,
        "corrected N2: {} vs {b}",
        c.dq_ddot
    );
    let paper = j_star.inverse * error.dx_ddot
        - j_star.inverse * d.jacobian * j_star.inverse * error.dx_dot;
    assert!(
        (paper - b).amax() > 1e-2,
        "the paper's block should miss Δq̈_a: {paper} vs {b}"
    );
}

#[test]
fn clamp_keeps_small_errors_and_shortens_large_ones() {
    let w = TaskWeights::<f64, 3>::for_task(kinematics::SpaceKind::Planar, &[0, 1, 2], 0.5);
    let small = V3::new(0.01, 0.02, 0.01);
    assert_eq!(clamp(&small, 0.1, &w), small);
    let large = V3::new(1.0, -2.0, 4.0);
    let c = clamp(&large, 0.1, &w);
    assert!((w.apply(&c).norm() - 0.1).abs() < 1e-15);
    assert!(
        (c.normalize() - large.normalize()).amax() < 1e-15,
        "direction kept"
    );
}

#[test]
fn torque_mapping_satisfies_virtual_work() {
    let mut rng = Rng::new(53);
    let params = params();
    for _ in 0..500 {
        let pose = PlanarPose::new(
            rng.uniform(1.3, 1.7),
            rng.uniform(1.0, 1.4),
            rng.uniform(0.2, 0.5),
        );
        let q_c = q_c_at(&pose);
        let d =
            ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default()).unwrap();
        let tau_a = random_v3(&mut rng, 10.0);
        let tau_p = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-10.0, 10.0));
        let q_a_dot = random_v3(&mut rng, 1.0);
        let q_p_dot = d.dqp_dqa * q_a_dot;
        let tau_c = ThreeRpr::torques(&d, &tau_a, &tau_p);
        let lhs = tau_c.dot(&q_a_dot);
        let rhs = tau_a.dot(&q_a_dot) + tau_p.dot(&q_p_dot);
        assert!(
            (lhs - rhs).abs() < 1e-10 * rhs.abs().max(1.0),
            "{lhs} vs {rhs}"
        );
        // Eq. (47) as written: τ_a − B_aᵀ (B_p⁻¹)ᵀ τ_p.
        // B itself, split by the selection matrices (eqs. 25-26).
        let b = ThreeRpr::closure_matrix(&ThreeRpr::closure(&q_c, &params));
        let b_p = b * ThreeRpr::selection_passive::<f64>().transpose();
        let b_a = b * ThreeRpr::selection_active::<f64>().transpose();
        let eq47 = tau_a - b_a.transpose() * b_p.try_inverse().unwrap().transpose() * tau_p;
        assert!((eq47 - tau_c).amax() < 1e-9 * tau_c.amax().max(1.0));
    }
}

#[test]
fn control_step_moves_toward_the_reference() {
    let params = params();
    let q_c = q_c_at(&PlanarPose::new(1.5, 1.2, 0.3));
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Fixed { lambda: 1e-3 },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let reference = Reference {
        pose: PlanarPose::new(1.6, 1.25, 0.35),
        velocity: V3::zeros(),
        acceleration: V3::zeros(),
    };
    let state = JointState {
        q: ThreeRpr::active(&q_c),
        q_dot: V3::zeros(),
        q_ddot: V3::zeros(),
    };
    let step = ThreeRpr::control_step(&reference, &state, &q_c, &params, &options).unwrap();
    assert!(step.unclamped_norm > 0.05);
    assert!(
        (options.weights.apply(&step.error.dx).norm() - 0.05).abs() < 1e-12,
        "the clamp is active"
    );
    // Applying Δq_a moves the platform along the clamped error, to first order.
    let fk = ThreeRpr::forward_kinematics(
        &(state.q + step.correction.dq),
        &ThreeRpr::passive(&q_c),
        &params,
        &FkOptions::default(),
    )
    .unwrap();
    let moved = V3::new(fk.pose.x - 1.5, fk.pose.y - 1.2, fk.pose.phi - 0.3);
    assert!(
        (moved - step.error.dx).norm() < 0.1 * step.error.dx.norm(),
        "{moved} vs {}",
        step.error.dx
    );
    let bad = Reference {
        pose: PlanarPose::new(f64::NAN, 0.0, 0.0),
        ..reference
    };
    assert!(ThreeRpr::control_step(&bad, &state, &q_c, &params, &options).is_err());
}

/// A controller's trajectory: the actuators that follow a smooth path of
/// the platform at cycle `k` of 1 ms, with their rates and accelerations by
/// central differences.
fn trajectory_state(k: usize) -> ThreeRprJointState<f64> {
    let actuators = |t: f64| {
        let pose = PlanarPose::new(
            1.5 + 0.1 * (2.0 * t).sin(),
            1.2 + 0.1 * t.cos(),
            0.3 + 0.05 * t.sin(),
        );
        ThreeRpr::active(&q_c_at(&pose))
    };
    let dt = 1e-3;
    let t = k as f64 * dt;
    let (before, now, after) = (actuators(t - dt), actuators(t), actuators(t + dt));
    JointState {
        q: now,
        q_dot: (after - before) / (2.0 * dt),
        q_ddot: (after - 2.0 * now + before) / (dt * dt),
    }
}

type Block = ThreeRprForwardBlock<f64>;

/// `block` is forward kinematics at `state` followed by the differential
/// there, to the tolerances a controller can tell apart.
fn assert_matches_separate_calls(block: &Block, previous: &Block, state: &ThreeRprJointState<f64>) {
    let (params, options) = (params(), FkOptions::default());
    let fk = ThreeRpr::forward_kinematics(
        &state.q,
        &ThreeRpr::passive(&previous.fk.q_c),
        &params,
        &options,
    )
    .unwrap();
    assert!((fk.q_c - block.fk.q_c).amax() < 1e-10);
    let d = ThreeRpr::differential(
        &block.fk.q_c,
        Some(&state.q_dot),
        &params,
        &DifferentialOptions::default(),
    )
    .unwrap();
    assert!((d.jacobian - block.differential.jacobian).amax() < 1e-12);
    assert!((d.jacobian_dot - block.differential.jacobian_dot).amax() < 1e-12);
    assert!((d.dqp_dqa - block.differential.dqp_dqa).amax() < 1e-12);
    let acceleration = d.jacobian * state.q_ddot + d.jacobian_dot * state.q_dot;
    assert!((acceleration - block.state.acceleration).amax() < 1e-9);
}

fn first_block() -> Block {
    ThreeRpr::forward_block(
        &trajectory_state(0),
        &q_c_at(&PlanarPose::new(1.5, 1.3, 0.3)),
        &params(),
        &FkOptions::default(),
    )
    .unwrap()
}

/// A tracker started where [`first_block`] is.
fn started_tracker() -> ThreeRprTracker<f64> {
    ThreeRpr::tracker(
        &trajectory_state(0),
        &q_c_at(&PlanarPose::new(1.5, 1.3, 0.3)),
        &params(),
        &FkOptions::default(),
    )
    .unwrap()
}

#[test]
fn warm_forward_block_follows_a_trajectory_and_matches_the_separate_calls() {
    // A controller's loop: each cycle N1 warm-started from the last cycle's
    // output. Every cycle must equal forward kinematics followed by the
    // differential at the answer, and take at most two Newton steps.
    let (params, options) = (params(), FkOptions::default());
    let mut previous = first_block();
    for k in 1..500 {
        let state = trajectory_state(k);
        let warm = ThreeRpr::forward_block_warm(&state, &previous, &params, &options).unwrap();
        assert_eq!(warm.fk.status, kinematics::FkStatus::Converged);
        assert!(
            warm.fk.iterations <= 2,
            "cycle {k}: {} iterations",
            warm.fk.iterations
        );
        assert_matches_separate_calls(&warm, &previous, &state);
        previous = warm;
    }
}

#[test]
fn tracker_follows_a_trajectory_like_the_warm_forward_block() {
    // The same loop through a tracker, which keeps its workspace between
    // cycles: every cycle the answer of `forward_block_warm` from the last
    // one, to rounding (the tracker moves the joints' sines and cosines by
    // angle addition), and bit for bit on the cycles that compute them
    // afresh; and so the separate calls'.
    let (params, options) = (params(), FkOptions::default());
    let mut tracker = started_tracker();
    assert_eq!(tracker.block(), &first_block());
    let fresh = ThreeRprTracker::<f64>::FRESH_EVERY as usize;
    let mut worst = 0.0f64;
    for k in 1..2000 {
        let state = trajectory_state(k);
        let previous = *tracker.block();
        let block = *tracker.step(&state, &params, &options).unwrap();
        let warm = ThreeRpr::forward_block_warm(&state, &previous, &params, &options).unwrap();
        if k % fresh == 1 && k > 1 {
            assert_eq!(block, warm, "cycle {k}, sines and cosines afresh");
        }
        let (b, w) = (&block.differential, &warm.differential);
        // Each quantity's largest difference, relative to its size.
        let off = |a: &[f64], b: &[f64]| {
            let (d, size) = a.iter().zip(b).fold((0.0f64, 1.0f64), |(d, s), (x, y)| {
                (d.max((x - y).abs()), s.max(y.abs()))
            });
            d / size
        };
        let deviation = [
            off(block.fk.q_c.as_slice(), warm.fk.q_c.as_slice()),
            off(b.jacobian.as_slice(), w.jacobian.as_slice()),
            off(b.jacobian_dot.as_slice(), w.jacobian_dot.as_slice()),
            off(b.dqp_dqa.as_slice(), w.dqp_dqa.as_slice()),
            off(
                block.state.velocity.as_slice(),
                warm.state.velocity.as_slice(),
            ),
            off(
                block.state.acceleration.as_slice(),
                warm.state.acceleration.as_slice(),
            ),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        worst = worst.max(deviation);
        assert!(deviation <= 1e-13, "cycle {k}: {deviation:e}");
        assert_eq!(block.fk.status, warm.fk.status);
        assert_eq!(block.fk.branch, warm.fk.branch);
        assert_eq!(tracker.block(), &block);
        assert_eq!(block.fk.status, kinematics::FkStatus::Converged);
        assert!(block.fk.iterations <= 2, "cycle {k}");
        if k % 50 == 0 {
            assert_matches_separate_calls(&block, &previous, &state);
        }
    }
    eprintln!("tracker against forward_block_warm: {worst:e} at most, relative");
}

#[test]
fn tracker_converges_after_a_jump() {
    // Actuators 0.1 m and 0.1 rad of the platform away from the last cycle,
    // where the predictor is poor: still the answer forward kinematics
    // finds from it.
    let (params, options) = (params(), FkOptions::default());
    let mut tracker = started_tracker();
    let previous = *tracker.block();
    let state = JointState {
        q: ThreeRpr::active(&q_c_at(&PlanarPose::new(1.6, 1.4, 0.4))),
        ..trajectory_state(0)
    };
    let block = *tracker.step(&state, &params, &options).unwrap();
    assert_eq!(block.fk.status, kinematics::FkStatus::Converged);
    assert!(
        block.fk.iterations > 1,
        "{} iterations",
        block.fk.iterations
    );
    assert_matches_separate_calls(&block, &previous, &state);
    assert!((block.state.pose.x - 1.6).abs() < 1e-9);
    assert!((block.state.pose.phi - 0.4).abs() < 1e-9);
}

#[test]
fn tracker_keeps_the_last_answer_after_a_failed_cycle() {
    let (params, options) = (params(), FkOptions::default());
    let mut tracker = started_tracker();
    let last = *tracker.block();
    // Non-finite input: refused before anything is touched.
    let mut bad = trajectory_state(1);
    bad.q_dot[1] = f64::NAN;
    assert_eq!(
        tracker.step(&bad, &params, &options).unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::ActiveRates,
            index: 1,
        }
    );
    assert_eq!(tracker.block(), &last);
    // Geometry that is not finite: found by the legs' poses, mid-cycle.
    let mut broken = params;
    broken.1.px = f64::INFINITY;
    assert_eq!(
        tracker
            .step(&trajectory_state(1), &broken, &options)
            .unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::Parameter { leg: 1, name: "px" },
            index: 0,
        }
    );
    assert_eq!(tracker.block(), &last);
    // The next good cycle starts from the last answer, its sines and
    // cosines computed afresh (the failed cycle left the workspace at
    // non-finite geometry): `forward_block_warm`'s answer, bit for bit.
    let state = trajectory_state(1);
    let block = *tracker.step(&state, &params, &options).unwrap();
    assert_eq!(block.fk.status, kinematics::FkStatus::Converged);
    assert_eq!(
        block,
        ThreeRpr::forward_block_warm(&state, &last, &params, &options).unwrap()
    );
    assert_matches_separate_calls(&block, &last, &state);
}

#[test]
fn tracker_in_f32_follows_the_f64_one() {
    // The tracker in `f32`, past many fresh starts of its sines and
    // cosines: the same joints and `J_c` as in `f64`, to `f32` precision.
    // (A cycle whose predictor already meets the tolerance, `100 ε`, takes
    // no Newton step, so the `f32` joints wander within it: up to a few
    // 1e-5 over these cycles.)
    let p64 = params();
    let leg = |p: &legs::RprParams<f64>| legs::RprParams {
        bx: p.bx as f32,
        by: p.by as f32,
        px: p.px as f32,
        py: p.py as f32,
    };
    let p32 = legs::ThreeRprParams(leg(&p64.0), leg(&p64.1), leg(&p64.2));
    let cast = |s: &ThreeRprJointState<f64>| JointState {
        q: s.q.cast::<f32>(),
        q_dot: s.q_dot.cast::<f32>(),
        q_ddot: s.q_ddot.cast::<f32>(),
    };
    let guess = q_c_at(&PlanarPose::new(1.5, 1.3, 0.3));
    let (o32, o64) = (FkOptions::<f32>::default(), FkOptions::<f64>::default());
    let mut t32 =
        ThreeRpr::tracker(&cast(&trajectory_state(0)), &guess.cast(), &p32, &o32).unwrap();
    let mut t64 = started_tracker();
    for k in 1..2000 {
        let state = trajectory_state(k);
        let b32 = *t32.step(&cast(&state), &p32, &o32).unwrap();
        let b64 = *t64.step(&state, &p64, &o64).unwrap();
        assert_eq!(b32.fk.status, kinematics::FkStatus::Converged, "cycle {k}");
        let dq = (b32.fk.q_c.cast::<f64>() - b64.fk.q_c).amax();
        assert!(dq < 1e-4, "cycle {k}: q_c off by {dq}");
        let dj = (b32.differential.jacobian.cast::<f64>() - b64.differential.jacobian).amax();
        assert!(
            dj < 1e-3 * b64.differential.jacobian.amax(),
            "cycle {k}: J_c off by {dj}"
        );
    }
}
