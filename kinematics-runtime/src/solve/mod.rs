//! The iterative solvers, each bounded and with a typed outcome:
//! [`forward`](ForwardKinematics) kinematics by Newton on the closure, and
//! [`inverse`](InverseKinematics) kinematics leg by leg.

mod forward;
mod inverse;

pub use forward::{FkOptions, FkStatus, ForwardKinematics};
pub(crate) use forward::{Newton, predict_passive};
pub(crate) use inverse::inverse_kinematics;
pub use inverse::{IkStatus, InverseKinematics};
