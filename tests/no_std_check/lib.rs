//! Compiles the project's reference legs and 3-RPR through the facade and
//! calls every generated function in `f32`, without `std`.
#![no_std]

use core::panic::PanicInfo;

use kinematics::__private::nalgebra::{Vector3, Vector6};
use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, JointState, Reference};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, Leg, PlanarPose};

// The paper's R-P-R leg and the 3-RPR of the `three_rpr` example, and the
// general U-P-S leg of the tests, as they are declared there.
use fixtures::reference_legs::{Ups, UpsParams};
use fixtures::three_rpr;
use three_rpr::{
    PaperRpr, PaperRprParams, RprParams, ThreeRpr, ThreeRprJoints, ThreeRprParams,
    ThreeRprPassiveJoints,
};

/// Every planar leg function, reduced to one number so none is optimised out.
#[unsafe(no_mangle)]
pub extern "C" fn rpr_check(theta: f32, rho: f32, psi: f32) -> f32 {
    let params = PaperRprParams {
        bx: 0.0,
        by: 0.0,
        x1: 0.5,
        x2: 0.5,
        x3: 1.0,
    };
    let q = Vector3::new(theta, rho, psi);
    let q_dot = Vector3::new(0.1, -0.2, 0.3);
    let pose = PaperRpr::pose(&q, &params);
    let j = PaperRpr::jacobian(&q, &params);
    let partials = PaperRpr::jacobian_partials(&q, &params);
    let j_dot = PaperRpr::jacobian_dot(&q, &q_dot, &params);
    let all = <PaperRpr as Leg<_, _>>::kinematics(&q, &q_dot, &params);
    pose.x + j.sum() + partials[2].sum() + j_dot.sum() + all.jacobian_dot.sum()
}

/// Every spatial leg function, reduced to one number.
#[unsafe(no_mangle)]
pub extern "C" fn ups_check(d: f32) -> f32 {
    let params = UpsParams {
        bx: 1.0,
        by: 0.0,
        bz: 0.0,
        px: 0.2,
        py: 0.1,
        pz: 0.0,
    };
    let q = Vector6::new(0.1, -0.2, d, 0.3, 0.2, -0.1);
    let pose = Ups::pose(&q, &params);
    let j = Ups::jacobian(&q, &params);
    let partials = Ups::jacobian_partials(&q, &params);
    let all = Ups::kinematics(&q, &q, &params);
    pose.position.x
        + pose.rotation.matrix().sum()
        + j.sum()
        + partials[5].sum()
        + all.jacobian_dot.sum()
}

/// The closed-loop entry points in `f32`: IK, FK, `J_c`, `J̇_c`, the
/// singularity report.
#[unsafe(no_mangle)]
pub extern "C" fn three_rpr_check(x: f32, y: f32, phi: f32) -> f32 {
    let leg = |bx, by, px, py| RprParams { bx, by, px, py };
    let params = ThreeRprParams(
        leg(0.0, 0.0, 0.0, 0.0),
        leg(4.0, 0.0, 1.0, 0.0),
        leg(1.5, 3.0, 0.4, 0.8),
    );
    let target = PlanarPose::new(x, y, phi);
    let seed = ThreeRprJoints::<f32>::repeat(0.5);
    let Ok(ik) = ThreeRpr::inverse_kinematics(&target, &seed, &params, &IkOptions::default())
    else {
        return f32::NAN;
    };
    let passive = ThreeRpr::passive(&ik.q_c);
    let Ok(fk) = ThreeRpr::forward_kinematics(&ik.q_a, &passive, &params, &FkOptions::default())
    else {
        return f32::NAN;
    };
    let rates = Vector3::new(0.1, 0.2, 0.3);
    let Ok(d) = ThreeRpr::differential(
        &fk.q_c,
        Some(&rates),
        &params,
        &DifferentialOptions {
            singular_threshold: 1e-3,
        },
    ) else {
        return f32::NAN;
    };
    let margins = ThreeRpr::singularities(&fk.q_c, &params);
    // N1, the clamp, N2 and the torque mapping: one control step.
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.1,
        },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let reference = Reference {
        pose: target,
        velocity: rates,
        acceleration: Vector3::zeros(),
    };
    let state = JointState {
        q: ik.q_a,
        q_dot: rates,
        q_ddot: Vector3::zeros(),
    };
    let Ok(step) = ThreeRpr::control_step(&reference, &state, &fk.q_c, &params, &options) else {
        return f32::NAN;
    };
    let tau = ThreeRpr::torques(&d, &rates, &ThreeRprPassiveJoints::<f32>::repeat(0.1));
    fk.pose.x
        + d.jacobian.sum()
        + d.jacobian_dot.sum()
        + margins.type_two.sigma_min
        + step.correction.dq.sum()
        + tau.sum()
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}
