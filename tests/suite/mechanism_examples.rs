//! The mechanisms of the examples (3-RRR, five-bar, Delta, Stewart-Gough,
//! and the Stewart-Gough platform read from its MJCF file),
//! each through the same checks: IK → FK round trip, `J_c` against finite
//! differences of the FK solve, `J̇_c` against finite differences of `J_c`,
//! finite singularity margins, the legs' closed forms against their
//! iteration, and the f32 closed loop and inverse kinematics against the f64
//! ones.

use crate::common;
use fixtures::delta;
use fixtures::five_bar;
use fixtures::robot_files;
use fixtures::stewart;
use fixtures::three_rrr;

use common::{Rng, TestPose};
use kinematics::DifferentialOptions;
use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, Kinematics};
use nalgebra::{SMatrix, SVector};

/// The worst relative errors seen, for the failure message.
#[derive(Debug, Default)]
struct Worst {
    round_trip: f64,
    closed_form: f64,
    jacobian: f64,
    jacobian_dot: f64,
    f32_position: f64,
    f32_actuators: f64,
    /// Forward kinematics on the pose against the passive-joint method:
    /// pose, `J_c`, `J̇_c`.
    task_space: [f64; 3],
}

fn check<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const U: usize,
    const TM: usize,
>(
    seed_rng: u64,
    poses: usize,
    pose: impl Fn([f64; U]) -> M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
    params32: &M::Params<f32>,
) -> Worst
where
    M: Kinematics<K, NC, NA, NP, R>,
    M::Pose<f64>: core::fmt::Debug + TestPose<TM>,
    M::Pose<f32>: TestPose<TM>,
{
    let fk_opts = FkOptions::default();
    let h = 1e-6;
    // Solve the nominal pose from the given seed; every other pose from it.
    let nominal =
        M::inverse_kinematics(&pose([0.5; U]), seed, params, &IkOptions::default()).unwrap();
    assert_eq!(
        nominal.status,
        IkStatus::Converged,
        "{}: nominal IK {:?}",
        M::NAME,
        nominal.legs
    );
    let mut rng = Rng::new(seed_rng);
    let mut worst = Worst::default();
    for _ in 0..poses {
        let target = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik =
            M::inverse_kinematics(&target, &nominal.q_c, params, &IkOptions::default()).unwrap();
        assert_eq!(
            ik.status,
            IkStatus::Converged,
            "{}: IK at {target:?}: {:?}",
            M::NAME,
            ik.legs
        );
        // The legs' closed forms and their iteration agree.
        if let Some(gap) =
            common::closed_form_gap::<M, K, NC, NA, NP, R>(&target, &nominal.q_c, params)
        {
            assert!(
                gap < 1e-8,
                "{}: closed form and iteration {gap:e} apart at {target:?}",
                M::NAME
            );
            worst.closed_form = worst.closed_form.max(gap);
        }
        let guess = M::passive(&ik.q_c) + SVector::<f64, NP>::repeat(0.02);
        let fk = M::forward_kinematics(&ik.q_a, &guess, params, &fk_opts).unwrap();
        assert_eq!(
            fk.status,
            FkStatus::Converged,
            "{}: FK at {target:?}: {fk:?}",
            M::NAME
        );
        worst.round_trip = worst
            .round_trip
            .max(M::pose_error(&target, &fk.pose).amax());

        let q_a_dot = SVector::<f64, NA>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let d = M::differential(
            &fk.q_c,
            Some(&q_a_dot),
            params,
            &DifferentialOptions::default(),
        )
        .unwrap();
        let solve = |q_a: &SVector<f64, NA>| {
            let fk = M::forward_kinematics(q_a, &M::passive(&fk.q_c), params, &fk_opts).unwrap();
            assert_eq!(fk.status, FkStatus::Converged);
            fk
        };
        let mut fd = SMatrix::<f64, K, NA>::zeros();
        for i in 0..NA {
            let mut e = SVector::<f64, NA>::zeros();
            e[i] = h;
            let (plus, minus) = (solve(&(ik.q_a + e)), solve(&(ik.q_a - e)));
            fd.set_column(i, &(M::pose_error(&plus.pose, &minus.pose) / (2.0 * h)));
        }
        let scale = d.jacobian.amax().max(1.0);
        worst.jacobian = worst.jacobian.max((d.jacobian - fd).amax() / scale);

        let jacobian_at = |q_a: &SVector<f64, NA>| {
            M::differential(
                &solve(q_a).q_c,
                None,
                params,
                &DifferentialOptions::default(),
            )
            .unwrap()
            .jacobian
        };
        let step = q_a_dot * h;
        let fd_dot = (jacobian_at(&(ik.q_a + step)) - jacobian_at(&(ik.q_a - step))) / (2.0 * h);
        worst.jacobian_dot = worst
            .jacobian_dot
            .max((d.jacobian_dot - fd_dot).amax() / d.jacobian_dot.amax().max(1.0));

        // The same closed loop in f32 lands on the same pose.
        // Forward kinematics on the pose, from a guess 0.02 away on every
        // closure row, against the answer on the joints.
        let guess = M::pose_moved(&target, &SVector::<f64, K>::repeat(0.02));
        if let Some(gaps) =
            common::task_space_gap::<M, K, NC, NA, NP, R>(&fk, &guess, &q_a_dot, params)
        {
            for (w, g) in worst.task_space.iter_mut().zip(gaps) {
                *w = w.max(g);
            }
        }

        let fk32 = M::forward_kinematics(
            &ik.q_a.cast::<f32>(),
            &M::passive(&fk.q_c).cast::<f32>(),
            params32,
            &FkOptions::default(),
        )
        .unwrap();
        assert_eq!(fk32.status, FkStatus::Converged, "{}: f32 FK", M::NAME);
        let (p64, p32) = (fk.pose.position(), fk32.pose.position());
        worst.f32_position = worst
            .f32_position
            .max((p32 - p64).amax() / p64.amax().max(1.0));

        // Inverse kinematics in f32 (the legs' closed forms in single
        // precision) returns the same actuators.
        let ik32 = M::inverse_kinematics(
            &fk32.pose,
            &nominal.q_c.cast::<f32>(),
            params32,
            &IkOptions::default(),
        )
        .unwrap();
        assert_eq!(
            ik32.status,
            IkStatus::Converged,
            "{}: f32 IK at {target:?}",
            M::NAME
        );
        worst.f32_actuators = worst
            .f32_actuators
            .max((ik32.q_a.cast::<f64>() - ik.q_a).amax() / ik.q_a.amax().max(1.0));

        let s = M::singularities(&fk.q_c, params);
        assert!(s.type_two.sigma_min.is_finite() && s.type_two.sigma_min > 0.0);
        assert!(s.type_one.conditioning.sigma_min.is_finite());
    }
    assert!(worst.round_trip <= 1e-10, "{}: {worst:?}", M::NAME);
    assert!(worst.jacobian <= 1e-6, "{}: {worst:?}", M::NAME);
    assert!(worst.jacobian_dot <= 1e-5, "{}: {worst:?}", M::NAME);
    assert!(worst.f32_position <= 1e-5, "{}: {worst:?}", M::NAME);
    // Measured: 1.0e-6 at most (the Delta), relative.
    assert!(worst.f32_actuators <= 1e-5, "{}: {worst:?}", M::NAME);
    assert!(worst.task_space[0] <= 1e-12, "{}: {worst:?}", M::NAME);
    assert!(worst.task_space[1] <= 1e-12, "{}: {worst:?}", M::NAME);
    assert!(worst.task_space[2] <= 1e-10, "{}: {worst:?}", M::NAME);
    worst
}

#[test]
fn three_rrr_passes_every_check_of_the_examples() {
    use three_rrr::*;
    let p = params();
    let leg = |l: RrrParams<f64>| RrrParams {
        bx: l.bx as f32,
        by: l.by as f32,
        px: l.px as f32,
        py: l.py as f32,
    };
    let p32 = ThreeRrrParams(leg(p.0), leg(p.1), leg(p.2));
    check::<ThreeRrr, _, _, _, _, _, _, _>(61, 10_000, pose, &seed(), &p, &p32);
}

#[test]
fn five_bar_passes_every_check_of_the_examples() {
    use five_bar::*;
    let p = params();
    let arm = |a: ArmParams<f64>| ArmParams {
        shoulder: a.shoulder as f32,
        upper: a.upper as f32,
        fore: a.fore as f32,
    };
    let p32 = FiveBarParams(arm(p.0), arm(p.1));
    check::<FiveBar, _, _, _, _, _, _, _>(62, 10_000, pose, &seed(), &p, &p32);
}

#[test]
fn delta_passes_every_check_of_the_examples() {
    use delta::*;
    let p = params();
    let leg = |l: DeltaLegParams<f64>| DeltaLegParams {
        azimuth: l.azimuth as f32,
    };
    let p32 = DeltaParams(leg(p.0), leg(p.1), leg(p.2));
    check::<Delta, _, _, _, _, _, _, _>(63, 10_000, pose, &seed(), &p, &p32);
}

#[test]
fn stewart_passes_every_check_of_the_examples() {
    use stewart::*;
    let p = params();
    let leg = |l: UpsParams<f64>| UpsParams {
        bx: l.bx as f32,
        by: l.by as f32,
        px: l.px as f32,
        py: l.py as f32,
    };
    let p32 = StewartParams(leg(p.0), leg(p.1), leg(p.2), leg(p.3), leg(p.4), leg(p.5));
    check::<Stewart, _, _, _, _, _, _, _>(64, 10_000, pose, &seed(), &p, &p32);
}

#[test]
fn stewart_from_its_mjcf_file_passes_every_check_of_the_examples() {
    use robot_files::StewartFromFile;
    let home = StewartFromFile::home();
    check::<StewartFromFile, _, _, _, _, _, _, _>(
        65,
        10_000,
        stewart::pose,
        &home,
        &Default::default(),
        &Default::default(),
    );
}
