//! The iterative solvers, each bounded and with a typed outcome:
//! [`forward`](ForwardKinematics) kinematics by Newton on the closure, and
//! forward kinematics on the platform pose itself ([`TaskSpaceFk`]) where
//! every actuator is a function of the pose alone, and
//! [`inverse`](InverseKinematics) kinematics leg by leg.

mod forward;
mod inverse;
mod legs;
mod pose_newton;
pub(crate) mod task_space;

pub use forward::{FkOptions, FkStatus, ForwardKinematics};
pub(crate) use forward::{Newton, NewtonOf};
pub use inverse::{IkStatus, InverseActuators, InverseKinematics};
pub(crate) use legs::LegsInverse;
pub(crate) use pose_newton::{Maybe, PoseNewton};
pub use task_space::{TaskSpaceDifferential, TaskSpaceFk};
