//! What each typed error says, produced by real calls and snapshot: every
//! non-finite input named (`q_a`, `q_p`, `q_c`, their rates, the target,
//! the parameter by leg and field), the two kinds of singularity with their
//! numbers, and an index past the actuators.

use fixtures::four_rrr;
use fixtures::three_rpr as legs;

use kinematics::control::{
    ControlOptions, Damping, JointState, OperationalError, Reference, SecondaryMotion, TaskWeights,
    damped_inverse, inverse_block,
};
use kinematics::prelude::*;
use kinematics::{DifferentialOptions, FkOptions, IkOptions, KinematicsError, PlanarPose};
use legs::{ThreeRpr, general_params, general_seed};

use nalgebra::{Matrix3, Vector3};

fn text<V>(result: Result<V, KinematicsError<f64>>) -> String {
    match result {
        Ok(_) => "no error".to_string(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn each_error_names_its_input_and_numbers() {
    let params = general_params();
    let target = PlanarPose::new(1.5, 1.2, 0.3);
    let q_c =
        ThreeRpr::inverse_kinematics(&target, &general_seed(), &params, &IkOptions::default())
            .expect("finite")
            .q_c;
    let (q_a, q_p) = (ThreeRpr::active(&q_c), ThreeRpr::passive(&q_c));
    let fk = FkOptions::default();
    let d = DifferentialOptions::default();
    let nan = f64::NAN;
    let mut lines = Vec::new();
    let mut say = |what: &str, e: String| lines.push(format!("{what}: {e}"));

    let mut bad = q_a;
    bad[1] = nan;
    say(
        "q_a",
        text(ThreeRpr::forward_kinematics(&bad, &q_p, &params, &fk)),
    );
    let mut bad = q_p;
    bad[4] = f64::INFINITY;
    say(
        "q_p",
        text(ThreeRpr::forward_kinematics(&q_a, &bad, &params, &fk)),
    );
    let mut bad = q_c;
    bad[7] = nan;
    say("q_c", text(ThreeRpr::differential(&bad, None, &params, &d)));
    say(
        "q̇_a",
        text(ThreeRpr::differential(
            &q_c,
            Some(&Vector3::new(0.0, 0.0, nan)),
            &params,
            &d,
        )),
    );
    let state = JointState {
        q: q_a,
        q_dot: Vector3::zeros(),
        q_ddot: Vector3::new(nan, 0.0, 0.0),
    };
    say(
        "q̈_a",
        text(ThreeRpr::forward_block(&state, &q_c, &params, &fk)),
    );
    say(
        "target",
        text(ThreeRpr::inverse_kinematics(
            &PlanarPose::new(nan, 0.0, 0.0),
            &q_c,
            &params,
            &IkOptions::default(),
        )),
    );
    let mut broken = params;
    broken.1.bx = nan;
    say(
        "parameter",
        text(ThreeRpr::forward_kinematics(&q_a, &q_p, &broken, &fk)),
    );
    // Finite inputs whose kinematics the scalar type cannot hold: leg 1's
    // base at the most negative x, its strut as long as it gets, leaning
    // towards −x.
    let mut far = params;
    far.1.bx = f64::MIN;
    let mut long = q_a;
    long[1] = f64::MAX;
    say(
        "overflow",
        text(ThreeRpr::forward_kinematics(&long, &q_p, &far, &fk)),
    );

    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Fixed { lambda: 1e-3 },
        weights: ThreeRpr::task_weights(0.5),
        fk,
    };
    let reference = Reference {
        pose: target,
        velocity: Vector3::new(0.0, nan, 0.0),
        acceleration: Vector3::zeros(),
    };
    let still = JointState {
        q: q_a,
        q_dot: Vector3::zeros(),
        q_ddot: Vector3::zeros(),
    };
    say(
        "reference velocity",
        text(ThreeRpr::control_step(
            &reference, &still, &q_c, &params, &options,
        )),
    );
    let forward = ThreeRpr::forward_block(&still, &q_c, &params, &fk).expect("regular");
    let reference = Reference {
        pose: target,
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let secondary = SecondaryMotion {
        q_dot: Vector3::new(nan, 0.0, 0.0),
        q_ddot: Vector3::zeros(),
    };
    say(
        "secondary motion",
        text(ThreeRpr::control_step_after_with(
            &reference, &forward, &still, &options, &secondary,
        )),
    );
    let mut j = Matrix3::identity();
    j[(2, 1)] = nan;
    say(
        "jacobian",
        text(damped_inverse(&j, Damping::Fixed { lambda: 0.1 })),
    );
    let error = OperationalError {
        dx: Vector3::new(0.0, 0.0, nan),
        dx_dot: Vector3::zeros(),
        dx_ddot: Vector3::zeros(),
    };
    say(
        "operational error",
        text(inverse_block(
            &error,
            &Matrix3::identity(),
            &Matrix3::zeros(),
            Damping::Fixed { lambda: 0.1 },
            &TaskWeights::<f64, 3>::unit(),
        )),
    );
    say(
        "no such joint",
        text(ThreeRpr::jacobian_partial(&q_c, 3, &params, &d)),
    );

    // Type II: every joint at zero puts each leg's two revolute joints on
    // its base point, so their columns of B_p coincide.
    say(
        "type II",
        text(ThreeRpr::differential(
            &nalgebra::SVector::zeros(),
            None,
            &params,
            &d,
        ))
        .replace(|c: char| c.is_ascii_digit(), "#"),
    );
    // Type I: a 4-RRR leg all but stretched, where no motor speed moves its
    // platform joint along it.
    let reach =
        (2.0 * four_rrr::LINK - (four_rrr::BASE_RADIUS - four_rrr::PLATFORM_RADIUS)) / 2f64.sqrt();
    let s = -(reach - 1e-9);
    let stretched = four_rrr::FourRrr::inverse_kinematics(
        &PlanarPose::new(s, s, 0.0),
        &four_rrr::seed(),
        &four_rrr::params(),
        &IkOptions::default(),
    )
    .expect("finite")
    .q_c;
    say(
        "type I",
        text(
            four_rrr::FourRrr::differential(&stretched, None, &four_rrr::params(), &d).and_then(
                |diff| {
                    diff.inverse_jacobian(&DifferentialOptions {
                        singular_threshold: 1e-3,
                    })
                },
            ),
        )
        .replace(|c: char| c.is_ascii_digit(), "#"),
    );

    lines.push(String::new());
    insta::assert_snapshot!("error_texts", lines.join("\n"));
}
