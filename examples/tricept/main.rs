//! A Tricept: a passive central column constrains the platform to three
//! degrees of freedom, three struts drive them; task `(x, y, z)`, the
//! orientation following the column.
//!
//! `cargo run --example tricept` prints the numbers for a person;
//! `cargo run --example tricept -- --json` prints the same as JSON.

#[path = "../common/cli.rs"]
mod cli;
#[path = "../common/json.rs"]
mod json;
// The mechanism: `tests/fixtures/src/tricept.rs`, shared with the tests.
use fixtures::tricept as mechanism;
mod report;

#[cfg(test)]
mod tests;

fn main() {
    cli::print(&report::json(), report::text);
}
