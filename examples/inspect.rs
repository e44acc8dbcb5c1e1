//! Prints the code `leg!` generates for the paper's R-P-R leg.
//!
//! Run with `cargo run --example inspect`.

kinematics::leg! {
    /// The R-P-R leg of the paper's 3-RPR robot (SPEC §10): a base revolute
    /// joint, an actuated prismatic joint between two offsets, and a distal
    /// revolute joint followed by the platform offset.
    pub planar leg PaperRpr {
        param bx, by, x1, x2, x3;
        translate(bx, by);
        revolute theta about z;
        translate(x1, 0.0);
        prismatic rho along x, active;
        translate(x2, 0.0);
        revolute psi about z;
        translate(x3, 0.0);
    }
}

fn main() {
    print!("{}", PaperRpr::SOURCE);
}
