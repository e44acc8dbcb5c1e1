//! The iterative solvers, each bounded and with a typed outcome:
//! [`forward`](ForwardKinematics) kinematics by Newton on the closure, and
//! forward kinematics on the platform pose itself ([`TaskSpaceFk`]) where
//! every actuator is a function of the pose alone, and
//! [`inverse`](InverseKinematics) kinematics leg by leg.

mod forward;
mod inverse;
pub(crate) mod task_space;

pub(crate) use forward::Newton;
pub use forward::{FkOptions, FkStatus, ForwardKinematics};
pub use inverse::{IkStatus, InverseActuators, InverseKinematics};
pub use task_space::{TaskSpaceDifferential, TaskSpaceFk};
