kinematics::leg! {
    spatial leg L {
        param w;
        frame(xyz = (w, 0.0, 0.0), quat = (w, 0.0, 0.0, 1.0));
        revolute theta about z;
    }
}

fn main() {}
