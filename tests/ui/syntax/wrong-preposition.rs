kinematics::leg! {
    planar leg L {
        revolute q1 along z;
    }
}

fn main() {}
