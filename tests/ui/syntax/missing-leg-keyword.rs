kinematics::leg! {
    planar Rpr {
        revolute q1 about z;
    }
}

fn main() {}
