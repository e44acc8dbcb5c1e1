kinematics::leg! {
    planar leg Rr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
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

// 6 closure equations for 6 passive joints and 3 actuators for 3 task rows,
// but the second leg's 4 passive joints meet the others only on its own 3
// rows: never all determined.
kinematics::mechanism! {
    planar mechanism Crowded {
        legs: Rr, Rrrrr, Rr;
        task: x, y, phi;
    }
}

fn main() {}
