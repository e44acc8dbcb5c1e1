//! A Tricept: a passive central column constrains the platform to three
//! degrees of freedom, three struts drive them; task `(x, y, z)`, the
//! orientation following the column.
//!
//! `cargo run --example tricept` prints the numbers for a person;
//! `cargo run --example tricept -- --json` prints the same as JSON.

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
