kinematics::leg! {
    planar leg Rrr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
        revolute c about z;
    }
}

kinematics::leg! {
    planar leg Rrrrr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
        revolute c about z;
        translate(1.0, 0.0);
        revolute d about z;
        translate(1.0, 0.0);
        revolute e about z;
    }
}

kinematics::leg! {
    planar leg Rr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
    }
}

kinematics::leg! {
    planar leg Passive {
        revolute a about z;
        translate(1.0, 0.0);
    }
}

// 9 closure equations for 8 passive joints, but the second leg's 4 passive
// joints meet the others only on its own 3 rows: never all determined.
kinematics::mechanism! {
    planar mechanism Crowded {
        legs: Rrr, Rrrrr, Rr, Passive;
        task: x, y, phi;
    }
}

fn main() {}
