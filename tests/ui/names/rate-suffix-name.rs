kinematics::leg! {
    planar leg L {
        revolute q_dot_dot about z;
    }
}

fn main() {}
