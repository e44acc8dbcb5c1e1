//! A 4-RRR planar robot, actuated redundantly: four motors for three
//! degrees of freedom. Forward kinematics when the motors agree and when
//! they do not, the inverse Jacobian, the motor torques for a platform
//! wrench with an antagonistic preload, and the Type II singularity the
//! fourth motor removes from the 3-RRR it is added to.
//!
//! `cargo run --example four_rrr` prints the numbers for a person;
//! `cargo run --example four_rrr -- --json` prints the same as JSON.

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
