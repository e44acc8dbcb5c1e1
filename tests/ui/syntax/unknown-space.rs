kinematics::leg! {
    cylindrical leg L {
        revolute q1 about z;
    }
}

fn main() {}
