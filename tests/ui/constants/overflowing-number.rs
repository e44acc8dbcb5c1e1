kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(1e400, 0.0);
    }
}

fn main() {}
