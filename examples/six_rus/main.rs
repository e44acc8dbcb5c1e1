//! A 6-RUS motion-simulator hexapod whose motor frames come from CAD as
//! 4 × 4 transforms, with its working modes declared, driven from poses:
//! inverse kinematics to the motors every cycle, forward kinematics from the
//! last pose to check where they put the platform, and a picture of it.
//!
//! `cargo run --release --example six_rus [output directory]` prints the
//! numbers and writes `six_rus_track.svg` (by default into
//! `examples/pictures/`); `-- --json` prints the numbers as JSON instead.

// The mechanism: `tests/fixtures/src/six_rus.rs`, shared with the tests.
use fixtures::six_rus as mechanism;
mod plot;
mod run;

use kinematics::{DifferentialOptions, FkOptions, IkOptions, Kinematics};
use serde_json::{Value, json};

use mechanism::*;

/// Rounded to 9 decimals, so that the output does not depend on the last
/// bits of `sin`.
fn r(v: f64) -> f64 {
    let x = (v * 1e9).round() / 1e9;
    if x == 0.0 { 0.0 } else { x }
}

/// The numbers of the example: the motor frames, home, and the run.
pub(crate) fn json(samples: &[run::Sample]) -> Value {
    let params = params();
    let frames: Vec<Value> = motor_frames()
        .iter()
        .map(|m| {
            Value::Array(
                m.row_iter()
                    .map(|row| json!(row.iter().map(|v| r(*v)).collect::<Vec<_>>()))
                    .collect(),
            )
        })
        .collect();
    let home = match SixRus::inverse_kinematics(
        &level(HOME_HEIGHT),
        &seed(),
        &params,
        &IkOptions::default(),
    ) {
        Ok(ik) => ik,
        Err(e) => return json!({ "error": e.to_string() }),
    };
    let conditioning =
        SixRus::differential(&home.q_c, None, &params, &DifferentialOptions::default())
            .and_then(|d| d.inverse_jacobian(&DifferentialOptions::default()))
            .map_or(f64::NAN, |inverse| inverse.sigma_min);
    let guess = level(HOME_HEIGHT + 0.01);
    let back =
        SixRus::forward_kinematics_from_pose(&home.q_a, &guess, &params, &FkOptions::default());
    let range = |i: usize| {
        samples
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.motors[i]), hi.max(s.motors[i]))
            })
    };
    json!({
        "crank_m": CRANK,
        "rod_m": ROD,
        "motor_frames": frames,
        "home": {
            "height_m": HOME_HEIGHT,
            "status": format!("{:?}", home.status),
            "motors_rad": home.q_a.iter().map(|v| r(*v)).collect::<Vec<_>>(),
            "elbows_rad": (0..6).map(|j| r(home.q_c[6 * j + 1])).collect::<Vec<_>>(),
            "sigma_min_j_c": r(conditioning),
            "forward_from_1cm_above": back.map_or_else(
                |e| json!(e.to_string()),
                |fk| json!({ "status": format!("{:?}", fk.status), "height_m": r(fk.pose.position.z), "iterations": fk.iterations }),
            ),
        },
        "run": {
            "cycle_s": run::DT,
            "cycles": samples.len(),
            "every_pose_within_1e-9": samples.iter().all(|s| s.error < 1e-9),
            "motor_ranges_rad": (0..6).map(|i| { let (lo, hi) = range(i); [r(lo), r(hi)] }).collect::<Vec<_>>(),
        },
    })
}

#[cfg(test)]
mod tests;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let samples = match run::run() {
        Ok(s) => s,
        Err(e) => return eprintln!("the run stopped: {e}"),
    };
    let report = json(&samples);
    if args.iter().any(|a| a == "--json") {
        match serde_json::to_string_pretty(&report) {
            Ok(s) => println!("{s}"),
            Err(e) => eprintln!("could not format the report: {e}"),
        }
        return;
    }
    let home = &report["home"];
    println!(
        "6-RUS: cranks {CRANK} m, rods {ROD} m; at home ({HOME_HEIGHT} m) the motors are at {} rad, the elbows at {} rad (declared positive), σ_min(J_c) {}",
        home["motors_rad"], home["elbows_rad"], home["sigma_min_j_c"]
    );
    println!(
        "  forward kinematics from a guess 1 cm above: {}",
        home["forward_from_1cm_above"]
    );
    let worst = samples.iter().map(|s| s.error).fold(0.0, f64::max);
    println!(
        "  {} cycles of {} s driven from poses: forward kinematics of the motors within {worst:.1e} of every reference",
        samples.len(),
        run::DT
    );
    let dir = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .cloned()
        .unwrap_or_else(|| "examples/pictures".to_string());
    if let Err(e) = std::fs::create_dir_all(&dir) {
        return eprintln!("cannot create {dir}: {e}");
    }
    let path = format!("{dir}/six_rus_track.svg");
    match plot::write(&path, &samples) {
        Ok(()) => println!("  wrote {path}"),
        Err(e) => eprintln!("  could not write {path}: {e}"),
    }
}
