kinematics::leg! {
    spatial leg L {
        param a;
        revolute q1 about (a, 0, 1);
        translate(a, 0, 0);
    }
}

fn main() {}
