kinematics::leg! {
    planar leg Strut {
        revolute theta about z, limits(1.5, -1.5);
        prismatic rho along x, active;
    }
}

fn main() {}
