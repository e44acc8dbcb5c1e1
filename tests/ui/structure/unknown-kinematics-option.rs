kinematics::leg! {
    #[kinematics(path = ::kinematics)]
    planar leg L {
        revolute q1 about z;
    }
}

fn main() {}
