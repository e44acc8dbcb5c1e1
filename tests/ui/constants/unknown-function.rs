kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(exp(1.0), 0.0);
    }
}

fn main() {}
