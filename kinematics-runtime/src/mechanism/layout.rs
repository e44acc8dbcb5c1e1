//! What `mechanism!` writes for each mechanism: [`Layout`], the functions
//! that evaluate its legs in place, and the pieces of layout they use. Not
//! part of the public API: the generated code reaches it through
//! `__private`.

use nalgebra::{RealField, SMatrix, SVector};

pub use super::closure::{assemble_rates, closure_first, closure_leg, leg_rates};
use super::{Closure, ClosureRates, Mechanism};
use crate::leg::{IkOptions, JointTrig, LegConditioning, LegsIk};
use crate::linalg::{BlockColumns, Conditioning};

/// The functions `mechanism!` writes for each mechanism: each evaluates
/// every leg at its joints of `q_c`, in place, so that the algorithms
/// ([`Kinematics`](crate::Kinematics), [`Control`](crate::Control)),
/// written once, are specialised to the mechanism's legs. The column
/// blocks of its `B_p` are its legs' passive joints ([`BlockColumns`]).
#[doc(hidden)]
pub trait Layout<const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>:
    Mechanism<K, NC, NA, NP, R> + BlockColumns
{
    /// Each leg's [`angles`](crate::Leg::angles) at its joints of `q_c`:
    /// the angles whose sines and cosines the legs take.
    fn leg_angles<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> SVector<T, NC>;

    /// The closure at `q_c` into `c`, from `trig`, the sines and cosines of
    /// [`leg_angles`](Layout::leg_angles) at `q_c`: fills the blocks that
    /// depend on `q_c` and leaves the structural zeros of `c` as they are
    /// (start from a closure this mechanism made).
    fn fill_closure<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        params: &Self::Params<T>,
        c: &mut Closure<T, Self::Pose<T>, K, NA, NP, R>,
    );

    /// The closure's rates `Ḃ Q` and `Ẇ Q` along `q̇_c`, for
    /// `Q = dq_c = ∂q_c/∂q_a`, from each leg's `J̇`.
    fn fill_rates<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        trig: &JointTrig<T, NC>,
        q_c_dot: &SVector<T, NC>,
        dq_c: &SMatrix<T, NC, NA>,
        params: &Self::Params<T>,
    ) -> ClosureRates<T, K, NA, R>;

    /// `target ⊖ actual` on the task rows.
    fn pose_error<T: RealField + Copy>(
        target: &Self::Pose<T>,
        actual: &Self::Pose<T>,
    ) -> SVector<T, K>;

    /// Whether every component of a pose is finite.
    fn pose_finite<T: RealField + Copy>(pose: &Self::Pose<T>) -> bool;

    /// Solves each leg for `target` from its joints in `q_c`, in place.
    fn solve_each_leg<T: RealField + Copy>(
        target: &Self::Pose<T>,
        q_c: &mut SVector<T, NC>,
        params: &Self::Params<T>,
        options: &IkOptions<T>,
    ) -> LegsIk<T>;

    /// The worst-conditioned leg Jacobian (on the task rows) at `q_c`.
    fn worst_leg<T: RealField + Copy>(
        q_c: &SVector<T, NC>,
        params: &Self::Params<T>,
    ) -> LegConditioning<T>;
}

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

/// Concatenates the joints' flags of each leg, in leg order.
pub const fn concat_flags<const NC: usize>(legs: &[&[bool]]) -> [bool; NC] {
    let mut out = [false; NC];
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

/// A compile-time error message with numbers in it, for the checks
/// `mechanism!` writes as constants (`const _: () = …`), whose `panic!`
/// the compiler reports at the declaration: `Message::new().text("…")
/// .number(n)…` then `as_str()`. Text past its 240 bytes is dropped.
#[derive(Clone, Copy, Debug)]
pub struct Message {
    bytes: [u8; 240],
    len: usize,
}

impl Message {
    /// The empty message.
    pub const fn new() -> Self {
        Message {
            bytes: [0; 240],
            len: 0,
        }
    }

    /// The message with `s` appended.
    pub const fn text(mut self, s: &str) -> Self {
        let s = s.as_bytes();
        let mut i = 0;
        while i < s.len() && self.len < self.bytes.len() {
            self.bytes[self.len] = s[i];
            self.len += 1;
            i += 1;
        }
        self
    }

    /// The message with `n` appended in decimal.
    pub const fn number(mut self, mut n: usize) -> Self {
        let mut digits = [0u8; 20];
        let mut k = 0;
        loop {
            digits[k] = b'0' + (n % 10) as u8;
            k += 1;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        while k > 0 && self.len < self.bytes.len() {
            k -= 1;
            self.bytes[self.len] = digits[k];
            self.len += 1;
        }
        self
    }

    /// The message so far (cut back to the last whole character if the
    /// text ran past its bytes).
    pub const fn as_str(&self) -> &str {
        let mut len = self.len;
        loop {
            let (head, _) = self.bytes.split_at(len);
            match core::str::from_utf8(head) {
                Ok(s) => return s,
                Err(e) => len = e.valid_up_to(),
            }
        }
    }
}

impl Default for Message {
    fn default() -> Self {
        Self::new()
    }
}
