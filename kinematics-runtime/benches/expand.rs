//! Expansion time of `leg!` on the snapshot legs: parse, check, build the
//! expressions with every derivative, emit, and format the `SOURCE`
//! constant: all a build pays per leg declaration.
#![allow(missing_docs, unreachable_pub)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};

#[path = "../../kinematics-macros/codegen/src/tests/legs.rs"]
mod legs;

fn expand(c: &mut Criterion) {
    let legs = [
        ("paper R-P-R", legs::paper_rpr()),
        ("U-P-S", legs::ups()),
        ("6R arm (UR5)", legs::ur5()),
    ];
    let mut g = c.benchmark_group("leg! expansion");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sample_size(30);
    for (name, tokens) in legs {
        assert!(kinematics_codegen::leg_source(tokens.clone()).is_ok());
        g.bench_function(name, |b| {
            b.iter(|| kinematics_codegen::leg(black_box(tokens.clone())))
        });
    }
    g.finish();
}

criterion_group!(benches, expand);
criterion_main!(benches);
