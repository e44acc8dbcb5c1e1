//! Runtime of the kinematics code generator.
//!
//! The `leg!` macro of `kinematics-macros` expands each leg declaration into
//! closed-form code that implements [`Leg`]; `mechanism!` describes a set of
//! legs on one platform as a [`Mechanism`]. Written once here, for every
//! mechanism: [`Kinematics`] (forward and inverse kinematics, `J_c`, `J̇_c`,
//! the singularity report) and [`Control`] (the operational-space control
//! blocks). Everything is `no_std` (nalgebra with `libm`), allocation-free,
//! sized at compile time, and bounded: every iteration has a cap and every
//! failure a typed outcome. The math, with the paper's equation numbers and
//! its corrections, is `docs/math.md` in the repository.
//!
//! The frames, units, row orders and derivatives every function follows
//! are on one page: [`conventions`].
//!
//! The modules, each depending only on those above it in this list:
//!
//! | module | what |
//! |---|---|
//! | [`scalar`] | sines, cosines and square roots at the scalar type's cost (single-precision in `f32`) |
//! | `error`, `pose` | typed errors; planar and spatial poses and their difference |
//! | [`linalg`] | Householder QR, the closure's block QR, Jacobi SVD |
//! | `stopping` | when Newton stops: a correction's size relative to the values it corrects |
//! | `leg` | the [`Leg`] trait, joint sines and cosines, a leg's own inverse kinematics |
//! | `mechanism` | the [`Mechanism`] description, each leg's place in it, the loop closure, `J_c` and `J̇_c`, the singularity report |
//! | `solve` | forward kinematics (Newton on the closure) and inverse kinematics |
//! | `closed_loop` | [`Kinematics`], the solvers on every mechanism |
//! | [`control`] | N1 and its [`Tracker`] (and [`PoseTracker`], on the pose), N2, the clamp, the control step: [`Control`] |
//! | `report` | with `std`: stable text of a leg's or a mechanism's kinematics, for snapshot tests |
#![cfg_attr(not(feature = "std"), no_std)]
// Unsafe code nowhere but one FPU instruction (`scalar::vsqrt`), allowed
// there with its reason.
#![deny(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod closed_loop;
pub mod control;
pub mod conventions;
mod error;
mod leg;
pub mod linalg;
mod mechanism;
mod pose;
#[cfg(feature = "std")]
pub mod report;
pub mod scalar;
#[cfg(feature = "serde")]
mod serde_rows;
#[cfg(feature = "serde")]
pub use serde_rows::{SerdeScalar, SerdeValue};
mod solve;
mod stopping;

pub use closed_loop::Kinematics;
pub use control::{Control, PoseTracker, Tracker};
pub use error::{Input, KinematicsError};
pub use leg::closed_form;
pub use leg::{
    Branch, IkOptions, Joint, JointKind, JointTrig, Leg, LegConditioning, LegIk, LegKinematics,
    LegsIk, Limits, OutsideLimits, Planar, PoseOf, SpaceKind, Spatial, TaskSpace,
};
pub use linalg::svd_margin;
pub use mechanism::{
    Actuation, Closure, ClosureRates, Differential, DifferentialOptions, InverseJacobian,
    Mechanism, SingularityReport, Task,
};
pub use pose::{PlanarPose, SpatialPose, TaskPose, log_so3, wrap_angle};
pub use solve::{
    FkOptions, FkStatus, ForwardKinematics, IkStatus, InverseActuators, InverseKinematics,
    TaskSpaceDifferential, TaskSpaceFk,
};

/// The traits to bring into scope to call everything on legs and
/// mechanisms: `use kinematics::prelude::*;`.
pub mod prelude {
    pub use crate::{Control, Kinematics, Leg, Mechanism, Task, TaskPose};
}

/// Paths used by generated code. Not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use crate::leg::{leg_ik, leg_jacobian_conditioning, put, slice, slice_trig};
    pub use crate::linalg::BlockColumns;
    pub use crate::mechanism::{
        Layout, LegSlot, Message, concat_flags, concat_joints, has_joint, indices, leg_actuator,
        with_branch, worst_of,
    };
    pub use nalgebra;
    #[cfg(feature = "serde")]
    pub use serde;
}

/// `Serialize` and `Deserialize` for a parameter struct that `leg!`
/// generates, when this crate's `serde` feature is on, and
/// nothing when it is off (generated code cannot test another crate's
/// features). `$serde` is the path to `serde` through the crate the code
/// names. Not part of the public API.
#[doc(hidden)]
#[cfg(feature = "serde")]
#[macro_export]
macro_rules! __serde_params {
    ($serde:literal, $name:ident { $($field:ident),* $(,)? }) => {
        const _: () = {
            use $crate::__private::serde;
            #[derive(serde::Serialize, serde::Deserialize)]
            #[serde(crate = $serde)]
            struct Fields<T> {
                $($field: T),*
            }
            impl<T: serde::Serialize + Copy> serde::Serialize for $name<T> {
                fn serialize<S: serde::Serializer>(
                    &self,
                    serializer: S,
                ) -> ::core::result::Result<S::Ok, S::Error> {
                    serde::Serialize::serialize(&Fields { $($field: self.$field),* }, serializer)
                }
            }
            impl<'de, T: serde::Deserialize<'de>> serde::Deserialize<'de> for $name<T> {
                fn deserialize<D: serde::Deserializer<'de>>(
                    deserializer: D,
                ) -> ::core::result::Result<Self, D::Error> {
                    let f = <Fields<T> as serde::Deserialize>::deserialize(deserializer)?;
                    ::core::result::Result::Ok($name { $($field: f.$field),* })
                }
            }
        };
    };
}

/// The items given, when this crate's `serde` feature is on; nothing when it
/// is off: the `serde` impls `mechanism!` writes for its parameters. Not
/// part of the public API.
#[doc(hidden)]
#[cfg(feature = "serde")]
#[macro_export]
macro_rules! __with_serde {
    ($($item:item)*) => {
        $($item)*
    };
}

/// Without the `serde` feature: nothing.
#[doc(hidden)]
#[cfg(not(feature = "serde"))]
#[macro_export]
macro_rules! __with_serde {
    ($($item:item)*) => {};
}

/// Without the `serde` feature: nothing.
#[doc(hidden)]
#[cfg(not(feature = "serde"))]
#[macro_export]
macro_rules! __serde_params {
    ($($tokens:tt)*) => {};
}
