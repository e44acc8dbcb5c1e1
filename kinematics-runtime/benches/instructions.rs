//! Instruction counts per call, for ratios that do not drift with the
//! machine's load: `benches/callgrind.sh` runs this binary under
//! `valgrind --tool=callgrind` at two iteration counts and divides the
//! difference. `instructions NAME ITERATIONS` runs one workload.
#![allow(missing_docs, unreachable_pub)]

mod chains;
mod mechanisms;

use std::hint::black_box;

use chains::{Rpr, Ups, Ur5, k_chain, k_eval};
use kinematics::DifferentialOptions;
use kinematics_runtime::Leg;
use nalgebra::SVector;

fn q<const N: usize>() -> SVector<f64, N> {
    SVector::from_fn(|i, _| 0.3 + 0.17 * i as f64)
}

fn floor<const N: usize>(q: &SVector<f64, N>, angles: &[usize]) -> f64 {
    let mut acc = 0.0;
    for &i in angles {
        let (s, c) = <f64 as nalgebra::ComplexField>::sin_cos(black_box(q[i]));
        acc += s + c;
    }
    acc
}

/// The floor with the fused call's output written too: the same `sin_cos`
/// calls, and as many values stored as a pose, `J` and `J̇` hold (`pose`
/// of them for the pose), each one of the sines or cosines. What any
/// implementation pays before its first multiplication.
fn floor_and_output<const M: usize, const N: usize>(
    q: &SVector<f64, N>,
    angles: &[usize],
    pose: usize,
) -> ([f64; 12], [[f64; M]; N], [[f64; M]; N]) {
    let mut trig = [0.0; 12];
    for (k, &i) in angles.iter().enumerate() {
        let (s, c) = <f64 as nalgebra::ComplexField>::sin_cos(black_box(q[i]));
        trig[2 * k] = s;
        trig[2 * k + 1] = c;
    }
    let n = 2 * angles.len();
    let mut out = ([0.0; 12], [[0.0; M]; N], [[0.0; M]; N]);
    for (i, v) in out.0.iter_mut().take(pose).enumerate() {
        *v = trig[i % n];
    }
    for (j, (a, b)) in out.1.iter_mut().zip(out.2.iter_mut()).enumerate() {
        for (i, (x, y)) in a.iter_mut().zip(b.iter_mut()).enumerate() {
            (*x, *y) = (trig[(i + j) % n], trig[(i + j + 1) % n]);
        }
    }
    out
}

/// The bench R-P-R leg's pose, `J` and `J̇` written by hand, as one would
/// with the angle sums: `sin_cos` of `θ` and of `θ + ψ` (two calls, as the
/// generated code makes), so that `J` and `J̇` come from the sines and
/// cosines of the absolute angles instead of angle-addition products. What
/// the generator could reach on planar legs.
fn rpr_by_hand(
    q: &SVector<f64, 3>,
    qd: &SVector<f64, 3>,
) -> ([f64; 3], [[f64; 3]; 3], [[f64; 3]; 3]) {
    let (theta, rho, psi) = (q[0], q[1], q[2]);
    let (theta_dot, rho_dot, psi_dot) = (qd[0], qd[1], qd[2]);
    let (s1, c1) = theta.sin_cos();
    let phi = theta + psi;
    let (s12, c12) = phi.sin_cos();
    let l = 1.0 + rho;
    let (x, y) = (c1 * l + c12, s1 * l + s12);
    let w12 = theta_dot + psi_dot;
    let (c1w, s1w, c12w, s12w) = (c1 * theta_dot, s1 * theta_dot, c12 * w12, s12 * w12);
    let jd0 = [
        -(c1w * l + s1 * rho_dot + c12w),
        c1 * rho_dot - s1w * l - s12w,
        0.0,
    ];
    (
        [x, y, phi],
        [[-y, x, 1.0], [c1, s1, 0.0], [-s12, c12, 1.0]],
        [jd0, [-s1w, c1w, 0.0], [-c12w, -s12w, 0.0]],
    )
}

fn run<L: Leg<M, N, Params<f64> = ()>, const M: usize, const N: usize>(
    what: &str,
    chain: &[chains::Elem],
    angles: &[usize],
    n: usize,
) -> bool {
    let (q, qd) = (q::<N>(), q::<N>() * 0.1);
    match what {
        "fused" => (0..n).for_each(|_| {
            black_box(L::kinematics(black_box(&q), black_box(&qd), &()));
        }),
        "pose_and_jacobian" => (0..n).for_each(|_| {
            black_box(L::pose_and_jacobian(black_box(&q), &()));
        }),
        "partials" => (0..n).for_each(|_| {
            black_box(L::jacobian_partials(black_box(&q), &()));
        }),
        "floor" => (0..n).for_each(|_| {
            black_box(floor(black_box(&q), angles));
        }),
        "by_hand" if N == 3 => {
            let (q3, qd3) = (
                SVector::<f64, 3>::from_fn(|i, _| q[i]),
                SVector::<f64, 3>::from_fn(|i, _| qd[i]),
            );
            // The same numbers as the generated call, or the figure is void.
            let (pose, j, jd) = rpr_by_hand(&q3, &qd3);
            let k = Rpr::kinematics(&q3, &qd3, &());
            let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
            let same = [k.pose.x, k.pose.y, k.pose.phi]
                .iter()
                .zip(&pose)
                .all(|(a, b)| close(*a, *b))
                && (0..9).all(|i| close(k.jacobian[i], j[i / 3][i % 3]))
                && (0..9).all(|i| close(k.jacobian_dot[i], jd[i / 3][i % 3]));
            if !same {
                return false;
            }
            (0..n).for_each(|_| {
                black_box(rpr_by_hand(black_box(&q3), black_box(&qd3)));
            })
        }
        "floor_out" => {
            let pose = if M == 3 { 3 } else { 12 };
            (0..n).for_each(|_| {
                black_box(floor_and_output::<M, N>(black_box(&q), angles, pose));
            })
        }
        "chain" => (0..n).for_each(|_| {
            let mut cols = [[0.0; 6]; N];
            black_box(chains::chain_eval(
                chain,
                black_box(q.as_slice()),
                &mut cols,
            ));
            black_box(cols);
        }),
        "k" => {
            let k = k_chain(chain);
            (0..n).for_each(|_| {
                black_box(k_eval(&k, black_box(q.as_slice())));
            })
        }
        _ => return false,
    }
    true
}

/// Closed-loop workloads: one control cycle of warm forward kinematics
/// (with and without `J_c`, `J̇_c`) against the legs' fused calls.
fn run_closed_loop(name: &str, n: usize) -> bool {
    use kinematics_runtime::control::{Control, JointState};
    use kinematics_runtime::{FkOptions, IkOptions, Kinematics, PlanarPose, SpatialPose};
    use mechanisms::*;
    use nalgebra::{Rotation3, Vector3};
    let opts = FkOptions::default();
    match name {
        "3rpr/fk_warm" | "3rpr/fk_jc_jdot" | "3rpr/cycle" | "3rpr/tracker" | "3rpr/legs"
        | "3rpr/step" | "3rpr/pose_fk" | "3rpr/pose_cycle" | "3rpr/pose_tracker" => {
            let params = rpr_params();
            let seed = SVector::<f64, 9>::from_column_slice(&[
                0.7, 1.9, -0.4, 2.6, 3.0, -2.3, -1.4, 1.6, 1.7,
            ]);
            let ik = |p| {
                ThreeRpr::inverse_kinematics(&p, &seed, &params, &IkOptions::default())
                    .map_or(seed, |ik| ik.q_c)
            };
            let q_c = ik(PlanarPose::new(1.5, 1.2, 0.3));
            let q_a = ThreeRpr::active(&ik(PlanarPose::new(1.5002, 1.2001, 0.3001)));
            let Ok(d) =
                ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default())
            else {
                return false;
            };
            let rates = Vector3::new(0.1, -0.2, 0.3);
            let legs = [params.0, params.1, params.2];
            // The last cycle's pose, for forward kinematics on the pose.
            let Ok(here) = ThreeRpr::forward_kinematics(
                &ThreeRpr::active(&q_c),
                &ThreeRpr::passive(&q_c),
                &params,
                &opts,
            ) else {
                return false;
            };
            let here = here.pose;
            let state = JointState {
                q: q_a,
                q_dot: rates,
                q_ddot: rates,
            };
            // The last cycle's N1, at q_c: this cycle moves the actuators to q_a.
            let last = JointState {
                q: ThreeRpr::active(&q_c),
                ..state
            };
            let Ok(previous) = ThreeRpr::forward_block(&last, &q_c, &params, &opts) else {
                return false;
            };
            let Ok(mut tracker) = ThreeRpr::tracker(&last, &q_c, &params, &opts) else {
                return false;
            };
            let Ok(mut pose_tracker) = ThreeRpr::pose_tracker(&last, &here, &params, &opts) else {
                return false;
            };
            // The rest of a control step after N1: the clamp and N2, to a
            // reference 2 mm and 1 mrad away.
            let reference = kinematics_runtime::control::Reference {
                pose: PlanarPose::new(1.502, 1.2, 0.301),
                velocity: Vector3::new(0.01, 0.0, 0.0),
                acceleration: Vector3::zeros(),
            };
            let control = kinematics_runtime::control::ControlOptions {
                d_max: 0.05,
                damping: kinematics_runtime::control::Damping::Adaptive {
                    lambda_max: 0.05,
                    epsilon: 0.01,
                },
                weights: ThreeRpr::task_weights(0.5),
                fk: opts,
            };
            for i in 0..n {
                match name {
                    "3rpr/step" => {
                        black_box(ThreeRpr::control_step_after(
                            black_box(&reference),
                            &previous,
                            &control,
                        ))
                        .ok();
                    }
                    "3rpr/tracker" => {
                        // Back and forth between the two actuator states:
                        // every cycle the same move from the last answer.
                        let s = if i % 2 == 0 { &state } else { &last };
                        black_box(tracker.step(black_box(s), &params, &opts)).ok();
                    }
                    "3rpr/pose_tracker" => {
                        let s = if i % 2 == 0 { &state } else { &last };
                        black_box(pose_tracker.step(black_box(s), &params, &opts)).ok();
                    }
                    "3rpr/cycle" => {
                        black_box(ThreeRpr::forward_block_warm(
                            black_box(&state),
                            &previous,
                            &params,
                            &opts,
                        ))
                        .ok();
                    }
                    "3rpr/pose_fk" => {
                        black_box(ThreeRpr::forward_kinematics_task_space(
                            black_box(&q_a),
                            &here,
                            &params,
                            &opts,
                        ))
                        .ok();
                    }
                    "3rpr/pose_cycle" => {
                        let fk = ThreeRpr::forward_kinematics_task_space(
                            black_box(&q_a),
                            &here,
                            &params,
                            &opts,
                        );
                        black_box(fk.map(|fk| {
                            ThreeRpr::task_space_differential(
                                &fk,
                                Some(&rates),
                                &DifferentialOptions::default(),
                            )
                        }))
                        .ok();
                    }
                    "3rpr/legs" => {
                        for (j, p) in legs.iter().enumerate() {
                            let q = q_c.fixed_rows::<3>(3 * j).into_owned();
                            black_box(Rpr::kinematics(black_box(&q), &rates, p));
                        }
                    }
                    "3rpr/fk_warm" => {
                        black_box(ThreeRpr::forward_kinematics_warm(
                            black_box(&q_a),
                            &q_c,
                            &d.dqp_dqa,
                            &params,
                            &opts,
                        ))
                        .ok();
                    }
                    _ => {
                        let fk = ThreeRpr::forward_kinematics_warm(
                            black_box(&q_a),
                            &q_c,
                            &d.dqp_dqa,
                            &params,
                            &opts,
                        );
                        black_box(fk.map(|fk| {
                            ThreeRpr::differential(
                                &fk.q_c,
                                Some(&rates),
                                &params,
                                &DifferentialOptions::default(),
                            )
                        }))
                        .ok();
                    }
                }
            }
            true
        }
        "stewart/fk_warm"
        | "stewart/fk_jc_jdot"
        | "stewart/cycle"
        | "stewart/tracker"
        | "stewart/legs"
        | "stewart/ik"
        | "stewart/ik_report"
        | "stewart/ik_actuators"
        | "stewart/ik_by_hand"
        | "stewart/pose_fk"
        | "stewart/pose_cycle"
        | "stewart/pose_tracker" => {
            let params = stewart_params();
            let seed = SVector::<f64, 36>::from_fn(|i, _| if i % 6 == 2 { 1.0 } else { 0.0 });
            let pose =
                |p: Vector3<f64>, w: Vector3<f64>| SpatialPose::new(p, *Rotation3::new(w).matrix());
            let ik = |p| {
                Stewart::inverse_kinematics(&p, &seed, &params, &IkOptions::default())
                    .map_or(seed, |ik| ik.q_c)
            };
            let q_c = ik(pose(
                Vector3::new(0.02, -0.01, 1.0),
                Vector3::new(0.05, -0.03, 0.02),
            ));
            let q_a = Stewart::active(&ik(pose(
                Vector3::new(0.0202, -0.0101, 1.0001),
                Vector3::new(0.0501, -0.0301, 0.0201),
            )));
            let Ok(d) = Stewart::differential(&q_c, None, &params, &DifferentialOptions::default())
            else {
                return false;
            };
            let legs = [params.0, params.1, params.2, params.3, params.4, params.5];
            let rates = SVector::<f64, 6>::repeat(0.01);
            let state = JointState {
                q: q_a,
                q_dot: rates,
                q_ddot: rates,
            };
            let last = JointState {
                q: Stewart::active(&q_c),
                ..state
            };
            let Ok(previous) = Stewart::forward_block(&last, &q_c, &params, &opts) else {
                return false;
            };
            let Ok(mut tracker) = Stewart::tracker(&last, &q_c, &params, &opts) else {
                return false;
            };
            let target = pose(
                Vector3::new(0.0202, -0.0101, 1.0001),
                Vector3::new(0.0501, -0.0301, 0.0201),
            );
            let report = IkOptions {
                singularity_report: true,
                ..IkOptions::default()
            };
            let Ok(here) = Stewart::forward_kinematics(
                &Stewart::active(&q_c),
                &Stewart::passive(&q_c),
                &params,
                &opts,
            ) else {
                return false;
            };
            let here = here.pose;
            let Ok(mut pose_tracker) = Stewart::pose_tracker(&last, &here, &params, &opts) else {
                return false;
            };
            // The floor of the whole inverse kinematics with the closed
            // form's choice, written for this chain by hand: each strut's
            // length (declared positive), the universal joint's two
            // solutions `(u₁, u₂)` and `(u₁ + π, π − u₂)` and the spherical
            // joint's two `(s₁, s₂, s₃)` and `(s₁ + π, π − s₂, s₃ + π)`,
            // each the one nearer the seed, the cosines and sines of the
            // first from the strut's direction (no `sin_cos`), five `atan2`
            // a leg; every angle on the seed's turn.
            let ik_by_hand = |x: &SpatialPose<f64>, seed: &SVector<f64, 36>| {
                use core::f64::consts::PI;
                use kinematics_runtime::wrap_angle;
                let r = x.rotation.matrix();
                let mut q = SVector::<f64, 36>::zeros();
                for (j, l) in legs.iter().enumerate() {
                    let s = |i: usize| seed[6 * j + i];
                    let u = x.position + r * Vector3::new(l.px, l.py, 0.0)
                        - Vector3::new(l.bx, l.by, 0.0);
                    let d = u.norm();
                    let n = u / d;
                    // Rx(u₁) Ry(u₂) z = n.
                    let c2 = n.y.hypot(n.z);
                    let (u1, u2) = ((-n.y).atan2(n.z), n.x.atan2(c2));
                    let off = |a: f64, b: f64, i: usize| {
                        let (x, y) = (wrap_angle(a - s(i)), wrap_angle(b - s(i + 1)));
                        x * x + y * y
                    };
                    let flip = off(u1 + PI, PI - u2, 0) < off(u1, u2, 0);
                    let sign = if flip { -1.0 } else { 1.0 };
                    let (cos2, sin2) = (sign * c2, n.x);
                    let (cos1, sin1) = (sign * n.z / c2, -sign * n.y / c2);
                    let (a1, a2) = if flip { (u1 + PI, PI - u2) } else { (u1, u2) };
                    let ru = nalgebra::Matrix3::new(
                        cos2,
                        0.0,
                        sin2,
                        sin1 * sin2,
                        cos1,
                        -sin1 * cos2,
                        -cos1 * sin2,
                        sin1,
                        cos1 * cos2,
                    );
                    // Rx(s₁) Ry(s₂) Rz(s₃) = Ruᵀ R.
                    let m = ru.transpose() * r;
                    let cs2 = m[(0, 0)].hypot(m[(0, 1)]);
                    let (s1, s2, s3) = (
                        (-m[(1, 2)]).atan2(m[(2, 2)]),
                        m[(0, 2)].atan2(cs2),
                        (-m[(0, 1)]).atan2(m[(0, 0)]),
                    );
                    let off3 = |a: f64, b: f64, c: f64| {
                        let (x, y, z) = (
                            wrap_angle(a - s(3)),
                            wrap_angle(b - s(4)),
                            wrap_angle(c - s(5)),
                        );
                        x * x + y * y + z * z
                    };
                    let (s1, s2, s3) = if off3(s1 + PI, PI - s2, s3 + PI) < off3(s1, s2, s3) {
                        (s1 + PI, PI - s2, s3 + PI)
                    } else {
                        (s1, s2, s3)
                    };
                    for (i, v) in [a1, a2, d, s1, s2, s3].into_iter().enumerate() {
                        q[6 * j + i] = if i == 2 {
                            v
                        } else {
                            s(i) + wrap_angle(v - s(i))
                        };
                    }
                }
                q
            };
            let whole = Stewart::inverse_kinematics(&target, &q_c, &params, &IkOptions::default())
                .map(|ik| ik.q_c);
            match whole {
                Ok(q) if (q - ik_by_hand(&target, &q_c)).amax() < 1e-9 => {}
                other => {
                    eprintln!(
                        "the IK by hand is off: {:?} vs {other:?}",
                        ik_by_hand(&target, &q_c)
                    );
                    return false;
                }
            }
            for i in 0..n {
                if name == "stewart/ik_by_hand" {
                    black_box(ik_by_hand(black_box(&target), &q_c));
                } else if name == "stewart/pose_tracker" {
                    let s = if i % 2 == 0 { &state } else { &last };
                    black_box(pose_tracker.step(black_box(s), &params, &opts)).ok();
                } else if name == "stewart/pose_fk" {
                    black_box(Stewart::forward_kinematics_task_space(
                        black_box(&q_a),
                        &here,
                        &params,
                        &opts,
                    ))
                    .ok();
                } else if name == "stewart/pose_cycle" {
                    let fk = Stewart::forward_kinematics_task_space(
                        black_box(&q_a),
                        &here,
                        &params,
                        &opts,
                    );
                    black_box(fk.map(|fk| {
                        Stewart::task_space_differential(
                            &fk,
                            Some(&rates),
                            &DifferentialOptions::default(),
                        )
                    }))
                    .ok();
                } else if name == "stewart/ik_actuators" {
                    black_box(Stewart::inverse_actuators(
                        black_box(&target),
                        &Stewart::active(&q_c),
                        &params,
                        &IkOptions::default(),
                    ))
                    .ok();
                } else if name == "stewart/ik" || name == "stewart/ik_report" {
                    let options = if name == "stewart/ik" {
                        IkOptions::default()
                    } else {
                        report
                    };
                    black_box(Stewart::inverse_kinematics(
                        black_box(&target),
                        &q_c,
                        &params,
                        &options,
                    ))
                    .ok();
                } else if name == "stewart/tracker" {
                    let s = if i % 2 == 0 { &state } else { &last };
                    black_box(tracker.step(black_box(s), &params, &opts)).ok();
                } else if name == "stewart/legs" {
                    for (j, p) in legs.iter().enumerate() {
                        let q = q_c.fixed_rows::<6>(6 * j).into_owned();
                        black_box(Ups::kinematics(black_box(&q), &rates, p));
                    }
                } else if name == "stewart/cycle" {
                    black_box(Stewart::forward_block_warm(
                        black_box(&state),
                        &previous,
                        &params,
                        &opts,
                    ))
                    .ok();
                } else if name == "stewart/fk_jc_jdot" {
                    let fk = Stewart::forward_kinematics_warm(
                        black_box(&q_a),
                        &q_c,
                        &d.dqp_dqa,
                        &params,
                        &opts,
                    );
                    black_box(fk.map(|fk| {
                        Stewart::differential(
                            &fk.q_c,
                            Some(&rates),
                            &params,
                            &DifferentialOptions::default(),
                        )
                    }))
                    .ok();
                } else {
                    black_box(Stewart::forward_kinematics_warm(
                        black_box(&q_a),
                        &q_c,
                        &d.dqp_dqa,
                        &params,
                        &opts,
                    ))
                    .ok();
                }
            }
            true
        }
        "sixrus/gn_step"
        | "sixrus/fk_warm"
        | "sixrus/pose_fk"
        | "sixrus/pose_tracker"
        | "sixrus/ik"
        | "sixrus/ik_actuators"
        | "sixrus/cranks_by_hand" => {
            let params = six_rus_params();
            let legs = [params.0, params.1, params.2, params.3, params.4, params.5];
            let pose =
                |p: Vector3<f64>, w: Vector3<f64>| SpatialPose::new(p, *Rotation3::new(w).matrix());
            let ik = |x: &SpatialPose<f64>| {
                SixRus::inverse_kinematics(x, &six_rus_seed(), &params, &IkOptions::default())
                    .map_or(six_rus_seed(), |ik| ik.q_c)
            };
            let here = pose(
                Vector3::new(0.01, -0.005, HOME_HEIGHT + 0.004),
                Vector3::new(0.03, -0.02, 0.01),
            );
            let q_c = ik(&here);
            let next = ik(&pose(
                Vector3::new(0.0102, -0.0051, HOME_HEIGHT + 0.0041),
                Vector3::new(0.0301, -0.0201, 0.0101),
            ));
            let q_a = SixRus::active(&next);
            let Ok(d) = SixRus::differential(&q_c, None, &params, &DifferentialOptions::default())
            else {
                return false;
            };
            // The baseline: one Gauss-Newton step on the six rod lengths
            // from the last pose, as a product's own FK does it: elbow
            // points from the motor frames and crank angles, platform
            // joints from the pose, `f_j = ‖P_j − E_j‖ − L`, its Jacobian
            // `(n_jᵀ, (R s_j × n_j)ᵀ)`, one 6 × 6 solve.
            let frames: [(Rotation3<f64>, Vector3<f64>); 6] = core::array::from_fn(|j| {
                let l = &legs[j];
                let r = Rotation3::from_euler_angles(l.roll, l.pitch, l.yaw);
                (r, Vector3::new(l.bx, l.by, l.bz))
            });
            let gn_step = |x: &SpatialPose<f64>, q_a: &SVector<f64, 6>| {
                let r = x.rotation;
                let mut jac = nalgebra::Matrix6::<f64>::zeros();
                let mut f = nalgebra::Vector6::<f64>::zeros();
                for j in 0..6 {
                    let (motor, at) = &frames[j];
                    let (s, c) = q_a[j].sin_cos();
                    let elbow = at + motor * Vector3::new(0.0, 0.06 * c, 0.06 * s);
                    let arm = r * Vector3::new(legs[j].px, legs[j].py, legs[j].pz);
                    let rod = x.position + arm - elbow;
                    let length = rod.norm();
                    let n = rod / length;
                    f[j] = length - 0.30;
                    let w = arm.cross(&n);
                    for k in 0..3 {
                        jac[(j, k)] = n[k];
                        jac[(j, k + 3)] = w[k];
                    }
                }
                let step = jac.lu().solve(&f).unwrap_or_default();
                let dp = Vector3::new(step[0], step[1], step[2]);
                let dw = Vector3::new(step[3], step[4], step[5]);
                SpatialPose::new(x.position - dp, *(Rotation3::new(-dw) * r).matrix())
            };
            // Both land on the next pose: the step to within its
            // second-order lag, the warm FK exactly.
            let truth = SixRus::forward_kinematics(&q_a, &SixRus::passive(&next), &params, &opts)
                .map(|fk| fk.pose);
            let Ok(truth) = truth else { return false };
            let stepped = gn_step(&here, &q_a);
            if (stepped.position - truth.position).amax() > 1e-6 {
                eprintln!("the Gauss-Newton step is off: {stepped:?} vs {truth:?}");
                return false;
            }
            // The cranks by hand, as a product's own IK does it: the platform
            // joint in the motor frame `u`, the elbow at `(0, r cos θ, r sin θ)`,
            // so `u_y cos θ + u_z sin θ = (‖u‖² + r² − L²) / 2r`: two roots,
            // the one nearer the last angle taken.
            let cranks_by_hand = |x: &SpatialPose<f64>, last: &SVector<f64, 6>| {
                let mut q = SVector::<f64, 6>::zeros();
                for j in 0..6 {
                    let (motor, at) = &frames[j];
                    let joint =
                        x.position + x.rotation * Vector3::new(legs[j].px, legs[j].py, legs[j].pz);
                    let u = motor.inverse() * (joint - at);
                    let (r, l) = (0.06, 0.30);
                    let k = (u.norm_squared() + r * r - l * l) / (2.0 * r);
                    let across = u.y.hypot(u.z);
                    let (middle, half) = (u.z.atan2(u.y), (k / across).acos());
                    let near = |a: f64| kinematics::wrap_angle(a - last[j]).abs();
                    q[j] = if near(middle + half) < near(middle - half) {
                        middle + half
                    } else {
                        middle - half
                    };
                }
                q
            };
            let next_pose =
                SixRus::forward_kinematics(&q_a, &SixRus::passive(&next), &params, &opts)
                    .map(|fk| fk.pose);
            let Ok(next_pose) = next_pose else {
                return false;
            };
            let by_hand = cranks_by_hand(&next_pose, &SixRus::active(&q_c));
            let alone = SixRus::inverse_actuators(
                &next_pose,
                &SixRus::active(&q_c),
                &params,
                &IkOptions::default(),
            )
            .map(|ik| ik.q_a);
            match alone {
                Ok(q) if (q - by_hand).amax() < 1e-9 => {}
                other => {
                    eprintln!("the cranks by hand are off: {by_hand:?} vs {other:?}");
                    return false;
                }
            }
            // N1 on the pose, back and forth between the two poses' actuators.
            let rates = SVector::<f64, 6>::repeat(0.01);
            let state = JointState {
                q: q_a,
                q_dot: rates,
                q_ddot: rates,
            };
            let last = JointState {
                q: SixRus::active(&q_c),
                ..state
            };
            let Ok(mut pose_tracker) = SixRus::pose_tracker(&last, &here, &params, &opts) else {
                return false;
            };
            for i in 0..n {
                if name == "sixrus/pose_tracker" {
                    let s = if i % 2 == 0 { &state } else { &last };
                    black_box(pose_tracker.step(black_box(s), &params, &opts)).ok();
                } else if name == "sixrus/ik" {
                    black_box(SixRus::inverse_kinematics(
                        black_box(&next_pose),
                        &q_c,
                        &params,
                        &IkOptions::default(),
                    ))
                    .ok();
                } else if name == "sixrus/ik_actuators" {
                    black_box(SixRus::inverse_actuators(
                        black_box(&next_pose),
                        &SixRus::active(&q_c),
                        &params,
                        &IkOptions::default(),
                    ))
                    .ok();
                } else if name == "sixrus/cranks_by_hand" {
                    black_box(cranks_by_hand(black_box(&next_pose), &SixRus::active(&q_c)));
                } else if name == "sixrus/gn_step" {
                    black_box(gn_step(black_box(&here), black_box(&q_a)));
                } else if name == "sixrus/pose_fk" {
                    black_box(SixRus::forward_kinematics_task_space(
                        black_box(&q_a),
                        &here,
                        &params,
                        &opts,
                    ))
                    .ok();
                } else {
                    black_box(SixRus::forward_kinematics_warm(
                        black_box(&q_a),
                        &q_c,
                        &d.dqp_dqa,
                        &params,
                        &opts,
                    ))
                    .ok();
                }
            }
            true
        }
        _ => false,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (Some(name), Some(n)) = (
        args.get(1),
        args.get(2).and_then(|n| n.parse::<usize>().ok()),
    ) else {
        eprintln!(
            "usage: instructions LEG/WHAT ITERATIONS, LEG in rpr, ups, ur5; WHAT in fused, pose_and_jacobian, partials, floor, chain, k"
        );
        std::process::exit(2);
    };
    let (leg, what) = name.split_once('/').unwrap_or((name.as_str(), ""));
    let ok = match leg {
        "rpr" => run::<Rpr, _, _>(what, &chains::rpr(), &[0, 2], n),
        "ups" => run::<Ups, _, _>(what, &chains::ups(), &[0, 1, 3, 4, 5], n),
        "ur5" => run::<Ur5, _, _>(what, &chains::ur5(), &[0, 1, 2, 3, 4, 5], n),
        _ => run_closed_loop(name, n),
    };
    if !ok {
        eprintln!("unknown workload {name}");
        std::process::exit(2);
    }
}
