//! Closed-loop kinematics of the 3-RPR and the Stewart-Gough platform:
//! forward kinematics warm (one control cycle) and cold, `J_c`, `J̇_c`, and a
//! full control step, against the legs' own fused calls as the baseline.
//! See `benches/README.md` for the figures.
#![allow(missing_docs, unreachable_pub)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use kinematics::DifferentialOptions;
use kinematics_runtime::control::{ControlOptions, Damping, JointState, Reference};
use kinematics_runtime::{
    Control, FkOptions, FkStatus, IkOptions, Kinematics, PlanarPose, SpatialPose,
};
use nalgebra::{Matrix3, Rotation3, SVector, Vector3, Vector6};

mod mechanisms;

use mechanisms::*;

fn group<'a>(
    c: &'a mut Criterion,
    name: &str,
) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(name);
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    g
}

/// The per-cycle N1 of mechanism `M`: `forward_block_warm` from the last
/// cycle's output at `last`, and the same cycle through a tracker, back and
/// forth between `last` and `state` so that every cycle is the same move
/// from the last answer.
#[allow(clippy::extra_unused_type_parameters)]
fn n1_cycle<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    state: &JointState<f64, NA>,
    q_c: &SVector<f64, NC>,
    params: &M::Params<f64>,
    opts: &FkOptions<f64>,
) where
    M: Control<K, NC, NA, NP, R, NT>,
{
    // The last cycle's N1, at q_c: this cycle moves the actuators to state.q.
    let last = JointState {
        q: M::active(q_c),
        ..*state
    };
    let previous = M::forward_block(&last, q_c, params, opts).unwrap_or_else(|_| unreachable!());
    g.bench_function("N1 warm: FK + J_c + J̇_c in one forward_block_warm", |b| {
        b.iter(|| M::forward_block_warm(black_box(state), &previous, params, opts))
    });
    let mut tracker = M::tracker(&last, q_c, params, opts).unwrap_or_else(|_| unreachable!());
    let mut forth = false;
    g.bench_function("N1 by a Tracker (workspace kept between cycles)", |b| {
        b.iter(|| {
            forth = !forth;
            let s = if forth { state } else { &last };
            tracker
                .step(black_box(s), params, opts)
                .map(|f| f.state.velocity)
        })
    });
}

fn three_rpr(c: &mut Criterion) {
    let params = rpr_params();
    let opts = FkOptions::default();
    let seed =
        SVector::<f64, 9>::from_column_slice(&[0.7, 1.9, -0.4, 2.6, 3.0, -2.3, -1.4, 1.6, 1.7]);
    let ik = |pose: PlanarPose<f64>| {
        ThreeRpr::inverse_kinematics(&pose, &seed, &params, &IkOptions::default())
            .map(|ik| ik.q_c)
            .unwrap_or(seed)
    };
    let q_c = ik(PlanarPose::new(1.5, 1.2, 0.3));
    // One control cycle away: the platform moved 0.2 mm and 0.1 mrad.
    let next = ik(PlanarPose::new(1.5002, 1.2001, 0.3001));
    let far = ik(PlanarPose::new(1.7, 1.0, 0.45));
    let d = ThreeRpr::differential(&q_c, None, &params, &DifferentialOptions::default())
        .unwrap_or_else(|_| unreachable!());
    let q_a_next = ThreeRpr::active(&next);
    let warm = ThreeRpr::forward_kinematics_warm(&q_a_next, &q_c, &d.dqp_dqa, &params, &opts);
    assert!(warm.is_ok_and(|fk| fk.status == FkStatus::Converged && fk.iterations <= 2));
    let q_dot = Vector3::new(0.1, -0.2, 0.3);
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Fixed { lambda: 1e-4 },
        weights: ThreeRpr::task_weights(0.5),
        fk: opts,
    };
    let reference = Reference {
        pose: PlanarPose::new(1.5003, 1.2, 0.3),
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
    };
    let state = JointState {
        q: q_a_next,
        q_dot,
        q_ddot: Vector3::zeros(),
    };

    let mut g = group(c, "3-RPR");
    g.bench_function("baseline: 3 × leg fused call", |b| {
        b.iter(|| {
            let legs = [params.0, params.1, params.2];
            core::array::from_fn::<_, 3, _>(|j| {
                let q = q_c.fixed_rows::<3>(3 * j).into_owned();
                Rpr::kinematics(black_box(&q), black_box(&q_dot), black_box(&legs[j]))
            })
        })
    });
    g.bench_function("FK warm (one control cycle)", |b| {
        b.iter(|| {
            ThreeRpr::forward_kinematics_warm(
                black_box(&q_a_next),
                &q_c,
                &d.dqp_dqa,
                &params,
                &opts,
            )
        })
    });
    g.bench_function("FK cold (pose 0.25 m away)", |b| {
        b.iter(|| {
            ThreeRpr::forward_kinematics(
                black_box(&ThreeRpr::active(&far)),
                &ThreeRpr::passive(&q_c),
                &params,
                &opts,
            )
        })
    });
    g.bench_function("J_c", |b| {
        b.iter(|| {
            ThreeRpr::differential(
                black_box(&q_c),
                None,
                &params,
                &DifferentialOptions::default(),
            )
        })
    });
    g.bench_function("J_c + J̇_c", |b| {
        b.iter(|| {
            ThreeRpr::differential(
                black_box(&q_c),
                Some(&q_dot),
                &params,
                &DifferentialOptions::default(),
            )
        })
    });
    g.bench_function("FK warm + J_c + J̇_c", |b| {
        b.iter(|| {
            let fk = ThreeRpr::forward_kinematics_warm(
                black_box(&q_a_next),
                &q_c,
                &d.dqp_dqa,
                &params,
                &opts,
            );
            fk.map(|fk| {
                ThreeRpr::differential(
                    &fk.q_c,
                    Some(&q_dot),
                    &params,
                    &DifferentialOptions::default(),
                )
            })
        })
    });
    n1_cycle::<ThreeRpr, _, _, _, _, _, _>(&mut g, &state, &q_c, &params, &opts);
    g.bench_function("control step (N1 + clamp + N2)", |b| {
        b.iter(|| ThreeRpr::control_step(black_box(&reference), &state, &q_c, &params, &options))
    });
    g.finish();
}

fn stewart(c: &mut Criterion) {
    let params = stewart_params();
    let opts = FkOptions::default();
    let seed = SVector::<f64, 36>::from_fn(|i, _| if i % 6 == 2 { 1.0 } else { 0.0 });
    let pose = |p: Vector3<f64>, w: Vector3<f64>| SpatialPose::new(p, *Rotation3::new(w).matrix());
    let ik = |pose: SpatialPose<f64>| {
        Stewart::inverse_kinematics(&pose, &seed, &params, &IkOptions::default())
            .map(|ik| ik.q_c)
            .unwrap_or(seed)
    };
    let q_c = ik(pose(
        Vector3::new(0.02, -0.01, 1.0),
        Vector3::new(0.05, -0.03, 0.02),
    ));
    let next = ik(pose(
        Vector3::new(0.0202, -0.0101, 1.0001),
        Vector3::new(0.0501, -0.0301, 0.0201),
    ));
    let far = ik(pose(
        Vector3::new(0.08, 0.05, 1.05),
        Vector3::new(-0.1, 0.08, 0.1),
    ));
    let d = Stewart::differential(&q_c, None, &params, &DifferentialOptions::default())
        .unwrap_or_else(|_| unreachable!());
    let q_a_next = Stewart::active(&next);
    let warm = Stewart::forward_kinematics_warm(&q_a_next, &q_c, &d.dqp_dqa, &params, &opts);
    assert!(warm.is_ok_and(|fk| fk.status == FkStatus::Converged && fk.iterations <= 2));
    let q_dot = Vector6::new(0.05, -0.02, 0.03, 0.01, -0.04, 0.02);
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Fixed { lambda: 1e-4 },
        weights: Stewart::task_weights(0.5),
        fk: opts,
    };
    let reference = Reference {
        pose: SpatialPose::new(Vector3::new(0.0203, -0.0101, 1.0001), Matrix3::identity()),
        velocity: Vector6::zeros(),
        acceleration: Vector6::zeros(),
    };
    let state = JointState {
        q: q_a_next,
        q_dot,
        q_ddot: Vector6::zeros(),
    };
    let legs = [params.0, params.1, params.2, params.3, params.4, params.5];

    let mut g = group(c, "Stewart 6-UPS");
    g.bench_function("baseline: 6 × leg fused call", |b| {
        b.iter(|| {
            core::array::from_fn::<_, 6, _>(|j| {
                let q = q_c.fixed_rows::<6>(6 * j).into_owned();
                Ups::kinematics(black_box(&q), black_box(&q_dot), black_box(&legs[j]))
            })
        })
    });
    g.bench_function("FK warm (one control cycle)", |b| {
        b.iter(|| {
            Stewart::forward_kinematics_warm(black_box(&q_a_next), &q_c, &d.dqp_dqa, &params, &opts)
        })
    });
    let target = SpatialPose::new(Vector3::new(0.0203, -0.0101, 1.0001), Matrix3::identity());
    g.bench_function("IK (legs in closed form)", |b| {
        b.iter(|| {
            Stewart::inverse_kinematics(black_box(&target), &q_c, &params, &IkOptions::default())
        })
    });
    g.bench_function("FK cold (pose 8 cm, 0.2 rad away)", |b| {
        b.iter(|| {
            Stewart::forward_kinematics(
                black_box(&Stewart::active(&far)),
                &Stewart::passive(&q_c),
                &params,
                &opts,
            )
        })
    });
    g.bench_function("J_c", |b| {
        b.iter(|| {
            Stewart::differential(
                black_box(&q_c),
                None,
                &params,
                &DifferentialOptions::default(),
            )
        })
    });
    g.bench_function("J_c + J̇_c", |b| {
        b.iter(|| {
            Stewart::differential(
                black_box(&q_c),
                Some(&q_dot),
                &params,
                &DifferentialOptions::default(),
            )
        })
    });
    n1_cycle::<Stewart, _, _, _, _, _, _>(&mut g, &state, &q_c, &params, &opts);
    g.bench_function("control step (N1 + clamp + N2)", |b| {
        b.iter(|| Stewart::control_step(black_box(&reference), &state, &q_c, &params, &options))
    });
    g.finish();
}

criterion_group!(benches, three_rpr, stewart);
criterion_main!(benches);
