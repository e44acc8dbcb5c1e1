//! A planar five-bar, task `(x, y)`.
//!
//! `cargo run --example five_bar`

mod mechanism;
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
