//! Redundant actuation: the planar 4-RRR, four actuators for three degrees
//! of freedom, 9 closure equations for 8 passive joints. Its motor angles
//! are computed here in closed form for any pose (`motor_angles`, written
//! independently of the generated legs), so that motions which keep the
//! loop closed are known exactly: `J_c`, `J̇_c`, the inverse Jacobian, the
//! admissible rates and accelerations and the statics are checked along
//! them by finite differences; forward kinematics against the closed form,
//! and its least-squares answer and typed outcome when the four motor
//! angles disagree; the control step's corrections against the motion that
//! reaches the commanded acceleration.

use crate::common;
use fixtures::four_rrr;

use common::Rng;
use four_rrr::*;
use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, JointState, Reference};
use kinematics::{
    Control, FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, KinematicsError, PlanarPose,
};
use nalgebra::{Matrix4, Vector3, Vector4};

const POSES: usize = 10_000;

fn random_pose(rng: &mut Rng) -> PlanarPose<f64> {
    pose([
        rng.uniform(0.0, 1.0),
        rng.uniform(0.0, 1.0),
        rng.uniform(0.0, 1.0),
    ])
}

/// The pose `x + t v + ½ t² a`.
fn along(x: &PlanarPose<f64>, v: &Vector3<f64>, a: &Vector3<f64>, t: f64) -> PlanarPose<f64> {
    let p = x.to_vector() + v * t + a * (0.5 * t * t);
    PlanarPose::new(p.x, p.y, p.z)
}

/// The motor angles at `x`, which the workspace keeps in reach.
fn motors(x: &PlanarPose<f64>) -> Vector4<f64> {
    motor_angles(x).expect("in reach")
}

/// The motor angles' rate and acceleration along `x + t v + ½ t² a` at
/// `t = 0`, by central differences of the closed form: an exactly
/// admissible motion.
fn motor_rates(
    x: &PlanarPose<f64>,
    v: &Vector3<f64>,
    a: &Vector3<f64>,
    h: f64,
) -> (Vector4<f64>, Vector4<f64>) {
    let (plus, zero, minus) = (
        motors(&along(x, v, a, h)),
        motors(x),
        motors(&along(x, v, a, -h)),
    );
    (
        (plus - minus) / (2.0 * h),
        (plus - zero * 2.0 + minus) / (h * h),
    )
}

/// Forward kinematics from the working mode's seed, converged.
fn fk(q_a: &Vector4<f64>) -> FourRrrForwardKinematics<f64> {
    let fk = FourRrr::forward_kinematics(
        q_a,
        &FourRrr::passive(&seed()),
        &params(),
        &FkOptions::default(),
    )
    .expect("finite");
    assert_eq!(fk.status, FkStatus::Converged, "{q_a}");
    fk
}

/// The pose difference with `φ` wrapped.
fn pose_error(a: &PlanarPose<f64>, b: &PlanarPose<f64>) -> f64 {
    let d = FourRrr::pose_error(a, b);
    d.amax()
}

#[test]
fn the_declaration_counts_a_redundant_actuator() {
    assert_eq!(
        (
            FourRrr::N_ACTIVE,
            FourRrr::N_PASSIVE,
            FourRrr::CLOSURE_EQUATIONS,
            FourRrr::TASK_ROWS
        ),
        (4, 8, 9, 3)
    );
}

#[test]
fn inverse_kinematics_meets_the_closed_form_and_forward_kinematics_returns() {
    let mut rng = Rng::new(401);
    let params = params();
    for _ in 0..POSES {
        let x = random_pose(&mut rng);
        let ik = FourRrr::inverse_kinematics(&x, &seed(), &params, &IkOptions::default())
            .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged, "{x:?}");
        let q_a = FourRrr::active(&ik.q_c);
        let expected = motors(&x);
        for (got, want) in q_a.iter().zip(expected.iter()) {
            let wrapped = (got - want + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(wrapped.abs() < 1e-10, "{x:?}: {q_a} against {expected}");
        }
        // The closed form's motor angles agree: forward kinematics closes the
        // loop on all nine equations, at the pose.
        let back = fk(&expected);
        assert!(back.residual < 1e-13, "{x:?}: {}", back.residual);
        assert!(pose_error(&back.pose, &x) < 1e-11, "{x:?}: {:?}", back.pose);
    }
}

#[test]
fn inconsistent_motor_angles_are_reported_with_their_least_squares_pose() {
    let mut rng = Rng::new(402);
    let params = params();
    // A loop closed to rounding.
    let closed = 1e-13;
    for _ in 0..POSES / 10 {
        let x = random_pose(&mut rng);
        let consistent = motors(&x);
        let d = FourRrr::differential(
            &fk(&consistent).q_c,
            None,
            &params,
            &DifferentialOptions::default(),
        )
        .expect("regular");
        let p = d.actuation.expect("redundant").forbidden;
        // One millirad of disagreement, in the direction that opens the loop.
        let dir = Vector4::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let forbidden = (p * dir).normalize() * 1e-3;
        let q_a = consistent + forbidden;
        let out = FourRrr::forward_kinematics(
            &q_a,
            &FourRrr::passive(&seed()),
            &params,
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(out.status, FkStatus::Inconsistent, "{x:?}");
        assert!(
            out.residual > 1e-6 && out.residual < 1e-2,
            "{}",
            out.residual
        );
        // Least squares: the residual is orthogonal to the passive columns.
        let c = FourRrr::closure(&out.q_c, &params);
        assert!((c.residual.norm() - out.residual).abs() < 1e-15);
        assert!((c.b_p.transpose() * c.residual).norm() < 1e-12 * out.residual.max(1.0));
        // The pose moved by the order of the disagreement, not more.
        assert!(pose_error(&out.pose, &x) < 1e-2);
        // The actuation's correction takes the motors back to agreement to
        // first order: what is left is second order in the millirad.
        let back = FourRrr::differential(&out.q_c, None, &params, &DifferentialOptions::default())
            .expect("regular");
        let corrected = q_a + back.actuation.expect("redundant").position_correction;
        let again = FourRrr::forward_kinematics(
            &corrected,
            &FourRrr::passive(&out.q_c),
            &params,
            &FkOptions::default(),
        )
        .expect("finite");
        assert!(
            again.residual < 1e-3 * out.residual || again.residual < closed,
            "{} after {}",
            again.residual,
            out.residual
        );
        // A change in the admissible directions keeps them consistent to
        // first order: its residual is second order.
        let admissible = ((Matrix4::identity() - p) * dir).normalize() * 1e-3;
        let moved = FourRrr::forward_kinematics(
            &(consistent + admissible),
            &FourRrr::passive(&seed()),
            &params,
            &FkOptions::default(),
        )
        .expect("finite");
        assert!(moved.residual < 1e-4, "{}", moved.residual);
    }
}

#[test]
fn jacobians_hold_along_every_motion_that_keeps_the_loop_closed() {
    let mut rng = Rng::new(403);
    let params = params();
    let h = 1e-4;
    for _ in 0..POSES {
        let x = random_pose(&mut rng);
        let v = Vector3::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let zero = Vector3::zeros();
        let (q_dot, q_ddot) = motor_rates(&x, &v, &zero, h);
        let q_c = fk(&motors(&x)).q_c;
        let d = FourRrr::differential(&q_c, Some(&q_dot), &params, &DifferentialOptions::default())
            .expect("regular");
        let a = d.actuation.expect("redundant");
        assert_eq!((a.degrees_of_freedom, d.degrees_of_freedom()), (3, 3));
        // The projector has rank one (one redundant actuator), and the
        // motion's rates are out of it.
        assert!((a.forbidden.trace() - 1.0).abs() < 1e-12);
        assert!(
            (a.forbidden * q_dot).amax() < 1e-7,
            "{}",
            a.forbidden * q_dot
        );
        // ẋ = J_c q̇_a, and J_inv ẋ = q̇_a.
        assert!((d.jacobian * q_dot - v).amax() < 1e-7, "{x:?}");
        let inverse = d
            .inverse_jacobian(&DifferentialOptions::default())
            .expect("regular");
        assert!((inverse.matrix * v - q_dot).amax() < 1e-7, "{x:?}");
        // ẍ = 0 along the line: J_c q̈_a + J̇_c q̇_a = 0, and the
        // acceleration keeps the loop closed, P q̈_a = q̈_c.
        let scale = q_ddot.amax().max(1.0);
        assert!(
            (d.jacobian * q_ddot + d.jacobian_dot * q_dot).amax() < 1e-5 * scale,
            "{x:?}: {}",
            d.jacobian * q_ddot + d.jacobian_dot * q_dot
        );
        assert!(
            (a.forbidden * q_ddot - a.acceleration_correction).amax() < 1e-5 * scale,
            "{x:?}"
        );
        // J̇_c q̇_a is the derivative of J_c along the motion.
        let jacobian_at = |t: f64| {
            let q_c = fk(&motors(&along(&x, &v, &zero, t))).q_c;
            FourRrr::differential(&q_c, None, &params, &DifferentialOptions::default())
                .expect("regular")
                .jacobian
        };
        let jacobian_rate = (jacobian_at(h) - jacobian_at(-h)) / (2.0 * h);
        assert!(
            ((jacobian_rate - d.jacobian_dot) * q_dot).amax() < 1e-6 * scale,
            "{x:?}"
        );
    }
}

#[test]
fn the_jacobian_is_that_of_forward_kinematics_in_least_squares() {
    // Forward kinematics at actuator values moved along an admissible q̇_a
    // (consistent to first order), by central differences.
    let mut rng = Rng::new(404);
    let params = params();
    let h = 1e-6;
    for _ in 0..POSES {
        let x = random_pose(&mut rng);
        let q_c = fk(&motors(&x)).q_c;
        let d = FourRrr::differential(&q_c, None, &params, &DifferentialOptions::default())
            .expect("regular");
        let dir = Vector4::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let q_dot = (Matrix4::identity() - d.actuation.expect("redundant").forbidden) * dir;
        let at = |s: f64| {
            FourRrr::forward_kinematics(
                &(FourRrr::active(&q_c) + q_dot * s),
                &FourRrr::passive(&q_c),
                &params,
                &FkOptions::default(),
            )
            .expect("finite")
            .pose
        };
        let fd = FourRrr::pose_error(&at(h), &at(-h)) / (2.0 * h);
        assert!((fd - d.jacobian * q_dot).amax() < 1e-7, "{x:?}");
    }
}

#[test]
fn motor_torques_hold_the_wrench_by_virtual_work_and_the_preload_is_internal() {
    let mut rng = Rng::new(405);
    let params = params();
    for _ in 0..POSES / 10 {
        let x = random_pose(&mut rng);
        let v = Vector3::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let (q_dot, _) = motor_rates(&x, &v, &Vector3::zeros(), 1e-5);
        let q_c = fk(&motors(&x)).q_c;
        let d = FourRrr::differential(&q_c, None, &params, &DifferentialOptions::default())
            .expect("regular");
        let inverse = d
            .inverse_jacobian(&DifferentialOptions::default())
            .expect("regular");
        let wrench = Vector3::from_fn(|_, _| rng.uniform(-10.0, 10.0));
        let preload = Vector4::from_fn(|_, _| rng.uniform(-5.0, 5.0));
        let tau = inverse.torques(&wrench, &Vector4::zeros());
        let preloaded = inverse.torques(&wrench, &preload);
        // τ · q̇_a = F · ẋ on the admissible motion, with or without preload.
        let power = wrench.dot(&v);
        assert!((tau.dot(&q_dot) - power).abs() < 1e-7 * power.abs().max(1.0));
        assert!((preloaded.dot(&q_dot) - power).abs() < 1e-7 * power.abs().max(1.0));
        // J_invᵀ τ = F: the wrench is held.
        assert!((inverse.matrix.transpose() * preloaded - wrench).amax() < 1e-9);
        // The preload is internal (a multiple of the forbidden direction)
        // and does not reach the platform; the wrench's torques have
        // minimum norm (no internal part).
        let internal = preloaded - tau;
        assert!((internal - d.actuation.expect("redundant").forbidden * preload).amax() < 1e-9);
        assert!((inverse.internal * tau).amax() < 1e-9 * tau.amax().max(1.0));
        // A preload along the forbidden direction is kept whole.
        let antagonistic = d.actuation.expect("redundant").forbidden * preload;
        let kept = inverse.torques(&Vector3::zeros(), &antagonistic);
        assert!((kept - antagonistic).amax() < 1e-9 * antagonistic.amax().max(1.0));
    }
}

#[test]
fn the_control_step_commands_the_motion_that_keeps_the_loop_closed() {
    // At the reference pose and velocity, the corrected acceleration is the
    // unique one that keeps the loop closed and gives the commanded ẍ:
    // that of the exact motion x + t v + ½ t² a, whatever acceleration the
    // motors had.
    let mut rng = Rng::new(406);
    let params = params();
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::PseudoInverse { tolerance: 1e-9 },
        weights: FourRrr::task_weights(0.25),
        fk: FkOptions::default(),
    };
    for _ in 0..POSES / 10 {
        let x = random_pose(&mut rng);
        let v = Vector3::from_fn(|_, _| rng.uniform(-0.5, 0.5));
        let acc = Vector3::from_fn(|_, _| rng.uniform(-0.5, 0.5));
        let (q_dot, q_ddot) = motor_rates(&x, &v, &acc, 1e-4);
        let state = JointState {
            q: motors(&x),
            q_dot,
            q_ddot: Vector4::from_fn(|_, _| rng.uniform(-1.0, 1.0)),
        };
        let reference = Reference {
            pose: x,
            velocity: v,
            acceleration: acc,
        };
        let step =
            FourRrr::control_step(&reference, &state, &seed(), &params, &options).expect("a step");
        assert_eq!(step.forward.fk.status, FkStatus::Converged);
        let c = &step.correction;
        assert!(c.dq.amax() < 1e-9 && c.dq_dot.amax() < 1e-6, "{c:?}");
        let commanded = state.q_ddot + c.dq_ddot;
        assert!(
            (commanded - q_ddot).amax() < 1e-5 * q_ddot.amax().max(1.0),
            "{x:?}: {commanded} against {q_ddot}"
        );
    }
}

#[test]
fn control_reaches_the_reference_with_the_motors_in_agreement() {
    let params = params();
    let options = ControlOptions {
        d_max: 0.02,
        damping: Damping::Fixed { lambda: 1e-3 },
        weights: FourRrr::task_weights(0.25),
        fk: FkOptions::default(),
    };
    let start = pose([0.2, 0.7, 0.3]);
    let target = pose([0.8, 0.3, 0.75]);
    let reference = Reference {
        pose: target,
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let mut state = JointState {
        q: motors(&start),
        q_dot: Vector4::zeros(),
        q_ddot: Vector4::zeros(),
    };
    let mut q_c = seed();
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let step =
            FourRrr::control_step(&reference, &state, &q_c, &params, &options).expect("a step");
        worst = worst.max(step.forward.fk.residual);
        q_c = step.forward.fk.q_c;
        state.q += step.correction.dq;
    }
    let last = fk(&state.q);
    assert!(pose_error(&last.pose, &target) < 1e-10, "{:?}", last.pose);
    // Along the way the motors never disagreed by more than second order
    // in a step of 2 cm.
    assert!(worst < 1e-3, "{worst}");
}

#[test]
fn out_of_reach_and_non_finite_inputs_are_typed() {
    let params = params();
    let far = PlanarPose::new(1.5, 0.0, 0.0);
    let ik =
        FourRrr::inverse_kinematics(&far, &seed(), &params, &IkOptions::default()).expect("finite");
    assert!(
        matches!(ik.status, IkStatus::DidNotConverge { .. }),
        "{ik:?}"
    );
    let mut q_a = motors(&pose([0.5, 0.5, 0.5]));
    q_a[2] = f64::NAN;
    let err = FourRrr::forward_kinematics(
        &q_a,
        &FourRrr::passive(&seed()),
        &params,
        &FkOptions::default(),
    );
    assert!(
        matches!(err, Err(KinematicsError::NonFinite { .. })),
        "{err:?}"
    );
}

#[test]
fn loss_of_rank_is_typed_with_sigma_min() {
    let params = params();
    // Type II: turned about its centre, the symmetric platform reaches the
    // angle at which every distal link points at the centre (found here by
    // bisection on leg 1's), and the platform turns with the motors locked.
    let pointing = |phi: f64| {
        let x = PlanarPose::new(0.0, 0.0, phi);
        let a = corner(0);
        let theta = motors(&x)[0];
        let base = nalgebra::Vector2::new(a.cos(), a.sin()) * BASE_RADIUS;
        let elbow = base + nalgebra::Vector2::new(theta.cos(), theta.sin()) * LINK;
        let (s, c) = phi.sin_cos();
        let local = nalgebra::Vector2::new(a.cos(), a.sin()) * PLATFORM_RADIUS;
        let joint = nalgebra::Vector2::new(c * local.x - s * local.y, s * local.x + c * local.y);
        let link = joint - elbow;
        link.x * joint.y - link.y * joint.x
    };
    let (mut lo, mut hi) = (0.4, 0.9);
    assert!(pointing(lo) * pointing(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if pointing(lo) * pointing(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let x = PlanarPose::new(0.0, 0.0, 0.5 * (lo + hi));
    // At the pose itself, B_p has lost rank; forward kinematics, which near
    // there moves along the curve of closed poses, lands within a few 1e-8
    // of it and says so with a threshold over that.
    let ik =
        FourRrr::inverse_kinematics(&x, &seed(), &params, &IkOptions::default()).expect("finite");
    let at = FourRrr::singularities(&ik.q_c, &params).type_two.sigma_min;
    assert!(at < 1e-9, "σ_min(B_p) = {at}");
    let err = FourRrr::differential(&ik.q_c, None, &params, &DifferentialOptions::default());
    assert!(
        matches!(err, Err(KinematicsError::Singular { sigma_min, .. }) if sigma_min < 1e-9),
        "{err:?}"
    );
    let options = FkOptions {
        singular_threshold: 1e-6,
        ..FkOptions::default()
    };
    let fk =
        FourRrr::forward_kinematics(&motors(&x), &FourRrr::passive(&ik.q_c), &params, &options)
            .expect("finite");
    assert_eq!(fk.status, FkStatus::Singular, "{fk:?}");
    assert!(fk.sigma_min.is_some_and(|s| s < 1e-6), "{fk:?}");

    // Type I: leg 1 stretched (its links in line), so no motor speed moves
    // the platform joint along the leg: the inverse Jacobian does not
    // exist there, and the closer to it, the smaller σ_min of `J_c N`.
    let reach = (2.0 * LINK - (BASE_RADIUS - PLATFORM_RADIUS)) / 2f64.sqrt();
    let regular = FourRrr::differential(
        &ik_at(-0.5 * reach),
        None,
        &params,
        &DifferentialOptions::default(),
    )
    .expect("regular")
    .inverse_jacobian(&DifferentialOptions {
        singular_threshold: 1e-3,
    });
    assert!(regular.is_ok(), "{regular:?}");
    let stretched = FourRrr::differential(
        &ik_at(-(reach - 1e-9)),
        None,
        &params,
        &DifferentialOptions::default(),
    )
    .expect("B_p regular")
    .inverse_jacobian(&DifferentialOptions {
        singular_threshold: 1e-3,
    });
    assert!(
        matches!(stretched, Err(KinematicsError::ActuationSingular { sigma_min, threshold }) if sigma_min < 1e-3 && threshold == 1e-3),
        "{stretched:?}"
    );
}

/// The joints at the level pose `(s, s, 0)`, by inverse kinematics.
fn ik_at(s: f64) -> FourRrrJoints<f64> {
    let x = PlanarPose::new(s, s, 0.0);
    let ik =
        FourRrr::inverse_kinematics(&x, &seed(), &params(), &IkOptions::default()).expect("finite");
    assert!(
        matches!(ik.status, IkStatus::Converged | IkStatus::Singular { .. }),
        "{ik:?}"
    );
    ik.q_c
}
