// Each number fits in an `f64`, and so does the leg's forward kinematics;
// the written-out inverse squares the offset, which does not.
kinematics::leg! {
    planar leg L {
        prismatic q0 along x, active;
        translate(0.0, 0.1);
        revolute q1 about z, active;
        translate(1e308, 0.1);
    }
}

fn main() {}
