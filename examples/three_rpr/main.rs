//! The paper's example: its 3-RPR at Table 1, and a well-conditioned 3-RPR.
//!
//! `cargo run --example three_rpr` prints the numbers for a person;
//! `cargo run --example three_rpr -- --json` prints the same as JSON.

mod legs;
mod report;

fn main() {
    let json = report::json();
    if std::env::args().any(|a| a == "--json") {
        match serde_json::to_string_pretty(&json) {
            Ok(s) => println!("{s}"),
            Err(e) => eprintln!("could not format the report: {e}"),
        }
    } else {
        print!("{}", report::text(&json));
    }
}
