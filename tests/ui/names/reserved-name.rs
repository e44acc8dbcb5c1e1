kinematics::leg! {
    planar leg L {
        revolute q about z;
    }
}

fn main() {}
