//! Closed-form inverses of the standard legs (docs/math.md, "Closed-form
//! leg inverses").
//!
//! `leg!` recognises the shape of a chain and writes it down as a
//! [`LegInverse`]: a [`Placement`] (the joints that put one point of the
//! leg, the centre of its wrist or its end, where the target puts it), a
//! [`Wrist`] (the revolute joints at that point that turn the end frame to
//! the target's orientation) and the constant transforms around them. This
//! module solves that description with three geometric subproblems:
//!
//! - [`turn_to`]: the rotation about an axis that takes one vector onto the
//!   direction of another;
//! - [`turn_to_distance`]: the rotations about an axis that put a point at
//!   a given distance from another (two, the two elbows);
//! - [`two_turns`]: the rotations about two axes through one point that take
//!   one vector onto another (two, the two ways a universal joint or the
//!   first two axes of a spherical one can do it);
//!
//! and [`slide_to_distance`], its prismatic counterpart. A [`Choice`]
//! ranks solutions: in the leg's declared working mode first, then within
//! its travel, then nearest the seed. Of the placements (up to four), the
//! best on the placement's own joints is kept; of its wrist's solutions
//! (two), the best on all joints.
//!
//! ```
//! use kinematics_runtime::closed_form::two_turns;
//! use nalgebra::Vector3;
//! // A universal joint (x then y) pointing the z axis at (1, 1, 1)/√3.
//! let q = Vector3::new(1.0, 1.0, 1.0).normalize();
//! for (a1, a2) in two_turns(&Vector3::x(), &Vector3::y(), &Vector3::z(), &q)
//!     .into_iter()
//!     .flatten()
//! {
//!     let r = a1.rotation(&Vector3::x()) * a2.rotation(&Vector3::y());
//!     assert!((r * Vector3::z() - q).norm() < 1e-15);
//! }
//! ```
//!
//! No trigonometric function of a joint is taken but the `atan2` that
//! gives each solution's angle (the closed forms' own, within two units in
//! the last place of the platform's, in about half its instructions): the
//! subproblems find cosines and sines, which build the rotations the next
//! one needs, and the solutions are told apart by their angles. Where
//! `leg!` writes a chain's inverse out and the second solution of a pair
//! is the first turned (`θ + π`, `π − θ`, `−θ`: a universal joint, a
//! spherical wrist of orthogonal axes), it has no `atan2` of its own
//! ([`turned`]).

mod actuator;
mod choice;
mod rigid;
mod shape;
mod solve;
mod subproblems;

pub use actuator::{Actuator, on_seed_turn, pick, pick_length, task_space_leg};
pub use choice::{Choice, Score, inverse};
pub use rigid::{Angle, Rigid, planar_frame, spatial_frame};
pub use shape::{Group, Lead, LegInverse, Placement, Solves, Values, Wrist, length, turned};
use solve::{in_declared_mode, those_that};
use subproblems::both;
pub use subproblems::{
    Across, slide_roots, slide_to_distance, sqrt_within, three_turns, turn_to, turn_to_distance,
    two_turns,
};

#[cfg(test)]
mod tests {
    use super::{Angle, turned};

    #[test]
    fn a_turned_angle_is_the_angle_of_its_flipped_cosine_and_sine() {
        let mut worst: f64 = 0.0;
        for i in 0..=20_000 {
            // Every angle of (−π, π], its ends included.
            let v = core::f64::consts::PI * (f64::from(i) / 10_000.0 - 1.0);
            let v = if i == 0 { core::f64::consts::PI } else { v };
            let angle = Angle::of(v.cos(), v.sin());
            let v = angle.value();
            for (cos, sin) in [(false, false), (true, true), (true, false), (false, true)] {
                let t = turned(v, cos, sin);
                let flipped = angle.turned(cos, sin);
                assert!(
                    t > -core::f64::consts::PI && t <= core::f64::consts::PI,
                    "{v} {t}"
                );
                // The same angle as the flipped cosine and sine, to rounding.
                let gap = (t - flipped.value()).abs();
                let gap = gap.min(core::f64::consts::TAU - gap);
                worst = worst.max(gap);
            }
        }
        assert!(worst < 1e-15, "{worst:e}");
    }
}
