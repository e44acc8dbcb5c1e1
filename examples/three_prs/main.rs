//! A 3-PRS spindle head: closure on the whole pose, task `(z, rx, ry)`, and
//! the parasitic motion `(x, y, rz)` that comes with every tilt.
//!
//! `cargo run --example three_prs`

mod mechanism;

use kinematics::{FkOptions, FkStatus, Kinematics};
use mechanism::*;
use nalgebra::Vector3;

fn main() {
    let params = params();
    let start = home(0.6);
    println!(
        "3-PRS head: rails at radius {BASE_RADIUS} m, platform radius {PLATFORM_RADIUS} m, links {LINK} m"
    );
    println!(
        "  closure rows: x, y, z, rx, ry, rz; task rows: z, rx, ry (rx, ry, rz: the rotation vector, rad)"
    );
    for q_a in [
        Vector3::new(0.2292, 0.2292, 0.2292),
        Vector3::new(0.26, 0.22, 0.21),
        Vector3::new(0.20, 0.25, 0.24),
    ] {
        let fk = match ThreePrs::forward_kinematics(
            &q_a,
            &ThreePrs::passive(&start),
            &params,
            &FkOptions::default(),
        ) {
            Ok(fk) if fk.status == FkStatus::Converged => fk,
            Ok(fk) => {
                println!("  sliders {:.4?}: FK {:?}", q_a.as_slice(), fk.status);
                continue;
            }
            Err(e) => {
                println!("  sliders {:.4?}: FK {e}", q_a.as_slice());
                continue;
            }
        };
        let w = kinematics::log_so3(fk.pose.rotation.matrix());
        let p = fk.pose.position;
        println!(
            "  sliders {:.4?} m: task z = {:.5} m, rx = {:.5}, ry = {:.5} rad; parasitic x = {:+.2e} m, y = {:+.2e} m, rz = {:+.2e} rad",
            q_a.as_slice(),
            p.z,
            w.x,
            w.y,
            p.x,
            p.y,
            w.z,
        );
        let Ok(d) = ThreePrs::differential(&fk.q_c, None, &params, 1e-8) else {
            println!("    J_c: singular here");
            continue;
        };
        for (name, row) in ["x", "y", "z", "rx", "ry", "rz"]
            .iter()
            .zip(d.jacobian.row_iter())
        {
            println!(
                "    J_c[{name:>2}] = {:+.4?}",
                row.iter().copied().collect::<Vec<_>>()
            );
        }
    }
}
