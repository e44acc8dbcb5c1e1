kinematics::leg! {
    planar leg L {
        frame(xyz = (1.0, 0.0, 0.0), rpy = (0.3, 0.0, 1.0));
        revolute theta about z;
    }
}

fn main() {}
