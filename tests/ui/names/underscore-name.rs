kinematics::leg! {
    planar leg L {
        revolute _q about z;
    }
}

fn main() {}
