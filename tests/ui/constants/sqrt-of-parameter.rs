kinematics::leg! {
    planar leg L {
        param a;
        revolute q1 about z;
        translate(sqrt(a), 0.0);
    }
}

fn main() {}
