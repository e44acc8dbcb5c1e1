kinematics::leg! {
    planar leg L {
        param pi;
        revolute q1 about z;
        translate(pi, 0.0);
    }
}

fn main() {}
