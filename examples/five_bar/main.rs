//! A planar five-bar, task `(x, y)`.
//!
//! `cargo run --example five_bar`

// The mechanism: `tests/fixtures/src/five_bar.rs`, shared with the tests.
use fixtures::five_bar as mechanism;
#[path = "../common/report.rs"]
mod report;

use mechanism::*;

fn main() {
    report::print_report(
        FiveBar,
        "five-bar",
        &pose([0.6, 0.5]),
        &seed(),
        &params(),
        &nalgebra::Vector2::new(0.2, -0.1),
    );
}
