// The numbers the `three_rpr` example prints, computed once, rendered as
// text or JSON.

use core::f64::consts::{FRAC_PI_3, PI};

use kinematics::DifferentialOptions;
use kinematics::linalg::Svd;
use kinematics::{FkOptions, FkStatus, IkOptions, Kinematics, PlanarPose};
use nalgebra::{Matrix3, Vector3};
use serde_json::{Value, json};

use super::legs::*;

/// Table 1: each leg's joints `(θ, ρ, ψ)`.
pub(crate) const TABLE_1: [[f64; 3]; 3] = [
    [FRAC_PI_3, 1.0, 0.0],
    [2.0 * PI / 3.0, 1.0, -PI / 3.0],
    [4.0 * PI / 3.0, 1.0, -PI],
];

/// Rounded to 10 decimals, so that the output does not depend on the last
/// bits of the platform's `sin`.
fn r(v: f64) -> f64 {
    let x = (v * 1e10).round() / 1e10;
    if x == 0.0 { 0.0 } else { x }
}

fn vec_json(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|x| json!(r(*x))).collect())
}

fn mat_json(m: &Matrix3<f64>) -> Value {
    Value::Array(
        (0..3)
            .map(|i| vec_json(&[m[(i, 0)], m[(i, 1)], m[(i, 2)]]))
            .collect(),
    )
}

fn pose_json(p: &PlanarPose<f64>) -> Value {
    json!({ "x": r(p.x), "y": r(p.y), "phi": r(p.phi) })
}

fn paper_leg(bx: f64, by: f64) -> PaperRprParams<f64> {
    PaperRprParams {
        bx,
        by,
        x1: 0.5,
        x2: 0.5,
        x3: 1.0,
    }
}

/// The paper's architecture: eq. (49), the bases closure implies, F_c and
/// the diagnosis of its singularity.
fn paper() -> Value {
    // Eq. (49): leg 1 at Table 1, base at the origin.
    let q1 = Vector3::from(TABLE_1[0]);
    let leg1 = PaperRpr::pose(&q1, &paper_leg(0.0, 0.0));

    // Closure puts each base where its leg, at Table 1, meets leg 1's pose:
    // the base is a pure translation at the head of the chain.
    let bases: Vec<[f64; 2]> = TABLE_1
        .iter()
        .map(|q| {
            let p = PaperRpr::pose(&Vector3::from(*q), &paper_leg(0.0, 0.0));
            [leg1.x - p.x, leg1.y - p.y]
        })
        .collect();
    let params = PaperThreeRprParams(
        paper_leg(bases[0][0], bases[0][1]),
        paper_leg(bases[1][0], bases[1][1]),
        paper_leg(bases[2][0], bases[2][1]),
    );

    // F_c for q_a = (1, 1, 1), started from Table 1's passive joints.
    let q_a = Vector3::new(1.0, 1.0, 1.0);
    let q_p = PaperThreeRprPassiveJoints::<f64>::from_fn(|i, _| {
        TABLE_1[i / 2][if i % 2 == 0 { 0 } else { 2 }]
    });
    let fk = PaperThreeRpr::forward_kinematics(&q_a, &q_p, &params, &FkOptions::default());
    let fk = match fk {
        Ok(fk) => fk,
        Err(e) => return json!({ "error": e.to_string() }),
    };

    // The diagnosis: the rank of B_p, its null motion, and where the
    // distal joints are (the leg chain without its last offset).
    let closure = PaperThreeRpr::closure(&fk.q_c, &params);
    let b_p = closure.b_p;
    let svd = Svd::new(b_p);
    let threshold = FkOptions::<f64>::default().singular_threshold;
    let rank = svd
        .singular_values
        .iter()
        .filter(|s| **s >= threshold)
        .count();
    let null = svd.v.column(5).into_owned();
    let w_p = closure.w_p;
    let mut platform = w_p * null;
    if platform[2] < 0.0 {
        platform = -platform;
    }
    let omega = platform[2];
    let centre = [
        fk.pose.x - platform[1] / omega,
        fk.pose.y + platform[0] / omega,
    ];
    let distal: Vec<Value> = [params.0, params.1, params.2]
        .iter()
        .enumerate()
        .map(|(j, p)| {
            let q = fk.q_c.fixed_rows::<3>(3 * j).into_owned();
            let d = PaperRpr::pose(&q, &PaperRprParams { x3: 0.0, ..*p });
            vec_json(&[d.x, d.y])
        })
        .collect();
    json!({
        "leg1_pose_eq49": pose_json(&leg1),
        "bases": bases.iter().map(|b| vec_json(b)).collect::<Vec<_>>(),
        "forward_kinematics": {
            "q_a": vec_json(q_a.as_slice()),
            "status": format!("{:?}", fk.status),
            "pose": pose_json(&fk.pose),
            "iterations": fk.iterations,
            "residual": r(fk.residual),
            "sigma_min_b_p": fk.sigma_min.map(r),
        },
        "diagnosis": {
            "rank_b_p": rank,
            "singular_values_b_p": vec_json(svd.singular_values.as_slice()),
            "distal_joints": distal,
            "null_motion_platform_rate": vec_json((platform / omega).as_slice()),
            "rotation_centre": vec_json(&centre),
        },
    })
}

/// The general 3-RPR at x = (1.5, 1.2, 0.3).
fn general() -> Value {
    let params = general_params();
    let target = PlanarPose::new(1.5, 1.2, 0.3);
    let seed = general_seed();
    let ik = match ThreeRpr::inverse_kinematics(&target, &seed, &params, &IkOptions::default()) {
        Ok(ik) => ik,
        Err(e) => return json!({ "error": e.to_string() }),
    };
    // FK back, from passive joints 0.05 off the IK answer.
    let guess = ThreeRpr::passive(&ik.q_c) + ThreeRprPassiveJoints::<f64>::repeat(0.05);
    let fk = match ThreeRpr::forward_kinematics(&ik.q_a, &guess, &params, &FkOptions::default()) {
        Ok(fk) if fk.status == FkStatus::Converged => fk,
        Ok(fk) => return json!({ "error": format!("FK: {:?}", fk.status) }),
        Err(e) => return json!({ "error": e.to_string() }),
    };
    let q_a_dot = Vector3::new(0.1, -0.2, 0.3);
    let d = match ThreeRpr::differential(
        &fk.q_c,
        Some(&q_a_dot),
        &params,
        &DifferentialOptions::default(),
    ) {
        Ok(d) => d,
        Err(e) => return json!({ "error": e.to_string() }),
    };
    let s = ThreeRpr::singularities(&fk.q_c, &params);
    json!({
        "target": pose_json(&target),
        "inverse_kinematics": {
            "status": format!("{:?}", ik.status),
            "q_c": vec_json(ik.q_c.as_slice()),
            "q_a": vec_json(ik.q_a.as_slice()),
        },
        "forward_kinematics": {
            "status": format!("{:?}", fk.status),
            "pose": pose_json(&fk.pose),
            "iterations": fk.iterations,
            "residual": r(fk.residual),
        },
        "j_c": mat_json(&d.jacobian),
        "q_a_dot": vec_json(q_a_dot.as_slice()),
        "j_c_dot": mat_json(&d.jacobian_dot),
        "platform_rate": vec_json((d.jacobian * q_a_dot).as_slice()),
        "singularity": {
            "type_two_sigma_min": r(s.type_two.sigma_min),
            "type_two_condition": r(s.type_two.condition_number()),
            "type_one_leg": s.type_one.leg,
            "type_one_sigma_min": r(s.type_one.conditioning.sigma_min),
            "type_one_condition": r(s.type_one.conditioning.condition_number()),
        },
    })
}

/// Everything the example reports.
pub(crate) fn json() -> Value {
    json!({ "paper": paper(), "general": general() })
}

fn fmt_vec(v: &Value) -> String {
    match v {
        Value::Array(items) => {
            let parts: Vec<String> = items.iter().map(fmt_vec).collect();
            format!("({})", parts.join(", "))
        }
        Value::Number(n) => format!("{:.4}", n.as_f64().unwrap_or(f64::NAN)),
        other => other.to_string(),
    }
}

/// A residual: rounded to zero in the JSON, so shown as a bound.
fn fmt_residual(v: &Value) -> String {
    match v.as_f64() {
        Some(0.0) => "< 1e-10".to_string(),
        Some(x) => format!("{x:.1e}"),
        None => v.to_string(),
    }
}

fn fmt_pose(p: &Value) -> String {
    format!(
        "(x, y, φ) = ({:.4}, {:.4}, {:.4})",
        p["x"].as_f64().unwrap_or(f64::NAN),
        p["y"].as_f64().unwrap_or(f64::NAN),
        p["phi"].as_f64().unwrap_or(f64::NAN)
    )
}

fn fmt_mat(m: &Value, indent: &str) -> String {
    match m {
        Value::Array(rows) => rows
            .iter()
            .map(|row| format!("{indent}{}", fmt_vec(row)))
            .collect::<Vec<_>>()
            .join("\n"),
        other => other.to_string(),
    }
}

/// The same numbers, for a person.
pub(crate) fn text(j: &Value) -> String {
    let p = &j["paper"];
    let g = &j["general"];
    let fk = &p["forward_kinematics"];
    let dg = &p["diagnosis"];
    let gfk = &g["forward_kinematics"];
    let s = &g["singularity"];
    format!(
        "The paper's 3-RPR (Table 1)\n\
         \x20 leg 1 at Table 1, eq. (49):       {}\n\
         \x20 bases implied by closure:          leg 1 {}, leg 2 {}, leg 3 {}\n\
         \x20 F_c(q_a = {}) from Table 1:   {}\n\
         \x20   status {}, {} iterations, residual {}, σ_min(B_p) {}\n\
         \x20 diagnosis: B_p has rank {} of 6 (singular values {})\n\
         \x20   the distal joints coincide at {}, {}, {}:\n\
         \x20   with the actuators locked the platform turns about {} (null motion ẋ = {}·ω),\n\
         \x20   so F_c(1, 1, 1) is not unique and J_c does not exist here.\n\
         \n\
         A well-conditioned 3-RPR at x = (1.5, 1.2, 0.3)\n\
         \x20 IK: {}, q_a = {}\n\
         \x20     q_c = {}\n\
         \x20 FK back from passive joints 0.05 off: {}, {} iterations, residual {}\n\
         \x20     {}\n\
         \x20 J_c =\n{}\n\
         \x20 J̇_c for q̇_a = {} =\n{}\n\
         \x20 ẋ = J_c q̇_a = {}\n\
         \x20 singularity margins: Type II σ_min(B_p) = {:.4}, cond = {:.2}; Type I worst leg {}: σ_min = {:.4}, cond = {:.2}\n",
        fmt_pose(&p["leg1_pose_eq49"]),
        fmt_vec(&p["bases"][0]),
        fmt_vec(&p["bases"][1]),
        fmt_vec(&p["bases"][2]),
        fmt_vec(&fk["q_a"]),
        fmt_pose(&fk["pose"]),
        fk["status"].as_str().unwrap_or("?"),
        fk["iterations"],
        fmt_residual(&fk["residual"]),
        fmt_residual(&fk["sigma_min_b_p"]),
        dg["rank_b_p"],
        fmt_vec(&dg["singular_values_b_p"]),
        fmt_vec(&dg["distal_joints"][0]),
        fmt_vec(&dg["distal_joints"][1]),
        fmt_vec(&dg["distal_joints"][2]),
        fmt_vec(&dg["rotation_centre"]),
        fmt_vec(&dg["null_motion_platform_rate"]),
        g["inverse_kinematics"]["status"].as_str().unwrap_or("?"),
        fmt_vec(&g["inverse_kinematics"]["q_a"]),
        fmt_vec(&g["inverse_kinematics"]["q_c"]),
        gfk["status"].as_str().unwrap_or("?"),
        gfk["iterations"],
        fmt_residual(&gfk["residual"]),
        fmt_pose(&gfk["pose"]),
        fmt_mat(&g["j_c"], "    "),
        fmt_vec(&g["q_a_dot"]),
        fmt_mat(&g["j_c_dot"], "    "),
        fmt_vec(&g["platform_rate"]),
        s["type_two_sigma_min"].as_f64().unwrap_or(f64::NAN),
        s["type_two_condition"].as_f64().unwrap_or(f64::NAN),
        s["type_one_leg"],
        s["type_one_sigma_min"].as_f64().unwrap_or(f64::NAN),
        s["type_one_condition"].as_f64().unwrap_or(f64::NAN),
    )
}
