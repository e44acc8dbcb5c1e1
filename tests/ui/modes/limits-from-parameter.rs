kinematics::leg! {
    planar leg Strut {
        param shortest;
        translate(shortest, 0.0);
        revolute theta about z;
        prismatic rho along x, active, limits(shortest, 2.0);
    }
}

fn main() {}
