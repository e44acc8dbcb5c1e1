kinematics::leg! {
    spatial leg L {
        prismatic d along (0, 0, 0);
    }
}

fn main() {}
