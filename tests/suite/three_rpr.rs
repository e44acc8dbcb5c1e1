//! The closed-loop runtime on the 3-RPR robots of docs/math.md ("The paper's
//! example"): the paper's (singular) architecture and a well-conditioned
//! general one.

use crate::common;

use common::Rng;
use core::f64::consts::{FRAC_PI_3, PI};
use kinematics::DifferentialOptions;
use kinematics::{
    FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, KinematicsError, Mechanism, PlanarPose,
};
use nalgebra::{SMatrix, SVector, Vector3};

use fixtures::three_rpr as legs;

use legs::*;

type V3 = Vector3<f64>;

fn paper_params() -> PaperThreeRprParams<f64> {
    let leg = |bx, by| PaperRprParams {
        bx,
        by,
        x1: 0.5,
        x2: 0.5,
        x3: 1.0,
    };
    PaperThreeRprParams(leg(0.0, 0.0), leg(2.0, 0.0), leg(2.0, 2.0 * 3f64.sqrt()))
}

fn ik(pose: &PlanarPose<f64>) -> SVector<f64, 9> {
    let ik = ThreeRpr::inverse_kinematics(
        pose,
        &general_seed(),
        &general_params(),
        &IkOptions::default(),
    )
    .unwrap();
    assert_eq!(ik.status, IkStatus::Converged, "{ik:?}");
    ik.q_c
}

/// Poses with `cond(B_p)` above this count as near-singular and are not drawn.
const MAX_CONDITION: f64 = 100.0;

/// A random non-singular pose around `(1.5, 1.2, 0.3)` (`cond(B_p) ≤
/// MAX_CONDITION`, drawn by rejection) and its joints from IK.
fn random_pose(rng: &mut Rng) -> (PlanarPose<f64>, SVector<f64, 9>) {
    loop {
        let pose = PlanarPose::new(
            rng.uniform(1.2, 1.8),
            rng.uniform(0.9, 1.5),
            rng.uniform(0.0, 0.6),
        );
        let q_c = ik(&pose);
        if ThreeRpr::singularities(&q_c, &general_params())
            .type_two
            .condition_number()
            <= MAX_CONDITION
        {
            return (pose, q_c);
        }
    }
}

/// The same pose, orientation compared modulo 2π.
fn same_pose(a: &PlanarPose<f64>, b: &PlanarPose<f64>, tol: f64) -> bool {
    (a.x - b.x).abs() <= tol
        && (a.y - b.y).abs() <= tol
        && kinematics::wrap_angle(a.phi - b.phi).abs() <= tol
}

fn fk_from(q_a: &V3, q_p: &SVector<f64, 6>) -> ThreeRprForwardKinematics<f64> {
    ThreeRpr::forward_kinematics(q_a, q_p, &general_params(), &FkOptions::default()).unwrap()
}

/// `J_c` at the closed configuration for `q_a`, solved from `q_p`.
fn jacobian_at(q_a: &V3, q_p: &SVector<f64, 6>) -> SMatrix<f64, 3, 3> {
    let fk = fk_from(q_a, q_p);
    assert_eq!(fk.status, FkStatus::Converged);
    ThreeRpr::differential(
        &fk.q_c,
        None,
        &general_params(),
        &DifferentialOptions::default(),
    )
    .unwrap()
    .jacobian
}

fn rel(a: f64, scale: f64) -> f64 {
    a / scale.max(1.0)
}

#[test]
fn paper_architecture_closes_at_table_1_and_reports_the_singularity() {
    let q_p = SVector::<f64, 6>::from_column_slice(&[
        FRAC_PI_3,
        0.0,
        2.0 * PI / 3.0,
        -PI / 3.0,
        4.0 * PI / 3.0,
        -PI,
    ]);
    let q_a = V3::new(1.0, 1.0, 1.0);
    let fk = PaperThreeRpr::forward_kinematics(&q_a, &q_p, &paper_params(), &FkOptions::default())
        .unwrap();
    assert!((fk.pose.x - 1.5).abs() < 1e-12, "{fk:?}");
    assert!((fk.pose.y - 1.5 * 3f64.sqrt()).abs() < 1e-12);
    assert!((fk.pose.phi - FRAC_PI_3).abs() < 1e-12);
    assert_eq!(
        fk.status,
        FkStatus::Singular,
        "B_p has rank 5 on this architecture: {fk:?}"
    );
    assert!(
        fk.sigma_min.is_some_and(|s| s < 1e-12),
        "σ_min = {:?}",
        fk.sigma_min
    );
    let report = PaperThreeRpr::singularities(&fk.q_c, &paper_params());
    assert!(report.type_two.sigma_min < 1e-12);
    assert!(matches!(
        PaperThreeRpr::differential(
            &fk.q_c,
            None,
            &paper_params(),
            &DifferentialOptions::default()
        ),
        Err(KinematicsError::Singular { .. })
    ));
}

#[test]
fn general_ik_fk_round_trip_and_jacobians() {
    let params = general_params();
    let target = PlanarPose::new(1.5, 1.2, 0.3);
    let q_c = ik(&target);
    let fk = ThreeRpr::forward_kinematics(
        &ThreeRpr::active(&q_c),
        &(ThreeRpr::passive(&q_c) + SVector::repeat(0.05)),
        &params,
        &FkOptions::default(),
    )
    .unwrap();
    assert_eq!(fk.status, FkStatus::Converged, "{fk:?}");
    assert!(
        (fk.pose.to_vector() - target.to_vector()).amax() < 1e-10,
        "{fk:?}"
    );
    let report = ThreeRpr::singularities(&fk.q_c, &params);
    let cond = report.type_two.condition_number();
    assert!((5.0..100.0).contains(&cond), "cond(B_p) = {cond}");

    // J_c against central differences of the FK solve.
    let d =
        ThreeRpr::differential(&fk.q_c, None, &params, &DifferentialOptions::default()).unwrap();
    let h = 1e-6;
    let q_a = ThreeRpr::active(&fk.q_c);
    let mut fd = SMatrix::<f64, 3, 3>::zeros();
    for i in 0..3 {
        let mut e = V3::zeros();
        e[i] = h;
        let solve = |qa: &V3| {
            ThreeRpr::forward_kinematics(
                qa,
                &ThreeRpr::passive(&fk.q_c),
                &params,
                &FkOptions::default(),
            )
            .unwrap()
        };
        let (p, m) = (solve(&(q_a + e)), solve(&(q_a - e)));
        fd.set_column(i, &((p.pose.to_vector() - m.pose.to_vector()) / (2.0 * h)));
    }
    assert!(
        (d.jacobian - fd).amax() < 1e-6 * d.jacobian.amax().max(1.0),
        "{}{}",
        d.jacobian,
        fd
    );
}

#[test]
fn jacobians_against_finite_differences_on_10000_poses() {
    let params = general_params();
    let mut rng = Rng::new(31);
    let h = 1e-6;
    let (mut worst_j, mut worst_jd, mut worst_legs) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..10_000 {
        let (_, q_c) = random_pose(&mut rng);
        let (q_a, q_p) = (ThreeRpr::active(&q_c), ThreeRpr::passive(&q_c));
        let q_a_dot = V3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        let d = ThreeRpr::differential(
            &q_c,
            Some(&q_a_dot),
            &params,
            &DifferentialOptions::default(),
        )
        .unwrap();

        let mut fd = SMatrix::<f64, 3, 3>::zeros();
        for i in 0..3 {
            let mut e = V3::zeros();
            e[i] = h;
            let (p, m) = (fk_from(&(q_a + e), &q_p), fk_from(&(q_a - e), &q_p));
            fd.set_column(i, &((p.pose.to_vector() - m.pose.to_vector()) / (2.0 * h)));
        }
        worst_j = worst_j.max(rel((d.jacobian - fd).amax(), d.jacobian.amax()));

        let step = q_a_dot * h;
        let fd_dot =
            (jacobian_at(&(q_a + step), &q_p) - jacobian_at(&(q_a - step), &q_p)) / (2.0 * h);
        worst_jd = worst_jd.max(rel((d.jacobian_dot - fd_dot).amax(), d.jacobian_dot.amax()));

        // Every leg gives the same J_c: J_j S_j Q, with column i of Q the
        // joint rates for q̇_a = e_i.
        for i in 0..3 {
            let mut e = V3::zeros();
            e[i] = 1.0;
            let q_c_dot = ThreeRpr::compose(&e, &(d.dqp_dqa * e));
            for (leg, p) in [params.0, params.1, params.2].iter().enumerate() {
                let at = 3 * leg;
                let q = q_c.fixed_rows::<3>(at).into_owned();
                let v = Rpr::jacobian(&q, p) * q_c_dot.fixed_rows::<3>(at);
                worst_legs = worst_legs.max((v - d.jacobian.column(i)).amax());
            }
        }
    }
    assert!(worst_j <= 1e-6, "J_c vs finite differences: {worst_j:e}");
    assert!(worst_jd <= 1e-5, "J̇_c vs finite differences: {worst_jd:e}");
    assert!(
        worst_legs <= 1e-10,
        "legs disagree on J_c by {worst_legs:e}"
    );
}

#[test]
fn ik_fk_round_trip_on_1000_poses() {
    let mut rng = Rng::new(32);
    for _ in 0..1000 {
        let (target, q_c) = random_pose(&mut rng);
        let fk = fk_from(&ThreeRpr::active(&q_c), &ThreeRpr::passive(&q_c));
        assert_eq!(fk.status, FkStatus::Converged);
        assert!(same_pose(&fk.pose, &target, 1e-10), "{target:?} -> {fk:?}");
    }
}

#[test]
fn warm_started_fk_along_a_trajectory_takes_at_most_3_iterations() {
    let params = general_params();
    let steps = 2000;
    let pose_at = |t: f64| {
        let a = 2.0 * PI * t;
        PlanarPose::new(
            1.5 + 0.25 * a.cos(),
            1.2 + 0.2 * (2.0 * a).sin(),
            0.3 + 0.2 * a.sin(),
        )
    };
    let mut q_c = ik(&pose_at(0.0));
    let mut d =
        ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default()).unwrap();
    let mut worst = 0;
    for k in 1..=steps {
        let target = pose_at(k as f64 / steps as f64);
        let ik =
            ThreeRpr::inverse_kinematics(&target, &q_c, &params, &IkOptions::default()).unwrap();
        let fk = ThreeRpr::forward_kinematics_warm(
            &ik.q_a,
            &q_c,
            &d.dqp_dqa,
            &params,
            &FkOptions::default(),
        )
        .unwrap();
        assert_eq!(fk.status, FkStatus::Converged, "step {k}: {fk:?}");
        assert!((fk.pose.to_vector() - target.to_vector()).amax() < 1e-10);
        worst = worst.max(fk.iterations);
        q_c = fk.q_c;
        d = ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default()).unwrap();
    }
    assert!(worst <= 3, "a warm-started step took {worst} iterations");
}

#[test]
fn fk_from_perturbed_seeds_on_10000_poses_and_the_cold_start_rate() {
    let mut rng = Rng::new(33);
    let n = 10_000;
    let (mut warm_ok, mut cold_ok, mut zero_ok) = (0, 0, 0);
    let cold_seed = ThreeRpr::passive(&ik(&PlanarPose::new(1.5, 1.2, 0.3)));
    for _ in 0..n {
        let (target, q_c) = random_pose(&mut rng);
        let q_a = ThreeRpr::active(&q_c);
        let seed =
            ThreeRpr::passive(&q_c) + SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-0.05, 0.05));
        let same = |fk: &ThreeRprForwardKinematics<f64>| {
            fk.status == FkStatus::Converged && same_pose(&fk.pose, &target, 1e-9)
        };
        if same(&fk_from(&q_a, &seed)) {
            warm_ok += 1;
        }
        if same(&fk_from(&q_a, &cold_seed)) {
            cold_ok += 1;
        }
        if same(&fk_from(&q_a, &SVector::zeros())) {
            zero_ok += 1;
        }
    }
    let warm_rate = warm_ok as f64 / n as f64;
    let cold_rate = cold_ok as f64 / n as f64;
    let zero_rate = zero_ok as f64 / n as f64;
    println!(
        "FK success on {n} poses with cond(B_p) ≤ {MAX_CONDITION}: seeds perturbed by 0.05: {warm_rate:.4}; \
         cold start from the nominal pose's joints: {cold_rate:.4}; from all passive joints at zero: {zero_rate:.4}"
    );
    assert!(
        warm_rate >= 0.999,
        "perturbed-seed success rate {warm_rate}"
    );
    // The cold start lands on the same assembly mode for most of this
    // region; the rate is reported, and only guarded against collapse.
    assert!(cold_rate >= 0.5, "cold-start success rate {cold_rate}");
}

#[test]
fn every_failure_outcome() {
    let params = general_params();
    let q_c = ik(&PlanarPose::new(1.5, 1.2, 0.3));
    let (q_a, q_p) = (ThreeRpr::active(&q_c), ThreeRpr::passive(&q_c));
    let opts = FkOptions::default();

    // Non-finite inputs are refused, naming the input and the entry.
    let mut bad = q_a;
    bad[1] = f64::NAN;
    let err = ThreeRpr::forward_kinematics(&bad, &q_p, &params, &opts).unwrap_err();
    assert_eq!(
        err,
        KinematicsError::NonFinite {
            input: kinematics::Input::ActiveJoints,
            index: 1
        }
    );
    let mut bad_p = q_p;
    bad_p[4] = f64::INFINITY;
    assert_eq!(
        ThreeRpr::forward_kinematics(&q_a, &bad_p, &params, &opts).unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::PassiveJoints,
            index: 4
        }
    );
    let mut bad_params = params;
    bad_params.2.px = f64::NAN;
    assert_eq!(
        ThreeRpr::forward_kinematics(&q_a, &q_p, &bad_params, &opts).unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::Parameter { leg: 2, name: "px" },
            index: 0
        }
    );
    let nan_pose = PlanarPose::new(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        ThreeRpr::inverse_kinematics(&nan_pose, &q_c, &params, &IkOptions::default()),
        Err(KinematicsError::NonFinite {
            input: kinematics::Input::TargetPose,
            ..
        })
    ));

    // Did not converge: one iteration from a far seed.
    let short = FkOptions {
        max_iterations: 1,
        ..opts
    };
    let fk =
        ThreeRpr::forward_kinematics(&q_a, &(q_p + SVector::repeat(0.3)), &params, &short).unwrap();
    assert_eq!(fk.status, FkStatus::DidNotConverge);
    assert_eq!(fk.iterations, 1);
    assert!(fk.residual > 1e-6);
    let ik_short = IkOptions {
        max_iterations: 0,
        ..IkOptions::default()
    };
    let ik =
        ThreeRpr::inverse_kinematics(&PlanarPose::new(1.6, 1.1, 0.2), &q_c, &params, &ik_short)
            .unwrap();
    // The R-P-R legs are solved in closed form: no iteration is needed.
    assert_eq!(ik.status, IkStatus::Converged);
    assert_eq!(ik.legs.iterations, 0);

    // Type I: the target puts leg 0's attachment point on its base, ρ = 0,
    // reported when the report is asked for.
    let report = IkOptions {
        singularity_report: true,
        ..IkOptions::default()
    };
    let at_base = PlanarPose::new(0.0, 0.0, 0.3);
    let ik = ThreeRpr::inverse_kinematics(&at_base, &q_c, &params, &report).unwrap();
    assert_eq!(ik.status, IkStatus::Singular { leg: 0 }, "{ik:?}");
    assert!(ik.legs.worst.expect("asked for").conditioning.sigma_min < 1e-6);
    let ik = ThreeRpr::inverse_kinematics(&at_base, &q_c, &params, &IkOptions::default()).unwrap();
    assert_eq!(ik.status, IkStatus::Converged);
    assert_eq!(ik.legs.worst, None);
}

#[test]
fn selections_are_index_maps() {
    let s_a = ThreeRpr::selection_active::<f64>();
    let s_p = ThreeRpr::selection_passive::<f64>();
    assert_eq!(ThreeRpr::ACTIVE, [1, 4, 7]);
    assert_eq!(ThreeRpr::PASSIVE, [0, 2, 3, 5, 6, 8]);
    assert_eq!(ThreeRpr::LEG_OFFSETS, &[0, 3, 6]);
    let q_c = SVector::<f64, 9>::from_fn(|i, _| i as f64);
    assert_eq!(s_a * q_c, ThreeRpr::active(&q_c));
    assert_eq!(s_p * q_c, ThreeRpr::passive(&q_c));
    assert_eq!(
        s_a.transpose() * ThreeRpr::active(&q_c) + s_p.transpose() * ThreeRpr::passive(&q_c),
        q_c
    );
    assert_eq!(ThreeRpr::N_JOINTS, 9);
    assert_eq!(ThreeRpr::CLOSURE_EQUATIONS, 6);
    assert_eq!((ThreeRpr::CLOSURE_ROWS, ThreeRpr::TASK_ROWS), (3, 3));
}

#[test]
fn damped_fk_reaches_the_same_pose() {
    let params = general_params();
    let q_c = ik(&PlanarPose::new(1.5, 1.2, 0.3));
    let seed = ThreeRpr::passive(&q_c) + SVector::repeat(0.1);
    let damped = FkOptions {
        damping: 1e-2,
        max_iterations: 200,
        ..FkOptions::default()
    };
    let fk =
        ThreeRpr::forward_kinematics(&ThreeRpr::active(&q_c), &seed, &params, &damped).unwrap();
    assert_eq!(fk.status, FkStatus::Converged, "{fk:?}");
    assert!(same_pose(&fk.pose, &PlanarPose::new(1.5, 1.2, 0.3), 1e-10));
    let plain = fk_from(&ThreeRpr::active(&q_c), &seed);
    assert!(
        fk.iterations > plain.iterations,
        "damping slows the steps: {} vs {}",
        fk.iterations,
        plain.iterations
    );
}

#[test]
fn jacobian_partials_against_finite_differences() {
    let params = general_params();
    let mut rng = Rng::new(34);
    let h = 1e-6;
    for _ in 0..200 {
        let (_, q_c) = random_pose(&mut rng);
        let (q_a, q_p) = (ThreeRpr::active(&q_c), ThreeRpr::passive(&q_c));
        for i in 0..3 {
            let dj = ThreeRpr::jacobian_partial(&q_c, i, &params, &DifferentialOptions::default())
                .unwrap();
            let mut e = V3::zeros();
            e[i] = h;
            let fd = (jacobian_at(&(q_a + e), &q_p) - jacobian_at(&(q_a - e), &q_p)) / (2.0 * h);
            assert!(
                rel((dj - fd).amax(), dj.amax()) <= 1e-5,
                "∂J_c/∂q_a{i}:{dj}{fd}"
            );
        }
    }
    // An index past the actuators is an error with the numbers, not a zero.
    let (_, q_c) = random_pose(&mut rng);
    let e = ThreeRpr::jacobian_partial(&q_c, 3, &params, &DifferentialOptions::default());
    assert_eq!(
        e,
        Err(KinematicsError::NoSuchJoint {
            index: 3,
            active_joints: 3
        })
    );
    let err = e.map(|_| ()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "no active joint 3: the mechanism has 3 (0 to 2)"
    );
    // A standard error, for `?` into `Box<dyn Error>` and error crates.
    let boxed: Box<dyn std::error::Error> = Box::new(err);
    assert!(boxed.source().is_none());
}

#[test]
fn differential_refuses_non_finite_input() {
    let params = general_params();
    let mut q_c = ik(&PlanarPose::new(1.5, 1.2, 0.3));
    let rates = V3::new(0.0, f64::NAN, 0.0);
    assert_eq!(
        ThreeRpr::differential(&q_c, Some(&rates), &params, &DifferentialOptions::default())
            .unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::ActiveRates,
            index: 1
        }
    );
    q_c[7] = f64::NEG_INFINITY;
    assert_eq!(
        ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default()).unwrap_err(),
        KinematicsError::NonFinite {
            input: kinematics::Input::AllJoints,
            index: 7
        }
    );
}

#[test]
fn f32_closed_loop_agrees_with_f64() {
    let p64 = general_params();
    let leg = |p: &RprParams<f64>| RprParams {
        bx: p.bx as f32,
        by: p.by as f32,
        px: p.px as f32,
        py: p.py as f32,
    };
    let p32 = ThreeRprParams(leg(&p64.0), leg(&p64.1), leg(&p64.2));
    let mut rng = Rng::new(35);
    for _ in 0..10_000 {
        let (target, q_c) = random_pose(&mut rng);
        let q_a: Vector3<f32> = ThreeRpr::active(&q_c).cast();
        let q_p: SVector<f32, 6> = (ThreeRpr::passive(&q_c) + SVector::repeat(0.02)).cast();
        let fk = ThreeRpr::forward_kinematics(&q_a, &q_p, &p32, &FkOptions::default()).unwrap();
        assert_eq!(fk.status, FkStatus::Converged, "{fk:?}");
        let pose = PlanarPose::new(fk.pose.x as f64, fk.pose.y as f64, fk.pose.phi as f64);
        assert!(same_pose(&pose, &target, 1e-4), "{pose:?} vs {target:?}");
        let d32 = ThreeRpr::differential(
            &fk.q_c,
            None,
            &p32,
            &DifferentialOptions {
                singular_threshold: 1e-3,
            },
        )
        .unwrap();
        let d64 =
            ThreeRpr::differential(&q_c, None, &p64, &DifferentialOptions::default()).unwrap();
        let diff = (d32.jacobian.cast::<f64>() - d64.jacobian).amax();
        assert!(diff < 1e-3 * d64.jacobian.amax(), "f32 J_c off by {diff}");
    }
}
