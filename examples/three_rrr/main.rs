//! A 3-RRR planar parallel robot actuated at the base.
//!
//! `cargo run --example three_rrr`

// The mechanism: `tests/fixtures/src/three_rrr.rs`, shared with the tests.
use fixtures::three_rrr as mechanism;
#[path = "../common/report.rs"]
mod report;

use mechanism::*;

fn main() {
    report::print_report(
        ThreeRrr,
        "3-RRR",
        &pose([0.7, 0.4, 0.6]),
        &seed(),
        &params(),
        &nalgebra::Vector3::new(0.1, -0.2, 0.3),
    );
}
