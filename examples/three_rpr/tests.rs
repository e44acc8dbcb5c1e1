//! The main example's numbers: asserted where the paper and docs/math.md fix them,
//! and snapshot as the JSON the example prints with `--json`.

use super::report;

#[test]
fn three_rpr_report() {
    let j = report::json();
    let paper = &j["paper"];
    assert_eq!(paper["leg1_pose_eq49"]["x"], 1.5);
    assert_eq!(paper["leg1_pose_eq49"]["y"], 2.5980762114);
    let phi = paper["leg1_pose_eq49"]["phi"].as_f64().unwrap_or(f64::NAN);
    assert!(
        (phi - core::f64::consts::FRAC_PI_3).abs() < 1e-10,
        "φ = {phi}"
    );
    assert_eq!(paper["bases"][1], serde_json::json!([2.0, 0.0]));
    assert_eq!(paper["bases"][2], serde_json::json!([2.0, 3.4641016151]));
    let fk = &paper["forward_kinematics"];
    assert_eq!(fk["status"], "Singular");
    assert_eq!(fk["pose"], paper["leg1_pose_eq49"]);
    assert_eq!(paper["diagnosis"]["rank_b_p"], 5);
    assert_eq!(
        paper["diagnosis"]["rotation_centre"],
        serde_json::json!([1.0, 1.7320508076])
    );
    let general = &j["general"];
    assert_eq!(general["forward_kinematics"]["status"], "Converged");
    assert_eq!(
        general["forward_kinematics"]["pose"],
        serde_json::json!({ "x": 1.5, "y": 1.2, "phi": 0.3 })
    );
    let cond = general["singularity"]["type_two_condition"]
        .as_f64()
        .unwrap_or(f64::NAN);
    assert!(
        (10.0..=50.0).contains(&cond),
        "docs/math.md: cond(B_p) ≈ 10-50 here, got {cond}"
    );
    insta::assert_snapshot!(
        "three_rpr_json",
        serde_json::to_string_pretty(&j).unwrap_or_default()
    );
    insta::assert_snapshot!("three_rpr_text", report::text(&j));
}
