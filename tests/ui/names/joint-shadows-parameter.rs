kinematics::leg! {
    planar leg L {
        param a;
        revolute a about z;
        translate(a, 0.0);
    }
}

fn main() {}
