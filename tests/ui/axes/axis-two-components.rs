kinematics::leg! {
    spatial leg L {
        revolute q1 about (1, 0);
    }
}

fn main() {}
