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
//! - `K`: the closure rows, the rows of the platform pose on which the legs
//!   meet (and the rows of `J_c`),
//! - `NC`, `NA`, `NP`: all, active and passive joints (`NC = NA + NP`),
//! - `R`: closure equations, `K · (legs − 1)`,
//! - `NT` (for control, [`Task`]): the task rows, those of the closure rows
//!   that the controller commands.
//!
//! `mechanism!` names the types sized for each mechanism (`ThreeRprJoints`,
//! `ThreeRprTracker`, …), so that user code need not spell them.

mod assemble;
mod closure;
mod differential;
mod layout;
mod message;
mod singularity;
mod slot;

use core::fmt::Debug;

use nalgebra::RealField;

pub use assemble::{concat_flags, concat_joints, has_joint, indices, with_branch, worst_of};
pub use closure::{Closure, ClosureRates};
pub use differential::{Actuation, Differential, DifferentialOptions, InverseJacobian};
pub use layout::Layout;
pub use message::Message;
pub use singularity::SingularityReport;
pub use slot::{LegSlot, leg_actuator};

use crate::leg::{Joint, SpaceKind};

/// A parallel manipulator of `NC` joints (`NA` active, `NP` passive) whose
/// legs meet on `K` rows of the platform pose, in `R` closure equations:
/// its description, which `mechanism!` writes. Its kinematics are
/// [`Kinematics`](crate::Kinematics).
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
    /// Index in `q_c` of each active joint, in `q_a` order (the map `S_a`;
    /// [conventions](crate::conventions#joints-in-order)).
    const ACTIVE: [usize; NA];
    /// Index in `q_c` of each passive joint, in `q_p` order (the map `S_p`).
    const PASSIVE: [usize; NP];
    /// The closure rows: which rows of the legs' pose (planar `x, y, φ`;
    /// spatial `x, y, z` then the rotation's) the legs meet on.
    const CLOSURE: [usize; K];
    /// Index in `q_c` of each leg's first joint (the maps `S_j`).
    const LEG_OFFSETS: &'static [usize];
    /// Which joints of `q_c` are revolute (those at which the legs take
    /// sines and cosines, [`JointTrig`](crate::JointTrig)).
    const REVOLUTE: [bool; NC];
    /// Every joint of `q_c`, leg by leg: its name, kind, actuation, and its
    /// working mode and travel where the leg declares them.
    const JOINTS: [Joint; NC];
    /// Whether forward kinematics can be solved on the platform pose itself
    /// ([`Kinematics::forward_kinematics_task_space`](crate::Kinematics::forward_kinematics_task_space)):
    /// every leg has as many joints as closure rows, a closed form that
    /// meets them, and one actuator, the joint that sets the distance its
    /// placement reaches ([`task_space_leg`](crate::closed_form::task_space_leg)).
    const TASK_SPACE: bool;
}

/// The task of a mechanism: the `NT` coordinates its controller commands,
/// chosen among its closure rows (all of them unless the declaration says
/// otherwise). The closure rows outside the task are the platform's
/// parasitic motion, which forward kinematics and `J_c` still report.
/// Written by `mechanism!`.
pub trait Task<const NT: usize> {
    /// Which of the closure rows are the task's, in the order the task
    /// lists them (indices into [`Mechanism::CLOSURE`]).
    const TASK: [usize; NT];
}
