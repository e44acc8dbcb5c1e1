//! A mechanism's joints assembled from its legs' at compile time, for the
//! constants `mechanism!` writes: flags and joints concatenated leg by
//! leg, the working modes the declaration sets, the indices of the active
//! and passive joints; and the worst-conditioned leg at run time.

use nalgebra::RealField;

use crate::leg::{Branch, Joint, JointKind, LegConditioning};
use crate::linalg::Conditioning;

/// Concatenates the joints' flags of each leg, in leg order.
pub const fn concat_flags<const NC: usize>(legs: &[&[bool]]) -> [bool; NC] {
    concat(legs, false)
}

/// Concatenates the joints of each leg, in leg order.
pub const fn concat_joints<const NC: usize>(legs: &[&[Joint]]) -> [Joint; NC] {
    const NONE: Joint = Joint {
        name: "",
        kind: JointKind::Revolute,
        active: false,
        branch: None,
        limits: None,
    };
    concat(legs, NONE)
}

/// Each leg's entries one after the other, at compile time (`fill` past
/// them).
const fn concat<T: Copy, const NC: usize>(legs: &[&[T]], fill: T) -> [T; NC] {
    let mut out = [fill; NC];
    let mut at = 0;
    let mut l = 0;
    while l < legs.len() {
        let mut j = 0;
        while j < legs[l].len() {
            out[at] = legs[l][j];
            at += 1;
            j += 1;
        }
        l += 1;
    }
    out
}

/// `joints` with the working mode of the leg joint named `name` (of the
/// leg whose joints are `leg`, from `offset` in `q_c`) set to `branch`;
/// evaluated at compile time. A name the leg does not have changes nothing
/// (and [`has_joint`] fails the declaration).
pub const fn with_branch<const NC: usize>(
    mut joints: [Joint; NC],
    offset: usize,
    leg: &[Joint],
    name: &str,
    branch: Branch,
) -> [Joint; NC] {
    if let Some(i) = joint_index(leg, name)
        && offset + i < NC
    {
        joints[offset + i].branch = Some(branch);
    }
    joints
}

/// Whether one of `leg`'s joints is named `name`, at compile time.
pub const fn has_joint(leg: &[Joint], name: &str) -> bool {
    joint_index(leg, name).is_some()
}

/// The index among `leg`'s joints of the one named `name`.
const fn joint_index(leg: &[Joint], name: &str) -> Option<usize> {
    let mut i = 0;
    while i < leg.len() {
        if same(leg[i].name.as_bytes(), name.as_bytes()) {
            return Some(i);
        }
        i += 1;
    }
    None
}

/// Whether two byte strings are equal, at compile time.
const fn same(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The indices where `flags` equals `want`; evaluated at compile time,
/// where a count mismatch is a compile error.
pub const fn indices<const NC: usize, const K: usize>(
    flags: &[bool; NC],
    want: bool,
) -> [usize; K] {
    let mut out = [0; K];
    let mut k = 0;
    let mut i = 0;
    while i < NC {
        if flags[i] == want {
            out[k] = i;
            k += 1;
        }
        i += 1;
    }
    out
}

/// The leg with the smallest `σ_min`.
pub fn worst_of<T: RealField + Copy, const NL: usize>(
    legs: &[Conditioning<T>; NL],
) -> LegConditioning<T> {
    let mut worst = 0;
    for (i, c) in legs.iter().enumerate() {
        if c.sigma_min < legs[worst].sigma_min {
            worst = i;
        }
    }
    LegConditioning {
        leg: worst,
        conditioning: legs[worst],
    }
}
