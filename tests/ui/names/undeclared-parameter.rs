kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(length, 0.0);
    }
}

fn main() {}
