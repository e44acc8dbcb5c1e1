kinematics::leg! {
    spatial leg L {
        frame(rpy = (0.0, 0.0, 1.0), quat = (1.0, 0.0, 0.0, 0.0));
        revolute theta about z;
    }
}

fn main() {}
