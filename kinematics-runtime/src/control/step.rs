//! The control step (eq. 48): N1, the clamped operational error, N2.

use core::marker::PhantomData;

use nalgebra::SVector;

use super::damping::{DampedInverse, Damping};
use super::forward_block::ForwardBlock;
use super::inverse_block::{JointCorrection, OperationalError};
use super::weights::TaskWeights;
use crate::solve::FkOptions;

/// A reference `[x_ref; ẋ_ref; ẍ_ref]` in operational space: a pose whose
/// task rows are to be reached, and a velocity and an acceleration on the
/// task rows.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, P: crate::SerdeValue")
)]
pub struct Reference<T, P, const NT: usize> {
    /// Pose to reach (its rows outside the task are not commanded).
    pub pose: P,
    /// Velocity to follow, on the task rows.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub velocity: SVector<T, NT>,
    /// Acceleration to follow, on the task rows.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub acceleration: SVector<T, NT>,
}

/// Settings of the control step.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct ControlOptions<T, const NT: usize> {
    /// `D_max` of the clamp, in weighted units (a length).
    pub d_max: T,
    /// How `J*` is damped.
    pub damping: Damping<T>,
    /// Task-row weights (rotational rows times a characteristic length).
    pub weights: TaskWeights<T, NT>,
    /// Forward kinematics settings.
    pub fk: FkOptions<T>,
}

/// One control step (eq. 48): N1 at the joint state, the error to the
/// reference on the task rows with the clamp taken out of the loop, and N2.
/// `F` is N1's output: a [`ForwardBlock`], or a
/// [`PoseBlock`](super::PoseBlock) for N1 on the pose.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: crate::SerdeScalar, F: crate::SerdeValue")
)]
pub struct ControlStep<
    T,
    P,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const NT: usize,
    F = ForwardBlock<T, P, K, NC, NA, NP>,
> {
    /// The joint correction to apply.
    pub correction: JointCorrection<T, NA>,
    /// The operational error on the task rows, after the clamp.
    pub error: OperationalError<T, NT>,
    /// `‖W Δx‖` before the clamp.
    pub unclamped_norm: T,
    /// N1's output and what it computed.
    pub forward: F,
    /// The pose type N1's output is on (which `F`'s default names).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub(crate) pose: PhantomData<fn() -> P>,
    /// The `J*` of the task rows of `J_c` used, with its damping and `σ_min`.
    pub inverse: DampedInverse<T, NT, NA>,
}
