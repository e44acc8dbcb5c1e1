//! The paper's example: its 3-RPR at Table 1, and a well-conditioned 3-RPR.
//!
//! `cargo run --example three_rpr` prints the numbers for a person;
//! `cargo run --example three_rpr -- --json` prints the same as JSON.

#[path = "../common/cli.rs"]
mod cli;
// The legs and mechanisms: `tests/fixtures/src/three_rpr.rs`, shared with the tests.
use fixtures::three_rpr as legs;
mod report;

#[cfg(test)]
mod tests;

fn main() {
    cli::print(&report::json(), report::text);
}
