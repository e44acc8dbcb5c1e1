kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate("one", 0.0);
    }
}

fn main() {}
