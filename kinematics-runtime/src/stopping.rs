//! When Newton stops (docs/math.md, "When Newton stops"): on the size of
//! its correction relative to the values it corrects, so that the test
//! means the same in metres and in millimetres, in `f64` and in `f32`.

use nalgebra::RealField;

use crate::scalar::larger;

/// The largest `|Δᵢ| / max(|xᵢ|, 1)`: how far the correction `step`
/// moves the values `x`, relative to them (and absolute under one: an angle
/// in radians, a length in units smaller than the mechanism). NaN if any
/// `Δᵢ` is, and infinite if any is: a correction that is no number is not
/// small.
pub(crate) fn relative_size<T: RealField + Copy>(step: &[T], x: &[T]) -> T {
    step.iter().zip(x).fold(T::zero(), |largest, (&d, &v)| {
        let size = d.abs() / larger(v.abs(), T::one());
        // (A NaN, once taken, fails every comparison after, so it stays.)
        if size > largest || !size.is_finite() {
            size
        } else {
            largest
        }
    })
}

/// The size of the residual that a correction of relative size one makes:
/// the largest entry of the Jacobian `columns` (one slice per value), each
/// times `max(|xᵢ|, 1)`. It puts a residual in the units the corrections
/// are measured in.
pub(crate) fn reach<'a, T: RealField + Copy>(columns: impl Iterator<Item = &'a [T]>, x: &[T]) -> T {
    columns.zip(x).fold(T::zero(), |largest, (column, &v)| {
        let entry = column.iter().fold(T::zero(), |m, e| larger(m, e.abs()));
        larger(largest, entry * larger(v.abs(), T::one()))
    })
}

/// Where rounding has stopped Newton: the corrections of one solve, and
/// whether the next one is small enough to stop at.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Corrections<T> {
    /// The last correction's relative size (infinite before the first).
    last: T,
    /// `√ε`: within it, Newton is in rounding's reach.
    reach_of_rounding: T,
}

impl<T: RealField + Copy> Corrections<T> {
    /// Before the first correction.
    pub(crate) fn new() -> Self {
        Corrections {
            last: T::one() / T::zero(),
            reach_of_rounding: crate::scalar::sqrt(T::default_epsilon()),
        }
    }

    /// Whether Newton stops at a point whose correction has relative size
    /// `size`: it is within `tolerance`, or within `√ε` it shrank less than
    /// four times from the last one. Newton near a regular answer squares
    /// its corrections, so only rounding keeps one that small from
    /// shrinking: the answer is as close as the precision can take it.
    pub(crate) fn stop(&mut self, size: T, tolerance: T) -> bool {
        let four = nalgebra::convert::<f64, T>(4.0);
        let rounding = self.in_rounding(size) && size * four > self.last;
        self.last = size;
        size <= tolerance || rounding
    }

    /// Whether a correction of relative size `size` is in rounding's
    /// reach, where steps only add noise: no step is halved there.
    pub(crate) fn in_rounding(&self, size: T) -> bool {
        size <= self.reach_of_rounding
    }
}

/// Whether a residual of norm `residual` closes the equations, at a stop
/// of corrections into `reach` ([`reach`]): within `ε^¾` of it. Used where
/// the equations outnumber the unknowns, whose least-squares stop may be
/// no answer at all.
pub(crate) fn closes<T: RealField + Copy>(residual: T, reach: T) -> bool {
    let eps = T::default_epsilon();
    let quarter = crate::scalar::sqrt(crate::scalar::sqrt(eps));
    residual * quarter <= eps * reach
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_relative_over_one_and_absolute_under() {
        assert_eq!(relative_size(&[1e-3, 2e-3], &[1000.0, 0.5]), 2e-3);
        assert_eq!(relative_size(&[1e-3, 2e-6], &[1000.0, 0.5]), 2e-6);
        assert_eq!(relative_size::<f64>(&[], &[]), 0.0);
        assert!(relative_size(&[1.0, f64::NAN, 0.5], &[1.0; 3]).is_nan());
        assert!(relative_size(&[f64::NAN, 0.5], &[1.0; 2]).is_nan());
        assert_eq!(
            relative_size(&[f64::INFINITY, 0.5], &[1.0; 2]),
            f64::INFINITY
        );
    }

    #[test]
    fn reach_is_the_largest_entry_times_its_value() {
        let (a, b) = ([0.5, -2.0], [3.0, 1.0]);
        assert_eq!(reach([&a[..], &b[..]].into_iter(), &[10.0, 0.1]), 20.0);
    }

    #[test]
    fn newton_stops_at_the_tolerance_or_where_rounding_stalls_it() {
        let tolerance = 4.0 * f64::EPSILON;
        let mut c = Corrections::new();
        // Squared corrections: on until the tolerance.
        assert!(!c.stop(1e-3, tolerance));
        assert!(!c.stop(1e-6, tolerance));
        assert!(!c.stop(1e-12, tolerance));
        assert!(c.stop(1e-16, tolerance));
        // Noise that does not shrink, past the tolerance but within √ε.
        let mut c = Corrections::new();
        assert!(!c.stop(1e-12, tolerance));
        assert!(!c.stop(2e-15, tolerance));
        assert!(c.stop(1e-15, tolerance));
        // Far from the answer, a correction that does not shrink is no stop.
        let mut c = Corrections::new();
        assert!(!c.stop(0.5, tolerance));
        assert!(!c.stop(0.5, tolerance));
    }

    #[test]
    fn a_residual_closes_within_three_quarters_of_the_precision() {
        assert!(closes(1e-12 * 1000.0, 1000.0));
        assert!(!closes(1e-10, 1.0));
        assert!(closes(1e-6f32, 1.0));
        assert!(!closes(1e-4f32, 1.0));
    }
}
