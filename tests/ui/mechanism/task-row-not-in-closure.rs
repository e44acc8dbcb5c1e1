kinematics::leg! {
    planar leg Rr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
    }
}

kinematics::mechanism! {
    planar mechanism FiveBar {
        legs: Rr, Rr;
        closure: x, y;
        task: x, phi;
    }
}

fn main() {}
