//! Prints the code `leg!` generates for the paper's R-P-R leg.
//!
//! Run with `cargo run --example inspect`.

#[path = "three_rpr/legs.rs"]
#[allow(dead_code)]
mod legs;

fn main() {
    print!("{}", legs::PaperRpr::SOURCE);
}
