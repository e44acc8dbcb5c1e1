// The switch every report example has: the numbers as JSON with `--json`,
// else as text for a person.

use serde_json::Value;

/// Prints `json` with `--json` on the command line, else `text(json)`.
pub(crate) fn print(json: &Value, text: impl FnOnce(&Value) -> String) {
    if std::env::args().any(|a| a == "--json") {
        match serde_json::to_string_pretty(json) {
            Ok(s) => println!("{s}"),
            Err(e) => eprintln!("could not format the report: {e}"),
        }
    } else {
        print!("{}", text(json));
    }
}
