//! What the firmware runs, in `f32`, on the board and (for the comparison)
//! on the host: for the 3-RPR and the Stewart platform of the examples,
//! inverse kinematics, forward kinematics from a pose guess, `differential`,
//! the singularity report and 1,000 cycles of the operational-space loop
//! (the pose tracker's N1, the clamp and N2, on a kinematic plant). Each
//! result is reported by name with its values; the board prints their
//! bits. Some calls are measured regions ([`Report::begin`]), whose
//! instructions and stack the board's measurement counts.
//!
//! The loop is generic in the scalar type, so that the host can hold
//! `f32`'s `J_c` to `f64`'s along it ([`jacobian_gap`]).
#![no_std]

use kinematics::__private::nalgebra::{self, RealField, SVector, Vector3};
use kinematics::control::{ControlOptions, Damping, ForwardOutput, JointState, Reference};
use kinematics::{Control, DifferentialOptions, FkOptions, IkOptions, PlanarPose, SpatialPose};

use fixtures::{stewart, three_rpr};

use stewart::{Stewart, StewartParams, UpsParams};
use three_rpr::{RprParams, ThreeRpr, ThreeRprParams};

/// Where the results go: one call per result, its name and its values.
pub trait Report<T = f32> {
    fn values(&mut self, name: &str, values: &[T]);

    /// The actuators at the start of cycle `k` of the loop.
    fn state(&mut self, _k: usize, _q_a: &[T]) {}

    /// `J_c` in cycle `k` of the loop (N1's, at that cycle's actuators),
    /// column by column.
    fn jacobian(&mut self, _k: usize, _jacobian: &[T]) {}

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
fn region<T, R>(report: &mut impl Report<T>, name: &str, f: impl FnOnce() -> R) -> R {
    report.begin(name);
    let r = core::hint::black_box(alone(f));
    report.end();
    r
}

/// `f()` in a frame of its own: what the call needs is on the stack only
/// while it runs, as in a firmware that makes it from its own function,
/// and not reserved in the caller's frame for every region it runs.
#[inline(never)]
fn alone<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// Control cycles per mechanism.
pub const CYCLES: usize = 1_000;

/// Every result of both mechanisms, in `f32`.
pub fn run(report: &mut impl Report) {
    run_three_rpr(report);
    if cfg!(not(feature = "three-rpr-only")) {
        run_stewart(report);
    }
}

/// Each mechanism in its own frame, gone when the next one runs, so that
/// the stack each reaches is its own.
#[inline(never)]
fn run_three_rpr(report: &mut impl Report) {
    exercise(&three_rpr(), report);
}

#[inline(never)]
fn run_stewart(report: &mut impl Report) {
    exercise(&stewart(), report);
}

/// The mechanisms, by name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mechanism {
    ThreeRpr,
    Stewart,
}

/// The loop alone, from the joints IK gives at the reference's start.
fn loop_alone<
    T: RealField + Copy,
    M,
    F,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    case: &Case<T, M, F, K, NC, NA, NP, R, NT>,
    report: &mut impl Report<T>,
) where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(T) -> Reference<T, M::Pose<T>, NT>,
{
    let start = (case.reference)(T::zero()).pose;
    match M::inverse_kinematics(&start, &case.seed, &case.params, &IkOptions::default()) {
        Ok(ik) => run_loop(case, ik.q_c, start, report),
        Err(_) => report.failed(case.name),
    }
}

/// How far `f32`'s `J_c` is from the exact one along the `f32` loop of
/// `mechanism`: at each cycle's actuators, `J_c` in `f64` (forward
/// kinematics on the pose from the reference's, then the differential),
/// and the largest difference of any entry relative to the largest entry,
/// over every cycle. The kinematics' own error, not the two loops'
/// trajectories parting (a kinematic plant integrated in `f32` drifts from
/// one in `f64` by far more than the kinematics' rounding).
pub fn jacobian_gap(mechanism: Mechanism) -> Option<f64> {
    match mechanism {
        Mechanism::ThreeRpr => gap_of(&three_rpr::<f32>(), &three_rpr::<f64>()),
        Mechanism::Stewart => gap_of(&stewart::<f32>(), &stewart::<f64>()),
    }
}

/// [`jacobian_gap`] of one mechanism; `None` when a solve failed.
fn gap_of<
    M,
    F,
    G,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    single: &Case<f32, M, F, K, NC, NA, NP, R, NT>,
    double: &Case<f64, M, G, K, NC, NA, NP, R, NT>,
) -> Option<f64>
where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(f32) -> Reference<f32, M::Pose<f32>, NT>,
    G: Fn(f64) -> Reference<f64, M::Pose<f64>, NT>,
{
    struct Compare<
        'a,
        M: Control<K, NC, NA, NP, R, NT>,
        G,
        const K: usize,
        const NC: usize,
        const NA: usize,
        const NP: usize,
        const R: usize,
        const NT: usize,
    > {
        double: &'a Case<f64, M, G, K, NC, NA, NP, R, NT>,
        q_a: SVector<f64, NA>,
        worst: Option<f64>,
    }
    impl<
        M,
        G,
        const K: usize,
        const NC: usize,
        const NA: usize,
        const NP: usize,
        const R: usize,
        const NT: usize,
    > Report<f32> for Compare<'_, M, G, K, NC, NA, NP, R, NT>
    where
        M: Control<K, NC, NA, NP, R, NT>,
        G: Fn(f64) -> Reference<f64, M::Pose<f64>, NT>,
    {
        fn values(&mut self, _: &str, _: &[f32]) {}

        fn failed(&mut self, _: &str) {
            self.worst = None;
        }

        fn state(&mut self, _k: usize, q_a: &[f32]) {
            for (d, s) in self.q_a.iter_mut().zip(q_a) {
                *d = f64::from(*s);
            }
        }

        fn jacobian(&mut self, k: usize, jacobian: &[f32]) {
            let Some(worst) = self.worst else {
                return;
            };
            let guess = (self.double.reference)(k as f64 / CYCLES as f64).pose;
            let exact = M::forward_kinematics_task_space(
                &self.q_a,
                &guess,
                &self.double.params,
                &FkOptions::default(),
            )
            .and_then(|fk| M::task_space_differential(&fk, None, &DifferentialOptions::default()));
            self.worst = exact.ok().map(|d| {
                let exact = d.jacobian;
                let scale = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let gap = exact
                    .iter()
                    .zip(jacobian)
                    .fold(0.0f64, |m, (e, s)| m.max((e - f64::from(*s)).abs()));
                worst.max(gap / scale)
            });
        }
    }
    let mut compare = Compare {
        double,
        q_a: SVector::zeros(),
        worst: Some(0.0),
    };
    loop_alone(single, &mut compare);
    compare.worst
}

/// `v` in `T`.
fn c<T: RealField + Copy>(v: f64) -> T {
    nalgebra::convert(v)
}

/// What one mechanism is run on: the IK target and seed, the FK guess
/// off the target, the rates of `differential`, the loop's options and
/// its reference.
struct Case<
    T: RealField + Copy,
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
    params: M::Params<T>,
    seed: SVector<T, NC>,
    target: M::Pose<T>,
    guess: M::Pose<T>,
    rates: SVector<T, NA>,
    options: ControlOptions<T, NT>,
    reference: F,
}

/// Adaptive damping, and the given clamp.
fn options<T: RealField + Copy, const NT: usize>(
    d_max: f64,
    weights: kinematics::control::TaskWeights<T, NT>,
) -> ControlOptions<T, NT> {
    ControlOptions {
        d_max: c(d_max),
        damping: Damping::Adaptive {
            lambda_max: c(0.05),
            epsilon: c(0.1),
        },
        weights,
        fk: FkOptions::default(),
    }
}

/// The 3-RPR, along a circle of radius 0.1 about its IK pose.
#[allow(clippy::type_complexity)]
fn three_rpr<T: RealField + Copy>()
-> Case<T, ThreeRpr, impl Fn(T) -> Reference<T, PlanarPose<T>, 3>, 3, 9, 3, 6, 6, 3> {
    let p = three_rpr::general_params();
    let leg = |l: RprParams<f64>| RprParams {
        bx: c(l.bx),
        by: c(l.by),
        px: c(l.px),
        py: c(l.py),
    };
    let reference = |t: T| {
        let w = T::two_pi();
        let (s, co) = kinematics::scalar::sin_cos(w * t);
        let r = c::<T>(0.1);
        Reference {
            pose: PlanarPose::new(c::<T>(1.4) + r * co, c::<T>(1.2) + r * s, c(0.3)),
            velocity: Vector3::new(-r * w * s, r * w * co, T::zero()),
            acceleration: Vector3::new(-r * w * w * co, -r * w * w * s, T::zero()),
        }
    };
    Case {
        name: "3rpr",
        params: ThreeRprParams(leg(p.0), leg(p.1), leg(p.2)),
        seed: three_rpr::general_seed().map(c),
        target: PlanarPose::new(c(1.5), c(1.2), c(0.3)),
        guess: PlanarPose::new(c(1.52), c(1.19), c(0.31)),
        rates: Vector3::new(c(0.1), c(-0.2), c(0.3)),
        options: options(0.05, ThreeRpr::task_weights(c(0.5))),
        reference,
    }
}

/// A spatial pose at `(x, y, z)`, turned by the rotation vector `w`.
fn spatial<T: RealField + Copy>(x: f64, y: f64, z: f64, w: Vector3<T>) -> SpatialPose<T> {
    SpatialPose::new(
        Vector3::new(c(x), c(y), c(z)),
        *nalgebra::Rotation3::new(w).matrix(),
    )
}

/// The Stewart platform, along a circle in x and y with a small turn
/// about z.
#[allow(clippy::type_complexity)]
fn stewart<T: RealField + Copy>()
-> Case<T, Stewart, impl Fn(T) -> Reference<T, SpatialPose<T>, 6>, 6, 36, 6, 30, 30, 6> {
    let p = stewart::params();
    let leg = |l: UpsParams<f64>| UpsParams {
        bx: c(l.bx),
        by: c(l.by),
        px: c(l.px),
        py: c(l.py),
    };
    let reference = |t: T| {
        let w = T::two_pi();
        let (s, co) = kinematics::scalar::sin_cos(w * t);
        let (r, v, a) = (c::<T>(0.05), c::<T>(0.05) * w, c::<T>(0.05) * w * w);
        let turn = c::<T>(0.02);
        let z = T::zero();
        let mut pose: SpatialPose<T> = spatial(0.0, 0.0, 1.0, Vector3::new(z, z, turn * s));
        pose.position.x = r * co;
        pose.position.y = r * s;
        Reference {
            pose,
            velocity: SVector::from_column_slice(&[-v * s, v * co, z, z, z, turn * w * co]),
            acceleration: SVector::from_column_slice(&[
                -a * co,
                -a * s,
                z,
                z,
                z,
                -turn * w * w * s,
            ]),
        }
    };
    let vector = |v: [f64; 3]| Vector3::new(c(v[0]), c(v[1]), c(v[2]));
    Case {
        name: "stewart",
        params: StewartParams(leg(p.0), leg(p.1), leg(p.2), leg(p.3), leg(p.4), leg(p.5)),
        seed: stewart::seed().map(c),
        target: spatial(0.02, -0.01, 1.0, vector([0.05, -0.03, 0.02])),
        guess: spatial(0.03, -0.01, 1.01, vector([0.04, -0.02, 0.03])),
        rates: SVector::from_column_slice(&[0.01, -0.02, 0.03, 0.01, 0.0, -0.01].map(c)),
        options: options(0.02, Stewart::task_weights(c(0.5))),
        reference,
    }
}

/// IK at the target; FK back from the guess (reported by its pose's
/// difference from the target and its joints); the differential and the
/// singularity report there; then the loop, from the joints IK gives at
/// the reference's start. (Each mechanism in its own frame, and the loop
/// once the single solves' frame is gone, so that the stack it reaches is
/// the loop's own.)
#[inline(never)]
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
    case: &Case<f32, M, F, K, NC, NA, NP, R, NT>,
    report: &mut impl Report,
) where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(f32) -> Reference<f32, M::Pose<f32>, NT>,
{
    if let Some(q_c) = solve_once(case, report) {
        run_loop(case, q_c, (case.reference)(0.0).pose, report);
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
    case: &Case<f32, M, F, K, NC, NA, NP, R, NT>,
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
/// actuators every 100 cycles, each cycle's `J_c`, and the last cycle's
/// pose error.
#[inline(never)]
fn run_loop<
    T: RealField + Copy,
    M,
    F,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    case: &Case<T, M, F, K, NC, NA, NP, R, NT>,
    q_c: SVector<T, NC>,
    pose: M::Pose<T>,
    report: &mut impl Report<T>,
) where
    M: Control<K, NC, NA, NP, R, NT>,
    F: Fn(T) -> Reference<T, M::Pose<T>, NT>,
{
    let (name, params, options) = (case.name, &case.params, &case.options);
    let (dt, gain) = (c::<T>(1e-3), c::<T>(50.0));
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
        let t = c::<T>(k as f64) / c::<T>(CYCLES as f64);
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
        report.state(k, state.q.as_slice());
        report.jacobian(k, step.forward.jacobian().as_slice());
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
