//! The `three_prs` example's numbers: asserted where the mechanism fixes
//! them, and snapshot as the JSON the example prints with `--json`.

use super::report;

#[test]
fn three_prs_report() {
    let j = report::json();
    let poses = j["poses"].as_array().cloned().unwrap_or_default();
    assert_eq!(poses.len(), 3);
    for pose in &poses {
        assert_eq!(pose["status"], "Converged", "{pose}");
    }
    // Level at home, with no parasitic motion; tilted, the centre moves
    // sideways by a millimetre or so.
    assert_eq!(
        poses[0]["parasitic"],
        serde_json::json!({ "x": 0.0, "y": 0.0, "rz": 0.0 })
    );
    let y = poses[1]["parasitic"]["y"].as_f64().unwrap_or(f64::NAN);
    assert!((1e-4..1e-2).contains(&-y), "parasitic y = {y}");
    insta::assert_snapshot!(
        "three_prs_json",
        serde_json::to_string_pretty(&j).unwrap_or_default()
    );
    insta::assert_snapshot!("three_prs_text", report::text(&j));
}
