kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        rotate(y, pi / 2);
    }
}

fn main() {}
