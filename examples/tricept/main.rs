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
mod mechanism;
mod report;

fn main() {
    cli::print(&report::json(), report::text);
}
