kinematics::leg! {
    planar leg Arm {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z, branch(up);
        translate(1.0, 0.0);
    }
}

fn main() {}
