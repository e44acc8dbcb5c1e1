// The numbers the `four_rrr` example prints, computed once, rendered as
// text or JSON.

use kinematics::DifferentialOptions;
use kinematics::{FkOptions, IkOptions, Kinematics, PlanarPose};
use nalgebra::{Vector3, Vector4};
use serde_json::{Value, json};

use super::json::{matrix, r};
use super::mechanism::*;

fn planar(p: &PlanarPose<f64>) -> Value {
    json!({ "x": r(p.x), "y": r(p.y), "phi": r(p.phi) })
}

/// The pose the example works at, m and rad.
pub(crate) const POSE: [f64; 3] = [0.05, -0.03, 0.1];
/// How far the fourth motor is moved off agreement, rad.
pub(crate) const DISAGREEMENT: f64 = 1e-3;
/// The platform wrench held: force (N) and moment (N·m).
pub(crate) const WRENCH: [f64; 3] = [10.0, 0.0, 1.0];
/// The antagonistic preload added, N·m along the internal direction.
pub(crate) const PRELOAD: f64 = 2.0;

/// Every number of the report.
pub(crate) fn json() -> Value {
    let params = params();
    let x = PlanarPose::new(POSE[0], POSE[1], POSE[2]);
    let fk_options = FkOptions::default();
    let error = |e: &dyn std::fmt::Display| json!({ "error": e.to_string() });
    let ik = match FourRrr::inverse_kinematics(&x, &seed(), &params, &IkOptions::default()) {
        Ok(ik) => ik,
        Err(e) => return error(&e),
    };
    let q_a = FourRrr::active(&ik.q_c);
    let fk =
        match FourRrr::forward_kinematics(&q_a, &FourRrr::passive(&seed()), &params, &fk_options) {
            Ok(fk) => fk,
            Err(e) => return error(&e),
        };
    let d = match FourRrr::differential(&fk.q_c, None, &params, &DifferentialOptions::default()) {
        Ok(d) => d,
        Err(e) => return error(&e),
    };
    let inverse = match d.inverse_jacobian(&DifferentialOptions::default()) {
        Ok(i) => i,
        Err(e) => return error(&e),
    };
    // The internal direction: the forbidden projector's range, signed so
    // that its first component is positive.
    let Some(actuation) = d.actuation else {
        return json!({ "error": "the actuators are not redundant" });
    };
    let p = actuation.forbidden;
    let column = (0..4)
        .map(|i| p.column(i).into_owned())
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or_else(Vector4::zeros);
    let mut internal = column.normalize();
    if internal[0] < 0.0 {
        internal = -internal;
    }

    // The fourth motor off by a millirad.
    let mut off = q_a;
    off[3] += DISAGREEMENT;
    let inconsistent =
        match FourRrr::forward_kinematics(&off, &FourRrr::passive(&fk.q_c), &params, &fk_options) {
            Ok(out) => {
                let correction =
                    FourRrr::differential(&out.q_c, None, &params, &DifferentialOptions::default())
                        .ok()
                        .and_then(|d| d.actuation)
                        .map_or_else(Vector4::zeros, |a| a.position_correction);
                json!({
                    "motors": matrix(&off),
                    "status": format!("{:?}", out.status),
                    "residual": r(out.residual),
                    "pose": planar(&out.pose),
                    "position_correction": matrix(&correction),
                })
            }
            Err(e) => error(&e),
        };

    let wrench = Vector3::from(WRENCH);
    let torques = inverse.torques(&wrench, &Vector4::zeros());
    let preloaded = inverse.torques(&wrench, &(internal * PRELOAD));

    json!({
        "geometry": { "base_radius": BASE_RADIUS, "platform_radius": PLATFORM_RADIUS, "link": LINK },
        "pose": planar(&x),
        "motors": matrix(&q_a),
        "forward_kinematics": {
            "status": format!("{:?}", fk.status),
            "iterations": fk.iterations,
            "pose": planar(&fk.pose),
        },
        "degrees_of_freedom": d.degrees_of_freedom(),
        "jacobian_rows_x_y_phi": matrix(&d.jacobian),
        "internal_direction": matrix(&internal),
        "inverse_jacobian": matrix(&inverse.matrix),
        "inconsistent": inconsistent,
        "statics": {
            "wrench": WRENCH,
            "torques": matrix(&torques),
            "preload": PRELOAD,
            "torques_preloaded": matrix(&preloaded),
        },
        "type_two_sweep": sweep(),
    })
}

/// Where the sweep of [`sweep`] ends: the platform translated, level.
pub(crate) const SWEEP_TO: [f64; 2] = [0.33, 0.286];

/// `σ_min(B_p)`, the distance to a Type II singularity, along the straight
/// translation of the level platform from the centre to [`SWEEP_TO`], for
/// the 4-RRR and for the 3-RRR of its first three legs: the smallest over
/// the sweep and where it is.
fn sweep() -> Value {
    let (four, three) = (params(), three_params());
    let steps = 300;
    let mut worst = [(f64::INFINITY, 0.0); 2];
    let mut start = seed();
    for k in 0..=steps {
        let s = k as f64 / steps as f64;
        let x = PlanarPose::new(SWEEP_TO[0] * s, SWEEP_TO[1] * s, 0.0);
        let Some(q_a) = motor_angles(&x) else {
            continue;
        };
        let Ok(fk) = FourRrr::forward_kinematics(
            &q_a,
            &FourRrr::passive(&start),
            &four,
            &FkOptions::default(),
        ) else {
            continue;
        };
        start = fk.q_c;
        let s4 = FourRrr::singularities(&fk.q_c, &four).type_two.sigma_min;
        // The 3-RRR at the same motor angles of its legs: its joints are
        // the 4-RRR's first nine.
        let q_c3 = nalgebra::SVector::<f64, 9>::from_fn(|i, _| fk.q_c[i]);
        let s3 = ThreeOfFour::singularities(&q_c3, &three).type_two.sigma_min;
        for (w, sigma) in worst.iter_mut().zip([s4, s3]) {
            if sigma < w.0 {
                *w = (sigma, s);
            }
        }
    }
    let at = |s: f64| json!([r(SWEEP_TO[0] * s), r(SWEEP_TO[1] * s)]);
    json!({
        "from": [0.0, 0.0], "to": SWEEP_TO, "phi": 0.0, "steps": steps,
        "four_rrr": { "min_sigma": r(worst[0].0), "at": at(worst[0].1) },
        "three_rrr": { "min_sigma": r(worst[1].0), "at": at(worst[1].1) },
    })
}

/// The same numbers, for a person.
pub(crate) fn text(j: &Value) -> String {
    if let Some(e) = j.get("error") {
        return format!("4-RRR: {e}\n");
    }
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let list = |v: &Value, digits: usize| {
        let items: Vec<String> = v
            .as_array()
            .into_iter()
            .flatten()
            .map(|x| format!("{:+.*}", digits, f(x)))
            .collect();
        format!("[{}]", items.join(", "))
    };
    let pose = |p: &Value| {
        format!(
            "x = {:.6} m, y = {:.6} m, φ = {:.6} rad",
            f(&p["x"]),
            f(&p["y"]),
            f(&p["phi"])
        )
    };
    let g = &j["geometry"];
    let mut out = format!(
        "4-RRR: base joints on a circle of radius {} m, platform joints on one of {} m, links {} m\n  4 motors, {} degrees of freedom: one motor is redundant\n",
        g["base_radius"], g["platform_radius"], g["link"], j["degrees_of_freedom"]
    );
    let fk = &j["forward_kinematics"];
    out += &format!(
        "\nAt {}:\n  motor angles (rad) {}\n  forward kinematics: {} in {} iterations, {}\n",
        pose(&j["pose"]),
        list(&j["motors"], 6),
        fk["status"].as_str().unwrap_or("?"),
        fk["iterations"],
        pose(&fk["pose"])
    );
    for (name, row) in ["x", "y", "φ"]
        .iter()
        .zip(j["jacobian_rows_x_y_phi"].as_array().into_iter().flatten())
    {
        out += &format!("  J_c[{name}] = {}\n", list(row, 4));
    }
    out += &format!(
        "  motor motion that would open the loop (the internal direction): {}\n",
        list(&j["internal_direction"], 4)
    );
    for (i, row) in j["inverse_jacobian"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        out += &format!("  J_inv[motor {}] = {}\n", i + 1, list(row, 4));
    }
    let bad = &j["inconsistent"];
    out += &format!(
        "\nMotor 4 off by 1 mrad: {} (least-squares residual {:.3e}), {}\n  correction that brings the motors back into agreement (rad): {}\n",
        bad["status"].as_str().unwrap_or("?"),
        f(&bad["residual"]),
        pose(&bad["pose"]),
        list(&bad["position_correction"], 6)
    );
    let st = &j["statics"];
    out += &format!(
        "\nHolding the wrench F = {} (N, N, N·m):\n  minimum-norm motor torques (N·m) {}\n  with {} N·m of antagonistic preload {}\n",
        list(&st["wrench"], 1),
        list(&st["torques"], 4),
        f(&st["preload"]),
        list(&st["torques_preloaded"], 4)
    );
    let sw = &j["type_two_sweep"];
    let at = |v: &Value| list(v, 4);
    out += &format!(
        "\nType II singularity, level platform moved from {} to {} m ({} steps):\n  3-RRR (the first three legs): smallest σ_min(B_p) {:.3e} at {}\n  4-RRR: smallest σ_min(B_p) {:.4} at {}\n",
        at(&sw["from"]),
        at(&sw["to"]),
        sw["steps"],
        f(&sw["three_rrr"]["min_sigma"]),
        at(&sw["three_rrr"]["at"]),
        f(&sw["four_rrr"]["min_sigma"]),
        at(&sw["four_rrr"]["at"])
    );
    out
}
