//! Prints the code `leg!` generates for the paper's R-P-R leg.
//!
//! Run with `cargo run --example inspect`.

// The legs and mechanisms: `tests/fixtures/src/three_rpr.rs`, shared with the tests.
use fixtures::three_rpr as legs;

fn main() {
    print!("{}", legs::PaperRpr::SOURCE);
}
