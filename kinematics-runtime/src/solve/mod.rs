//! The iterative solvers, each bounded and with a typed outcome:
//! [`forward`](ForwardKinematics) kinematics by Newton on the closure, and
//! [`inverse`](InverseKinematics) kinematics leg by leg.

mod forward;
mod inverse;

pub(crate) use forward::Newton;
pub use forward::{FkOptions, FkStatus, ForwardKinematics};
pub use inverse::{IkStatus, InverseKinematics};
