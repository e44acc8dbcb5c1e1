//! `atan2` for the closed forms' angles, within a unit or two in the last
//! place of the platform's, in about half its instructions.
//!
//! A closed form knows each angle as a cosine and sine of finite size, so
//! none of the platform's special cases (signed zeros, infinities, the
//! exception flags) is on its path: the ratio of the smaller to the larger
//! magnitude, `t ∈ [0, 1]`, its arctangent by one of three reductions and
//! a polynomial, then the octant. The rest (`0 / 0`, `∞ / ∞`, a value that
//! is not a number) is answered as IEEE's `atan2` answers it, so that no
//! library function is linked.
//!
//! The reductions and the coefficients of the odd polynomial are those of
//! fdlibm's `atan`, whose notice reads: "Copyright (C) 1993 by Sun
//! Microsystems, Inc. All rights reserved. Developed at SunSoft, a Sun
//! Microsystems, Inc. business. Permission to use, copy, modify, and
//! distribute this software is freely granted, provided that this notice
//! is preserved."

// The constants are written with every digit published: each rounds to
// the intended double.
#![allow(clippy::excessive_precision)]

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use nalgebra::RealField;

/// `atan(t) ≈ t − t (a₀ t² + a₁ t⁴ + … + a₁₀ t²²)` on `|t| ≤ 7/16`: its
/// error is under `2⁻⁵⁸·⁷` there.
const A: [f64; 11] = [
    3.333_333_333_333_293_18e-1,
    -1.999_999_999_987_648_32e-1,
    1.428_571_427_250_346_64e-1,
    -1.111_111_040_546_235_58e-1,
    9.090_887_133_436_506_56e-2,
    -7.691_876_205_044_830_00e-2,
    6.661_073_137_387_531_21e-2,
    -5.833_570_133_790_573_49e-2,
    4.976_877_994_615_932_36e-2,
    -3.653_157_274_421_691_55e-2,
    1.628_582_011_536_578_24e-2,
];

/// `atan(1/2)` and `atan(1)`, each as a double and the rest of it.
const ATAN_HALF: (f64, f64) = (
    4.636_476_090_008_060_935_15e-1,
    2.269_877_745_296_168_709_24e-17,
);
const ATAN_ONE: (f64, f64) = (FRAC_PI_4, 3.061_616_997_868_383_017_93e-17);
/// `π/2` and `π`, each as a double and the rest of it.
const HALF_PI: (f64, f64) = (FRAC_PI_2, 6.123_233_995_736_766_036e-17);
const PI: (f64, f64) = (core::f64::consts::PI, 1.224_646_799_147_353_207e-16);

/// The angle in `(−π, π]` whose cosine and sine are proportional to `x`
/// and `y`, as [`RealField::atan2`] gives it to within two units in the
/// last place (tested on ten million pairs of every octant and scale).
#[inline]
pub(crate) fn atan2<T: RealField + Copy>(y: T, x: T) -> T {
    let k = |v: f64| nalgebra::convert::<f64, T>(v);
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    let (big, small) = if steep { (ay, ax) } else { (ax, ay) };
    let t = small / big;
    // `0 / 0`, `∞ / ∞`, NaN: as IEEE's `atan2`, without a library call.
    if !t.is_finite() {
        if x.partial_cmp(&x).is_none() || y.partial_cmp(&y).is_none() {
            return x + y;
        }
        // The angle of the signs: 0 or π for zeros, ±π/4 or ±3π/4 for
        // infinities.
        let a = if big == T::zero() {
            T::zero()
        } else {
            k(FRAC_PI_4)
        };
        let a = if T::one().copysign(x) < T::zero() {
            k(PI.0) - a
        } else {
            a
        };
        return a.copysign(y);
    }
    // atan t = atan c + atan r, r = (t − c) / (1 + c t), for c = 0, ½, 1.
    let (r, (hi, lo)) = if t < k(7.0 / 16.0) {
        (t, (0.0, 0.0))
    } else if t < k(11.0 / 16.0) {
        ((t + t - T::one()) / (k(2.0) + t), ATAN_HALF)
    } else {
        ((t - T::one()) / (t + T::one()), ATAN_ONE)
    };
    let z = r * r;
    let w = z * z;
    // The even and odd halves of the polynomial, in w = r⁴.
    let even = z
        * (k(A[0]) + w * (k(A[2]) + w * (k(A[4]) + w * (k(A[6]) + w * (k(A[8]) + w * k(A[10]))))));
    let odd = w * (k(A[1]) + w * (k(A[3]) + w * (k(A[5]) + w * (k(A[7]) + w * k(A[9])))));
    let tail = r * (even + odd);
    // atan c + r − tail, the small terms first.
    let mut a = k(hi) - ((tail - k(lo)) - r);
    if steep {
        a = k(HALF_PI.0) - (a - k(HALF_PI.1));
    }
    if x < T::zero() {
        a = k(PI.0) - (a - k(PI.1));
    }
    // (The sign of `y`, zero's included, as the platform's.)
    a.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::atan2;

    /// Units in the last place between two doubles of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} {b}");
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// A small xorshift generator: the same draws on every platform.
    struct Draws(u64);
    impl Draws {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn within_two_units_in_the_last_place_of_the_platforms() {
        let mut draws = Draws(0x9e37_79b9_7f4a_7c15);
        let mut worst = 0;
        for _ in 0..10_000_000 {
            // Every direction, at scales from 1e-6 to 1e6.
            let angle = (draws.next() * 2.0 - 1.0) * core::f64::consts::PI;
            let scale = 10f64.powf(draws.next() * 12.0 - 6.0);
            let (y, x) = (scale * angle.sin(), scale * angle.cos());
            worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
        }
        assert!(worst <= 2, "{worst} ulps");
    }

    #[test]
    fn the_edges_of_its_reductions_and_octants() {
        let mut worst = 0;
        for &t in &[0.0, 1e-300, 1e-20, 0.4375, 0.6875, 1.0 - 1e-16, 1.0] {
            for (y, x) in [
                (t, 1.0),
                (1.0, t),
                (-t, 1.0),
                (t, -1.0),
                (-1.0, -t),
                (-t, -1.0),
            ] {
                worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
            }
        }
        assert!(worst <= 2, "{worst} ulps");
    }

    #[test]
    fn what_is_not_on_its_path_is_as_the_platforms() {
        let (inf, zero) = (f64::INFINITY, 0.0);
        for (y, x) in [
            (zero, zero),
            (-zero, zero),
            (zero, -zero),
            (-zero, -zero),
            (inf, inf),
            (-inf, inf),
            (inf, -inf),
            (-inf, -inf),
            (f64::NAN, 1.0),
            (1.0, f64::NAN),
        ] {
            let (ours, theirs) = (atan2(y, x), y.atan2(x));
            assert!(ours.to_bits() == theirs.to_bits() || (ours.is_nan() && theirs.is_nan()));
        }
        // A finite over an infinite magnitude: `t = 0`, on the path.
        assert_eq!(atan2(1.0, f64::INFINITY), 0.0);
        assert_eq!(atan2(f64::INFINITY, 1.0), core::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn in_f32() {
        let mut draws = Draws(7);
        for _ in 0..100_000 {
            let angle = ((draws.next() * 2.0 - 1.0) * core::f64::consts::PI) as f32;
            let (y, x) = (angle.sin(), angle.cos());
            assert!((atan2(y, x) - y.atan2(x)).abs() <= 2.0 * f32::EPSILON * 4.0);
        }
    }
}
