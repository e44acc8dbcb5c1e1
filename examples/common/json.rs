// The numbers of the report examples as JSON, rounded so that the output
// does not depend on the last bits of `sin`, and the rows of a matrix back
// as text.

use nalgebra::SMatrix;
use serde_json::{Value, json};

/// Rounded to 10 decimals (and never `-0`).
pub(crate) fn r(v: f64) -> f64 {
    let x = (v * 1e10).round() / 1e10;
    if x == 0.0 { 0.0 } else { x }
}

/// A matrix as its rounded rows (a vector as one column's entries).
pub(crate) fn matrix<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Value {
    if C == 1 {
        return Value::Array(m.iter().map(|x| json!(r(*x))).collect());
    }
    Value::Array(
        m.row_iter()
            .map(|row| Value::Array(row.iter().map(|x| json!(r(*x))).collect()))
            .collect(),
    )
}

/// The rows of a JSON matrix as `    J_c[name] = [+a, +b, …]` lines.
#[allow(dead_code)]
pub(crate) fn rows_text(rows: &Value, names: &[&str]) -> String {
    let mut out = String::new();
    for (name, row) in names.iter().zip(rows.as_array().into_iter().flatten()) {
        let row: Vec<String> = row
            .as_array()
            .into_iter()
            .flatten()
            .map(|v| format!("{:+.4}", v.as_f64().unwrap_or(f64::NAN)))
            .collect();
        out += &format!("    J_c[{name:>2}] = [{}]\n", row.join(", "));
    }
    out
}
