//! A parallel manipulator: legs on one platform, sized at compile time.
//!
//! - [`Mechanism`]: what a mechanism is (its parameters, pose type, joint
//!   layout and task rows), implemented by `mechanism!`;
//! - `Layout` (hidden): the few functions `mechanism!` writes for each
//!   mechanism, which evaluate its legs in place;
//! - [`Closure`], [`ClosureRates`]: the loop closure assembled from the
//!   legs;
//! - [`Differential`]: `∂q_p/∂q_a`, `J_c` and `J̇_c` from the closure;
//! - [`SingularityReport`]: the distances to Type I and Type II
//!   singularities.
//!
//! The algorithms on top, forward and inverse kinematics among them, are
//! [`Kinematics`](crate::Kinematics) and [`Control`](crate::Control),
//! written once for every mechanism.
//!
//! Every size is a const generic:
//!
//! - `K`: task rows the mechanism closes on (and rows of `J_c`),
//! - `NC`, `NA`, `NP`: all, active and passive joints (`NC = NA + NP`),
//! - `R`: closure equations, `K · (legs − 1)`.
//!
//! `mechanism!` names the types sized for each mechanism (`ThreeRprJoints`,
//! `ThreeRprTracker`, …), so that user code need not spell them.

mod closure;
mod differential;
mod layout;
mod singularity;

use core::fmt::Debug;

use nalgebra::RealField;

pub use closure::{Closure, ClosureRates};
pub use differential::Differential;
pub use layout::{Layout, LegSlot, Message, concat_flags, indices, worst_of};
pub use singularity::SingularityReport;

use crate::leg::SpaceKind;

/// A parallel manipulator of `NC` joints (`NA` active, `NP` passive) closing
/// on `K` task rows with `R` closure equations: its description, which
/// `mechanism!` writes. Its kinematics are [`Kinematics`](crate::Kinematics).
pub trait Mechanism<
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>: Sized
{
    /// Each leg's parameters, in leg order.
    type Params<T: RealField + Copy>: Copy + Debug;
    /// The platform pose (the legs' pose type).
    type Pose<T: RealField + Copy>: Copy + Debug + Default;

    /// The mechanism's name in its declaration.
    const NAME: &'static str;
    /// Planar or spatial.
    const SPACE: SpaceKind;
    /// Number of legs.
    const N_LEGS: usize;
    /// Index in `q_c` of each active joint, in `q_a` order (the map `S_a`).
    const ACTIVE: [usize; NA];
    /// Index in `q_c` of each passive joint, in `q_p` order (the map `S_p`).
    const PASSIVE: [usize; NP];
    /// Which of the legs' task rows the mechanism closes on.
    const TASK: [usize; K];
    /// Index in `q_c` of each leg's first joint (the maps `S_j`).
    const LEG_OFFSETS: &'static [usize];
    /// Which joints of `q_c` are revolute (those at which the legs take
    /// sines and cosines, [`JointTrig`](crate::JointTrig)).
    const REVOLUTE: [bool; NC];
}
