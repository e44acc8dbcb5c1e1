//! `serde` on every value type (the `serde` feature, on in the tests):
//! each survives a JSON round trip unchanged, and matrices are written as
//! the math writes them, a vector as its entries and a matrix as its rows.
//! (`TaskSpaceFk` has no `PartialEq`: its text and what it computes are
//! compared.) The outcomes come from real solves of the 3-RPR and the Stewart
//! platform; the other values are built by hand.

use fixtures::stewart;
use fixtures::three_rpr;

use core::fmt::Debug;

use kinematics::control::{
    Damping, JointCorrection, JointState, OperationalError, Reference, SecondaryMotion, TaskWeights,
};
use kinematics::linalg::Conditioning;
use kinematics::prelude::*;
use kinematics::{
    Actuation, Branch, DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, Input,
    InverseJacobian, JointKind, KinematicsError, LegConditioning, LegIk, LegsIk, Limits,
    OutsideLimits, PlanarPose, SpaceKind, TaskSpaceDifferential,
};
use nalgebra::{SMatrix, SVector};
use serde::Serialize;
use serde::de::DeserializeOwned;
use three_rpr::{Rpr, ThreeRpr, general_params, general_seed};

/// `value` to JSON and back: the same value.
fn round_trip<V: Serialize + DeserializeOwned + PartialEq + Debug>(value: &V) -> String {
    let json = serde_json::to_string(value).expect("serialises");
    let back: V = serde_json::from_str(&json).expect("deserialises");
    assert_eq!(&back, value, "{json}");
    json
}

/// The same for the types that hold a joint's or a mechanism's name (a
/// `&'static str`), which deserialise from `'static` text only.
fn round_trip_static<V: Serialize + serde::Deserialize<'static> + PartialEq + Debug>(
    value: &V,
) -> String {
    let json = serde_json::to_string(value).expect("serialises");
    let text: &'static str = Box::leak(json.clone().into_boxed_str());
    let back: V = serde_json::from_str(text).expect("deserialises");
    assert_eq!(&back, value, "{json}");
    json
}

#[test]
fn matrices_are_written_row_by_row() {
    let q = SVector::<f64, 3>::new(0.3, 1.2, -0.4);
    let k = Rpr::kinematics(&q, &SVector::repeat(0.1), &general_params().1);
    let json: serde_json::Value = serde_json::from_str(&round_trip(&k)).expect("JSON");
    for r in 0..3 {
        let row: Vec<f64> = (0..3).map(|c| k.jacobian[(r, c)]).collect();
        assert_eq!(json["jacobian"][r], serde_json::json!(row));
    }
    let pose = stewart::pose([0.6, 0.4, 0.5, 0.7, 0.3, 0.5]);
    let json: serde_json::Value = serde_json::from_str(&round_trip(&pose)).expect("JSON");
    assert_eq!(
        json["position"],
        serde_json::json!([pose.position.x, pose.position.y, pose.position.z])
    );
    for r in 0..3 {
        let row: Vec<f64> = (0..3).map(|c| pose.rotation[(r, c)]).collect();
        assert_eq!(json["rotation"][r], serde_json::json!(row));
    }
    // A list of the wrong length is refused, saying what was expected.
    let wrong = r#"{"position": [1.0, 2.0], "rotation": [[1,0,0],[0,1,0],[0,0,1]]}"#;
    let e = serde_json::from_str::<kinematics::SpatialPose<f64>>(wrong).unwrap_err();
    assert!(e.to_string().contains("a list of 3 numbers"), "{e}");
}

#[test]
fn the_solvers_outcomes_round_trip() {
    let params = general_params();
    let target = PlanarPose::new(1.5, 1.2, 0.3);
    let ik = ThreeRpr::inverse_kinematics(&target, &general_seed(), &params, &IkOptions::default())
        .expect("finite");
    round_trip_static(&ik);
    round_trip_static(&ik.legs);
    let actuators = ThreeRpr::inverse_actuators(
        &target,
        &ThreeRpr::active(&ik.q_c),
        &params,
        &IkOptions::default(),
    )
    .expect("finite");
    round_trip_static(&actuators);
    let guess = PlanarPose::new(1.51, 1.19, 0.31);
    let q_a = ThreeRpr::active(&ik.q_c);
    let fk = ThreeRpr::forward_kinematics_from_pose(&q_a, &guess, &params, &FkOptions::default())
        .expect("finite");
    round_trip(&fk);
    let rates = SVector::<f64, 3>::new(0.1, -0.05, 0.02);
    let d = ThreeRpr::differential(
        &ik.q_c,
        Some(&rates),
        &params,
        &DifferentialOptions::default(),
    )
    .expect("regular");
    round_trip(&d);
    round_trip(&ThreeRpr::singularities(&ik.q_c, &params));
    // The closure and its rates (no `PartialEq`: the same text back).
    let same_text = |json: String, back: String| assert_eq!(json, back);
    let closure = ThreeRpr::closure(&ik.q_c, &params);
    let json = serde_json::to_string(&closure).expect("serialises");
    let back: kinematics::Closure<f64, PlanarPose<f64>, 3, 3, 6, 6> =
        serde_json::from_str(&json).expect("deserialises");
    same_text(json, serde_json::to_string(&back).expect("serialises"));
    let q_c_dot = SVector::<f64, 9>::repeat(0.01);
    let dq_c =
        SMatrix::<f64, 9, 3>::from_fn(|r, c| if r % 3 == 1 && r / 3 == c { 1.0 } else { 0.0 });
    let closure_rates = ThreeRpr::closure_rates(&ik.q_c, &q_c_dot, &dq_c, &params);
    let json = serde_json::to_string(&closure_rates).expect("serialises");
    let back: kinematics::ClosureRates<f64, 3, 3, 6> =
        serde_json::from_str(&json).expect("deserialises");
    same_text(json, serde_json::to_string(&back).expect("serialises"));
    round_trip(&Rpr::trig(
        &SVector::<f64, 3>::new(0.3, 1.2, -0.4),
        &params.1,
    ));
    // Forward kinematics on the pose holds the factored `J_inv`, which
    // reading it back factors again: the same text, and the same `J_c`
    // and `J̇_c` from it.
    let on_pose =
        ThreeRpr::forward_kinematics_task_space(&q_a, &guess, &params, &FkOptions::default())
            .expect("finite");
    let json = serde_json::to_string(&on_pose).expect("serialises");
    let back: kinematics::TaskSpaceFk<f64, PlanarPose<f64>, 3, 3> =
        serde_json::from_str(&json).expect("deserialises");
    assert_eq!(serde_json::to_string(&back).expect("serialises"), json);
    let options = DifferentialOptions::default();
    let differential = ThreeRpr::task_space_differential(&on_pose, Some(&rates), &options);
    assert_eq!(
        ThreeRpr::task_space_differential(&back, Some(&rates), &options),
        differential
    );
    // The pose tracker's block: the state, that answer and its differential.
    let block = kinematics::control::PoseBlock {
        state: kinematics::control::OperationalState {
            pose: on_pose.pose,
            velocity: SVector::<f64, 3>::zeros(),
            acceleration: SVector::zeros(),
        },
        fk: on_pose,
        differential: differential.expect("regular"),
    };
    let json = serde_json::to_string(&block).expect("serialises");
    let back: kinematics::control::PoseBlock<f64, PlanarPose<f64>, 3, 3> =
        serde_json::from_str(&json).expect("deserialises");
    assert_eq!(serde_json::to_string(&back).expect("serialises"), json);
    let state = JointState {
        q: q_a,
        q_dot: rates,
        q_ddot: SVector::zeros(),
    };
    let block =
        ThreeRpr::forward_block(&state, &ik.q_c, &params, &FkOptions::default()).expect("finite");
    round_trip(&block);
    round_trip(&block.state);
    round_trip(&state);
    let options = kinematics::control::ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.1,
            epsilon: 0.01,
        },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    round_trip(&options);
    let reference = Reference {
        pose: PlanarPose::new(1.6, 1.25, 0.35),
        velocity: SVector::<f64, 3>::new(0.1, 0.0, -0.1),
        acceleration: SVector::zeros(),
    };
    round_trip(&reference);
    let step =
        ThreeRpr::control_step(&reference, &state, &ik.q_c, &params, &options).expect("finite");
    round_trip(&step);
    round_trip(&step.inverse);
    // The Stewart platform: spatial poses in the outcomes.
    let target = stewart::pose([0.6, 0.4, 0.5, 0.7, 0.3, 0.5]);
    let ik = stewart::Stewart::inverse_kinematics(
        &target,
        &stewart::seed(),
        &stewart::params(),
        &IkOptions::default(),
    )
    .expect("finite");
    round_trip_static(&ik);
    let fk = stewart::Stewart::forward_kinematics_from_pose(
        &stewart::Stewart::active(&ik.q_c),
        &target,
        &stewart::params(),
        &FkOptions::default(),
    )
    .expect("finite");
    round_trip(&fk);
}

#[test]
fn the_generated_parameters_round_trip() {
    // A leg's, by name; a mechanism's, one leg's after another.
    let p = general_params();
    let json: serde_json::Value = serde_json::from_str(&round_trip(&p)).expect("JSON");
    assert_eq!(
        json[1],
        serde_json::json!({"bx": 4.0, "by": 0.0, "px": 1.0, "py": 0.0})
    );
    round_trip(&p.2);
    round_trip(&stewart::params());
    let two = r#"[{"bx":0,"by":0,"px":0,"py":0},{"bx":4,"by":0,"px":1,"py":0}]"#;
    let e = serde_json::from_str::<three_rpr::ThreeRprParams<f64>>(two).unwrap_err();
    assert!(e.to_string().contains("the parameters of 3 legs"), "{e}");
    let missing = r#"{"bx": 0, "by": 0, "px": 0}"#;
    assert!(serde_json::from_str::<three_rpr::RprParams<f64>>(missing).is_err());
}

#[test]
fn every_other_value_type_round_trips() {
    for kind in [SpaceKind::Planar, SpaceKind::Spatial] {
        round_trip(&kind);
    }
    for kind in [JointKind::Revolute, JointKind::Prismatic] {
        round_trip(&kind);
    }
    for branch in [Branch::Positive, Branch::Negative] {
        round_trip(&branch);
    }
    round_trip(&Limits {
        lower: -1.5,
        upper: 2.0,
    });
    for joint in stewart::Ups::JOINTS {
        round_trip_static(&joint);
    }
    round_trip(&IkOptions::<f64>::default());
    round_trip(&FkOptions::<f32>::default());
    round_trip(&DifferentialOptions::<f64>::default());
    let conditioning = Conditioning {
        sigma_min: 1e-3,
        sigma_max: 2.5,
        converged: true,
    };
    round_trip(&conditioning);
    let leg_conditioning = LegConditioning {
        leg: 2,
        conditioning,
    };
    round_trip(&leg_conditioning);
    let outside = OutsideLimits {
        joint: 1,
        name: "rho",
        value: 5.0,
        lower: 0.2,
        upper: 4.5,
    };
    round_trip_static(&outside);
    round_trip_static(&LegIk {
        converged: false,
        iterations: 7,
        residual: 1e-3,
        conditioning: Some(conditioning),
        other_branch: Some(2),
        outside: Some(outside),
    });
    round_trip_static(&LegsIk::<f64>::new());
    for status in [
        FkStatus::Converged,
        FkStatus::DidNotConverge,
        FkStatus::Singular,
        FkStatus::AssemblyModeChanged,
        FkStatus::OutsideLimits,
        FkStatus::Inconsistent,
    ] {
        round_trip(&status);
    }
    for status in [
        IkStatus::Converged,
        IkStatus::DidNotConverge { leg: 1 },
        IkStatus::OtherBranch {
            leg: 0,
            joint: 2,
            name: "rho",
        },
        IkStatus::OutOfLimits { leg: 2, outside },
    ] {
        round_trip_static(&status);
    }
    for input in [
        Input::ActiveJoints,
        Input::TargetPose,
        Input::Parameter { leg: 1, name: "bx" },
    ] {
        round_trip_static(&input);
    }
    for error in [
        KinematicsError::NonFinite {
            input: Input::PassiveJoints,
            index: 3,
        },
        KinematicsError::Singular {
            sigma_min: 1e-12,
            threshold: 1e-8,
        },
        KinematicsError::NotTaskSpace {
            mechanism: "Tricept",
        },
        KinematicsError::NoSuchJoint {
            index: 4,
            active_joints: 3,
        },
    ] {
        round_trip_static(&error);
    }
    let m = SMatrix::<f64, 2, 3>::from_fn(|r, c| (r * 3 + c) as f64 * 0.5 - 1.0);
    round_trip(&Actuation {
        forbidden: SMatrix::<f64, 3, 3>::identity(),
        position_correction: SVector::<f64, 3>::new(1.0, -2.0, 0.5),
        acceleration_correction: SVector::zeros(),
        degrees_of_freedom: 2,
    });
    round_trip(&InverseJacobian {
        matrix: m.transpose(),
        admissible_jacobian: m,
        internal: SMatrix::<f64, 3, 3>::identity(),
        sigma_min: 0.25,
    });
    round_trip(&TaskSpaceDifferential::<f64, 2, 3> {
        jacobian: m,
        jacobian_dot: -m,
        actuation: None,
    });
    let v = SVector::<f64, 3>::new(0.1, 0.2, 0.3);
    round_trip(&OperationalError {
        dx: v,
        dx_dot: -v,
        dx_ddot: v * 2.0,
    });
    round_trip(&JointCorrection {
        dq: v,
        dq_dot: -v,
        dq_ddot: v * 2.0,
    });
    round_trip(&SecondaryMotion {
        q_dot: v,
        q_ddot: -v,
    });
    round_trip(&TaskWeights::<f64, 3>::unit());
    round_trip(&Damping::PseudoInverse { tolerance: 1e-9 });
    round_trip(&Damping::Fixed { lambda: 0.01 });
    round_trip(&kinematics::control::OperationalState {
        pose: PlanarPose::new(1.0, 2.0, 0.5),
        velocity: v,
        acceleration: -v,
    });
}
