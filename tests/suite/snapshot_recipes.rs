//! The README's "Snapshot-testing your kinematics", as a user writes it:
//! the kinematics at chosen configurations as a stable report, the
//! declaration as data (`serde`), and the code `leg!` generated. Its
//! snapshots are in `tests/snapshots/snapshot_recipes__*.snap`.

use kinematics::prelude::*;
use kinematics::report::Report;
use kinematics::{FkOptions, PlanarPose};
use nalgebra::Vector2;

kinematics::leg! {
    /// One arm of a five-bar: shoulder on the base line, upper arm 0.4,
    /// elbow, forearm 0.6.
    pub planar leg Arm {
        param shoulder;
        translate(shoulder, 0.0);
        revolute a about z, active;
        translate(0.4, 0.0);
        revolute b about z;
        translate(0.6, 0.0);
    }
}

kinematics::mechanism! {
    /// Shoulders 0.5 apart, elbows out.
    pub planar mechanism FiveBar {
        legs: Arm(b: negative), Arm(b: positive);
        task: x, y;
    }
}

fn params() -> FiveBarParams<f64> {
    FiveBarParams(ArmParams { shoulder: -0.25 }, ArmParams { shoulder: 0.25 })
}

/// The numbers: a leg and the mechanism at configurations that matter to
/// you, 8 significant digits, zeros that are noise printed as `0`.
#[test]
fn the_kinematics_at_chosen_configurations() {
    let mut report = Report::new();
    for q in [[2.0, -1.2], [1.7, -0.8]] {
        report.section("left arm").leg(
            Arm,
            &Vector2::from(q),
            &Vector2::new(0.1, -0.2),
            &params().0,
        );
    }
    report.section("five-bar").forward(
        FiveBar,
        &Vector2::new(2.2, 1.0),
        &Vector2::new(0.1, 0.1),
        &PlanarPose::new(0.0, 0.7, 0.0),
        &params(),
        &FkOptions::default(),
    );
    insta::assert_snapshot!(report.finish());
}

/// The declaration as data: the joints' names, kinds, modes and travel,
/// and the options a controller runs with (the `serde` feature).
#[test]
fn the_declaration_as_data() {
    insta::assert_json_snapshot!("joints", Arm::JOINTS);
    insta::assert_json_snapshot!("fk_options", FkOptions::<f64>::default());
}

/// The code `leg!` generated: pinned, so that an upgrade that changes it
/// shows as a diff to review.
#[test]
fn the_generated_code() {
    insta::assert_snapshot!(Arm::SOURCE);
}
