kinematics::leg! {
    planar leg L {
        helical h about z;
        revolute q1 about z;
    }
}

fn main() {}
