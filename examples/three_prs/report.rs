// The numbers the `three_prs` example prints, computed once, rendered as
// text or JSON.

use kinematics::DifferentialOptions;
use kinematics::{FkOptions, FkStatus, Kinematics};
use nalgebra::Vector3;
use serde_json::{Value, json};

use super::json::{matrix, r, rows_text};
use super::mechanism::*;

/// The slider positions the example reports on, m: the home pose's, then
/// two that tilt the platform.
pub(crate) const SLIDERS: [[f64; 3]; 3] = [
    [0.2292, 0.2292, 0.2292],
    [0.26, 0.22, 0.21],
    [0.20, 0.25, 0.24],
];

/// Each slider setting: the task coordinates, the parasitic motion and
/// `J_c`, or why there are none.
pub(crate) fn json() -> Value {
    let params = params();
    let start = home(0.6);
    let poses: Vec<Value> = SLIDERS
        .iter()
        .map(|s| {
            let q_a = Vector3::from(*s);
            let fk = match ThreePrs::forward_kinematics(
                &q_a,
                &ThreePrs::passive(&start),
                &params,
                &FkOptions::default(),
            ) {
                Ok(fk) if fk.status == FkStatus::Converged => fk,
                Ok(fk) => return json!({ "sliders": s, "status": format!("{:?}", fk.status) }),
                Err(e) => return json!({ "sliders": s, "error": e.to_string() }),
            };
            let p = fk.pose.position;
            let w = kinematics::log_so3(fk.pose.rotation.matrix());
            let jacobian = match ThreePrs::differential(
                &fk.q_c,
                None,
                &params,
                &DifferentialOptions::default(),
            ) {
                Ok(d) => matrix(&d.jacobian),
                Err(e) => json!(e.to_string()),
            };
            json!({
                "sliders": s,
                "status": "Converged",
                "iterations": fk.iterations,
                "task": { "z": r(p.z), "rx": r(w.x), "ry": r(w.y) },
                "parasitic": { "x": r(p.x), "y": r(p.y), "rz": r(w.z) },
                "jacobian_rows_x_y_z_rx_ry_rz": jacobian,
            })
        })
        .collect();
    json!({
        "geometry": { "base_radius": BASE_RADIUS, "platform_radius": PLATFORM_RADIUS, "link": LINK },
        "closure_rows": ["x", "y", "z", "rx", "ry", "rz"],
        "task_rows": ["z", "rx", "ry"],
        "poses": poses,
    })
}

/// The same numbers, for a person.
pub(crate) fn text(j: &Value) -> String {
    let g = &j["geometry"];
    let mut out = format!(
        "3-PRS head: rails at radius {} m, platform radius {} m, links {} m\n  closure rows: x, y, z, rx, ry, rz; task rows: z, rx, ry (rx, ry, rz: the rotation vector, rad)\n",
        g["base_radius"], g["platform_radius"], g["link"]
    );
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    for pose in j["poses"].as_array().into_iter().flatten() {
        let s = &pose["sliders"];
        if pose["status"] != "Converged" {
            out += &format!(
                "  sliders {s}: {}\n",
                pose.get("error").unwrap_or(&pose["status"])
            );
            continue;
        }
        let (t, p) = (&pose["task"], &pose["parasitic"]);
        out += &format!(
            "  sliders {s} m: task z = {:.5} m, rx = {:.5}, ry = {:.5} rad; parasitic x = {:+.2e} m, y = {:+.2e} m, rz = {:+.2e} rad\n",
            f(&t["z"]),
            f(&t["rx"]),
            f(&t["ry"]),
            f(&p["x"]),
            f(&p["y"]),
            f(&p["rz"]),
        );
        out += &rows_text(
            &pose["jacobian_rows_x_y_z_rx_ry_rz"],
            &["x", "y", "z", "rx", "ry", "rz"],
        );
    }
    out
}
