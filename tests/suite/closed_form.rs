//! The closed-form inverses of the standard legs, leg by leg: on 10,000
//! joint configurations of each leg type, in both working modes, the pose
//! of those joints is inverted back to them (seeded near them) and, seeded
//! far, to a solution in the declared mode that puts the end frame there.
//! The legs are written with tilted frames, parameterised rotations and
//! axes that are not the textbook ones, so that the shapes, not one
//! spelling of them, are what is recognised. The mechanisms' inverse
//! kinematics with and without the closed forms: `mechanism_examples`.

use crate::common;

use common::Rng;
use kinematics::closed_form::{Choice, Solves};
use kinematics::{Branch, Joint, JointKind, Leg, PoseOf, TaskPose, TaskSpace};
use nalgebra::SVector;

kinematics::leg! {
    /// U-P-S with a base frame from roll, pitch and yaw, the universal
    /// joint's axes the other way round, a tilted wrist and tool.
    pub spatial leg Ups {
        param bx, by, bz, roll, pitch, yaw, px, py, pz;
        frame(xyz = (bx, by, bz), rpy = (roll, pitch, yaw));
        revolute u1 about y;
        revolute u2 about x;
        rotate(z, 0.4);
        prismatic d along z, active, branch(positive);
        revolute s1 about z;
        rotate(x, 0.3);
        revolute s2 about x;
        revolute s3 about y;
        translate(-px, -py, -pz);
        rotate(z, 0.7);
    }
}

kinematics::leg! {
    /// R-U-S: a crank about a parameterised direction, a universal joint
    /// with a constant turn between its axes, a spherical joint.
    pub spatial leg Rus {
        param azimuth, crank, rod, px, py;
        rotate(z, azimuth);
        translate(0.3, 0, 0);
        revolute motor about y, active;
        translate(crank, 0, 0);
        revolute elbow about y, branch(negative);
        rotate(x, 0.2);
        revolute swing about z;
        translate(rod, 0, 0);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(px, py, 0);
    }
}

kinematics::leg! {
    /// P-U-S: a vertical slider, a universal joint, a rod, a spherical joint.
    pub spatial leg Pus {
        param bx, by, rod, px, py;
        translate(bx, by, 0);
        prismatic lift along z, active;
        translate(0.05, 0, 0);
        revolute u1 about y, branch(positive);
        revolute u2 about x;
        translate(0, 0, rod);
        revolute s1 about z;
        revolute s2 about x;
        revolute s3 about y;
        translate(-px, -py, 0);
    }
}

kinematics::leg! {
    /// P-R-S, five joints: a slider, a revolute joint across it, a link, a
    /// spherical joint.
    pub spatial leg Prs {
        param azimuth, link;
        rotate(z, azimuth);
        translate(0.4, 0, 0);
        prismatic d along z, active;
        revolute theta about y, branch(negative);
        translate(0, 0, link);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-0.1, 0, 0);
    }
}

kinematics::leg! {
    /// R-P-S, five joints: a revolute joint, a strut, a spherical joint.
    pub spatial leg Rps {
        param bx;
        translate(bx, 0, 0);
        revolute r about y;
        prismatic d along z, active, branch(positive);
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(0.1, 0.05, 0);
    }
}

kinematics::leg! {
    /// The Delta's R-U arm: three joints placing the end of the forearm.
    pub spatial leg Arm {
        param azimuth;
        rotate(z, azimuth);
        translate(0.15, 0, 0);
        revolute shoulder about y, active;
        translate(0.35, 0, 0);
        revolute swing about z;
        revolute lift about y, branch(positive);
        translate(0.8, 0, 0);
    }
}

kinematics::leg! {
    /// U-P: a universal joint and a strut placing its end.
    pub spatial leg Column {
        revolute a about x;
        revolute b about y;
        prismatic length along z, branch(positive);
    }
}

kinematics::leg! {
    /// Planar R-P-R with a tool offset.
    pub planar leg Rpr {
        param bx, by;
        translate(bx, by);
        revolute theta about z;
        prismatic rho along x, active, branch(positive);
        revolute phi about z;
        translate(-0.2, 0.1);
    }
}

kinematics::leg! {
    /// Planar R-R-R, one joint about −z.
    pub planar leg Rrr {
        param bx, by;
        translate(bx, by);
        revolute shoulder about z, active;
        translate(0.6, 0.0);
        revolute elbow about -z, branch(positive);
        translate(0.5, 0.0);
        revolute wrist about z;
        translate(-0.1, 0.05);
    }
}

kinematics::leg! {
    /// Planar P-R-R: a slider along a tilted rail, a link, the platform
    /// joint.
    pub planar leg Prr {
        param bx, rail;
        translate(bx, 0);
        rotate(z, rail);
        prismatic s along x, active;
        revolute a about z, branch(negative);
        translate(0.5, 0);
        revolute b about z;
        translate(0.1, 0);
    }
}

kinematics::leg! {
    /// A five-bar's arm: two joints placing the end of its forearm.
    pub planar leg FiveBarArm {
        param shoulder;
        translate(shoulder, 0);
        revolute a about z, active;
        translate(0.4, 0);
        revolute b about z, branch(positive);
        translate(0.6, 0);
    }
}

const CONFIGS: usize = 10_000;

/// The joints' declaration with the working mode of each joint that has
/// one set to the sign it has in `q`: the mode `q` is in.
fn mode_of<const N: usize>(joints: &[Joint; N], q: &SVector<f64, N>) -> [Joint; N] {
    let mut joints = *joints;
    for (joint, &v) in joints.iter_mut().zip(q.iter()) {
        if joint.branch.is_some() {
            let s = if joint.kind == JointKind::Revolute {
                v.sin()
            } else {
                v
            };
            joint.branch = Some(if s >= 0.0 {
                Branch::Positive
            } else {
                Branch::Negative
            });
        }
    }
    joints
}

fn joint_gap<const N: usize>(joints: &[Joint; N], a: &SVector<f64, N>, b: &SVector<f64, N>) -> f64 {
    joints
        .iter()
        .zip(a.iter().zip(b.iter()))
        .map(|(j, (&x, &y))| match j.kind {
            JointKind::Revolute => kinematics::wrap_angle(x - y).abs(),
            JointKind::Prismatic => (x - y).abs(),
        })
        .fold(0.0, f64::max)
}

/// Inverts `L::pose(q)` for `CONFIGS` draws of `q` (where the leg's
/// Jacobian on `rows` is not within 1% of singular), with the working mode
/// declared as `q`'s: seeded near `q`, `q` comes back; seeded far, a
/// solution in that mode that puts the end frame at the pose (on the task
/// rows `rows`).
fn check<L, const M: usize, const N: usize>(
    params: &L::Params<f64>,
    rows: &[usize],
    seed: u64,
    mut draw: impl FnMut(&mut Rng) -> SVector<f64, N>,
) where
    L: Leg<M, N>,
    PoseOf<L, f64, M, N>: TaskPose<f64, M>,
{
    assert!(L::CLOSED_FORM.is_some(), "{} has a closed form", L::NAME);
    let mut rng = Rng::new(seed);
    let mut modes = [0usize; 2];
    let (mut checked, mut skipped) = (0, 0);
    let (mut actuator_gap, mut found, mut solve_gap) = (0.0f64, 0, 0.0f64);
    while checked < CONFIGS {
        assert!(
            skipped < 2 * CONFIGS,
            "{}: {skipped} near-singular draws",
            L::NAME
        );
        let q = draw(&mut rng);
        // Away from the leg's own (Type I) singularities, where two
        // solutions meet and nearness to a seed no longer tells them apart.
        let jacobian = L::jacobian(&q, params);
        let on_rows = nalgebra::DMatrix::from_fn(rows.len(), N, |i, j| jacobian[(rows[i], j)]);
        let sigma = on_rows.singular_values();
        if sigma.min() < 0.01 * sigma.max() {
            skipped += 1;
            continue;
        }
        let pose = L::pose(&q, params);
        let joints = mode_of(&L::JOINTS, &q);
        modes[usize::from(joints.iter().any(|j| j.branch == Some(Branch::Negative)))] += 1;
        let near = q.map(|v| v + rng.uniform(-0.01, 0.01));
        let mut choice = Choice::new(&joints, near);
        L::closed_form_inverse(&pose, params, &mut choice);
        let solved = choice
            .best()
            .unwrap_or_else(|| panic!("{}: no solution at {q}", L::NAME));
        let gap = joint_gap(&L::JOINTS, &solved, &q);
        assert!(gap < 1e-8, "{}: {solved} for {q} ({gap:e})", L::NAME);
        // Where `leg!` writes the inverse out, the runtime's solve of the
        // same description takes the same solution.
        let (position, rotation) = <L::Space as TaskSpace<M>>::frame(&pose);
        let inverse = L::leg_inverse(params).expect("a closed form");
        for seed in [
            near,
            SVector::<f64, N>::from_fn(|_, _| rng.uniform(-3.0, 3.0)),
        ] {
            let mut written = Choice::new(&joints, seed);
            L::closed_form_inverse(&pose, params, &mut written);
            let mut runtime = Choice::new(&joints, seed);
            inverse.solve(&position, &rotation, &mut runtime);
            match (written.best(), runtime.best()) {
                (Some(w), Some(r)) => {
                    let gap = joint_gap(&L::JOINTS, &w, &r);
                    assert!(gap < 1e-9, "{}: {w} against {r} ({gap:e})", L::NAME);
                    solve_gap = solve_gap.max(gap);
                }
                (w, r) => assert_eq!(w.is_some(), r.is_some(), "{}: at {q}", L::NAME),
            }
        }
        // From far away: a solution in q's mode.
        let far = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-0.5, 0.5));
        let mut choice = Choice::new(&joints, far);
        L::closed_form_inverse(&pose, params, &mut choice);
        let solved = choice.best().expect("a solution");
        let error = TaskPose::error(&L::pose(&solved, params), &pose);
        let worst = rows.iter().map(|&r| error[r].abs()).fold(0.0, f64::max);
        assert!(
            worst < 1e-11,
            "{}: {solved} misses {q} by {worst:e}",
            L::NAME
        );
        for (j, &v) in joints.iter().zip(solved.iter()) {
            if let Some(b) = j.branch {
                assert!(
                    b.holds(j.kind, v),
                    "{}: {} of {solved} for {q}",
                    L::NAME,
                    j.name
                );
            }
        }
        // The distance joint alone at that pose, as `leg!` writes it out
        // (`Leg::actuator`) and as the runtime's closed form evaluates it:
        // the same joint value (q's, seeded near it) and derivatives.
        let inverse = L::leg_inverse(params).expect("a closed form");
        let (position, rotation) = <L::Space as TaskSpace<M>>::frame(&pose);
        let d = L::DISTANCE_JOINT.expect("a distance joint");
        for seed in [near[d], far[d]] {
            let written = L::actuator(&position, &rotation, params, &inverse, &joints, seed);
            let runtime = inverse.actuator(&position, &rotation, &joints, seed);
            let (Some(w), Some(g)) = (written, runtime) else {
                assert_eq!(written.is_some(), runtime.is_some(), "{}: at {q}", L::NAME);
                continue;
            };
            let value_gap = (w.value - g.value).abs() / g.value.abs().max(1.0);
            let relative = |a: nalgebra::Vector3<f64>, b: nalgebra::Vector3<f64>| {
                (a - b).amax() / b.amax().max(1.0)
            };
            let hessian = (w.hessian() - g.hessian()).amax() / g.hessian().amax().max(1.0);
            let worst = value_gap
                .max(relative(w.gradient, g.gradient))
                .max(relative(w.lever, g.lever))
                .max(hessian);
            assert!(
                worst < 1e-10,
                "{}: {w:?} against {g:?} ({worst:e})",
                L::NAME
            );
            actuator_gap = actuator_gap.max(worst);
            found += 1;
            if seed == near[d] {
                let off = joint_gap(
                    &[L::JOINTS[d]],
                    &SVector::from([w.value]),
                    &SVector::from([q[d]]),
                );
                assert!(off < 1e-8, "{}: actuator {} for {q}", L::NAME, w.value);
            }
        }
        checked += 1;
    }
    eprintln!(
        "{}: {found} actuators of {} written out within {actuator_gap:.1e}; \
         the inverse within {solve_gap:.1e} of the runtime's",
        L::NAME,
        2 * CONFIGS
    );
    // Every pose is in the leg's reach: each seed finds the actuator.
    assert_eq!(found, 2 * CONFIGS, "{}", L::NAME);
    // Both modes drawn, often.
    if L::JOINTS.iter().any(|j| j.branch.is_some()) {
        assert!(
            modes.iter().all(|&m| m > CONFIGS / 5),
            "{}: {modes:?}",
            L::NAME
        );
    }
}

/// A revolute angle away from the multiples of π/2 where spherical and
/// universal joints lose one of their axes (margin 0.15 rad).
fn clear(rng: &mut Rng, half_range: f64) -> f64 {
    loop {
        let v = rng.uniform(-half_range, half_range);
        if (v.abs() - core::f64::consts::FRAC_PI_2).abs() > 0.15 {
            return v;
        }
    }
}

/// A magnitude in `[lo, hi)`, positive or negative with even odds.
fn either_sign(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    let v = rng.uniform(lo, hi);
    if rng.uniform(0.0, 1.0) < 0.5 { v } else { -v }
}

/// An elbow angle bent at least 0.1 rad either way, short of folding.
fn bent(rng: &mut Rng) -> f64 {
    either_sign(rng, 0.1, 3.0)
}

const SPATIAL: [usize; 6] = [0, 1, 2, 3, 4, 5];
const PLANAR: [usize; 3] = [0, 1, 2];

#[test]
fn tilted_u_p_s_leg_inverts_its_poses() {
    let p = UpsParams {
        bx: 0.3,
        by: -0.2,
        bz: 0.05,
        roll: 0.2,
        pitch: -0.3,
        yaw: 1.1,
        px: 0.1,
        py: 0.05,
        pz: -0.02,
    };
    assert_eq!(<Ups as Leg<6, 6>>::CLOSED_FORM, Some(Solves::Pose));
    check::<Ups, 6, 6>(&p, &SPATIAL, 1, |rng| {
        SVector::from([
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            either_sign(rng, 0.2, 2.0),
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn r_u_s_leg_inverts_its_poses() {
    let p = RusParams {
        azimuth: 0.8,
        crank: 0.1,
        rod: 0.4,
        px: 0.05,
        py: -0.03,
    };
    check::<Rus, 6, 6>(&p, &SPATIAL, 2, |rng| {
        SVector::from([
            rng.uniform(-3.0, 3.0),
            bent(rng),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn p_u_s_leg_inverts_its_poses() {
    let p = PusParams {
        bx: 0.2,
        by: 0.1,
        rod: 0.5,
        px: 0.04,
        py: 0.02,
    };
    check::<Pus, 6, 6>(&p, &SPATIAL, 3, |rng| {
        SVector::from([
            rng.uniform(-0.5, 0.5),
            either_sign(rng, 0.15, 1.4),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn five_joint_p_r_s_leg_reaches_its_positions() {
    let p = PrsParams {
        azimuth: 2.1,
        link: 0.3,
    };
    assert_eq!(<Prs as Leg<6, 5>>::CLOSED_FORM, Some(Solves::Reachable));
    check::<Prs, 6, 5>(&p, &SPATIAL, 4, |rng| {
        SVector::from([
            rng.uniform(-0.5, 0.5),
            bent(rng).clamp(-1.4, 1.4),
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn five_joint_r_p_s_leg_reaches_its_positions() {
    let p = RpsParams { bx: 0.25 };
    check::<Rps, 6, 5>(&p, &SPATIAL, 5, |rng| {
        SVector::from([
            rng.uniform(-3.0, 3.0),
            either_sign(rng, 0.2, 1.0),
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn delta_arm_places_its_end() {
    let p = ArmParams { azimuth: -0.6 };
    assert_eq!(<Arm as Leg<6, 3>>::CLOSED_FORM, Some(Solves::Position));
    check::<Arm, 6, 3>(&p, &[0, 1, 2], 6, |rng| {
        SVector::from([rng.uniform(-1.5, 1.5), clear(rng, 1.3), bent(rng)])
    });
}

#[test]
fn column_places_its_end() {
    check::<Column, 6, 3>(&(), &[0, 1, 2], 7, |rng| {
        SVector::from([
            rng.uniform(-3.0, 3.0),
            clear(rng, 1.4),
            either_sign(rng, 0.2, 2.0),
        ])
    });
}

#[test]
fn planar_r_p_r_leg_inverts_its_poses() {
    let p = RprParams { bx: 1.0, by: -0.5 };
    check::<Rpr, 3, 3>(&p, &PLANAR, 8, |rng| {
        SVector::from([
            rng.uniform(-3.0, 3.0),
            either_sign(rng, 0.2, 2.0),
            rng.uniform(-3.0, 3.0),
        ])
    });
}

#[test]
fn planar_r_r_r_leg_inverts_its_poses() {
    let p = RrrParams { bx: 0.2, by: 0.3 };
    check::<Rrr, 3, 3>(&p, &PLANAR, 9, |rng| {
        SVector::from([rng.uniform(-3.0, 3.0), bent(rng), rng.uniform(-3.0, 3.0)])
    });
}

#[test]
fn planar_p_r_r_leg_inverts_its_poses() {
    let p = PrrParams { bx: 0.2, rail: 0.5 };
    check::<Prr, 3, 3>(&p, &PLANAR, 10, |rng| {
        SVector::from([rng.uniform(-1.0, 1.0), bent(rng), rng.uniform(-3.0, 3.0)])
    });
}

#[test]
fn five_bar_arm_places_its_end() {
    let p = FiveBarArmParams { shoulder: -0.25 };
    check::<FiveBarArm, 3, 2>(&p, &[0, 1], 11, |rng| {
        SVector::from([rng.uniform(-3.0, 3.0), bent(rng)])
    });
}

#[test]
fn out_of_reach_has_no_solution() {
    // The five-bar arm reaches 0.2 to 1.0 from its shoulder.
    let p = FiveBarArmParams { shoulder: 0.0 };
    for (x, found) in [(1.01, false), (0.999, true), (0.21, true), (0.19, false)] {
        let pose = kinematics::PlanarPose::new(x, 0.0, 0.0);
        let solved =
            kinematics::closed_form::inverse::<FiveBarArm, _, 3, 2>(&pose, &SVector::zeros(), &p);
        assert_eq!(solved.is_some(), found, "{x}");
        // Its actuator alone, written out, says the same.
        let inverse = FiveBarArm::leg_inverse(&p).expect("a closed form");
        let (position, rotation) = kinematics::closed_form::planar_frame(&pose);
        let actuator =
            FiveBarArm::actuator(&position, &rotation, &p, &inverse, &FiveBarArm::JOINTS, 0.0);
        assert_eq!(actuator.is_some(), found, "{x}");
    }
}

/// Of a leg's written-out inverse (in its `SOURCE`), how many pairs of
/// solutions take their second from the first turned, and how many are
/// solved for each sign of `γ`.
fn pairs_turned_and_solved(source: &str) -> (usize, usize) {
    let inverse = source
        .split("fn closed_form_inverse")
        .nth(1)
        .unwrap_or_default();
    // One `turned` value per pair and angle; a pair's first angle is
    // turned by `θ + π` whenever it is turned at all.
    let turned = inverse.matches("::turned(v1,").count();
    (
        turned,
        inverse.matches("for gamma in [gamma, -gamma]").count(),
    )
}

#[test]
fn a_second_solution_is_turned_from_the_first_where_the_algebra_says_so() {
    // P-U-S: a universal joint about y then x with the rod along their
    // common normal, and a wrist about z, x, y: both pairs are turned.
    assert_eq!(pairs_turned_and_solved(Pus::SOURCE), (2, 0));
    // U-P-S with a wrist about z, x and a tilted y: the strut is along the
    // universal joint's common normal, but the wrist's third axis is not
    // along the first two's, so its pair is solved for each sign.
    assert_eq!(pairs_turned_and_solved(Ups::SOURCE), (1, 1));
    // R-U-S with a constant turn between the universal joint's axes: the
    // rod is no longer along their common normal; the wrist is turned.
    assert_eq!(pairs_turned_and_solved(Rus::SOURCE), (1, 1));
}
