//! The `tricept` example's numbers: asserted where the mechanism fixes
//! them, and snapshot as the JSON the example prints with `--json`.

use super::report;

#[test]
fn tricept_report() {
    let j = report::json();
    let settings = j["settings"].as_array().cloned().unwrap_or_default();
    assert_eq!(settings.len(), 2);
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    for s in &settings {
        assert_eq!(s["status"], "Converged", "{s}");
        // The platform centre is the column's end: as far from the base
        // origin as the column is long.
        let p = &s["position"];
        let distance = (f(&p[0]).powi(2) + f(&p[1]).powi(2) + f(&p[2]).powi(2)).sqrt();
        assert!((distance - f(&s["column_length"])).abs() < 1e-9, "{s}");
        // The column turns the platform about x and y only: no rotation
        // about its own axis.
        assert!(f(&s["rotation_vector"][2]).abs() < 1e-2, "{s}");
    }
    insta::assert_snapshot!(
        "tricept_json",
        serde_json::to_string_pretty(&j).unwrap_or_default()
    );
    insta::assert_snapshot!("tricept_text", report::text(&j));
}
