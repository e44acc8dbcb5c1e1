//! A 4-RRR planar robot, actuated redundantly: four motors for three
//! degrees of freedom. Forward kinematics when the motors agree and when
//! they do not, the inverse Jacobian, the motor torques for a platform
//! wrench with an antagonistic preload, and the Type II singularity the
//! fourth motor removes from the 3-RRR it is added to.
//!
//! `cargo run --example four_rrr` prints the numbers for a person;
//! `cargo run --example four_rrr -- --json` prints the same as JSON.

#[path = "../common/cli.rs"]
mod cli;
#[path = "../common/json.rs"]
mod json;
// The mechanism: `tests/fixtures/src/four_rrr.rs`, shared with the tests.
use fixtures::four_rrr as mechanism;
mod report;

#[cfg(test)]
mod tests;

fn main() {
    cli::print(&report::json(), report::text);
}
