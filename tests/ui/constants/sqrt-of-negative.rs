kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(sqrt(-2.0), 0.0);
    }
}

fn main() {}
