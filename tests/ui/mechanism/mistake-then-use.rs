// A mistake in the declaration is the one error: the mechanism's type is
// still there for the code that uses it.
kinematics::leg! {
    planar leg Rr {
        revolute a about z, active;
        translate(1.0, 0.0);
        revolute b about z;
        translate(1.0, 0.0);
    }
}

kinematics::mechanism! {
    pub planar mechanism FiveBar {
        legs: Rr, Rr;
        task: x, yy;
    }
}

fn build() -> FiveBar {
    FiveBar
}

fn main() {
    let _ = build();
}
