//! A leg generated against this crate directly (not the facade), used
//! through the `Leg` trait alone.

use kinematics_runtime::{Leg, PlanarPose};
use nalgebra::{SMatrix, SVector, Vector2};

kinematics_macros::leg! {
    /// A planar 2R arm with unit links.
    #[kinematics(crate = kinematics_runtime)]
    planar leg TwoR {
        revolute q1 about z, active;
        translate(1.0, 0.0);
        revolute q2 about z, active;
        translate(1.0, 0.0);
    }
}

/// Code that knows only the trait: the end point and its Jacobian columns.
fn tip<L: Leg<3, N, Space = kinematics_runtime::Planar>, const N: usize>(
    q: &SVector<f64, N>,
    params: &L::Params<f64>,
) -> (PlanarPose<f64>, SMatrix<f64, 3, N>) {
    (L::pose(q, params), L::jacobian(q, params))
}

#[test]
fn two_r_arm_through_the_trait() {
    let q = Vector2::new(0.3, 0.4);
    let (pose, jac) = tip::<TwoR, 2>(&q, &());
    assert!((pose.x - (0.3f64.cos() + 0.7f64.cos())).abs() < 1e-15);
    assert!((pose.y - (0.3f64.sin() + 0.7f64.sin())).abs() < 1e-15);
    assert!((pose.phi - 0.7).abs() < 1e-15);
    assert!((jac[(0, 1)] + 0.7f64.sin()).abs() < 1e-15);
    assert_eq!(<TwoR as Leg<_, _>>::N_ACTIVE, 2);
}
