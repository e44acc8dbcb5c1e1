kinematics::leg! {
    planar leg L {
        translate(1.0, 0.0);
    }
}

fn main() {}
