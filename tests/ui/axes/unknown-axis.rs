kinematics::leg! {
    spatial leg L {
        revolute q1 about w;
    }
}

fn main() {}
