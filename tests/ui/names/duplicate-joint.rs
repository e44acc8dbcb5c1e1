kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        revolute q1 about z;
    }
}

fn main() {}
