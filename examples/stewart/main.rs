//! A Stewart-Gough 6-UPS platform, task = spatial pose.
//!
//! `cargo run --example stewart`

// The mechanism: `tests/fixtures/src/stewart.rs`, shared with the tests.
use fixtures::stewart as mechanism;
#[path = "../common/report.rs"]
mod report;

use mechanism::*;

fn main() {
    report::print_report(
        Stewart,
        "Stewart-Gough 6-UPS",
        &pose([0.6, 0.4, 0.5, 0.7, 0.3, 0.5]),
        &seed(),
        &params(),
        &nalgebra::Vector6::new(0.05, -0.02, 0.03, 0.01, -0.04, 0.02),
    );
}
