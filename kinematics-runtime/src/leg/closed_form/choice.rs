//! How a solution is chosen among a closed form's: in the declared working
//! mode first, then within travel, then nearest the seed.

use nalgebra::{RealField, SVector};

use super::{Angle, Values, in_declared_mode, those_that};
use crate::leg::ik::within_turn;
use crate::leg::{Joint, JointKind, Leg, PoseOf};
use crate::pose::wrap_angle;

/// The best of the solutions offered: in the declared working mode, then
/// within the travel, then nearest the seed (revolute joints by the
/// shorter way round).
#[derive(Clone, Copy, Debug)]
pub struct Choice<'a, T, const N: usize> {
    joints: &'a [Joint; N],
    /// The seed, revolute joints on any turn.
    seed: SVector<T, N>,
    best: Option<(Score<T>, Values<T>)>,
}

/// How a solution ranks ([`Choice`]): misses of the working mode, misses
/// of the travel, distance² from the seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score<T> {
    branch: usize,
    limits: usize,
    distance: T,
}

impl<T: RealField + Copy> Score<T> {
    /// Whether this ranks before `other`.
    pub fn better_than(&self, other: &Score<T>) -> bool {
        (self.branch, self.limits) < (other.branch, other.limits)
            || ((self.branch, self.limits) == (other.branch, other.limits)
                && self.distance < other.distance)
    }
}

impl<'a, T: RealField + Copy, const N: usize> Choice<'a, T, N> {
    /// A choice for the leg whose `joints` (as the mechanism has them,
    /// working modes included) start at `seed`; a seed value that is not
    /// finite is unknown, and counts for no solution over another.
    pub fn new(joints: &'a [Joint; N], seed: SVector<T, N>) -> Self {
        Choice {
            joints,
            seed,
            best: None,
        }
    }

    /// Whether joint `index` at `value` is in its declared working mode
    /// (every value is, for a joint with none): the sign of a revolute
    /// joint's sine, of a prismatic joint's length.
    fn holds(&self, index: usize, value: &Angle<T>) -> bool {
        self.joints
            .get(index)
            .is_none_or(|j| in_declared_mode(j, value))
    }

    /// Of two solutions for joint `index` (its value by `value`), the one
    /// in its declared mode when only one is; both otherwise.
    pub fn in_mode<X: Copy>(
        &self,
        index: usize,
        pair: [Option<X>; 2],
        value: impl Fn(&X) -> Angle<T>,
    ) -> [Option<X>; 2] {
        those_that(pair, |x| self.holds(index, &value(x)))
    }

    /// The score of `values[from..to]`.
    #[inline]
    pub fn score(&self, values: &Values<T>, from: usize, to: usize) -> Score<T> {
        let mut score = Score {
            branch: 0,
            limits: 0,
            distance: T::zero(),
        };
        // (Indices under `N` and six: for the constant bounds the written-out
        // inverses pass, the compiler unrolls the loop.)
        for i in from..to.min(N) {
            let (Some(joint), Some(&value), Some(&s)) =
                (self.joints.get(i), values.get(i), self.seed.get(i))
            else {
                break;
            };
            if joint.branch.is_some_and(|b| !b.holds(joint.kind, value)) {
                score.branch += 1;
            }
            let d = match joint.kind {
                // The shorter way round.
                JointKind::Revolute => wrap_angle(value - s),
                JointKind::Prismatic => value - s,
            };
            // (A seed that is not finite is unknown, and tells nothing.)
            if d.is_finite() {
                score.distance += d * d;
            }
            if let Some(limits) = joint.limits {
                let v = match joint.kind {
                    JointKind::Revolute => within_turn(value, limits),
                    JointKind::Prismatic => value,
                };
                if v < nalgebra::convert(limits.lower) || v > nalgebra::convert(limits.upper) {
                    score.limits += 1;
                }
            }
        }
        score
    }

    /// Offers a solution whose first `from` joints scored `before`: kept
    /// if every value is finite and it beats the best so far.
    #[inline]
    pub fn take_after(&mut self, values: &Values<T>, before: &Score<T>, from: usize) {
        // `0 v` is zero for every finite `v` and not a number otherwise.
        let zeros = values
            .iter()
            .take(N)
            .fold(T::zero(), |sum, &v| sum + T::zero() * v);
        if zeros != T::zero() {
            return;
        }
        let rest = self.score(values, from, N);
        let score = Score {
            branch: before.branch + rest.branch,
            limits: before.limits + rest.limits,
            distance: before.distance + rest.distance,
        };
        if self.best.as_ref().is_none_or(|(b, _)| score.better_than(b)) {
            self.best = Some((score, *values));
        }
    }

    /// Whether the best solution offered is in every joint's declared
    /// working mode and within every joint's travel.
    pub fn best_is_clean(&self) -> bool {
        self.best
            .as_ref()
            .is_some_and(|(score, _)| score.branch == 0 && score.limits == 0)
    }

    /// The best solution offered, if any.
    pub fn best(&self) -> Option<SVector<T, N>> {
        let (_, values) = self.best?;
        Some(SVector::from_fn(|i, _| {
            values.get(i).copied().unwrap_or_else(T::zero)
        }))
    }
}

/// Leg `L`'s closed-form inverse for `target`: of every solution, the one
/// in its declared working mode, within its travel and nearest `seed`;
/// `None` when the leg has no closed form or the target is out of its
/// reach.
pub fn inverse<L, T, const M: usize, const N: usize>(
    target: &PoseOf<L, T, M, N>,
    seed: &SVector<T, N>,
    params: &L::Params<T>,
) -> Option<SVector<T, N>>
where
    L: Leg<M, N>,
    T: RealField + Copy,
{
    let mut choice = Choice::new(&L::JOINTS, *seed);
    L::closed_form_inverse(target, params, &mut choice);
    choice.best()
}
