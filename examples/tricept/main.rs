//! A Tricept: a passive central column constrains the platform to three
//! degrees of freedom, three struts drive them; task `(x, y, z)`, the
//! orientation following the column.
//!
//! `cargo run --example tricept`

mod mechanism;

use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, Kinematics};
use mechanism::*;
use nalgebra::Vector3;

fn main() {
    let params = params();
    let home =
        match Tricept::inverse_kinematics(&level(0.8), &seed(), &params, &IkOptions::default()) {
            Ok(ik) if ik.status == IkStatus::Converged => ik,
            Ok(ik) => return println!("IK at home: {:?}", ik.status),
            Err(e) => return println!("IK at home: {e}"),
        };
    println!(
        "Tricept: struts {BASE_RADIUS} m to {PLATFORM_RADIUS} m radius; at home the struts are {:.4?} m",
        home.q_a.as_slice()
    );
    for q_a in [
        Vector3::new(0.86, 0.84, 0.82),
        Vector3::new(0.80, 0.88, 0.86),
    ] {
        let fk = match Tricept::forward_kinematics(
            &q_a,
            &Tricept::passive(&home.q_c),
            &params,
            &FkOptions::default(),
        ) {
            Ok(fk) if fk.status == FkStatus::Converged => fk,
            Ok(fk) => {
                println!("  struts {:.3?}: FK {:?}", q_a.as_slice(), fk.status);
                continue;
            }
            Err(e) => {
                println!("  struts {:.3?}: FK {e}", q_a.as_slice());
                continue;
            }
        };
        let p = fk.pose.position;
        let w = kinematics::log_so3(fk.pose.rotation.matrix());
        println!(
            "  struts {:.3?} m: platform at ({:.4}, {:.4}, {:.4}) m, tilted by ({:+.4}, {:+.4}, {:+.2e}) rad, column {:.4} m",
            q_a.as_slice(),
            p.x,
            p.y,
            p.z,
            w.x,
            w.y,
            w.z,
            fk.q_c[2]
        );
        if let Ok(d) = Tricept::differential(&fk.q_c, None, &params, 1e-8) {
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
}
