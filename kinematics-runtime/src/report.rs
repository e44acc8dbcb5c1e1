//! Reports for snapshot tests (with `std`): a leg's or a mechanism's
//! kinematics at given configurations as stable text, for
//! `insta::assert_snapshot!` or any golden file.
//!
//! What makes it stable:
//!
//! - **Significant digits**: 8 by default. A real change of `1e-6`
//!   (relative) moves a value by at least ten units of its eighth digit, so
//!   it always shows; `f64` round-off (`1e-16`, or `1e-13` after a solve's
//!   conditioning) moves it across a rounding boundary only when it lies
//!   within that of one, about once in `10⁵` values or fewer. Fewer digits
//!   ([`Report::with_digits`]) compare single precision with double: `f32`
//!   computes a leg's kinematics to about `1e-7` (relative) and a closed
//!   loop's `J_c` to a few `1e-6`, under a unit of the fourth digit
//!   (`1e-4` to `1e-3`). At 4 digits the two print alike at the
//!   configurations `tests/suite/report.rs` checks; a value within that error of
//!   a rounding boundary would not, so compare precisions at
//!   configurations you have checked.
//! - **Zeros**: an entry smaller than `10^−(digits + 2)` of its matrix's (or
//!   vector's, or pose's) largest entry, and at least of 1, prints as `0`:
//!   a zero computed by cancellation is noise of either sign, and `−0` is
//!   `0`.
//! - **Rows** as the math writes them: a matrix row by row, a vector as one
//!   row of its entries, a spatial pose as its position and its rotation's
//!   rows.

use std::fmt::Write as _;
use std::string::String;

use nalgebra::{RealField, SMatrix, SVector};

use crate::closed_loop::Kinematics;
use crate::leg::{Leg, PoseOf};
use crate::mechanism::DifferentialOptions;
use crate::pose::{PlanarPose, SpatialPose};
use crate::solve::FkOptions;

/// A report being written: sections of named values, each line stable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    digits: usize,
    text: String,
}

impl Default for Report {
    fn default() -> Self {
        Report::new()
    }
}

impl Report {
    /// An empty report, 8 significant digits.
    pub fn new() -> Self {
        Report::with_digits(8)
    }

    /// An empty report printing `digits` significant digits (at least 1).
    pub fn with_digits(digits: usize) -> Self {
        Report {
            digits: digits.max(1),
            text: String::new(),
        }
    }

    /// The text written so far.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The text.
    pub fn finish(self) -> String {
        self.text
    }

    /// `== title`, a heading.
    pub fn section(&mut self, title: &str) -> &mut Self {
        if !self.text.is_empty() {
            self.text.push('\n');
        }
        let _ = writeln!(self.text, "== {title}");
        self
    }

    /// `name: text`, as given (a status, a count).
    pub fn line(&mut self, name: &str, text: impl core::fmt::Display) -> &mut Self {
        let _ = writeln!(self.text, "{name}: {text}");
        self
    }

    /// `name: v`.
    pub fn scalar<T: RealField + Copy>(&mut self, name: &str, v: T) -> &mut Self {
        let v = to_f64(v);
        let text = self.number(v, v.abs());
        self.line(name, text)
    }

    /// `name: [a, b, …]`.
    pub fn vector<T: RealField + Copy, const N: usize>(
        &mut self,
        name: &str,
        v: &SVector<T, N>,
    ) -> &mut Self {
        let values: Vec<f64> = v.iter().map(|x| to_f64(*x)).collect();
        let row = self.row(&values, largest(&values));
        self.line(name, row)
    }

    /// `name:` then each row, `[a, b, …]`, on a line of its own.
    pub fn matrix<T: RealField + Copy, const R: usize, const C: usize>(
        &mut self,
        name: &str,
        m: &SMatrix<T, R, C>,
    ) -> &mut Self {
        let values: Vec<f64> = m.iter().map(|x| to_f64(*x)).collect();
        let scale = largest(&values);
        let _ = writeln!(self.text, "{name}:");
        for r in 0..R {
            let row: Vec<f64> = (0..C).map(|c| to_f64(m[(r, c)])).collect();
            let row = self.row(&row, scale);
            let _ = writeln!(self.text, "  {row}");
        }
        self
    }

    /// A pose: planar `x, y, phi`, or spatial position and rotation rows.
    pub fn pose<P: Reported>(&mut self, name: &str, pose: &P) -> &mut Self {
        pose.write(name, self);
        self
    }

    /// The leg `L` (its unit value, `Rpr`) at `q` moving at `q_dot`: its
    /// pose, `J` and `J̇`.
    pub fn leg<L, T, const M: usize, const N: usize>(
        &mut self,
        _leg: L,
        q: &SVector<T, N>,
        q_dot: &SVector<T, N>,
        params: &L::Params<T>,
    ) -> &mut Self
    where
        L: Leg<M, N>,
        T: RealField + Copy,
        PoseOf<L, T, M, N>: Reported,
    {
        let k = L::kinematics(q, q_dot, params);
        self.vector("q", q)
            .vector("q_dot", q_dot)
            .pose("pose", &k.pose)
            .matrix("J", &k.jacobian)
            .matrix("J_dot", &k.jacobian_dot)
    }

    /// The mechanism `M`'s (its unit value, `ThreeRpr`) forward kinematics
    /// at the actuators `q_a` from `guess`, moving at `q_a_dot`: status,
    /// iterations and pose, then `J_c` and `J̇_c` at the answer (or why they
    /// are not).
    #[allow(clippy::too_many_arguments)]
    pub fn forward<
        M,
        T,
        const K: usize,
        const NC: usize,
        const NA: usize,
        const NP: usize,
        const R: usize,
    >(
        &mut self,
        _mechanism: M,
        q_a: &SVector<T, NA>,
        q_a_dot: &SVector<T, NA>,
        guess: &M::Pose<T>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> &mut Self
    where
        M: Kinematics<K, NC, NA, NP, R>,
        T: RealField + Copy,
        M::Pose<T>: Reported,
    {
        self.vector("q_a", q_a).vector("q_a_dot", q_a_dot);
        let fk = match M::forward_kinematics_from_pose(q_a, guess, params, options) {
            Ok(fk) => fk,
            Err(e) => return self.line("error", e),
        };
        self.line("status", format_args!("{:?}", fk.status))
            .line("iterations", fk.iterations)
            .pose("pose", &fk.pose);
        let options = DifferentialOptions {
            singular_threshold: options.singular_threshold,
        };
        match M::differential(&fk.q_c, Some(q_a_dot), params, &options) {
            Ok(d) => self
                .matrix("J_c", &d.jacobian)
                .matrix("J_c_dot", &d.jacobian_dot),
            Err(e) => self.line("J_c", e),
        }
    }

    /// `[a, b, …]`, each entry against `scale`.
    fn row(&self, values: &[f64], scale: f64) -> String {
        let entries: Vec<String> = values.iter().map(|v| self.number(*v, scale)).collect();
        format!("[{}]", entries.join(", "))
    }

    /// `v` in the report's digits, `0` under the floor of `scale`.
    fn number(&self, v: f64, scale: f64) -> String {
        number(v, scale, self.digits)
    }
}

/// `v` with `digits` significant digits: fixed notation from `1e-4` up to
/// `10^digits`, scientific beyond; `0` when `|v|` is under
/// `10^−(digits + 2) · max(scale, 1)`.
fn number(v: f64, scale: f64, digits: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let floor = 10f64.powi(-(digits as i32 + 2)) * scale.max(1.0);
    if v.abs() < floor {
        return "0".into();
    }
    // Rounded once, by the formatter: its digits and exponent.
    let sci = format!("{:.*e}", digits - 1, v);
    let Some((mantissa, exponent)) = sci.split_once('e') else {
        return sci;
    };
    let Ok(exponent) = exponent.parse::<i32>() else {
        return sci;
    };
    let (sign, mantissa) = match mantissa.strip_prefix('-') {
        Some(m) => ("-", m),
        None => ("", mantissa),
    };
    let figures: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    if exponent < -4 || exponent >= digits as i32 {
        return format!("{sign}{mantissa}e{exponent}");
    }
    let fixed = if exponent < 0 {
        format!("0.{}{figures}", "0".repeat((-exponent - 1) as usize))
    } else {
        let point = exponent as usize + 1;
        if point >= figures.len() {
            figures.clone()
        } else {
            format!("{}.{}", &figures[..point], &figures[point..])
        }
    };
    format!("{sign}{fixed}")
}

fn to_f64<T: RealField + Copy>(v: T) -> f64 {
    nalgebra::try_convert::<T, f64>(v).unwrap_or(f64::NAN)
}

/// The largest magnitude of `values` (NaN and infinities aside).
fn largest(values: &[f64]) -> f64 {
    values
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0, |m, v| m.max(v.abs()))
}

/// A pose a [`Report`] can write.
pub trait Reported {
    /// Writes the pose as `name`.
    fn write(&self, name: &str, report: &mut Report);
}

impl<T: RealField + Copy> Reported for PlanarPose<T> {
    fn write(&self, name: &str, report: &mut Report) {
        let (x, y, phi) = (to_f64(self.x), to_f64(self.y), to_f64(self.phi));
        let scale = x.abs().max(y.abs());
        let text = format!(
            "x {}, y {}, phi {}",
            report.number(x, scale),
            report.number(y, scale),
            report.number(phi, phi.abs())
        );
        report.line(name, text);
    }
}

impl<T: RealField + Copy> Reported for SpatialPose<T> {
    fn write(&self, name: &str, report: &mut Report) {
        report
            .vector(&format!("{name} position"), &self.position)
            .matrix(&format!("{name} rotation"), self.rotation.matrix());
    }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_keep_their_significant_digits() {
        assert_eq!(number(4.151399621672701, 4.2, 8), "4.1513996");
        assert_eq!(number(-0.09983341664682818, 1.0, 8), "-0.099833417");
        assert_eq!(number(1234.56789, 1234.6, 4), "1235");
        assert_eq!(number(9.999999999, 10.0, 8), "10.000000");
        assert_eq!(number(123456789.0, 1.0, 8), "1.2345679e8");
        assert_eq!(number(2.5e-7, 1e-6, 8), "2.5000000e-7");
        // Under the floor, either sign: 0.
        assert_eq!(number(-3e-17, 1.0, 8), "0");
        assert_eq!(number(-0.0, 0.0, 8), "0");
        assert_eq!(number(f64::NAN, 1.0, 8), "NaN");
    }
}
