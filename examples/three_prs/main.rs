//! A 3-PRS spindle head: closure on the whole pose, task `(z, rx, ry)`, and
//! the parasitic motion `(x, y, rz)` that comes with every tilt.
//!
//! `cargo run --example three_prs` prints the numbers for a person;
//! `cargo run --example three_prs -- --json` prints the same as JSON.

#[path = "../common/cli.rs"]
mod cli;
#[path = "../common/json.rs"]
mod json;
// The mechanism: `tests/fixtures/src/three_prs.rs`, shared with the tests.
use fixtures::three_prs as mechanism;
mod report;

#[cfg(test)]
mod tests;

fn main() {
    cli::print(&report::json(), report::text);
}
