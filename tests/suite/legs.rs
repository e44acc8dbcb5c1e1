//! The generated legs against an independent numeric chain evaluator and
//! against finite differences of themselves, in f64 and f32.

use crate::common;

use common::{Elem, Rng, TestPose, chain_pose, scale};
use core::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI};
use kinematics::{JointKind, JointTrig, Leg, PoseOf, TaskSpace, closed_form};
use nalgebra::{SMatrix, SVector};

// The paper's R-P-R leg, as the `three_rpr` example declares it.
use fixtures::three_rpr as paper;

use paper::{PaperRpr, PaperRprParams};

// The general U-P-S leg and the UR5 arm, declared once for the tests, the
// benchmarks and the generator's snapshots.
use fixtures::reference_legs::{Ups, UpsParams, Ur5};

kinematics::leg! {
    /// A planar leg that uses every planar construct: a negative axis, an
    /// oblique prismatic axis, constant and parameter rotations.
    planar leg PlanarMix {
        param a, alpha;
        rotate(z, pi / 6);
        revolute q1 about -z, active;
        translate(a, 0.25);
        prismatic d along (1, 1, 0);
        rotate(z, alpha);
        revolute q2 about z;
        translate(0.5 * a - 0.1, -a);
    }
}

kinematics::leg! {
    /// Oblique axes and a parameter rotation in space.
    spatial leg SpatialMix {
        param l, beta;
        revolute a about (0, 0.6, 0.8);
        translate(l, 0.1, 0);
        rotate(y, beta);
        prismatic e along (1, -2, 2);
        rotate((1, 1, 1), 0.4);
        revolute b about -x;
        translate(0, 0, l * l);
    }
}

/// Seeded configurations per leg and check (f64 and f32 alike).
const CONFIGS: usize = 10_000;

/// The paper's geometry for leg 1 (Table 1), base at the origin.
fn paper_params() -> PaperRprParams<f64> {
    PaperRprParams {
        bx: 0.0,
        by: 0.0,
        x1: 0.5,
        x2: 0.5,
        x3: 1.0,
    }
}

fn paper_chain(p: &PaperRprParams<f64>) -> Vec<Elem> {
    use Elem::*;
    vec![
        Translate([p.bx, p.by, 0.0]),
        Revolute([0.0, 0.0, 1.0]),
        Translate([p.x1, 0.0, 0.0]),
        Prismatic([1.0, 0.0, 0.0]),
        Translate([p.x2, 0.0, 0.0]),
        Revolute([0.0, 0.0, 1.0]),
        Translate([p.x3, 0.0, 0.0]),
    ]
}

fn planar_mix_chain(a: f64, alpha: f64) -> Vec<Elem> {
    use Elem::*;
    vec![
        Rotate([0.0, 0.0, 1.0], PI / 6.0),
        Revolute([0.0, 0.0, -1.0]),
        Translate([a, 0.25, 0.0]),
        Prismatic([1.0, 1.0, 0.0]),
        Rotate([0.0, 0.0, 1.0], alpha),
        Revolute([0.0, 0.0, 1.0]),
        Translate([0.5 * a - 0.1, -a, 0.0]),
    ]
}

fn ups_params() -> UpsParams<f64> {
    UpsParams {
        bx: 0.8,
        by: -0.3,
        bz: 0.05,
        px: 0.25,
        py: 0.1,
        pz: -0.02,
    }
}

fn ups_chain(p: &UpsParams<f64>) -> Vec<Elem> {
    use Elem::*;
    let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    vec![
        Translate([p.bx, p.by, p.bz]),
        Revolute(x),
        Revolute(y),
        Prismatic(z),
        Revolute(x),
        Revolute(y),
        Revolute(z),
        Translate([-p.px, -p.py, -p.pz]),
    ]
}

fn ur5_chain() -> Vec<Elem> {
    use Elem::*;
    let (x, z) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    vec![
        Revolute(z),
        Translate([0.0, 0.0, 0.089159]),
        Rotate(x, FRAC_PI_2),
        Revolute(z),
        Translate([-0.425, 0.0, 0.0]),
        Revolute(z),
        Translate([-0.39225, 0.0, 0.0]),
        Revolute(z),
        Translate([0.0, 0.0, 0.10915]),
        Rotate(x, FRAC_PI_2),
        Revolute(z),
        Translate([0.0, 0.0, 0.09465]),
        Rotate(x, -FRAC_PI_2),
        Revolute(z),
        Translate([0.0, 0.0, 0.0823]),
    ]
}

fn spatial_mix_chain(l: f64, beta: f64) -> Vec<Elem> {
    use Elem::*;
    vec![
        Revolute([0.0, 0.6, 0.8]),
        Translate([l, 0.1, 0.0]),
        Rotate([0.0, 1.0, 0.0], beta),
        Prismatic([1.0, -2.0, 2.0]),
        Rotate([1.0, 1.0, 1.0], 0.4),
        Revolute([-1.0, 0.0, 0.0]),
        Translate([0.0, 0.0, l * l]),
    ]
}

/// A random configuration: angles in (−π, π), prismatic travel in (0.2, 2).
fn random_q<L: Leg<M, N>, const M: usize, const N: usize>(rng: &mut Rng) -> SVector<f64, N> {
    SVector::from_fn(|i, _| match L::JOINTS[i].kind {
        JointKind::Revolute => rng.uniform(-PI, PI),
        JointKind::Prismatic => rng.uniform(0.2, 2.0),
    })
}

fn max_abs<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    m.iter().fold(0.0, |a, b| a.max(b.abs()))
}

/// Every check of one leg over `CONFIGS` seeded configurations.
fn check_leg<L, const M: usize, const N: usize>(seed: u64, params: &L::Params<f64>, chain: &[Elem])
where
    L: Leg<M, N>,
    <L::Space as TaskSpace<M>>::Pose<f64>: TestPose<M>,
{
    let mut rng = Rng::new(seed);
    let h = 1e-6;
    for _ in 0..CONFIGS {
        let q = random_q::<L, M, N>(&mut rng);
        let q_dot = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let pose: PoseOf<L, f64, M, N> = L::pose(&q, params);

        // Pose against the numeric chain.
        let (p_gen, r_gen) = pose.iso();
        let (p_ref, r_ref) = chain_pose(chain, q.as_slice());
        let tol = 1e-12 * scale(p_ref.amax());
        assert!(
            (p_gen - p_ref).amax() <= tol,
            "position {p_gen} vs chain {p_ref} at q = {q}"
        );
        let dr = (r_gen.matrix() - r_ref.matrix()).amax();
        assert!(
            dr <= 1e-12,
            "rotation differs from the chain by {dr} at q = {q}"
        );

        // J against central differences of F.
        let jac = L::jacobian(&q, params);
        let mut fd = SMatrix::<f64, M, N>::zeros();
        for k in 0..N {
            let mut e = SVector::<f64, N>::zeros();
            e[k] = h;
            let (plus, minus) = (L::pose(&(q + e), params), L::pose(&(q - e), params));
            fd.set_column(k, &(plus.minus(&minus) / (2.0 * h)));
        }
        let tol_j = 1e-6 * scale(max_abs(&jac));
        assert!(
            max_abs(&(jac - fd)) <= tol_j,
            "J differs from finite differences at q = {q}:\n{jac}{fd}"
        );

        // ∂J/∂q_k against central differences of J.
        let partials = L::jacobian_partials(&q, params);
        for (k, dj) in partials.iter().enumerate() {
            let mut e = SVector::<f64, N>::zeros();
            e[k] = h;
            let fd = (L::jacobian(&(q + e), params) - L::jacobian(&(q - e), params)) / (2.0 * h);
            let tol = 1e-6 * scale(max_abs(dj).max(max_abs(&jac)));
            assert!(
                max_abs(&(dj - fd)) <= tol,
                "∂J/∂q_{k} differs from finite differences at q = {q}"
            );
        }

        // The position Hessian is symmetric: ∂J_pos[:, j]/∂q_k = ∂J_pos[:, k]/∂q_j.
        let pos_rows = if M == 3 { 2 } else { 3 };
        let hess_scale = partials.iter().map(max_abs).fold(1.0, f64::max);
        for j in 0..N {
            for k in 0..N {
                for row in 0..pos_rows {
                    let d = (partials[k][(row, j)] - partials[j][(row, k)]).abs();
                    assert!(
                        d <= 1e-12 * hess_scale,
                        "Hessian not symmetric ({row}, {j}, {k}): {d}"
                    );
                }
            }
        }

        // J̇ is the contraction of the partials with q̇, and the fused call
        // returns exactly what the separate calls do.
        let jac_dot = L::jacobian_dot(&q, &q_dot, params);
        let contracted = partials
            .iter()
            .zip(q_dot.iter())
            .fold(SMatrix::<f64, M, N>::zeros(), |acc, (dj, &v)| acc + dj * v);
        assert!(
            max_abs(&(jac_dot - contracted)) <= 1e-12 * scale(max_abs(&contracted)),
            "J̇ ≠ Σ ∂J/∂q_k q̇_k"
        );
        let fused = L::kinematics(&q, &q_dot, params);
        assert_eq!(fused.jacobian, jac);
        assert_eq!(fused.jacobian_dot, jac_dot);
        assert_eq!(fused.pose.iso(), pose.iso());

        // With the sines and cosines of the leg's angles given: the same
        // numbers, to the last bit; and the angles are the ones the leg
        // takes (a planar leg's absolute angles).
        let trig = L::trig(&q, params);
        let (pose_with, jac_with) = L::pose_and_jacobian_with(&q, &trig, params);
        assert_eq!(jac_with, jac, "J with trig");
        assert_eq!(pose_with.iso(), pose.iso(), "pose with trig");
        let jd_with = L::jacobian_dot_with(&q, &trig, &q_dot, params);
        assert_eq!(jd_with, jac_dot, "J̇ with trig");
        let angles = L::angles(&q, params);
        for (i, joint) in L::JOINTS.iter().enumerate() {
            match joint.kind {
                JointKind::Revolute => {
                    assert_eq!((trig.sin[i], trig.cos[i]), angles[i].sin_cos());
                }
                JointKind::Prismatic => assert_eq!(angles[i], 0.0),
            }
        }
    }
}

#[test]
fn joint_trig_follows_steps_to_rounding() {
    // Newton's steps, and the tracker's moves from one cycle to the next,
    // move the sines and cosines by angle addition: after each of up to
    // five steps, short (series, up to 1e-2) or long (`sin_cos`), they are
    // within a few units in the last place of `sin_cos` at the new value.
    let mut rng = Rng::new(77);
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        let mut q = SVector::<f64, 2>::new(rng.uniform(-PI, PI), rng.uniform(0.2, 2.0));
        let mut trig = JointTrig::of(&q, &[true, false]);
        assert_eq!((trig.sin[1], trig.cos[1]), (0.0, 1.0));
        for step in 0..5 {
            let d = match step {
                0 => rng.uniform(-0.3, 0.3),
                _ => rng.uniform(-1e-2, 1e-2) * 10f64.powi(1 - step),
            };
            let from = q[0];
            q[0] += d;
            trig.shift(0, q[0], q[0] - from);
            let (s, c) = q[0].sin_cos();
            worst = worst
                .max((trig.sin[0] - s).abs())
                .max((trig.cos[0] - c).abs());
        }
    }
    assert!(worst <= 1e-15, "{worst:e}");
    // Thirty-two steps at the series' limit, both ways: what a tracker's
    // sines and cosines go through at most between two fresh ones.
    let mut trig = JointTrig::of(&SVector::<f64, 1>::new(0.7), &[true]);
    let mut q = 0.7f64;
    for k in 0..32 {
        let from = q;
        q += if k % 2 == 0 { 1e-2 } else { -0.5e-2 };
        trig.shift(0, q, q - from);
    }
    let drift = (trig.sin[0] - q.sin())
        .abs()
        .max((trig.cos[0] - q.cos()).abs());
    assert!(drift <= 4e-15, "{drift:e}");
}

/// The f32 instantiation agrees with the f64 one.
fn check_f32<L, const M: usize, const N: usize>(
    seed: u64,
    p64: &L::Params<f64>,
    p32: &L::Params<f32>,
) where
    L: Leg<M, N>,
    <L::Space as TaskSpace<M>>::Pose<f64>: TestPose<M>,
    <L::Space as TaskSpace<M>>::Pose<f32>: TestPose<M>,
{
    let mut rng = Rng::new(seed);
    for _ in 0..CONFIGS {
        let q = random_q::<L, M, N>(&mut rng);
        let q32: SVector<f32, N> = q.cast();
        let q64: SVector<f64, N> = q32.cast();
        let reference = L::kinematics(&q64, &q64, p64);
        let k32 = L::kinematics(&q32, &q32, p32);
        let j32: SMatrix<f64, M, N> = k32.jacobian.cast();
        let tol = 1e-5 * scale(max_abs(&reference.jacobian));
        assert!(
            max_abs(&(j32 - reference.jacobian)) <= tol,
            "f32 Jacobian off at q = {q}"
        );
        let jd32: SMatrix<f64, M, N> = k32.jacobian_dot.cast();
        let tol = 1e-5 * scale(max_abs(&reference.jacobian_dot));
        assert!(
            max_abs(&(jd32 - reference.jacobian_dot)) <= tol,
            "f32 J̇ off at q = {q}"
        );
        let p64 = L::pose(&q64, p64).position();
        let p32 = L::pose(&q32, p32).position();
        assert!(
            (p32 - p64).amax() <= 1e-5 * scale(p64.amax()),
            "f32 position {p32} vs {p64}"
        );
    }
}

#[test]
fn paper_leg_matches_chain_and_finite_differences() {
    let p = paper_params();
    check_leg::<PaperRpr, _, _>(1, &p, &paper_chain(&p));
    let shifted = PaperRprParams {
        bx: 2.0,
        by: 2.0 * 3f64.sqrt(),
        ..p
    };
    check_leg::<PaperRpr, _, _>(2, &shifted, &paper_chain(&shifted));
}

#[test]
fn planar_mix_matches_chain_and_finite_differences() {
    let (a, alpha) = (0.7, -0.4);
    check_leg::<PlanarMix, _, _>(
        3,
        &PlanarMixParams { a, alpha },
        &planar_mix_chain(a, alpha),
    );
}

#[test]
fn ups_leg_matches_chain_and_finite_differences() {
    let p = ups_params();
    check_leg::<Ups, _, _>(4, &p, &ups_chain(&p));
}

#[test]
fn ur5_matches_chain_and_finite_differences() {
    check_leg::<Ur5, _, _>(5, &(), &ur5_chain());
}

#[test]
fn spatial_mix_matches_chain_and_finite_differences() {
    let (l, beta) = (0.3, 0.9);
    check_leg::<SpatialMix, _, _>(
        6,
        &SpatialMixParams { l, beta },
        &spatial_mix_chain(l, beta),
    );
}

#[test]
fn paper_leg_at_table_1() {
    let q = nalgebra::Vector3::new(FRAC_PI_3, 1.0, 0.0);
    let pose = PaperRpr::pose(&q, &paper_params());
    assert!((pose.x - 1.5).abs() <= 1e-12, "x = {}", pose.x);
    assert!(
        (pose.y - 1.5 * 3f64.sqrt()).abs() <= 1e-12,
        "y = {}",
        pose.y
    );
    assert!((pose.y - 2.598076).abs() < 1e-6);
    assert!((pose.phi - FRAC_PI_3).abs() <= 1e-12, "φ = {}", pose.phi);
}

#[test]
fn every_leg_in_f32() {
    let p = paper_params();
    let p32 = PaperRprParams {
        bx: 0.0f32,
        by: 0.0,
        x1: 0.5,
        x2: 0.5,
        x3: 1.0,
    };
    check_f32::<PaperRpr, _, _>(11, &p, &p32);
    check_f32::<PlanarMix, _, _>(
        12,
        &PlanarMixParams {
            a: 0.7,
            alpha: -0.4,
        },
        &PlanarMixParams {
            a: 0.7f32,
            alpha: -0.4,
        },
    );
    let u = ups_params();
    let u32 = UpsParams {
        bx: u.bx as f32,
        by: u.by as f32,
        bz: u.bz as f32,
        px: u.px as f32,
        py: u.py as f32,
        pz: u.pz as f32,
    };
    check_f32::<Ups, _, _>(13, &u, &u32);
    check_f32::<Ur5, _, _>(14, &(), &());
    check_f32::<SpatialMix, _, _>(
        15,
        &SpatialMixParams { l: 0.3, beta: 0.9 },
        &SpatialMixParams {
            l: 0.3f32,
            beta: 0.9,
        },
    );
}

#[test]
fn a_leg_names_its_joints_kinds_and_space() {
    assert_eq!(PaperRpr::NAME, "PaperRpr");
    assert_eq!(<PaperRpr as Leg<_, _>>::N_ACTIVE, 1);
    let names: Vec<_> = <Ups as Leg<_, _>>::JOINTS
        .iter()
        .map(|j| (j.name, j.kind, j.active))
        .collect();
    assert_eq!(names[2], ("d", JointKind::Prismatic, true));
    assert_eq!(names[0], ("u1", JointKind::Revolute, false));
    assert_eq!(<Ur5 as Leg<_, _>>::N_ACTIVE, 6);
    assert_eq!(
        <<Ups as Leg<_, _>>::Space as TaskSpace<6>>::KIND,
        kinematics::SpaceKind::Spatial
    );
    assert!(PaperRpr::SOURCE.contains("pub fn jacobian_dot"));
}

#[test]
fn ups_leg_inverse_in_closed_form() {
    let p = ups_params();
    let mut rng = Rng::new(21);
    for _ in 0..CONFIGS {
        // Targets the leg can reach with its universal joint within ±π/2.
        let q = SVector::<f64, 6>::from_fn(|i, _| match i {
            2 => rng.uniform(0.3, 2.0),
            1 | 4 => rng.uniform(-1.4, 1.4),
            _ => rng.uniform(-PI, PI),
        });
        let target = Ups::pose(&q, &p);
        // Seeded near q: of the four solutions, q is the one taken.
        let seed = q.map(|v| v + rng.uniform(-0.3, 0.3));
        let solved = closed_form::inverse::<Ups, _, 6, 6>(&target, &seed, &p)
            .expect("a closed-form solution");
        let back = Ups::pose(&solved, &p);
        assert!((back.position - target.position).amax() < 1e-12, "{q}");
        assert!((back.rotation.matrix() - target.rotation.matrix()).amax() < 1e-12);
        assert!(
            (solved - q).amax() < 1e-9,
            "the solution nearest the seed: {solved} vs {q}"
        );
    }
    // Domain guards: the leg along +x puts asin at exactly 1.
    let along_x = SVector::<f64, 6>::new(0.0, FRAC_PI_2, 1.0, 0.0, -FRAC_PI_2, 0.0);
    let target = Ups::pose(&along_x, &p);
    let solved = closed_form::inverse::<Ups, _, 6, 6>(&target, &along_x, &p)
        .expect("finite at the boundary");
    assert!(solved.iter().all(|v| v.is_finite()));
    assert!((Ups::pose(&solved, &p).position - target.position).amax() < 1e-12);
    // The platform point on the base point: every direction does, and the
    // one given puts the end frame where it is.
    let degenerate = SVector::<f64, 6>::new(0.3, 0.2, 0.0, 0.1, 0.0, 0.0);
    let target = Ups::pose(&degenerate, &p);
    let solved = closed_form::inverse::<Ups, _, 6, 6>(&target, &degenerate, &p)
        .expect("a strut of no length");
    let back = Ups::pose(&solved, &p);
    assert!((back.position - target.position).amax() < 1e-12);
    assert!((back.rotation.matrix() - target.rotation.matrix()).amax() < 1e-12);
    // A six-revolute arm with offsets everywhere has none.
    let ur5 = Ur5::pose(&SVector::<f64, 6>::repeat(0.1), &());
    assert_eq!(<Ur5 as Leg<6, 6>>::CLOSED_FORM, None);
    assert!(closed_form::inverse::<Ur5, _, 6, 6>(&ur5, &SVector::zeros(), &()).is_none());
}
