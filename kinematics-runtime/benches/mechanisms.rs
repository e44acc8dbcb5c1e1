// The benchmarked mechanisms (the general 3-RPR and a 6-UPS Stewart
// platform), shared by the wall-clock and instruction-count benchmarks.
#![allow(dead_code)]

kinematics_macros::leg! {
    /// The general 3-RPR leg.
    #[kinematics(crate = kinematics_runtime)]
    pub planar leg Rpr {
        param bx, by, px, py;
        translate(bx, by);
        revolute theta about z;
        prismatic rho along x, active;
        revolute psi about z;
        translate(-px, -py);
    }
}

kinematics_macros::mechanism! {
    /// The general 3-RPR.
    #[kinematics(crate = kinematics_runtime)]
    pub planar mechanism ThreeRpr {
        legs: Rpr, Rpr, Rpr;
        task: x, y, phi;
    }
}

kinematics_macros::leg! {
    /// The U-P-S leg.
    #[kinematics(crate = kinematics_runtime)]
    pub spatial leg Ups {
        param bx, by, px, py;
        translate(bx, by, 0);
        revolute u1 about x;
        revolute u2 about y;
        prismatic d along z, active;
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-px, -py, 0);
    }
}

kinematics_macros::mechanism! {
    /// A 6-UPS Stewart-Gough platform.
    #[kinematics(crate = kinematics_runtime)]
    pub spatial mechanism Stewart {
        legs: Ups, Ups, Ups, Ups, Ups, Ups;
        task: x, y, z, rx, ry, rz;
    }
}

pub fn rpr_params() -> ThreeRprParams<f64> {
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

pub fn stewart_params() -> StewartParams<f64> {
    let leg = |j: usize| {
        let pair = (j / 2) as f64;
        let sign = if j.is_multiple_of(2) { -1.0 } else { 1.0 };
        let b = (120.0 * pair + 15.0 * sign).to_radians();
        let p = (120.0 * pair + 60.0 * sign).to_radians();
        UpsParams {
            bx: b.cos(),
            by: b.sin(),
            px: 0.5 * p.cos(),
            py: 0.5 * p.sin(),
        }
    };
    StewartParams(leg(0), leg(1), leg(2), leg(3), leg(4), leg(5))
}
