kinematics::leg! {
    planar leg Rrr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
        revolute c about z;
    }
}

// Two legs of one active and two passive joints each, closing on (x, y):
// 2 equations for 4 passive joints.
kinematics::mechanism! {
    planar mechanism Loose {
        legs: Rrr, Rrr;
        task: x, y;
    }
}

fn main() {}
