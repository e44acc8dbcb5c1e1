kinematics::leg! {
    planar leg L {
        prismatic d along z;
    }
}

fn main() {}
