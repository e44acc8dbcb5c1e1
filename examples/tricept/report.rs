// The numbers the `tricept` example prints, computed once, rendered as text
// or JSON.

use kinematics::DifferentialOptions;
use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, Kinematics};
use nalgebra::Vector3;
use serde_json::{Value, json};

use super::json::{matrix, r, rows_text};
use super::mechanism::*;

/// The strut lengths the example reports on, m.
pub(crate) const STRUTS: [[f64; 3]; 2] = [[0.86, 0.84, 0.82], [0.80, 0.88, 0.86]];

/// The home pose's struts, then for each setting of [`STRUTS`] the pose,
/// the column's length and `J_c`, or why there are none.
pub(crate) fn json() -> Value {
    let params = params();
    let home =
        match Tricept::inverse_kinematics(&level(0.8), &seed(), &params, &IkOptions::default()) {
            Ok(ik) if ik.status == IkStatus::Converged => ik,
            Ok(ik) => return json!({ "home": { "status": format!("{:?}", ik.status) } }),
            Err(e) => return json!({ "home": { "error": e.to_string() } }),
        };
    let settings: Vec<Value> = STRUTS
        .iter()
        .map(|s| {
            let q_a = Vector3::from(*s);
            let fk = match Tricept::forward_kinematics(
                &q_a,
                &Tricept::passive(&home.q_c),
                &params,
                &FkOptions::default(),
            ) {
                Ok(fk) if fk.status == FkStatus::Converged => fk,
                Ok(fk) => return json!({ "struts": s, "status": format!("{:?}", fk.status) }),
                Err(e) => return json!({ "struts": s, "error": e.to_string() }),
            };
            let p = fk.pose.position;
            let w = kinematics::log_so3(fk.pose.rotation.matrix());
            let jacobian = match Tricept::differential(
                &fk.q_c,
                None,
                &params,
                &DifferentialOptions::default(),
            ) {
                Ok(d) => matrix(&d.jacobian),
                Err(e) => json!(e.to_string()),
            };
            json!({
                "struts": s,
                "status": "Converged",
                "iterations": fk.iterations,
                "position": [r(p.x), r(p.y), r(p.z)],
                "rotation_vector": [r(w.x), r(w.y), r(w.z)],
                "column_length": r(fk.q_c[2]),
                "jacobian_rows_x_y_z_rx_ry_rz": jacobian,
            })
        })
        .collect();
    json!({
        "geometry": { "base_radius": BASE_RADIUS, "platform_radius": PLATFORM_RADIUS },
        "closure_rows": ["x", "y", "z", "rx", "ry", "rz"],
        "task_rows": ["x", "y", "z"],
        "home": { "height": 0.8, "struts": home.q_a.iter().map(|v| r(*v)).collect::<Vec<_>>() },
        "settings": settings,
    })
}

/// The same numbers, for a person.
pub(crate) fn text(j: &Value) -> String {
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let g = &j["geometry"];
    let home = &j["home"];
    if home.get("struts").is_none() {
        return format!("Tricept: inverse kinematics at home: {home}\n");
    }
    let mut out = format!(
        "Tricept: struts {} m to {} m radius; at home ({} m up) the struts are {} m\n",
        g["base_radius"], g["platform_radius"], home["height"], home["struts"]
    );
    for setting in j["settings"].as_array().into_iter().flatten() {
        let s = &setting["struts"];
        if setting["status"] != "Converged" {
            out += &format!(
                "  struts {s}: forward kinematics {}\n",
                setting.get("error").unwrap_or(&setting["status"])
            );
            continue;
        }
        let (p, w) = (&setting["position"], &setting["rotation_vector"]);
        out += &format!(
            "  struts {s} m: platform at ({:.4}, {:.4}, {:.4}) m, tilted by ({:+.4}, {:+.4}, {:+.2e}) rad, column {:.4} m\n",
            f(&p[0]),
            f(&p[1]),
            f(&p[2]),
            f(&w[0]),
            f(&w[1]),
            f(&w[2]),
            f(&setting["column_length"]),
        );
        out += &rows_text(
            &setting["jacobian_rows_x_y_z_rx_ry_rz"],
            &["x", "y", "z", "rx", "ry", "rz"],
        );
    }
    out
}
