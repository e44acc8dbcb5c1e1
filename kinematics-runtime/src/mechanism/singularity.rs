//! The distances to the two kinds of singularity (docs/math.md,
//! "Singularities").

use crate::leg::LegConditioning;
use crate::linalg::Conditioning;

/// Distances to the two kinds of singularity at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct SingularityReport<T> {
    /// Type II ("parallel"): `B_p` loses rank and the platform gains freedom
    /// with the actuators locked.
    pub type_two: Conditioning<T>,
    /// Type I ("serial"): a leg Jacobian loses rank and an actuator loses
    /// effect on the platform. The worst leg.
    pub type_one: LegConditioning<T>,
}
