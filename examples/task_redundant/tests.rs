//! Task redundancy: the 3-RPR commanded on `x, y` only, its legs still
//! meeting on `x, y, φ`. The free degree of freedom carries a secondary
//! objective (the actuators kept mid-travel) without moving the task.

// The mechanism and the run of the `task_redundant` example.

use super::legs::{self, general_params, general_seed};
use super::{ThreeRprXy, ThreeRprXyControlOptions, ThreeRprXyJoints, ThreeRprXyParams};
use kinematics::control::{ControlOptions, Damping, JointState, Reference, SecondaryMotion};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, Mechanism, PlanarPose, Task};
use nalgebra::{Vector2, Vector3};

fn params() -> ThreeRprXyParams<f64> {
    let p = general_params();
    ThreeRprXyParams(p.0, p.1, p.2)
}

fn start() -> ThreeRprXyJoints<f64> {
    let ik = ThreeRprXy::inverse_kinematics(
        &PlanarPose::new(1.5, 1.2, 0.3),
        &general_seed(),
        &params(),
        &IkOptions::default(),
    )
    .unwrap();
    ik.q_c
}

fn options() -> ThreeRprXyControlOptions<f64> {
    ControlOptions {
        d_max: 0.05,
        damping: Damping::PseudoInverse { tolerance: 1e-9 },
        weights: ThreeRprXy::task_weights(0.5),
        fk: FkOptions::default(),
    }
}

/// Actuator travel: the middle at 2.0 m.
const LOWER: f64 = 0.5;
const UPPER: f64 = 3.5;

#[test]
fn three_degrees_of_freedom_for_two_task_rows() {
    assert_eq!(ThreeRprXy::CLOSURE, [0, 1, 2]);
    assert_eq!(ThreeRprXy::TASK, [0, 1]);
    assert_eq!((ThreeRprXy::N_ACTIVE, ThreeRprXy::TASK_ROWS), (3, 2));
}

#[test]
fn the_secondary_motion_leaves_the_task_where_it_is() {
    let (p, q_c) = (params(), start());
    let state = JointState {
        q: ThreeRprXy::active(&q_c),
        q_dot: Vector3::new(0.01, -0.02, 0.03),
        q_ddot: Vector3::zeros(),
    };
    let forward = ThreeRprXy::forward_block(&state, &q_c, &p, &FkOptions::default()).unwrap();
    let reference = Reference {
        pose: PlanarPose::new(1.51, 1.19, 0.0),
        velocity: Vector2::new(0.02, 0.0),
        acceleration: Vector2::zeros(),
    };
    let plain = ThreeRprXy::control_step_after(&reference, &forward, &options()).unwrap();
    let secondary = SecondaryMotion {
        q_dot: Vector3::new(0.3, -0.1, 0.2),
        q_ddot: Vector3::new(-0.5, 0.4, 0.1),
    };
    let with =
        ThreeRprXy::control_step_after_with(&reference, &forward, &state, &options(), &secondary)
            .unwrap();
    // The task's correction is the same, and what is added moves the task
    // rows by nothing: J_T (Δq̇ − Δq̇_plain) = 0.
    assert_eq!(with.correction.dq, plain.correction.dq);
    let j_task = forward
        .differential
        .jacobian
        .fixed_rows::<2>(0)
        .into_owned();
    let added = with.correction.dq_dot - plain.correction.dq_dot;
    assert!(added.norm() > 1e-2, "something is added: {added}");
    assert!((j_task * added).amax() < 1e-12, "{}", j_task * added);
    let added = with.correction.dq_ddot - plain.correction.dq_ddot;
    assert!((j_task * added).amax() < 1e-12);
    // After the step the free part of the rates is the secondary motion's:
    // N (q̇_a + Δq̇_a) = N q̇_0, with N = I − J_T⁺ J_T.
    let n = kinematics::control::null_space_projector(&j_task, 1e-12);
    let after = n * (state.q_dot + with.correction.dq_dot) - n * secondary.q_dot;
    assert!(after.amax() < 1e-12, "{after}");
    let after = n * (state.q_ddot + with.correction.dq_ddot) - n * secondary.q_ddot;
    assert!(after.amax() < 1e-12, "{after}");
    // A secondary motion equal to the joints' own free motion adds nothing.
    let own = SecondaryMotion {
        q_dot: state.q_dot,
        q_ddot: state.q_ddot,
    };
    let same = ThreeRprXy::control_step_after_with(&reference, &forward, &state, &options(), &own)
        .unwrap();
    assert!((same.correction.dq_dot - plain.correction.dq_dot).amax() < 1e-15);
}

#[test]
fn a_task_that_takes_every_degree_of_freedom_leaves_nothing_free() {
    let p = general_params();
    let q_c = general_seed();
    let q_c = legs::ThreeRpr::inverse_kinematics(
        &PlanarPose::new(1.5, 1.2, 0.3),
        &q_c,
        &p,
        &IkOptions::default(),
    )
    .unwrap()
    .q_c;
    let state = JointState {
        q: legs::ThreeRpr::active(&q_c),
        q_dot: Vector3::zeros(),
        q_ddot: Vector3::zeros(),
    };
    let forward = legs::ThreeRpr::forward_block(&state, &q_c, &p, &FkOptions::default()).unwrap();
    let reference = Reference {
        pose: PlanarPose::new(1.51, 1.19, 0.31),
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::PseudoInverse { tolerance: 1e-9 },
        weights: legs::ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let plain = legs::ThreeRpr::control_step_after(&reference, &forward, &options).unwrap();
    let secondary = SecondaryMotion {
        q_dot: Vector3::new(0.3, -0.1, 0.2),
        q_ddot: Vector3::new(0.1, 0.1, 0.1),
    };
    let with =
        legs::ThreeRpr::control_step_after_with(&reference, &forward, &state, &options, &secondary)
            .unwrap();
    assert!((with.correction.dq_dot - plain.correction.dq_dot).amax() < 1e-12);
    assert!((with.correction.dq_ddot - plain.correction.dq_ddot).amax() < 1e-12);
}

/// A resolved-rate loop holding `(x, y)` at the start, with or without the
/// actuators pulled to mid-travel; returns the actuators' distance from the
/// middle and the task error at the end.
fn hold(centre: bool) -> (f64, f64) {
    let p = params();
    let mut q_c = start();
    let target = ThreeRprXy::forward_kinematics(
        &ThreeRprXy::active(&q_c),
        &ThreeRprXy::passive(&q_c),
        &p,
        &FkOptions::default(),
    )
    .unwrap()
    .pose;
    let reference = Reference {
        pose: target,
        velocity: Vector2::zeros(),
        acceleration: Vector2::zeros(),
    };
    let (lower, upper) = (Vector3::repeat(LOWER), Vector3::repeat(UPPER));
    let mut q = ThreeRprXy::active(&q_c);
    let (dt, gain) = (0.01, 20.0);
    let mut error = f64::INFINITY;
    for _ in 0..2000 {
        let state = JointState {
            q,
            q_dot: Vector3::zeros(),
            q_ddot: Vector3::zeros(),
        };
        let forward = ThreeRprXy::forward_block(&state, &q_c, &p, &FkOptions::default()).unwrap();
        let secondary = if centre {
            SecondaryMotion::centring(&q, &lower, &upper, 0.5)
        } else {
            SecondaryMotion {
                q_dot: Vector3::zeros(),
                q_ddot: Vector3::zeros(),
            }
        };
        let step = ThreeRprXy::control_step_after_with(
            &reference,
            &forward,
            &state,
            &options(),
            &secondary,
        )
        .unwrap();
        q_c = step.forward.fk.q_c;
        error = step.unclamped_norm;
        q += (step.correction.dq_dot + step.correction.dq * gain) * dt;
    }
    let middle = 0.5 * (LOWER + UPPER);
    ((q - Vector3::repeat(middle)).norm(), error)
}

#[test]
fn the_free_degree_of_freedom_centres_the_actuators_and_the_task_holds() {
    let (spread_held, error_held) = hold(false);
    let (spread_centred, error_centred) = hold(true);
    // Measured: 1.08 m from mid-travel held, 0.094 m centred; task error
    // 2e-16 and 3e-9.
    assert!(
        error_held < 1e-9 && error_centred < 1e-6,
        "{error_held} {error_centred}"
    );
    assert!(
        spread_centred < 0.2 * spread_held,
        "the actuators from mid-travel: {spread_centred} with centring, {spread_held} without"
    );
}

#[test]
fn the_example_keeps_away_from_the_singularities_the_plain_loop_meets() {
    let (plain, guided) = (super::run(false).unwrap(), super::run(true).unwrap());
    let ((plain_margin, plain_error), (guided_margin, guided_error)) =
        (super::summary(&plain), super::summary(&guided));
    // Measured: σ_min(B_p) down to 0.000 and task error up to 1.3e-2 m
    // without the objective; at least 0.029, and 1.0e-4 m, with it.
    assert!(plain_margin < 0.005, "{plain_margin}");
    assert!(
        guided_margin > 0.02 && guided_error < 2e-4,
        "{guided_margin} {guided_error}"
    );
    assert!(plain_error > 10.0 * guided_error);
    // What `--json` prints is the same summary.
    let j = super::json(&plain, &guided);
    assert_eq!(j["runs"][0]["min_sigma_min_b_p"], plain_margin);
    assert_eq!(j["runs"][1]["max_task_error_m"], guided_error);
    assert_eq!(j["runs"][1]["cycles"], guided.len());
    let phi = |run: usize, end: usize| j["runs"][run]["phi_range_rad"][end].as_f64();
    assert!(
        phi(1, 0).zip(phi(1, 1)).is_some_and(|(lo, hi)| lo < hi),
        "{j}"
    );
}
