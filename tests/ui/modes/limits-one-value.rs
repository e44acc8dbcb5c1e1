kinematics::leg! {
    planar leg Strut {
        revolute theta about z;
        prismatic rho along x, active, limits(0.5);
    }
}

fn main() {}
