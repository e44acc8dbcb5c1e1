// Several independent mistakes in one declaration: every one is reported in
// the same build, each at its own token.
kinematics::leg! {
    planar leg L {
        param a, a;
        revolute q1 about x;
        prismatic d along (0, 0, 0);
        revolute q1 about z;
        translate(b, 0.0);
        helical h about z;
    }
}

fn main() {}
