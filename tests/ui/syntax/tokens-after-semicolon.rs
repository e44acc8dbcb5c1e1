kinematics::leg! {
    planar leg L {
        revolute q1 about z; active
    }
}

fn main() {}
