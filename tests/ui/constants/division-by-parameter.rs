kinematics::leg! {
    planar leg L {
        param a;
        revolute q1 about z;
        translate(1.0 / a, 0.0);
    }
}

fn main() {}
