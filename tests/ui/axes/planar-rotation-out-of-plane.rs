kinematics::leg! {
    planar leg L {
        revolute q1 about x;
    }
}

fn main() {}
