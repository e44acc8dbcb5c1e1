//! Leg kinematics: the generated code against the plain run-time chain
//! evaluator, the `k` crate, and the trigonometry floor (the same `sin_cos`
//! calls and nothing else), on the paper's R-P-R leg, a U-P-S leg and a 6R
//! arm. See `benches/README.md` for the figures.
#![allow(missing_docs, unreachable_pub)]

mod chains;

use std::hint::black_box;
use std::time::Duration;

use chains::{Rpr, Ups, Ur5, chain_eval, k_chain, k_eval};
use criterion::{Criterion, criterion_group, criterion_main};
use kinematics_runtime::Leg;
use nalgebra::SVector;

/// The trigonometry floor: the generated code's `sin_cos` calls (the same
/// `RealField::sin_cos`, on the same joint values) and nothing else.
fn floor<const N: usize>(q: &SVector<f64, N>, angles: &[usize]) -> f64 {
    let mut acc = 0.0;
    for &i in angles {
        let (s, c) = <f64 as nalgebra::ComplexField>::sin_cos(q[i]);
        acc += s + c;
    }
    acc
}

/// Checks that the evaluators agree before timing them.
fn agree<const M: usize, const N: usize>(
    generated: &nalgebra::SMatrix<f64, M, N>,
    other: &[[f64; 6]],
    rows: &[usize],
) {
    for (k, col) in other.iter().enumerate().take(N) {
        for (r, &row) in rows.iter().enumerate() {
            assert!(
                (generated[(r, k)] - col[row]).abs() < 1e-9,
                "evaluators disagree at ({r}, {k})"
            );
        }
    }
}

fn bench_leg<L: Leg<M, N>, const M: usize, const N: usize>(
    c: &mut Criterion,
    name: &str,
    params: &L::Params<f64>,
    chain: &[chains::Elem],
    angles: &[usize],
) {
    let q = SVector::<f64, N>::from_fn(|i, _| 0.3 + 0.17 * i as f64);
    let q_dot = SVector::<f64, N>::from_fn(|i, _| 0.1 - 0.05 * i as f64);
    let rows: Vec<usize> = if M == 3 {
        vec![0, 1, 5]
    } else {
        (0..6).collect()
    };
    let mut cols = [[0.0; 6]; N];
    chain_eval(chain, q.as_slice(), &mut cols);
    agree(&L::jacobian(&q, params), &cols, &rows);
    let k = k_chain(chain);
    let (_, kj) = k_eval(&k, q.as_slice());
    let k_cols: Vec<[f64; 6]> = (0..N)
        .map(|j| core::array::from_fn(|r| kj[(r, j)]))
        .collect();
    agree(&L::jacobian(&q, params), &k_cols, &rows);

    let mut g = c.benchmark_group(name);
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    // Each ratio's two sides run one after the other (floor and fused,
    // pose + J and k), so that the machine's drift over the group's run
    // weighs on them least.
    g.bench_function("trigonometry floor", |b| {
        b.iter(|| floor(black_box(&q), angles))
    });
    g.bench_function("generated: pose + J + J̇ (fused)", |b| {
        b.iter(|| L::kinematics(black_box(&q), black_box(&q_dot), black_box(params)))
    });
    g.bench_function("generated: pose + J", |b| {
        b.iter(|| L::pose_and_jacobian(black_box(&q), black_box(params)))
    });
    g.bench_function("k: pose + J", |b| {
        b.iter(|| k_eval(&k, black_box(q.as_slice())))
    });
    g.bench_function("generated: pose", |b| {
        b.iter(|| L::pose(black_box(&q), black_box(params)))
    });
    g.bench_function("generated: J", |b| {
        b.iter(|| L::jacobian(black_box(&q), black_box(params)))
    });
    g.bench_function("generated: ∂J/∂q", |b| {
        b.iter(|| L::jacobian_partials(black_box(&q), black_box(params)))
    });
    g.bench_function("generated: J̇", |b| {
        b.iter(|| L::jacobian_dot(black_box(&q), black_box(&q_dot), black_box(params)))
    });
    g.bench_function("chain evaluator: pose + J", |b| {
        b.iter(|| {
            let mut cols = [[0.0; 6]; N];
            let pose = chain_eval(chain, black_box(q.as_slice()), &mut cols);
            (pose, cols)
        })
    });
    g.finish();
}

fn legs(c: &mut Criterion) {
    bench_leg::<Rpr, _, _>(c, "R-P-R leg", &(), &chains::rpr(), &[0, 2]);
    bench_leg::<Ups, _, _>(c, "U-P-S leg", &(), &chains::ups(), &[0, 1, 3, 4, 5]);
    bench_leg::<Ur5, _, _>(c, "6R arm (UR5)", &(), &chains::ur5(), &[0, 1, 2, 3, 4, 5]);
}

criterion_group!(benches, legs);
criterion_main!(benches);
