//! The sines and cosines of a leg's (or a mechanism's) revolute joints,
//! computed once and moved along with the joints by angle addition.

use nalgebra::{RealField, SVector};

/// The sines and cosines of the angles at a leg's (or a mechanism's)
/// revolute joints ([`Leg::angles`](crate::Leg::angles): the joints' own values in space, the
/// frames' absolute angles in the plane): what the legs' `_with` functions
/// take. Computed once where a mechanism's legs are evaluated, they serve
/// every function evaluated there (the closure and its rates), and follow
/// the angles through a Newton step by [`shift`](JointTrig::shift) instead
/// of new `sin_cos` calls.
///
/// Entries of prismatic joints are `0` and `1` and are never read.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct JointTrig<T, const N: usize> {
    /// `sin φ_i` for each revolute joint `i`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub sin: SVector<T, N>,
    /// `cos φ_i` for each revolute joint `i`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub cos: SVector<T, N>,
}

/// Steps at most this long (radians) are taken by angle addition with
/// `sin δ ≈ δ − δ³/6 + δ⁵/120` and `1 − cos δ ≈ δ²/2 − δ⁴/24 + δ⁶/720`,
/// whose truncation (`δ⁷/5040` and `δ⁸/40320`, under `3·10⁻¹⁸`) is below
/// rounding in `f64`; longer ones by `sin_cos` of the new value. Newton's
/// steps, and a joint's motion over one cycle of a fast control loop, are
/// shorter.
const SERIES_STEP: f64 = 1e-2;

/// Steps at most this long take the series' first terms only,
/// `sin δ ≈ δ − δ³/6` and `1 − cos δ ≈ δ²/2` (truncation under `5·10⁻¹⁸`):
/// a Newton iteration's last steps, and most cycles' moves.
const SHORT_STEP: f64 = 1e-4;

impl<T: RealField + Copy, const N: usize> JointTrig<T, N> {
    /// The sines (`0`) and cosines (`1`) of zero angles.
    pub fn zeroed() -> Self {
        JointTrig {
            sin: SVector::zeros(),
            cos: SVector::repeat(T::one()),
        }
    }

    /// `sin φ_i`, `cos φ_i` of the angles `φ` at the joints flagged `revolute`.
    pub fn of(q: &SVector<T, N>, revolute: &[bool; N]) -> Self {
        let mut trig = Self::zeroed();
        trig.set(q, revolute);
        trig
    }

    /// [`of`](JointTrig::of) in place: the entries of the joints flagged
    /// `revolute` from `q`, the others left as they are.
    pub fn set(&mut self, q: &SVector<T, N>, revolute: &[bool; N]) {
        let slots = self.sin.iter_mut().zip(self.cos.iter_mut());
        for ((s, c), (&q, _)) in slots.zip(q.iter().zip(revolute)).filter(|(_, (_, r))| **r) {
            (*s, *c) = crate::scalar::sin_cos(q);
        }
    }

    /// Joint `i` moved by `delta` to `to`: `sin(q + δ) = sin q + (cos q sin δ
    /// − sin q (1 − cos δ))` and `cos(q + δ) = cos q − (sin q sin δ + cos q
    /// (1 − cos δ))` for a short step (the corrections are small, so their
    /// rounding is too), `sin_cos(to)` for a long one. Accurate to a unit or
    /// two in the last place per step. `delta` should be `to` minus the
    /// value the entry is of, as stored (exact for short steps), so that the
    /// entry follows the stored joint value and not its rounding.
    pub fn shift(&mut self, i: usize, to: T, delta: T) {
        if let (Some(sin), Some(cos)) = (self.sin.get_mut(i), self.cos.get_mut(i)) {
            (*sin, *cos) = shifted(*sin, *cos, to, delta);
        }
    }

    /// [`shift`](JointTrig::shift) of every joint flagged `revolute`, from the
    /// values `from` the entries are of to `to`.
    #[inline]
    pub fn shift_all(&mut self, from: &SVector<T, N>, to: &SVector<T, N>, revolute: &[bool; N]) {
        let slots = self
            .sin
            .as_mut_slice()
            .iter_mut()
            .zip(self.cos.as_mut_slice());
        let moves = from.as_slice().iter().zip(to.as_slice()).zip(revolute);
        for ((s, c), ((&from, &to), &revolute)) in slots.zip(moves) {
            // Shifted whatever the joint, kept if revolute: the compiler
            // makes a select of it, not a branch around the shift.
            let moved = shifted(*s, *c, to, to - from);
            if revolute {
                (*s, *c) = moved;
            }
        }
    }
}

/// `(sin, cos)` of an angle whose sine and cosine are `(s, c)`, moved by
/// `delta` to `to` (see [`JointTrig::shift`]).
#[inline]
fn shifted<T: RealField + Copy>(s: T, c: T, to: T, delta: T) -> (T, T) {
    let k = |v: f64| nalgebra::convert::<f64, T>(v);
    let d2 = delta * delta;
    let (sin_d, versine) = if delta.abs() <= k(SHORT_STEP) {
        (delta - delta * d2 * k(1.0 / 6.0), d2 * k(0.5))
    } else if delta.abs() <= k(SERIES_STEP) {
        (
            delta - delta * d2 * (k(1.0 / 6.0) - d2 * k(1.0 / 120.0)),
            d2 * (k(0.5) - d2 * (k(1.0 / 24.0) - d2 * k(1.0 / 720.0))),
        )
    } else {
        return crate::scalar::sin_cos(to);
    };
    (s + (c * sin_d - s * versine), c - (s * sin_d + c * versine))
}
