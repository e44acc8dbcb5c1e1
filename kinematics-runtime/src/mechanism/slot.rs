//! Where one leg sits in the mechanism's joint vectors, and its actuator
//! there at a platform pose.

use nalgebra::{Matrix3, RealField, SVector, Vector3};

use crate::closed_form::{Actuator, LegInverse};
use crate::leg::{Joint, Leg};

/// Where one leg's joints go: its first joint in `q_c`, `q_a` and `q_p`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LegSlot {
    /// Index in `q_c` of the leg's first joint.
    pub joint: usize,
    /// Index in `q_a` of the leg's first active joint.
    pub active: usize,
    /// Index in `q_p` of the leg's first passive joint.
    pub passive: usize,
}

impl LegSlot {
    /// The slot of a leg that comes after `joints` joints, `active` of them
    /// active.
    pub const fn after(joints: usize, active: usize) -> Self {
        LegSlot {
            joint: joints,
            active,
            passive: joints.saturating_sub(active),
        }
    }
}

/// The actuator of leg `L`, whose closed form at `params` is `inverse`
/// (`None`: it has none), at the end frame (`position`, `rotation`), into
/// `out` at its place in `q_a` (`slot`), seeded by `q_a` there; `None`
/// there when it is out of reach. `joints` are the mechanism's, working
/// modes included.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn leg_actuator<L, T, const M: usize, const N: usize, const NC: usize, const NA: usize>(
    position: &Vector3<T>,
    rotation: &Matrix3<T>,
    slot: LegSlot,
    joints: &[Joint; NC],
    params: &L::Params<T>,
    inverse: Option<&LegInverse<T>>,
    q_a: &SVector<T, NA>,
    out: &mut [Option<Actuator<T>>; NA],
) where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let (Some(_), Some(inverse)) = (L::DISTANCE_JOINT, inverse) else {
        return;
    };
    if let (Some(leg), Some(&seed), Some(at)) = (
        joints.get(slot.joint..),
        q_a.get(slot.active),
        out.get_mut(slot.active),
    ) {
        *at = L::actuator(position, rotation, params, inverse, leg, seed);
    }
}
