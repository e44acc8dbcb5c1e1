//! Runtime of the kinematics code generator.
//!
//! The `leg!` macro of `kinematics-macros` expands each leg declaration into
//! closed-form code that implements [`Leg`]; `mechanism!` assembles legs into
//! a parallel manipulator that implements [`Mechanism`], whose provided
//! methods are the closed-loop kinematics: forward kinematics, `J_c`, `J̇_c`,
//! inverse kinematics and the singularity report. Everything is `no_std`
//! (nalgebra with `libm`), allocation-free, sized at compile time, and
//! bounded: every iteration has a cap and every failure a typed outcome.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod block_qr;
mod closure;
pub mod control;
mod error;
mod leg;
pub mod linalg;
mod mechanism;
mod pose;
mod solve;
mod tracker;

pub use closure::{Closure, ClosureRates, LegSlot};
pub use control::Control;
pub use error::{Input, KinematicsError};
pub use leg::{
    Joint, JointKind, JointTrig, Leg, LegKinematics, Planar, PoseOf, SpaceKind, Spatial, TaskSpace,
};
pub use mechanism::{Differential, LegConditioning, Mechanism, SingularityReport};
pub use pose::{PlanarPose, SpatialPose, TaskPose, log_so3, wrap_angle};
pub use solve::{
    FkOptions, FkStatus, ForwardKinematics, IkOptions, IkStatus, InverseKinematics, LegIk, LegsIk,
    SVD_MARGIN,
};
pub use tracker::Tracker;

/// Paths used by generated code. Not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use crate::closure::{
        assemble_rates, closure_first, closure_leg, leg_rates, put, slice, slice_trig,
    };
    pub use crate::solve::{leg_ik, leg_jacobian_conditioning};
    pub use nalgebra;

    /// Concatenates the joints' `active` flags of each leg, in leg order.
    pub const fn concat_flags<const NC: usize>(legs: &[&[bool]]) -> [bool; NC] {
        let mut out = [false; NC];
        let mut at = 0;
        let mut l = 0;
        while l < legs.len() {
            let mut j = 0;
            while j < legs[l].len() {
                out[at] = legs[l][j];
                at += 1;
                j += 1;
            }
            l += 1;
        }
        out
    }

    /// The indices where `flags` equals `want`; evaluated at compile time,
    /// where a count mismatch is a compile error.
    pub const fn indices<const NC: usize, const K: usize>(
        flags: &[bool; NC],
        want: bool,
    ) -> [usize; K] {
        let mut out = [0; K];
        let mut k = 0;
        let mut i = 0;
        while i < NC {
            if flags[i] == want {
                out[k] = i;
                k += 1;
            }
            i += 1;
        }
        out
    }

    /// The leg with the smallest `σ_min`.
    pub fn worst_leg<T: nalgebra::RealField + Copy, const NL: usize>(
        legs: &[crate::linalg::Conditioning<T>; NL],
    ) -> crate::mechanism::LegConditioning<T> {
        let mut worst = 0;
        for (i, c) in legs.iter().enumerate() {
            if c.sigma_min < legs[worst].sigma_min {
                worst = i;
            }
        }
        crate::mechanism::LegConditioning {
            leg: worst,
            conditioning: legs[worst],
        }
    }
}
