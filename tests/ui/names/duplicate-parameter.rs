kinematics::leg! {
    planar leg L {
        param a, a;
        revolute q1 about z;
        translate(a, 0.0);
    }
}

fn main() {}
