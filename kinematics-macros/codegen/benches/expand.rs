//! Expansion time of `leg!` on the snapshot legs: parse, check, build the
//! expressions with every derivative, emit, and format the `SOURCE`
//! constant: all a build pays per leg declaration.
#![allow(missing_docs)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use quote::quote;

fn expand(c: &mut Criterion) {
    let legs = [
        (
            "paper R-P-R",
            quote! {
                pub planar leg PaperRpr {
                    param bx, by, x1, x2, x3;
                    translate(bx, by);
                    revolute theta about z;
                    translate(x1, 0.0);
                    prismatic rho along x, active;
                    translate(x2, 0.0);
                    revolute psi about z;
                    translate(x3, 0.0);
                }
            },
        ),
        (
            "U-P-S",
            quote! {
                pub spatial leg Ups {
                    param bx, by, bz, px, py, pz;
                    translate(bx, by, bz);
                    revolute u1 about x;
                    revolute u2 about y;
                    prismatic d along z, active;
                    revolute s1 about x;
                    revolute s2 about y;
                    revolute s3 about z;
                    translate(-px, -py, -pz);
                }
            },
        ),
        (
            "6R arm (UR5)",
            quote! {
                pub spatial leg Ur5 {
                    revolute q1 about z, active;
                    translate(0, 0, 0.089159);
                    rotate(x, pi / 2);
                    revolute q2 about z, active;
                    translate(-0.425, 0, 0);
                    revolute q3 about z, active;
                    translate(-0.39225, 0, 0);
                    revolute q4 about z, active;
                    translate(0, 0, 0.10915);
                    rotate(x, pi / 2);
                    revolute q5 about z, active;
                    translate(0, 0, 0.09465);
                    rotate(x, -pi / 2);
                    revolute q6 about z, active;
                    translate(0, 0, 0.0823);
                }
            },
        ),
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
