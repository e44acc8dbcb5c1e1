//! Every closed-loop entry point a controller calls each cycle (and forward
//! kinematics from a pose, with its homotopy), in `f64`
//! on the general 3-RPR and on the redundantly actuated 4-RRR, marked
//! `#[no_panic]`: if any can panic, linking this binary fails and names it.

use kinematics::__private::nalgebra::{SVector, Vector3, Vector4};
use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, JointState, Reference};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, Leg, PlanarPose};
use no_panic::no_panic;

// The general 3-RPR, as the example declares it.
use fixtures::three_rpr as legs;
use legs::{Rpr, RprParams, ThreeRpr, ThreeRprJointState, ThreeRprJoints, ThreeRprParams};
use legs::{ThreeRprControlOptions, ThreeRprReference};

// The 4-RRR, as its example declares it.
use fixtures::four_rrr;
use four_rrr::{FourRrr, FourRrrControlOptions, FourRrrJoints, FourRrrParams, FourRrrReference};

#[no_panic]
fn leg(q: &Vector3<f64>, p: &RprParams<f64>) -> f64 {
    let k = Rpr::kinematics(q, q, p);
    k.pose.x + Rpr::jacobian_partials(q, p)[2].sum()
}

#[no_panic]
fn forward(q_a: &Vector3<f64>, q_p: &SVector<f64, 6>, p: &ThreeRprParams<f64>) -> f64 {
    ThreeRpr::forward_kinematics(q_a, q_p, p, &FkOptions::default())
        .map_or(f64::NAN, |fk| fk.pose.x)
}

#[no_panic]
fn differential(q_c: &ThreeRprJoints<f64>, rates: &Vector3<f64>, p: &ThreeRprParams<f64>) -> f64 {
    ThreeRpr::differential(q_c, Some(rates), p, &DifferentialOptions::default())
        .map_or(f64::NAN, |d| d.jacobian_dot.sum())
}

#[no_panic]
fn inverse(target: &PlanarPose<f64>, seed: &ThreeRprJoints<f64>, p: &ThreeRprParams<f64>) -> f64 {
    ThreeRpr::inverse_kinematics(target, seed, p, &IkOptions::default())
        .map_or(f64::NAN, |ik| ik.q_a.sum())
}

#[no_panic]
fn actuators(target: &PlanarPose<f64>, seed: &Vector3<f64>, p: &ThreeRprParams<f64>) -> f64 {
    // Each strut in closed form at the pose, no passive joint solved.
    ThreeRpr::inverse_actuators(target, seed, p, &IkOptions::default())
        .map_or(f64::NAN, |ik| ik.q_a.sum())
}

#[no_panic]
fn from_pose(q_a: &Vector3<f64>, guess: &PlanarPose<f64>, p: &ThreeRprParams<f64>) -> f64 {
    // The legs' closed forms at the guess, then the closure, and the
    // homotopy where that fails.
    ThreeRpr::forward_kinematics_from_pose(q_a, guess, p, &FkOptions::default())
        .map_or(f64::NAN, |fk| fk.pose.x)
}

#[no_panic]
fn tracking(q_a: &Vector3<f64>, q_c: &ThreeRprJoints<f64>, p: &ThreeRprParams<f64>) -> f64 {
    // Warm, then watching the assembly mode, in steps where Newton fails.
    let options = FkOptions::default();
    let Ok(d) = ThreeRpr::differential(q_c, None, p, &DifferentialOptions::default()) else {
        return f64::NAN;
    };
    match ThreeRpr::forward_kinematics_warm(q_a, q_c, &d.dqp_dqa, p, &options) {
        Ok(previous) => {
            ThreeRpr::forward_kinematics_tracking(q_a, &previous, &d.dqp_dqa, p, &options)
                .map_or(f64::NAN, |fk| fk.pose.y)
        }
        Err(_) => f64::NAN,
    }
}

#[no_panic]
fn margins(q_c: &ThreeRprJoints<f64>, p: &ThreeRprParams<f64>) -> f64 {
    ThreeRpr::singularities(q_c, p).type_two.sigma_min
}

#[no_panic]
fn step(
    reference: &ThreeRprReference<f64>,
    state: &ThreeRprJointState<f64>,
    q_c: &ThreeRprJoints<f64>,
    p: &ThreeRprParams<f64>,
    options: &ThreeRprControlOptions<f64>,
) -> f64 {
    ThreeRpr::control_step(reference, state, q_c, p, options)
        .map_or(f64::NAN, |s| s.correction.dq.sum())
}

#[no_panic]
fn cycle(
    state: &ThreeRprJointState<f64>,
    q_c: &ThreeRprJoints<f64>,
    p: &ThreeRprParams<f64>,
    options: &FkOptions<f64>,
) -> f64 {
    // N1 cold, then warm-started from its own answer: the control loop's call.
    match ThreeRpr::forward_block(state, q_c, p, options) {
        Ok(previous) => ThreeRpr::forward_block_warm(state, &previous, p, options)
            .map_or(f64::NAN, |b| b.state.velocity.sum()),
        Err(_) => f64::NAN,
    }
}

#[no_panic]
fn tracked(
    state: &ThreeRprJointState<f64>,
    q_c: &ThreeRprJoints<f64>,
    reference: &ThreeRprReference<f64>,
    p: &ThreeRprParams<f64>,
    options: &ThreeRprControlOptions<f64>,
) -> f64 {
    // A tracker started, stepped, and N2 after it.
    let Ok(mut tracker) = ThreeRpr::tracker(state, q_c, p, &options.fk) else {
        return f64::NAN;
    };
    match tracker.step(state, p, &options.fk) {
        Ok(forward) => ThreeRpr::control_step_after(reference, forward, options)
            .map_or(f64::NAN, |s| s.unclamped_norm),
        Err(_) => f64::NAN,
    }
}

#[no_panic]
fn tracked_on_pose(
    state: &ThreeRprJointState<f64>,
    guess: &PlanarPose<f64>,
    reference: &ThreeRprReference<f64>,
    p: &ThreeRprParams<f64>,
    options: &ThreeRprControlOptions<f64>,
) -> f64 {
    // N1 on the pose started, stepped, N2 after it, and the joints there.
    let Ok(mut tracker) = ThreeRpr::pose_tracker(state, guess, p, &options.fk) else {
        return f64::NAN;
    };
    let n2 = match tracker.step(state, p, &options.fk) {
        Ok(forward) => ThreeRpr::control_step_after(reference, forward, options)
            .map_or(f64::NAN, |s| s.unclamped_norm),
        Err(_) => f64::NAN,
    };
    n2 + tracker
        .joints(p, &options.fk)
        .map_or(f64::NAN, |fk| fk.q_c.sum())
}

#[no_panic]
fn redundant_on_pose(
    reference: &FourRrrReference<f64>,
    state: &JointState<f64, 4>,
    guess: &PlanarPose<f64>,
    p: &FourRrrParams<f64>,
    options: &FourRrrControlOptions<f64>,
) -> f64 {
    let Ok(tracker) = FourRrr::pose_tracker(state, guess, p, &options.fk) else {
        return f64::NAN;
    };
    FourRrr::control_step_after(reference, tracker.block(), options)
        .map_or(f64::NAN, |s| s.correction.dq_ddot.sum())
}

#[no_panic]
fn redundant_forward(q_a: &Vector4<f64>, q_p: &SVector<f64, 8>, p: &FourRrrParams<f64>) -> f64 {
    FourRrr::forward_kinematics(q_a, q_p, p, &FkOptions::default())
        .map_or(f64::NAN, |fk| fk.residual)
}

#[no_panic]
fn redundant_statics(
    q_c: &FourRrrJoints<f64>,
    rates: &Vector4<f64>,
    p: &FourRrrParams<f64>,
) -> f64 {
    match FourRrr::differential(q_c, Some(rates), p, &DifferentialOptions::default())
        .and_then(|d| d.inverse_jacobian(&DifferentialOptions::default()))
    {
        Ok(inverse) => inverse.torques(&Vector3::repeat(1.0), rates).sum(),
        Err(_) => f64::NAN,
    }
}

#[no_panic]
fn redundant_step(
    reference: &FourRrrReference<f64>,
    state: &JointState<f64, 4>,
    q_c: &FourRrrJoints<f64>,
    p: &FourRrrParams<f64>,
    options: &FourRrrControlOptions<f64>,
) -> f64 {
    FourRrr::control_step(reference, state, q_c, p, options)
        .map_or(f64::NAN, |s| s.correction.dq_ddot.sum())
}

fn main() {
    // Inputs the optimiser cannot see through.
    let n = std::env::args().count() as f64;
    let leg_params = |bx, by, px, py| RprParams { bx, by, px, py };
    let p = ThreeRprParams(
        leg_params(0.0, 0.0, 0.0, 0.0),
        leg_params(4.0, 0.0, 1.0, 0.0),
        leg_params(1.5, 3.0, 0.4, 0.8),
    );
    let q = Vector3::repeat(n);
    let q_c = SVector::<f64, 9>::repeat(n);
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.1,
        },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let target = PlanarPose::new(1.5, 1.2, 0.3);
    let reference = Reference {
        pose: target,
        velocity: q,
        acceleration: q,
    };
    let state = JointState {
        q,
        q_dot: q,
        q_ddot: q,
    };
    let redundant = {
        let p = four_rrr::params();
        let q = Vector4::repeat(n);
        let q_c = SVector::<f64, 12>::repeat(n);
        let options = ControlOptions {
            weights: FourRrr::task_weights(0.25),
            ..options
        };
        let state = JointState {
            q,
            q_dot: q,
            q_ddot: q,
        };
        redundant_forward(&q, &SVector::repeat(n), &p)
            + redundant_statics(&q_c, &q, &p)
            + redundant_step(&reference, &state, &q_c, &p, &options)
            + redundant_on_pose(&reference, &state, &target, &p, &options)
    };
    println!(
        "{} {} {} {} {} {} {} {} {} {} {} {} {} {redundant}",
        from_pose(&q, &target, &p),
        tracking(&q, &q_c, &p),
        leg(&q, &p.0),
        forward(&q, &SVector::repeat(n), &p),
        differential(&q_c, &q, &p),
        inverse(&target, &q_c, &p),
        actuators(&target, &q, &p),
        margins(&q_c, &p),
        step(&reference, &state, &q_c, &p, &options),
        cycle(&state, &q_c, &p, &options.fk),
        tracked(&state, &q_c, &reference, &p, &options),
        tracked_on_pose(&state, &target, &reference, &p, &options),
        <Rpr as Leg<_, _>>::N_ACTIVE,
    );
}
