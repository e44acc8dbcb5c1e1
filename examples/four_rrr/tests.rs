//! The `four_rrr` example's numbers: asserted where the mechanism fixes
//! them, and snapshot as the JSON the example prints with `--json`.

use super::report;

#[test]
fn four_rrr_report() {
    let j = report::json();
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    assert_eq!(j["degrees_of_freedom"], 3);
    assert_eq!(j["forward_kinematics"]["status"], "Converged");
    assert_eq!(j["forward_kinematics"]["pose"], j["pose"]);
    // A millirad of disagreement is reported, with a residual of its order.
    let bad = &j["inconsistent"];
    assert_eq!(bad["status"], "Inconsistent");
    assert!((1e-5..1e-3).contains(&f(&bad["residual"])), "{bad}");
    // The preload changes the torques by a multiple of the internal
    // direction only.
    let st = &j["statics"];
    for i in 0..4 {
        let change = f(&st["torques_preloaded"][i]) - f(&st["torques"][i]);
        let along = f(&st["preload"]) * f(&j["internal_direction"][i]);
        assert!(
            (change - along).abs() < 1e-9,
            "motor {i}: {change} against {along}"
        );
    }
    // The 3-RRR of the first three legs passes a Type II singularity on the
    // sweep; the fourth leg keeps the 4-RRR well away from one.
    let sweep = &j["type_two_sweep"];
    assert!(f(&sweep["three_rrr"]["min_sigma"]) < 1e-3, "{sweep}");
    assert!(f(&sweep["four_rrr"]["min_sigma"]) > 0.05, "{sweep}");
    insta::assert_snapshot!(
        "four_rrr_json",
        serde_json::to_string_pretty(&j).unwrap_or_default()
    );
    insta::assert_snapshot!("four_rrr_text", report::text(&j));
}
