//! Runtime of the kinematics code generator.
//!
//! The `leg!` macro of `kinematics-macros` expands each leg declaration into
//! closed-form code that implements [`Leg`]. This crate holds that trait, the
//! pose types it returns and the task spaces it lives in. It is `no_std`
//! (nalgebra with `libm`), allocates nothing and has no panicking paths.
//!
//! The closed-loop assembly of several legs into a parallel manipulator builds
//! on [`Leg`] and lives here too.
#![cfg_attr(not(feature = "std"), no_std)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod leg;
mod pose;

pub use leg::{
    Joint, JointKind, Leg, LegKinematics, Planar, PoseOf, SpaceKind, Spatial, TaskSpace,
};
pub use pose::{PlanarPose, SpatialPose};

/// Paths used by generated code. Not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use nalgebra;
}
