//! The same mechanisms in millimetres as in metres, with the default
//! options: every solve converges, to the same relative accuracy, in
//! `f64` and in `f32`. Newton's tolerance is on its corrections relative to
//! the values they correct (docs/math.md, "When Newton stops"); a residual
//! threshold in the residual's units could not be met by a platform whose
//! coordinates round by more than it.

use crate::common;
use fixtures::stewart;
use fixtures::three_rpr;

use common::Rng;
use kinematics::prelude::*;
use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, PlanarPose, SpatialPose};
use nalgebra::{RealField, Vector3};

/// `v` in `T`.
fn c<T: RealField + Copy>(v: f64) -> T {
    nalgebra::convert(v)
}

/// The Stewart platform with every length times `scale`, in `T`.
fn stewart_params<T: RealField + Copy>(scale: f64) -> stewart::StewartParams<T> {
    let p = stewart::params();
    let leg = |l: &stewart::UpsParams<f64>| stewart::UpsParams {
        bx: c(l.bx * scale),
        by: c(l.by * scale),
        px: c(l.px * scale),
        py: c(l.py * scale),
    };
    stewart::StewartParams(
        leg(&p.0),
        leg(&p.1),
        leg(&p.2),
        leg(&p.3),
        leg(&p.4),
        leg(&p.5),
    )
}

/// The 3-RPR with every length times `scale`, in `T`.
fn three_rpr_params<T: RealField + Copy>(scale: f64) -> three_rpr::ThreeRprParams<T> {
    let p = three_rpr::general_params();
    let leg = |l: &three_rpr::RprParams<f64>| three_rpr::RprParams {
        bx: c(l.bx * scale),
        by: c(l.by * scale),
        px: c(l.px * scale),
        py: c(l.py * scale),
    };
    three_rpr::ThreeRprParams(leg(&p.0), leg(&p.1), leg(&p.2))
}

/// At the actuators `q_a` of the joints `q_c` (closed at `target`),
/// forward kinematics on the pose from `guess` and on the passive joints
/// from `q_c`'s moved by 0.01 rad: both converge. Returns the larger error
/// of the first `P` rows (positions) over `scale`, and of the others
/// (angles, in radians).
fn both_ways<
    M,
    T,
    const P: usize,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    q_c: &nalgebra::SVector<T, NC>,
    target: &M::Pose<T>,
    guess: &M::Pose<T>,
    params: &M::Params<T>,
    scale: f64,
) -> (f64, f64)
where
    M: Kinematics<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    let q_a = M::active(q_c);
    let options = FkOptions::default();
    let on_pose = M::forward_kinematics_from_pose(&q_a, guess, params, &options).expect("finite");
    let passive = M::passive(q_c).map(|v| v + c(0.01));
    let on_joints = M::forward_kinematics(&q_a, &passive, params, &options).expect("finite");
    let (mut position, mut rotation) = (0.0f64, 0.0f64);
    for fk in [on_pose, on_joints] {
        assert_eq!(
            fk.status,
            FkStatus::Converged,
            "{}, scale {scale}: {fk:?}",
            M::NAME
        );
        let e = M::pose_error(&fk.pose, target);
        for (row, v) in e.iter().enumerate() {
            let v = nalgebra::try_convert::<T, f64>(*v).unwrap().abs();
            if row < P {
                position = position.max(v / scale);
            } else {
                rotation = rotation.max(v);
            }
        }
    }
    (position, rotation)
}

/// For `POSES` poses of the Stewart platform's workspace at `scale`:
/// inverse kinematics, then forward kinematics from a guess 2% of the
/// scale off (on the pose, and on the passive joints from the answer's
/// joints moved by 0.01 rad). Returns the largest position error over the
/// scale and the largest rotation error, in radians.
fn stewart_at<T: RealField + Copy>(scale: f64) -> (f64, f64) {
    use stewart::*;
    let params = stewart_params::<T>(scale);
    let mut seed = seed().map(c::<T>);
    for k in 0..6 {
        seed[6 * k + 2] *= c(scale);
    }
    let mut rng = Rng::new(1601);
    let (mut position, mut rotation) = (0.0f64, 0.0f64);
    for _ in 0..POSES {
        let target = pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let target = SpatialPose {
            position: (target.position * scale).map(c::<T>),
            rotation: target.rotation.cast::<T>(),
        };
        let ik = Stewart::inverse_kinematics(&target, &seed, &params, &IkOptions::default())
            .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged, "scale {scale}: {target:?}");
        let off = Vector3::new(0.02, -0.01, 0.015).map(|v| c::<T>(v * scale));
        let guess = SpatialPose {
            position: target.position + off,
            rotation: target.rotation,
        };
        let (p, r) =
            both_ways::<Stewart, T, 3, 6, 36, 6, 30, 30>(&ik.q_c, &target, &guess, &params, scale);
        (position, rotation) = (position.max(p), rotation.max(r));
    }
    (position, rotation)
}

/// The same for the 3-RPR about its home pose, the guess 1% of the scale
/// off.
fn three_rpr_at<T: RealField + Copy>(scale: f64) -> (f64, f64) {
    use three_rpr::*;
    let params = three_rpr_params::<T>(scale);
    let mut seed = general_seed().map(c::<T>);
    for k in 0..3 {
        seed[3 * k + 1] *= c(scale);
    }
    let mut rng = Rng::new(1602);
    let (mut position, mut rotation) = (0.0f64, 0.0f64);
    for _ in 0..POSES {
        let target = PlanarPose::new(
            c::<T>((1.5 + rng.uniform(-0.2, 0.2)) * scale),
            c::<T>((1.2 + rng.uniform(-0.2, 0.2)) * scale),
            c::<T>(0.3 + rng.uniform(-0.2, 0.2)),
        );
        let ik = ThreeRpr::inverse_kinematics(&target, &seed, &params, &IkOptions::default())
            .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged, "scale {scale}: {target:?}");
        let guess = PlanarPose::new(
            target.x + c(0.01 * scale),
            target.y - c(0.01 * scale),
            target.phi + c(0.01),
        );
        let (p, r) =
            both_ways::<ThreeRpr, T, 2, 3, 9, 3, 6, 6>(&ik.q_c, &target, &guess, &params, scale);
        (position, rotation) = (position.max(p), rotation.max(r));
    }
    (position, rotation)
}

const POSES: usize = 200;

#[test]
fn the_stewart_platform_converges_in_millimetres_as_in_metres() {
    for (precision, bound, at) in [
        ("f64", 1e-13, stewart_at::<f64> as fn(f64) -> (f64, f64)),
        ("f32", 2e-5, stewart_at::<f32>),
    ] {
        for scale in [1.0, 1000.0] {
            let (position, rotation) = at(scale);
            eprintln!("{precision}, scale {scale}: position {position:e}, rotation {rotation:e}");
            assert!(
                position < bound && rotation < bound,
                "{precision}, scale {scale}"
            );
        }
    }
}

#[test]
fn the_three_rpr_converges_in_millimetres_as_in_metres() {
    for (precision, bound, at) in [
        ("f64", 1e-13, three_rpr_at::<f64> as fn(f64) -> (f64, f64)),
        ("f32", 2e-5, three_rpr_at::<f32>),
    ] {
        for scale in [1.0, 1000.0] {
            let (position, rotation) = at(scale);
            eprintln!("{precision}, scale {scale}: position {position:e}, rotation {rotation:e}");
            assert!(
                position < bound && rotation < bound,
                "{precision}, scale {scale}"
            );
        }
    }
}
