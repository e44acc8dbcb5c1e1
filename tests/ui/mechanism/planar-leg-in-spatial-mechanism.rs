kinematics::leg! {
    planar leg Rpr {
        revolute theta about z;
        translate(0.5, 0.0);
        prismatic rho along x, active;
        revolute psi about z;
        translate(0.3, 0.0);
    }
}

kinematics::leg! {
    spatial leg Ups {
        revolute u1 about x;
        revolute u2 about y;
        prismatic d along z, active;
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
    }
}

kinematics::mechanism! {
    spatial mechanism Mixed {
        legs: Ups, Ups, Rpr, Ups, Ups, Ups;
        task: x, y, z, rx, ry, rz;
    }
}

fn main() {}
