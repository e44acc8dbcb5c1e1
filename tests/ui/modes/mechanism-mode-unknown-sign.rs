kinematics::leg! {
    planar leg Arm {
        param shoulder;
        translate(shoulder, 0.0);
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
    }
}

kinematics::mechanism! {
    planar mechanism FiveBar {
        legs: Arm(b: left), Arm(b: positive);
        task: x, y;
    }
}

fn main() {}
