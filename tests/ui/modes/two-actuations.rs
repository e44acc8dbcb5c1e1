kinematics::leg! {
    planar leg Strut {
        revolute theta about z;
        prismatic rho along x, active, branch(positive), passive;
    }
}

fn main() {}
