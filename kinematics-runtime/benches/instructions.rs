//! Instruction counts per call, for ratios that do not drift with the
//! machine's load: `benches/callgrind.sh` runs this binary under
//! `valgrind --tool=callgrind` at two iteration counts and divides the
//! difference. `instructions NAME ITERATIONS` runs one workload.
#![allow(missing_docs, unreachable_pub)]

mod chains;

use std::hint::black_box;

use chains::{Rpr, Ups, Ur5, k_chain, k_eval};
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
        "rpr" => run::<Rpr, 3, 3>(what, &chains::rpr(), &[0, 2], n),
        "ups" => run::<Ups, 6, 6>(what, &chains::ups(), &[0, 1, 3, 4, 5], n),
        "ur5" => run::<Ur5, 6, 6>(what, &chains::ur5(), &[0, 1, 2, 3, 4, 5], n),
        _ => false,
    };
    if !ok {
        eprintln!("unknown workload {name}");
        std::process::exit(2);
    }
}
