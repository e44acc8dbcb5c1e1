kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(1.0 / (2.0 - 2.0), 0.0);
    }
}

fn main() {}
