//! A 3-PRS spindle head: closure on the whole pose, task `(z, rx, ry)`, and
//! the parasitic motion `(x, y, rz)` that comes with every tilt.
//!
//! `cargo run --example three_prs` prints the numbers for a person;
//! `cargo run --example three_prs -- --json` prints the same as JSON.

mod mechanism;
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
