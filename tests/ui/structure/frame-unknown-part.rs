kinematics::leg! {
    spatial leg L {
        frame(xyz = (0.1, 0.0, 0.0), euler = (0.0, 0.0, 1.0));
        revolute theta about z;
    }
}

fn main() {}
