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
use kinematics::{Control, DifferentialOptions, FkOptions, IkOptions, PlanarPose, SpatialPose};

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

/// What one mechanism is run on: the IK target and seed, the FK guess
/// off the target, the rates of `differential`, the loop's options and
/// its reference.
struct Case<
    M: Control<K, NC, NA, NP, R, NT>,
    F,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
> {
    name: &'static str,
    params: M::Params<f32>,
    seed: SVector<f32, NC>,
    target: M::Pose<f32>,
    guess: M::Pose<f32>,
    rates: SVector<f32, NA>,
    options: ControlOptions<f32, NT>,
    reference: F,
}

/// The 3-RPR along a circle of radius 0.1 about its IK pose. (Each
/// mechanism in its own frame, which is gone when the next one runs.)
#[inline(never)]
fn three_rpr(report: &mut impl Report) {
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
    let case: Case<ThreeRpr, _, 3, 9, 3, 6, 6, 3> = Case {
        name: "3rpr",
        params: three_rpr_params(),
        seed: three_rpr::general_seed().map(|v| v as f32),
        target: PlanarPose::new(1.5, 1.2, 0.3),
        guess: PlanarPose::new(1.52, 1.19, 0.31),
        rates: Vector3::new(0.1, -0.2, 0.3),
        options,
        reference,
    };
    exercise(&case, report);
}

/// The Stewart platform along a circle in x and y, with a small turn
/// about z.
#[inline(never)]
fn stewart(report: &mut impl Report) {
    let pose = |x: f32, y: f32, z: f32, w: Vector3<f32>| {
        SpatialPose::new(
            Vector3::new(x, y, z),
            *kinematics::__private::nalgebra::Rotation3::new(w).matrix(),
        )
    };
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
        let (r, v, a) = (0.05, 0.05 * w, 0.05 * w * w);
        let (turn, spin, spin_rate) = (0.02 * s, 0.02 * w * c, -0.02 * w * w * s);
        Reference {
            pose: pose(r * c, r * s, 1.0, Vector3::new(0.0, 0.0, turn)),
            velocity: SVector::from_column_slice(&[-v * s, v * c, 0.0, 0.0, 0.0, spin]),
            acceleration: SVector::from_column_slice(&[-a * c, -a * s, 0.0, 0.0, 0.0, spin_rate]),
        }
    };
    let case: Case<Stewart, _, 6, 36, 6, 30, 30, 6> = Case {
        name: "stewart",
        params: stewart_params(),
        seed: stewart::seed().map(|v| v as f32),
        target: pose(0.02, -0.01, 1.0, Vector3::new(0.05, -0.03, 0.02)),
        guess: pose(0.03, -0.01, 1.01, Vector3::new(0.04, -0.02, 0.03)),
        rates: SVector::from_column_slice(&[0.01, -0.02, 0.03, 0.01, 0.0, -0.01]),
        options,
        reference,
    };
    exercise(&case, report);
}

/// IK at the target; FK back from the guess (reported by its pose's
/// difference from the target and its joints); the differential and the
/// singularity report there; then the loop, from the joints IK gives at
/// the reference's start. (The loop runs once the single solves' frame is
/// gone, so that the stack it reaches is the loop's own.)
fn exercise<
    M,
    F,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    case: &Case<M, F, K, NC, NA, NP, R, NT>,
    report: &mut impl Report,
) where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(f32) -> Reference<f32, M::Pose<f32>, NT>,
{
    if let Some(q_c) = solve_once(case, report) {
        run_loop::<M, K, NC, NA, NP, R, NT>(case, q_c, (case.reference)(0.0).pose, report);
    }
}

/// [`exercise`]'s single solves; the joints the loop starts from.
#[inline(never)]
fn solve_once<
    M,
    F,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    case: &Case<M, F, K, NC, NA, NP, R, NT>,
    report: &mut impl Report,
) -> Option<SVector<f32, NC>>
where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(f32) -> Reference<f32, M::Pose<f32>, NT>,
{
    let (name, params) = (case.name, &case.params);
    let mut line = [0u8; 40];
    let ik = region(report, label(&mut line, name, " IK", None), || {
        M::inverse_kinematics(&case.target, &case.seed, params, &IkOptions::default())
    });
    let Ok(ik) = ik else {
        report.failed(label(&mut line, name, " ik", None));
        return None;
    };
    report.values(label(&mut line, name, " ik q_c", None), ik.q_c.as_slice());
    let fk = region(
        report,
        label(&mut line, name, " FK from a pose guess", None),
        || M::forward_kinematics_from_pose(&ik.q_a, &case.guess, params, &FkOptions::default()),
    );
    let Ok(fk) = fk else {
        report.failed(label(&mut line, name, " fk", None));
        return None;
    };
    let off = M::pose_error(&case.target, &fk.pose);
    report.values(
        label(&mut line, name, " fk pose off the target", None),
        off.as_slice(),
    );
    report.values(label(&mut line, name, " fk q_c", None), fk.q_c.as_slice());
    let d = region(
        report,
        label(&mut line, name, " differential", None),
        || {
            M::differential(
                &fk.q_c,
                Some(&case.rates),
                params,
                &DifferentialOptions::default(),
            )
        },
    );
    let Ok(d) = d else {
        report.failed(label(&mut line, name, " differential", None));
        return None;
    };
    report.values(label(&mut line, name, " J_c", None), d.jacobian.as_slice());
    report.values(
        label(&mut line, name, " J_c dot", None),
        d.jacobian_dot.as_slice(),
    );
    let margins = region(
        report,
        label(&mut line, name, " singularity report", None),
        || M::singularities(&fk.q_c, params),
    );
    report.values(
        label(&mut line, name, " singularities", None),
        &[
            margins.type_two.sigma_min,
            margins.type_two.sigma_max,
            margins.type_one.conditioning.sigma_min,
        ],
    );
    let start = (case.reference)(0.0).pose;
    let Ok(ik) = M::inverse_kinematics(&start, &fk.q_c, params, &IkOptions::default()) else {
        report.failed(label(&mut line, name, " loop start", None));
        return None;
    };
    Some(ik.q_c)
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
    case: &Case<M, impl Fn(f32) -> Reference<f32, M::Pose<f32>, NT>, K, NC, NA, NP, R, NT>,
    q_c: SVector<f32, NC>,
    pose: M::Pose<f32>,
    report: &mut impl Report,
) where
    M: Control<K, NC, NA, NP, R, NT>,
{
    let (name, params, options) = (case.name, &case.params, &case.options);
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
    let mut line = [0u8; 40];
    for k in 0..CYCLES {
        let t = k as f32 * dt / (CYCLES as f32 * dt);
        let r = (case.reference)(t);
        // One cycle half way round measured, by its halves: N1 (the
        // tracker's forward kinematics, J_c and J̇_c), then the clamp and N2.
        let measured = k == CYCLES / 2;
        let forward = if measured {
            region(report, label(&mut line, name, " N1 step", None), || {
                tracker.step(&state, params, &options.fk)
            })
        } else {
            tracker.step(&state, params, &options.fk)
        };
        let step = forward.and_then(|forward| {
            if measured {
                region(report, label(&mut line, name, " N2 step", None), || {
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
                label(&mut line, name, " cycle ", Some(k + 1)),
                state.q.as_slice(),
            );
        }
        if k + 1 == CYCLES {
            report.values(
                label(&mut line, name, " last error", None),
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

/// `name`, then `what`, then `number` if any, in `buffer` (cut at its
/// length): a line's name without formatting machinery.
fn label<'b>(
    buffer: &'b mut [u8; 40],
    name: &'b str,
    what: &str,
    number: Option<usize>,
) -> &'b str {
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
    put(what.as_bytes());
    if let Some(k) = number {
        let mut digits = [0u8; 20];
        let (mut n, mut d) = (k, digits.len());
        loop {
            d -= 1;
            digits[d] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 || d == 0 {
                break;
            }
        }
        put(&digits[d..]);
    }
    core::str::from_utf8(&buffer[..len]).unwrap_or(name)
}
