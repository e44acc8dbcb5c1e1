kinematics::leg! {
    planar leg Rrr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
        revolute c about z;
    }
}

// A planar 4-RRR: four actuators for the platform's three degrees of freedom.
kinematics::mechanism! {
    planar mechanism FourRrr {
        legs: Rrr, Rrr, Rrr, Rrr;
        task: x, y, phi;
    }
}

fn main() {}
