// A mistake in a leg is the one error: the leg's type, parameters and
// joints are still there for the mechanism and the code that use them.
kinematics::leg! {
    planar leg Arm {
        param shoulder;
        translate(shoulder, 0.0);
        revolute a about x, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
    }
}

kinematics::mechanism! {
    planar mechanism FiveBar {
        legs: Arm, Arm;
        task: x, y;
    }
}

fn main() {
    let params = FiveBarParams(ArmParams { shoulder: -0.5 }, ArmParams { shoulder: 0.5 });
    let _: FiveBarJoints<f64> = nalgebra::SVector::zeros();
    let _ = (FiveBar::N_JOINTS, params);
}
