kinematics::leg! {
    #[derive(Debug)]
    planar leg L {
        revolute q1 about z;
    }
}

fn main() {}
