// The legs and mechanisms of the paper's example (docs/math.md, "The
// paper's example"), shared by the `three_rpr` example and the tests that
// need the same 3-RPR robots.

kinematics::leg! {
    /// The paper's R-P-R leg: base, R, offset, actuated P, offset, R, offset
    /// along the current x axis.
    pub planar leg PaperRpr {
        param bx, by, x1, x2, x3;
        translate(bx, by);
        revolute theta about z;
        translate(x1, 0.0);
        prismatic rho along x, active, branch(positive);
        translate(x2, 0.0);
        revolute psi about z;
        translate(x3, 0.0);
    }
}

kinematics::leg! {
    /// The general 3-RPR leg: base point, R, actuated P, R, then from the
    /// platform attachment point back to the platform origin.
    pub planar leg Rpr {
        param bx, by, px, py;
        translate(bx, by);
        revolute theta about z;
        prismatic rho along x, active, branch(positive);
        revolute psi about z;
        translate(-px, -py);
    }
}

kinematics::mechanism! {
    /// The paper's 3-RPR (Table 1): bases where closure at Table 1 puts them.
    pub planar mechanism PaperThreeRpr {
        legs: PaperRpr, PaperRpr, PaperRpr;
        task: x, y, phi;
    }
}

kinematics::mechanism! {
    /// A well-conditioned 3-RPR: bases (0, 0), (4, 0), (1.5, 3); platform
    /// points (0, 0), (1, 0), (0.4, 0.8).
    pub planar mechanism ThreeRpr {
        legs: Rpr, Rpr, Rpr;
        task: x, y, phi;
    }
}

/// The well-conditioned 3-RPR's geometry: bases (0, 0), (4, 0), (1.5, 3);
/// platform points (0, 0), (1, 0), (0.4, 0.8).
pub(crate) fn general_params() -> ThreeRprParams<f64> {
    ThreeRprParams(
        RprParams {
            bx: 0.0,
            by: 0.0,
            px: 0.0,
            py: 0.0,
        },
        RprParams {
            bx: 4.0,
            by: 0.0,
            px: 1.0,
            py: 0.0,
        },
        RprParams {
            bx: 1.5,
            by: 3.0,
            px: 0.4,
            py: 0.8,
        },
    )
}

/// Joints near the pose (1.5, 1.2, 0.3): a seed that puts leg IK on the
/// assembly mode every example and test works in.
pub(crate) fn general_seed() -> ThreeRprJoints<f64> {
    ThreeRprJoints::from_column_slice(&[0.7, 1.9, -0.4, 2.6, 3.0, -2.3, -1.4, 1.6, 1.7])
}
