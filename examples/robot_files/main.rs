//! Robots read from their description files at compile time: a UR5 arm
//! from URDF (`examples/robots/ur5.urdf`) and the Stewart-Gough platform of
//! `examples/stewart` from MJCF (`examples/robots/stewart.xml`), each next
//! to the same robot written in the leg language.
//!
//! `cargo run --example robot_files`

// The mechanism: `tests/fixtures/src/robot_files.rs`, shared with the tests.
use fixtures::robot_files as mechanism;
// The Stewart platform: `tests/fixtures/src/stewart.rs`, shared with the tests.
use fixtures::stewart;

use kinematics::prelude::*;
use kinematics::{DifferentialOptions, FkOptions, IkOptions, SpatialPose};
use mechanism::{StewartFromFile, Ur5};
use nalgebra::{SVector, Vector3};

fn main() {
    println!("UR5, from examples/robots/ur5.urdf:");
    for joint in Ur5::JOINTS {
        let travel = joint.limits.map_or("no limits".to_owned(), |l| {
            format!("{} to {}", l.lower, l.upper)
        });
        println!("  {:<20} {:?}, {travel}", joint.name, joint.kind);
    }
    let q = SVector::<f64, 6>::new(0.3, -1.2, 1.4, -0.2, 1.57, 0.0);
    let tool = Ur5::pose(&q, &());
    println!(
        "  tool at q = {:?}: {:.6?}",
        q.as_slice(),
        tool.position.as_slice()
    );

    println!("\nStewart-Gough platform, from examples/robots/stewart.xml:");
    println!(
        "  {} joints, {} active, closing on {} rows; drawn at the joints HOME",
        StewartFromFile::N_JOINTS,
        StewartFromFile::N_ACTIVE,
        StewartFromFile::CLOSURE_ROWS,
    );
    let target = stewart::pose([0.6, 0.4, 0.5, 0.7, 0.3, 0.5]);
    let ik = StewartFromFile::inverse_kinematics(
        &target,
        &StewartFromFile::home(),
        &Default::default(),
        &IkOptions::default(),
    )
    .expect("finite");
    let written = stewart::Stewart::inverse_kinematics(
        &target,
        &stewart::seed(),
        &stewart::params(),
        &IkOptions::default(),
    )
    .expect("finite");
    let q_a = StewartFromFile::active(&ik.q_c);
    let q_a_written = stewart::Stewart::active(&written.q_c);
    println!("  strut lengths at {:.3?}:", target.position.as_slice());
    println!("    read    {:.15?}", q_a.as_slice());
    println!("    written {:.15?}", q_a_written.as_slice());
    let guess = SpatialPose::new(
        target.position + Vector3::new(0.02, -0.01, 0.015),
        *target.rotation.matrix(),
    );
    let fk = StewartFromFile::forward_kinematics_from_pose(
        &q_a,
        &guess,
        &Default::default(),
        &FkOptions::default(),
    )
    .expect("finite");
    println!(
        "  forward kinematics from a guess 2.7 cm off: {:?}, {:.1e} from the target",
        fk.status,
        StewartFromFile::pose_error(&fk.pose, &target).amax()
    );
    let options = DifferentialOptions::default();
    let d = StewartFromFile::differential(&ik.q_c, None, &Default::default(), &options)
        .expect("regular");
    let d_written =
        stewart::Stewart::differential(&written.q_c, None, &stewart::params(), &options)
            .expect("regular");
    println!(
        "  J_c: largest entry {:.3}, largest difference from the written platform's {:.1e}",
        d.jacobian.amax(),
        (d.jacobian - d_written.jacobian).amax()
    );
}
