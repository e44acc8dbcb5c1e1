//! Sines, cosines and square roots at the cost the scalar type allows.
//!
//! In `f64`, and in any scalar type but `f32`, these are the platform's
//! (`RealField`'s). In `f32` they are what a single-precision FPU does
//! well:
//!
//! - `sin_cos` by single-precision polynomials. The libm a `no_std` build
//!   links computes `sinf` and `cosf` in `f64`, which a Cortex-M4F emulates
//!   in software, at about 2,300 instructions a call.
//! - `sqrt` by the FPU's `VSQRT.F32` on Arm targets that have one. libm's
//!   `sqrtf` is software there.
//!
//! The `f32` results are the same on every target: IEEE single-precision
//! operations, with no fused multiply-add, so the board and the host agree
//! to the bit.

use core::any::Any;

use nalgebra::RealField;

/// `(sin x, cos x)`: in `f32`, within 2 units in the last place of the
/// exact values for `|x| ≤ 4` and within `f32::EPSILON` of them for
/// `|x| ≤ 8192` (ten million points each, `tests`); beyond, `x` is first
/// taken within a turn of zero in single precision (an `f32` that large
/// is itself only good to a thousandth of a radian), and not a number for
/// an infinite or not-a-number `x`. So no libm function is linked for
/// `f32`. The platform's in other types.
#[inline]
pub fn sin_cos<T: RealField + Copy>(x: T) -> (T, T) {
    if let Some(&v) = (&x as &dyn Any).downcast_ref::<f32>() {
        let (s, c) = sin_cos_f32(v);
        return (T::from_subset(&s), T::from_subset(&c));
    }
    x.sin_cos()
}

/// `√x`: the FPU's `VSQRT.F32` for `f32` on Arm targets with one (the
/// hard-float ABI's: every VFP has it), the platform's otherwise (both
/// correctly rounded).
#[inline]
pub fn sqrt<T: RealField + Copy>(x: T) -> T {
    #[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
    if let Some(&v) = (&x as &dyn Any).downcast_ref::<f32>() {
        return T::from_subset(&vsqrt(v));
    }
    x.sqrt()
}

/// `‖v‖`, with [`sqrt`]: nalgebra's `norm`, with the FPU's square root
/// for `f32` on Arm.
#[inline]
pub(crate) fn norm<T: RealField + Copy, const N: usize>(v: &nalgebra::SVector<T, N>) -> T {
    sqrt(v.norm_squared())
}

/// The larger of `a` and `b` by one comparison, `a` where `b` is NaN (as
/// `max` is): inline, where `RealField::max` calls libm's `fmaxf` on a
/// target without `std`.
#[inline]
pub(crate) fn larger<T: RealField + Copy>(a: T, b: T) -> T {
    if b > a { b } else { a }
}

/// The smaller of `a` and `b` by one comparison, `a` where `b` is NaN:
/// [`larger`]'s counterpart.
#[inline]
pub(crate) fn smaller<T: RealField + Copy>(a: T, b: T) -> T {
    if b < a { b } else { a }
}

/// `VSQRT.F32`. (Rust names the FPU's registers only with a target
/// feature it does not let a stable build enable, so the value goes in
/// and out through core registers, and `s0` is saved around it.)
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
#[inline]
#[allow(unsafe_code)]
fn vsqrt(x: f32) -> f32 {
    let bits: u32;
    // SAFETY: five instructions on registers and the stack: `s0` is pushed
    // first and popped last, so no register the compiler uses changes.
    unsafe {
        core::arch::asm!(
            "vpush {{s0}}",
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {r}, s0",
            "vpop {{s0}}",
            x = in(reg) x.to_bits(),
            r = lateout(reg) bits,
            options(pure, nomem, preserves_flags)
        );
    }
    f32::from_bits(bits)
}

/// `π/2` in three parts, the first two with few enough bits that `k` times
/// them is exact for `|k| < 2¹³` (Cody and Waite's reduction).
const HALF_PI: [f32; 3] = [1.570_312_5, 4.837_513e-4, 7.549_79e-8];

/// `1.5 · 2²³`: adding then subtracting it rounds an `f32` under `2²²` to
/// the nearest integer, without a library call.
const ROUND: f32 = 12_582_912.0;

/// `sin r ≈ r + r³ (S₀ + S₁ r² + S₂ r⁴)` and
/// `cos r ≈ 1 − r²/2 + r⁴ (C₀ + C₁ r² + C₂ r⁴)` on `|r| ≤ π/4` (the
/// single-precision minimax polynomials of Cephes' `sinf` and `cosf`).
const S: [f32; 3] = [-1.666_665_5e-1, 8.332_161e-3, -1.951_529_6e-4];
const C: [f32; 3] = [4.166_664_6e-2, -1.388_731_6e-3, 2.443_315_7e-5];

/// `(sin x, cos x)` in single precision.
fn sin_cos_f32(x: f32) -> (f32, f32) {
    if !x.is_finite() {
        return (f32::NAN, f32::NAN);
    }
    // Far out: within a turn of zero first, by whole turns of 2π in two
    // parts; each pass leaves at most |x| ε, so a few reach any f32.
    let mut x = x;
    let mut passes = 0;
    while x.abs() > 8192.0 && passes < 8 {
        let turns = x * (0.5 * core::f32::consts::FRAC_1_PI);
        let turns = if turns.abs() < 4_194_304.0 {
            (turns + ROUND) - ROUND
        } else {
            turns
        };
        x = (x - turns * 6.281_25) - turns * 1.935_307_2e-3;
        passes += 1;
    }
    // x = k π/2 + r, |r| ≤ π/4.
    let k = (x * core::f32::consts::FRAC_2_PI + ROUND) - ROUND;
    let r = ((x - k * HALF_PI[0]) - k * HALF_PI[1]) - k * HALF_PI[2];
    let z = r * r;
    let s = r + r * z * (S[0] + z * (S[1] + z * S[2]));
    let c = (1.0 - 0.5 * z) + z * z * (C[0] + z * (C[1] + z * C[2]));
    // The quadrant, k mod 4 (two's complement keeps it for negative k).
    match (k as i32) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place of `f32` between `a` and the `f64` value
    /// `exact`, at `exact`'s magnitude (or at 2⁻²⁴, the spacing near one,
    /// for values under it: a sine's zero is only as sharp as its
    /// argument).
    fn ulps(a: f32, exact: f64) -> f64 {
        let scale = exact.abs().max(2f64.powi(-24));
        let ulp = 2f64.powi(scale.log2().floor() as i32 - 23);
        (f64::from(a) - exact).abs() / ulp
    }

    #[test]
    fn single_precision_sin_cos_within_two_ulps_and_epsilon() {
        let n = 10_000_000;
        let (mut near, mut far, mut absolute) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..=n {
            let u = f64::from(i) / f64::from(n) * 2.0 - 1.0;
            for x in [(u * 4.0) as f32, (u * 8192.0) as f32] {
                let (s, c) = sin_cos(x);
                let exact = f64::from(x);
                let (es, ec) = (exact.sin(), exact.cos());
                let e = ulps(s, es).max(ulps(c, ec));
                if x.abs() <= 4.0 {
                    near = near.max(e)
                } else {
                    far = far.max(e)
                }
                absolute = absolute
                    .max((f64::from(s) - es).abs())
                    .max((f64::from(c) - ec).abs());
            }
        }
        // Measured: 1.55 ulps on [−4, 4]; 9.3e-8 absolute up to 8192, where
        // the reduced argument's own rounding, not the polynomials, is the
        // error (relative to a sine near its zeros, that is many ulps).
        assert!(near <= 2.0, "{near} ulps");
        assert!(
            absolute <= f64::from(f32::EPSILON),
            "{absolute:e} ({far} ulps)"
        );
    }

    #[test]
    fn beyond_its_range_within_a_turn_and_in_f64_the_platforms() {
        // Far out, as good as the f32 argument: within its own spacing.
        for x in [8192.5f32, -1e5, 3.3e6, -7e7] {
            let (s, c) = sin_cos(x);
            let exact = f64::from(x);
            let spacing = f64::from(x.abs()) * f64::from(f32::EPSILON);
            assert!((f64::from(s) - exact.sin()).abs() <= spacing, "{x}: {s}");
            assert!((f64::from(c) - exact.cos()).abs() <= spacing, "{x}: {c}");
        }
        // Past any meaning (the f32 spacing is more than a turn): still a
        // sine and a cosine.
        for x in [1e9f32, -3e20, f32::MAX] {
            let (s, c) = sin_cos(x);
            assert!(
                s.abs() <= 1.0 && c.abs() <= 1.0 && (s * s + c * c - 1.0).abs() < 1e-6,
                "{x}"
            );
        }
        for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
        for x in [0.3f64, -2.0, 1e5] {
            assert_eq!(sin_cos(x), x.sin_cos());
            assert_eq!(sqrt(x.abs()), x.abs().sqrt());
        }
        for x in [0.0f32, 2.0, 1e-30, 3e38] {
            assert_eq!(sqrt(x), x.sqrt());
        }
    }
}
