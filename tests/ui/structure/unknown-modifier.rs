kinematics::leg! {
    planar leg L {
        revolute q1 about z, actuated;
    }
}

fn main() {}
