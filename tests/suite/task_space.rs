//! Forward kinematics on the platform pose itself (docs/math.md,
//! "Task-space forward kinematics") on the mechanisms the
//! mechanism_examples checks do not cover: the 6-RUS head, a general 3-RPR
//! and the redundantly actuated 4-RRR. On 10,000 poses each it agrees with
//! Newton on the passive joints (pose, `J_c`, `J̇_c`); its `J̇_c` is checked
//! against finite differences of its own `J_c`; and the mechanisms it does
//! not apply to say so.

use crate::common;
use fixtures::four_rrr;
use fixtures::six_rus;
use fixtures::three_prs;
use fixtures::three_rpr;

use common::Rng;
use kinematics::prelude::*;
use kinematics::{
    DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, KinematicsError, PlanarPose,
};
use nalgebra::{SMatrix, SVector};

const POSES: usize = 10_000;

/// On `POSES` poses drawn by `pose`: inverse kinematics from `seed`, the
/// passive-joint method from its joints 0.02 away, the task-space method
/// from the pose 0.002 away on every closure row (a tracking loop's guess); the largest gaps between
/// them (pose, `J_c`, `J̇_c`) and between the task-space `J̇_c` and central
/// differences of its `J_c` along the motion.
fn agree<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const U: usize,
>(
    rng_seed: u64,
    pose: impl Fn([f64; U]) -> M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
) -> [f64; 4]
where
    M: Kinematics<K, NC, NA, NP, R>,
{
    assert!(M::TASK_SPACE, "{}", M::NAME);
    let mut rng = Rng::new(rng_seed);
    let (fk_options, options) = (FkOptions::default(), DifferentialOptions::default());
    let mut worst = [0.0f64; 4];
    let (mut solved, mut unreached) = (0, 0);
    while solved < POSES {
        let target = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik = M::inverse_kinematics(&target, seed, params, &IkOptions::default()).unwrap();
        if ik.status != IkStatus::Converged {
            continue;
        }
        let guess = M::passive(&ik.q_c) + SVector::<f64, NP>::repeat(0.02);
        let fk = M::forward_kinematics(&ik.q_a, &guess, params, &fk_options).unwrap();
        if fk.status != FkStatus::Converged {
            continue;
        }
        let guess = M::pose_moved(&target, &SVector::<f64, K>::repeat(0.002));
        let at_guess =
            M::forward_kinematics_task_space(&ik.q_a, &guess, params, &fk_options).unwrap();
        if at_guess.residual.is_infinite() {
            // The guess is out of a leg's reach (the target at its edge).
            unreached += 1;
            continue;
        }
        solved += 1;
        // Actuator rates that keep the loop closed (any, unless the
        // actuators are redundant): J_inv ẋ.
        let x_dot = SVector::<f64, K>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let q_a_dot = at_guess.inverse_jacobian * x_dot;
        let gaps = common::task_space_gap::<M, K, NC, NA, NP, R>(&fk, &guess, &q_a_dot, params)
            .expect("a task-space mechanism");
        for (w, g) in worst.iter_mut().zip(gaps) {
            *w = w.max(g);
        }
        // J̇_c against J_c at the pose solved h along q̇_a either way.
        if solved % 10 == 0 {
            let h = 1e-6;
            let at = |q_a: &SVector<f64, NA>| {
                let fk =
                    M::forward_kinematics_task_space(q_a, &target, params, &fk_options).unwrap();
                // (Redundant actuators h along a motion that keeps the loop
                // closed are off it by h²: the least-squares pose.)
                let redundant = NA > K && fk.status == FkStatus::Inconsistent;
                assert!(fk.status == FkStatus::Converged || redundant, "{fk:?}");
                fk
            };
            let here = at(&ik.q_a);
            let d = M::task_space_differential(&here, Some(&q_a_dot), &options).unwrap();
            let jacobian = |q_a: &SVector<f64, NA>| {
                M::task_space_differential(&at(q_a), None, &options)
                    .unwrap()
                    .jacobian
            };
            let step = q_a_dot * h;
            let fd: SMatrix<f64, K, NA> =
                (jacobian(&(ik.q_a + step)) - jacobian(&(ik.q_a - step))) / (2.0 * h);
            let gap = (d.jacobian_dot - fd).amax() / d.jacobian_dot.amax().max(1.0);
            worst[3] = worst[3].max(gap);
        }
    }
    assert!(
        unreached <= POSES / 100,
        "{}: {unreached} guesses out of reach",
        M::NAME
    );
    assert!(worst[0] <= 1e-12, "{}: pose {worst:?}", M::NAME);
    assert!(worst[1] <= 1e-12, "{}: J_c {worst:?}", M::NAME);
    assert!(worst[2] <= 1e-10, "{}: J̇_c {worst:?}", M::NAME);
    assert!(
        worst[3] <= 1e-6,
        "{}: J̇_c by differences {worst:?}",
        M::NAME
    );
    worst
}

#[test]
fn six_rus_agrees_with_the_passive_joint_method() {
    use six_rus::*;
    agree::<SixRus, _, _, _, _, _, 6>(91, pose, &seed(), &params());
}

#[test]
fn three_rpr_agrees_with_the_passive_joint_method() {
    use three_rpr::*;
    let (params, seed) = (general_params(), general_seed());
    let home = ThreeRpr::forward_kinematics(
        &ThreeRpr::active(&seed),
        &ThreeRpr::passive(&seed),
        &params,
        &FkOptions::default(),
    )
    .unwrap();
    assert_eq!(home.status, FkStatus::Converged);
    let centre = home.pose;
    let pose = |u: [f64; 3]| {
        let s = |i: usize, a: f64| a * (2.0 * u[i] - 1.0);
        PlanarPose::new(
            centre.x + s(0, 0.2),
            centre.y + s(1, 0.2),
            centre.phi + s(2, 0.2),
        )
    };
    agree::<ThreeRpr, _, _, _, _, _, 3>(92, pose, &home.q_c, &params);
}

#[test]
fn four_rrr_agrees_with_the_passive_joint_method_in_least_squares() {
    // Four actuators for three degrees of freedom: Gauss-Newton on the
    // pose, and J_c = J_inv⁺, which agrees with the passive-joint method's.
    use four_rrr::*;
    agree::<FourRrr, _, _, _, _, _, 3>(93, pose, &seed(), &params());
}

#[test]
fn four_rrr_actuators_that_disagree_are_inconsistent() {
    use four_rrr::*;
    let params = params();
    let target = pose([0.6, 0.4, 0.5]);
    let ik = FourRrr::inverse_kinematics(&target, &seed(), &params, &IkOptions::default()).unwrap();
    assert_eq!(ik.status, IkStatus::Converged);
    let mut q_a = ik.q_a;
    q_a[3] += 0.01;
    let fk = FourRrr::forward_kinematics_task_space(&q_a, &target, &params, &FkOptions::default())
        .unwrap();
    assert_eq!(fk.status, FkStatus::Inconsistent, "{fk:?}");
    assert!(fk.residual > 1e-4, "{fk:?}");
}

#[test]
fn mechanisms_with_a_leg_it_does_not_fit_say_so() {
    // The 3-PRS legs have five joints for six closure rows.
    use three_prs::*;
    const { assert!(!ThreePrs::TASK_SPACE) };
    let q_a = ThreePrs::active(&home(0.3));
    let err = ThreePrs::forward_kinematics_task_space(
        &q_a,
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
    assert!(err.to_string().contains("`ThreePrs` has a leg"), "{err}");
}

#[test]
fn a_crank_is_taken_with_its_elbow_in_the_declared_mode() {
    // An R-R-R arm reaches a point with its shoulder at two angles, the
    // elbow bent either way; the elbow is declared `branch(positive)`.
    // Whatever the seed, the actuator is the shoulder angle of that mode
    // (the one the closed-form inverse kinematics takes), not the nearer.
    use fixtures::three_rrr::{Rrr, RrrParams};
    let params = RrrParams {
        bx: 1.0,
        by: 0.0,
        px: 0.2,
        py: 0.0,
    };
    let inverse = Rrr::leg_inverse(&params).expect("a closed form");
    let free = Rrr::JOINTS.map(|j| kinematics::Joint { branch: None, ..j });
    let mut rng = Rng::new(94);
    let mut other = 0;
    for _ in 0..1_000 {
        let target = PlanarPose::new(
            rng.uniform(0.2, 1.4),
            rng.uniform(-0.6, 0.6),
            rng.uniform(-1.0, 1.0),
        );
        let (p, r) = kinematics::closed_form::planar_frame(&target);
        let Some(q) =
            kinematics::closed_form::inverse::<Rrr, f64, 3, 3>(&target, &SVector::zeros(), &params)
        else {
            continue;
        };
        let wrapped = kinematics::wrap_angle::<f64>;
        for k in 0..8 {
            let seed = -3.0 + 0.75 * k as f64;
            let moded = inverse
                .actuator(&p, &r, &Rrr::JOINTS, seed)
                .expect("in reach");
            assert!(
                wrapped(moded.value - q[0]).abs() < 1e-9,
                "{target:?} from {seed}: {} against {}",
                moded.value,
                q[0]
            );
            // Without the mode, the nearer of the two: sometimes the other.
            let nearer = inverse.actuator(&p, &r, &free, seed).expect("in reach");
            assert!(
                wrapped(nearer.value - seed).abs() <= wrapped(moded.value - seed).abs() + 1e-12
            );
            if wrapped(nearer.value - moded.value).abs() > 1e-6 {
                other += 1;
            }
        }
    }
    // The seeds do reach the other mode's angle first, often.
    assert!(other > 1_000, "{other}");
}
