//! What the firmware runs, in `f32`, on the board and (for the comparison)
//! on the host: for the 3-RPR and the Stewart platform of the examples,
//! inverse kinematics, forward kinematics from a pose guess, `differential`,
//! the singularity report and 1,000 cycles of the operational-space loop
//! (the pose tracker's N1, the clamp and N2, on a kinematic plant). Each
//! result is reported by name with its values; the board prints their
//! bits. Some calls are measured regions ([`Report::begin`]), whose
//! instructions and stack the board's measurement counts.
#![no_std]

use kinematics::__private::nalgebra::{SVector, Vector3};
use kinematics::control::{ControlOptions, Damping, JointState, Reference};
use kinematics::{
    Control, DifferentialOptions, FkOptions, IkOptions, Kinematics, PlanarPose, SpatialPose,
};

#[path = "../../../examples/stewart/mechanism.rs"]
#[allow(dead_code)]
mod stewart;
#[path = "../../../examples/three_rpr/legs.rs"]
#[allow(dead_code)]
mod three_rpr;

use stewart::{Stewart, StewartParams, UpsParams};
use three_rpr::{RprParams, ThreeRpr, ThreeRprParams};

/// Where the results go: one call per result, its name and its values.
pub trait Report {
    fn values(&mut self, name: &str, values: &[f32]);

    /// A run that could not go on (the host's run says why: the board
    /// prints no error's text, which would take the formatting machinery
    /// into its flash).
    fn failed(&mut self, name: &str);

    /// A measured region starts: one call (a solve, a control step) that
    /// the board counts the instructions and stack of, up to [`end`](Report::end).
    fn begin(&mut self, _name: &str) {}

    /// The region begun last ends.
    fn end(&mut self) {}
}

/// `f()` as the region `name`.
fn region<R>(report: &mut impl Report, name: &str, f: impl FnOnce() -> R) -> R {
    report.begin(name);
    let r = core::hint::black_box(f());
    report.end();
    r
}

/// Control cycles per mechanism.
pub const CYCLES: usize = 1_000;

/// Every result of both mechanisms.
pub fn run(report: &mut impl Report) {
    three_rpr(report);
    if cfg!(not(feature = "three-rpr-only")) {
        stewart(report);
    }
}

fn three_rpr_params() -> ThreeRprParams<f32> {
    let p = three_rpr::general_params();
    let leg = |l: RprParams<f64>| RprParams {
        bx: l.bx as f32,
        by: l.by as f32,
        px: l.px as f32,
        py: l.py as f32,
    };
    ThreeRprParams(leg(p.0), leg(p.1), leg(p.2))
}

fn stewart_params() -> StewartParams<f32> {
    let p = stewart::params();
    let leg = |l: UpsParams<f64>| UpsParams {
        bx: l.bx as f32,
        by: l.by as f32,
        px: l.px as f32,
        py: l.py as f32,
    };
    StewartParams(leg(p.0), leg(p.1), leg(p.2), leg(p.3), leg(p.4), leg(p.5))
}

/// The 3-RPR: IK at a pose, FK back from a guess off it, the differential
/// and the singularity report there, then the loop along a circle.
fn three_rpr(report: &mut impl Report) {
    let params = three_rpr_params();
    let seed = three_rpr::general_seed().map(|v| v as f32);
    let target = PlanarPose::new(1.5f32, 1.2, 0.3);
    let ik = match region(report, "3rpr IK", || {
        ThreeRpr::inverse_kinematics(&target, &seed, &params, &IkOptions::default())
    }) {
        Ok(ik) => ik,
        Err(_) => return report.failed("3rpr ik"),
    };
    report.values("3rpr ik q_c", ik.q_c.as_slice());
    let guess = PlanarPose::new(1.52f32, 1.19, 0.31);
    let fk = match region(report, "3rpr FK from a pose guess", || {
        ThreeRpr::forward_kinematics_from_pose(&ik.q_a, &guess, &params, &FkOptions::default())
    }) {
        Ok(fk) => fk,
        Err(_) => return report.failed("3rpr fk"),
    };
    report.values("3rpr fk pose", &[fk.pose.x, fk.pose.y, fk.pose.phi]);
    report.values("3rpr fk q_c", fk.q_c.as_slice());
    let rates = Vector3::new(0.1f32, -0.2, 0.3);
    let d = match region(report, "3rpr differential", || {
        ThreeRpr::differential(
            &fk.q_c,
            Some(&rates),
            &params,
            &DifferentialOptions::default(),
        )
    }) {
        Ok(d) => d,
        Err(_) => return report.failed("3rpr differential"),
    };
    report.values("3rpr J_c", d.jacobian.as_slice());
    report.values("3rpr J_c dot", d.jacobian_dot.as_slice());
    let margins = region(report, "3rpr singularity report", || {
        ThreeRpr::singularities(&fk.q_c, &params)
    });
    report.values(
        "3rpr singularities",
        &[
            margins.type_two.sigma_min,
            margins.type_two.sigma_max,
            margins.type_one.conditioning.sigma_min,
        ],
    );
    // The loop: a circle of radius 0.1 about the IK pose, once round in
    // CYCLES cycles of 1 ms.
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.1,
        },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let reference = |t: f32| {
        let w = core::f32::consts::TAU;
        let (s, c) = kinematics::scalar::sin_cos(w * t);
        Reference {
            pose: PlanarPose::new(1.4 + 0.1 * c, 1.2 + 0.1 * s, 0.3),
            velocity: Vector3::new(-0.1 * w * s, 0.1 * w * c, 0.0),
            acceleration: Vector3::new(-0.1 * w * w * c, -0.1 * w * w * s, 0.0),
        }
    };
    let start = match ThreeRpr::inverse_kinematics(
        &reference(0.0).pose,
        &fk.q_c,
        &params,
        &IkOptions::default(),
    ) {
        Ok(ik) => ik.q_c,
        Err(_) => return report.failed("3rpr loop start"),
    };
    let at = reference(0.0).pose;
    run_loop::<ThreeRpr, 3, 9, 3, 6, 6, 3>("3rpr", &params, start, at, &options, reference, report);
}

/// The Stewart platform: the same, along a circle in x and y with a small
/// turn about z.
fn stewart(report: &mut impl Report) {
    let params = stewart_params();
    let seed = stewart::seed().map(|v| v as f32);
    let pose = |x: f32, y: f32, z: f32, w: Vector3<f32>| {
        SpatialPose::new(
            Vector3::new(x, y, z),
            *kinematics::__private::nalgebra::Rotation3::new(w).matrix(),
        )
    };
    let target = pose(0.02, -0.01, 1.0, Vector3::new(0.05, -0.03, 0.02));
    let ik = match region(report, "stewart IK", || {
        Stewart::inverse_kinematics(&target, &seed, &params, &IkOptions::default())
    }) {
        Ok(ik) => ik,
        Err(_) => return report.failed("stewart ik"),
    };
    report.values("stewart ik q_c", ik.q_c.as_slice());
    let guess = pose(0.03, -0.01, 1.01, Vector3::new(0.04, -0.02, 0.03));
    let fk = match region(report, "stewart FK from a pose guess", || {
        Stewart::forward_kinematics_from_pose(&ik.q_a, &guess, &params, &FkOptions::default())
    }) {
        Ok(fk) => fk,
        Err(_) => return report.failed("stewart fk"),
    };
    report.values("stewart fk position", fk.pose.position.as_slice());
    report.values("stewart fk rotation", fk.pose.rotation.matrix().as_slice());
    report.values("stewart fk q_c", fk.q_c.as_slice());
    let rates = SVector::<f32, 6>::from_column_slice(&[0.01, -0.02, 0.03, 0.01, 0.0, -0.01]);
    let d = match region(report, "stewart differential", || {
        Stewart::differential(
            &fk.q_c,
            Some(&rates),
            &params,
            &DifferentialOptions::default(),
        )
    }) {
        Ok(d) => d,
        Err(_) => return report.failed("stewart differential"),
    };
    report.values("stewart J_c", d.jacobian.as_slice());
    report.values("stewart J_c dot", d.jacobian_dot.as_slice());
    let margins = region(report, "stewart singularity report", || {
        Stewart::singularities(&fk.q_c, &params)
    });
    report.values(
        "stewart singularities",
        &[
            margins.type_two.sigma_min,
            margins.type_two.sigma_max,
            margins.type_one.conditioning.sigma_min,
        ],
    );
    let options = ControlOptions {
        d_max: 0.02,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.1,
        },
        weights: Stewart::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let reference = |t: f32| {
        let w = core::f32::consts::TAU;
        let (s, c) = kinematics::scalar::sin_cos(w * t);
        let turn = 0.02 * s;
        let v = SVector::<f32, 6>::from_column_slice(&[
            -0.05 * w * s,
            0.05 * w * c,
            0.0,
            0.0,
            0.0,
            0.02 * w * c,
        ]);
        let a = SVector::<f32, 6>::from_column_slice(&[
            -0.05 * w * w * c,
            -0.05 * w * w * s,
            0.0,
            0.0,
            0.0,
            -0.02 * w * w * s,
        ]);
        Reference {
            pose: pose(0.05 * c, 0.05 * s, 1.0, Vector3::new(0.0, 0.0, turn)),
            velocity: v,
            acceleration: a,
        }
    };
    let start = match Stewart::inverse_kinematics(
        &reference(0.0).pose,
        &fk.q_c,
        &params,
        &IkOptions::default(),
    ) {
        Ok(ik) => ik.q_c,
        Err(_) => return report.failed("stewart loop start"),
    };
    let at = reference(0.0).pose;
    run_loop::<Stewart, 6, 36, 6, 30, 30, 6>(
        "stewart", &params, start, at, &options, reference, report,
    );
}

/// `CYCLES` cycles of 1 ms from `q_c` (closed at the reference's start):
/// each N1 from the last cycle's by the pose tracker (both mechanisms'
/// actuators are functions of the platform pose: forward kinematics on the
/// pose, as a user of them would run it), the clamp and N2, then a
/// kinematic plant that follows the resolved-rate command. Reports the
/// actuators every 100 cycles and the last cycle's pose error.
fn run_loop<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    name: &str,
    params: &M::Params<f32>,
    q_c: SVector<f32, NC>,
    pose: M::Pose<f32>,
    options: &ControlOptions<f32, NT>,
    reference: impl Fn(f32) -> Reference<f32, M::Pose<f32>, NT>,
    report: &mut impl Report,
) where
    M: Control<K, NC, NA, NP, R, NT>,
{
    let (dt, gain) = (1e-3f32, 50.0f32);
    let mut state = JointState {
        q: M::active(&q_c),
        q_dot: SVector::zeros(),
        q_ddot: SVector::zeros(),
    };
    let mut tracker = match M::pose_tracker(&state, &pose, params, &options.fk) {
        Ok(tracker) => tracker,
        Err(_) => return report.failed(name),
    };
    let mut line = [0u8; 32];
    for k in 0..CYCLES {
        let t = k as f32 * dt / (CYCLES as f32 * dt);
        let r = reference(t);
        // One cycle half way round measured, by its halves: N1 (the
        // tracker's forward kinematics, J_c and J̇_c), then the clamp and N2.
        let measured = k == CYCLES / 2;
        let forward = if measured {
            region(report, label(&mut line, name, Label::N1), || {
                tracker.step(&state, params, &options.fk)
            })
        } else {
            tracker.step(&state, params, &options.fk)
        };
        let step = forward.and_then(|forward| {
            if measured {
                region(report, label(&mut line, name, Label::N2), || {
                    M::control_step_after(&r, forward, options)
                })
            } else {
                M::control_step_after(&r, forward, options)
            }
        });
        let step = match step {
            Ok(step) => step,
            Err(_) => return report.failed(name),
        };
        if (k + 1) % 100 == 0 {
            report.values(
                label(&mut line, name, Label::Cycle(k + 1)),
                state.q.as_slice(),
            );
        }
        if k + 1 == CYCLES {
            report.values(
                label(&mut line, name, Label::LastError),
                &[step.unclamped_norm],
            );
        }
        let command = state.q_dot + step.correction.dq_dot + step.correction.dq * gain;
        let next = state.q + command * dt;
        let q_dot = (next - state.q) / dt;
        state = JointState {
            q: next,
            q_ddot: (q_dot - state.q_dot) / dt,
            q_dot,
        };
    }
}

/// What a line of the loop is about.
enum Label {
    Cycle(usize),
    LastError,
    N1,
    N2,
}

/// `"{name} cycle {k}"`, `"{name} last error"`, `"{name} N1 step"` or
/// `"{name} N2 step"`, in `buffer`.
fn label<'b>(buffer: &'b mut [u8; 32], name: &'b str, what: Label) -> &'b str {
    let mut len = 0;
    let mut put = |bytes: &[u8]| {
        for &b in bytes {
            if len < buffer.len() {
                buffer[len] = b;
                len += 1;
            }
        }
    };
    put(name.as_bytes());
    let k = match what {
        Label::Cycle(k) => k,
        Label::LastError => 0,
        Label::N1 => {
            put(b" N1 step");
            0
        }
        Label::N2 => {
            put(b" N2 step");
            0
        }
    };
    if matches!(what, Label::LastError) {
        put(b" last error");
    } else if k > 0 {
        put(b" cycle ");
        let mut digits = [0u8; 8];
        let (mut n, mut d) = (k, digits.len());
        while n > 0 && d > 0 {
            d -= 1;
            digits[d] = b'0' + (n % 10) as u8;
            n /= 10;
        }
        put(&digits[d..]);
    }
    core::str::from_utf8(&buffer[..len]).unwrap_or(name)
}
