//! The snapshot report (`kinematics::report`): stable where the numbers
//! are the same to round-off, changed where the geometry moves.
//!
//! The rule, as measured here: at the default 8 significant digits, a
//! geometry parameter moved by `1e-6` (relative) changes the report, and
//! inputs moved by their last bit (one ulp of every joint and parameter) do
//! not; at 4 digits, `f32` prints the numbers `f64` prints (the Newton
//! steps each takes are its own).

use fixtures::three_rpr;

use kinematics::report::Report;
use kinematics::{FkOptions, PlanarPose};
use nalgebra::{RealField, SVector};
use three_rpr::{Rpr, RprParams, ThreeRpr, ThreeRprParams, general_params};

/// The 3-RPR's parameters with each changed by `f`.
fn params_by(f: impl Fn(f64) -> f64) -> ThreeRprParams<f64> {
    let p = general_params();
    let leg = |l: &RprParams<f64>| RprParams {
        bx: f(l.bx),
        by: f(l.by),
        px: f(l.px),
        py: f(l.py),
    };
    ThreeRprParams(leg(&p.0), leg(&p.1), leg(&p.2))
}

/// The configurations reported: a leg at three joint values, the
/// mechanism at three actuator values near the pose (1.5, 1.2, 0.3).
const LEG_Q: [[f64; 3]; 3] = [[0.3, 1.2, -0.4], [2.4, 2.1, 1.0], [-1.3, 0.9, 2.2]];
const Q_A: [[f64; 3]; 3] = [
    [1.9209372712298547, 2.150015360493777, 0.9290219662235794],
    [1.95, 2.1, 0.95],
    [1.88, 2.2, 0.9],
];

/// The report of the 3-RPR's second leg and of the mechanism, in `T`, at
/// `digits`, with the joints changed by `f` and the parameters by `g` (in
/// `f64`).
fn report_with<T: RealField + Copy>(
    digits: usize,
    f: impl Fn(f64) -> f64,
    g: impl Fn(f64) -> f64,
) -> String {
    let c = |v: f64| nalgebra::convert::<f64, T>(f(v));
    let p = params_by(g);
    let cast = |l: &RprParams<f64>| RprParams {
        bx: nalgebra::convert::<f64, T>(l.bx),
        by: nalgebra::convert::<f64, T>(l.by),
        px: nalgebra::convert::<f64, T>(l.px),
        py: nalgebra::convert::<f64, T>(l.py),
    };
    let params = ThreeRprParams(cast(&p.0), cast(&p.1), cast(&p.2));
    let mut r = Report::with_digits(digits);
    for q in LEG_Q {
        let q = SVector::<T, 3>::from_fn(|i, _| c(q[i]));
        r.section("Rpr")
            .leg(Rpr, &q, &SVector::repeat(c(0.1)), &params.1);
    }
    for q_a in Q_A {
        let q_a = SVector::<T, 3>::from_fn(|i, _| c(q_a[i]));
        let guess = PlanarPose::new(c(1.5), c(1.2), c(0.3));
        let rates = SVector::<T, 3>::new(c(0.1), c(-0.05), c(0.02));
        r.section("ThreeRpr").forward(
            ThreeRpr,
            &q_a,
            &rates,
            &guess,
            &params,
            &FkOptions::default(),
        );
    }
    r.finish()
}

/// [`report_with`], joints and parameters changed alike.
fn report<T: RealField + Copy>(digits: usize, f: impl Fn(f64) -> f64) -> String {
    report_with::<T>(digits, &f, &f)
}

#[test]
fn a_change_of_one_part_in_a_million_shows() {
    let base = report::<f64>(8, |v| v);
    // Every geometry parameter moved by 1e-6 (relative), the joints not.
    let moved = report_with::<f64>(8, |v| v, |v| v * (1.0 + 1e-6));
    assert_eq!(base.lines().count(), moved.lines().count());
    let changed: Vec<&str> = base
        .lines()
        .zip(moved.lines())
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a)
        .collect();
    // Each leg's pose and each mechanism's pose and J_c show it.
    assert_eq!(changed.iter().filter(|l| l.starts_with("pose:")).count(), 6);
    assert!(changed.iter().any(|l| l.starts_with("  [")), "{changed:?}");
    assert!(!changed.iter().any(|l| l.starts_with("q")), "{changed:?}");
}

#[test]
fn last_bits_do_not_show() {
    let base = report::<f64>(8, |v| v);
    let up = report::<f64>(8, f64::next_up);
    let down = report::<f64>(8, f64::next_down);
    assert_eq!(base, up);
    assert_eq!(base, down);
}

#[test]
fn single_precision_prints_as_double_at_four_digits() {
    // (How many Newton steps each takes is its own: f32 may need one more.)
    let numbers = |text: String| -> Vec<String> {
        text.lines()
            .filter(|l| !l.starts_with("iterations:"))
            .map(str::to_owned)
            .collect()
    };
    assert_eq!(
        numbers(report::<f32>(4, |v| v)),
        numbers(report::<f64>(4, |v| v))
    );
}

#[test]
fn the_report_reads_as_the_math_writes_it() {
    let text = report::<f64>(8, |v| v);
    // The first leg's section and the first mechanism's.
    let sections: Vec<&str> = text.split("\n\n").collect();
    insta::assert_snapshot!("three_rpr_leg", sections[0]);
    insta::assert_snapshot!("three_rpr_forward", sections[3]);
}

#[test]
fn a_solve_from_another_guess_reports_the_same_numbers() {
    // The same forward kinematics computed two ways, from the pose and from
    // a guess 1% off: the answers differ in their last bits, and (apart
    // from the Newton steps each took) the reports not at all.
    let params = general_params();
    let at = |guess: PlanarPose<f64>| {
        let mut r = Report::new();
        for q_a in Q_A {
            r.section("ThreeRpr").forward(
                ThreeRpr,
                &SVector::from(q_a),
                &SVector::<f64, 3>::new(0.1, -0.05, 0.02),
                &guess,
                &params,
                &FkOptions::default(),
            );
        }
        r.finish()
            .lines()
            .filter(|l| !l.starts_with("iterations:"))
            .map(str::to_owned)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        at(PlanarPose::new(1.5, 1.2, 0.3)),
        at(PlanarPose::new(1.515, 1.188, 0.303))
    );
}
