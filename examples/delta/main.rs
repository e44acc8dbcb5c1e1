//! A Delta robot, task = position of the travelling plate.
//!
//! `cargo run --example delta`

// The mechanism: `tests/fixtures/src/delta.rs`, shared with the tests.
use fixtures::delta as mechanism;
#[path = "../common/report.rs"]
mod report;

use mechanism::*;

fn main() {
    report::print_report(
        Delta,
        "Delta",
        &pose([0.6, 0.4, 0.5]),
        &seed(),
        &params(),
        &nalgebra::Vector3::new(0.5, -0.2, 0.3),
    );
}
