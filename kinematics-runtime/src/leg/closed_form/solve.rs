//! A [`LegInverse`] solved: the placements, then the wrist of the best.

use nalgebra::{Matrix3, RealField, Vector3};

use super::{
    Angle, Choice, Lead, LegInverse, Placement, Score, Values, Wrist, both, length,
    slide_to_distance, three_turns, turn_to_distance,
};
use crate::leg::{Joint, JointKind};

/// A value of a swing's first joint, the frame it turns the group's in, and
/// where it puts the group's point.
pub(super) type LeadValue<T> = (Angle<T>, Matrix3<T>, Vector3<T>);

/// A placement found: its joints' values, the rotation of the frame the
/// group turns in, and the group's angles.
pub(super) type Placed<T> = (Values<T>, Matrix3<T>, [Angle<T>; 2]);

impl<T: RealField + Copy> LegInverse<T> {
    /// Solves for the end frame at (`position`, `rotation`): of the
    /// placements, the best by `choice` on the placement's joints; then of
    /// the wrist's solutions for it, the best on all joints, which
    /// `choice` keeps.
    pub fn solve<const N: usize>(
        &self,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        choice: &mut Choice<'_, T, N>,
    ) {
        // The placed point: the end frame's origin less the end's offset.
        let point = match self.wrist {
            Wrist::None => *position,
            _ => position - rotation * self.end.rotation.transpose() * self.end.translation,
        };
        let base_t = self.base.rotation.transpose();
        let u = base_t * (point - self.base.translation);
        let mut placed: [Option<Placed<T>>; 4] = [None; 4];
        let (group, count, tail) = match &self.placement {
            Placement::Swing {
                lead,
                offset,
                group,
                rod,
            } => {
                let rod_length = rod.translation.norm();
                // Each value of the first joint, the frame it turns the
                // group's in, and where it puts the group's point.
                let leads: [Option<LeadValue<T>>; 2] = match lead {
                    Lead::Revolute(k) => both(
                        turn_to_distance(k, &offset.translation, &u, rod_length),
                        |a| {
                            let r = a.rotation(k);
                            (a, r * offset.rotation, r * offset.translation)
                        },
                    ),
                    Lead::Prismatic(a) => both(
                        slide_to_distance(a, &(offset.translation - u), rod_length),
                        |s| (length(s), offset.rotation, a * s + offset.translation),
                    ),
                };
                let mut slot = placed.iter_mut();
                for (value, frame, at) in choice.in_mode(0, leads, |l| l.0).into_iter().flatten() {
                    let toward = frame.transpose() * (u - at);
                    let value = match lead {
                        Lead::Revolute(_) => value.value(),
                        Lead::Prismatic(_) => value.cos,
                    };
                    for angles in group.turns(&rod.translation, &toward).into_iter().flatten() {
                        let mut values = [T::zero(); 6];
                        values[0] = value;
                        values[1] = angles[0].value();
                        values[2] = angles[1].value();
                        if let Some(slot) = slot.next() {
                            *slot = Some((values, frame, angles));
                        }
                    }
                }
                (group, 1 + group.joints, rod.rotation)
            }
            Placement::Slide {
                group,
                between,
                axis,
                offset,
            } => {
                let lengths = both(
                    slide_to_distance(axis, &offset.translation, u.norm()),
                    length,
                );
                let mut slot = placed.iter_mut();
                for s in choice
                    .in_mode(group.joints, lengths, |v| *v)
                    .into_iter()
                    .flatten()
                {
                    let along = between * (axis * s.cos + offset.translation);
                    for angles in group.turns(&along, &u).into_iter().flatten() {
                        let mut values = [T::zero(); 6];
                        values[0] = angles[0].value();
                        values[1] = angles[1].value();
                        values[group.joints] = s.cos;
                        if let Some(slot) = slot.next() {
                            *slot = Some((values, Matrix3::identity(), angles));
                        }
                    }
                }
                (group, group.joints + 1, between * offset.rotation)
            }
        };
        // The best placement on its own joints, then its wrist.
        let mut best: Option<(Score<T>, Placed<T>)> = None;
        for candidate in placed.into_iter().flatten() {
            let score = choice.score(&candidate.0, 0, count);
            if best.as_ref().is_none_or(|(b, _)| score.better_than(b)) {
                best = Some((score, candidate));
            }
        }
        let Some((placement, (mut values, frame, angles))) = best else {
            return;
        };
        let left = (frame * group.rotation_at(&angles) * tail).transpose()
            * base_t
            * rotation
            * self.end.rotation.transpose();
        // The wrist's solutions, scored on its own joints with the
        // placement's score added.
        match &self.wrist {
            Wrist::None => choice.take_after(&values, &placement, count),
            Wrist::Planar => {
                if let Some(v) = values.get_mut(count) {
                    *v = Angle::of(left[(0, 0)], left[(1, 0)]).value();
                }
                choice.take_after(&values, &placement, count);
            }
            Wrist::Spherical { axes, rotation } => {
                for angles in three_turns(axes, &(left * rotation.transpose()))
                    .into_iter()
                    .flatten()
                {
                    for (slot, a) in values.iter_mut().skip(count).zip(angles) {
                        *slot = a.value();
                    }
                    choice.take_after(&values, &placement, count);
                }
            }
        }
    }
}

/// Whether `joint` at `value` (an angle's cosine and sine, or a length as
/// [`length`] holds it) is in its declared working mode (every value is,
/// for a joint with none): the sign of a revolute joint's sine, of a
/// prismatic joint's length.
pub(super) fn in_declared_mode<T: RealField + Copy>(joint: &Joint, value: &Angle<T>) -> bool {
    joint.branch.is_none_or(|b| {
        b.has_sign(match joint.kind {
            JointKind::Revolute => value.sin,
            JointKind::Prismatic => value.cos,
        })
    })
}

/// Of two solutions, those that `hold`, when one does and the other not;
/// both otherwise.
#[inline(always)]
pub(super) fn those_that<X: Copy>(
    pair: [Option<X>; 2],
    hold: impl Fn(&X) -> bool,
) -> [Option<X>; 2] {
    let keep = [
        pair[0].is_some_and(|x| hold(&x)),
        pair[1].is_some_and(|x| hold(&x)),
    ];
    if keep[0] == keep[1] {
        pair
    } else {
        [pair[0].filter(|_| keep[0]), pair[1].filter(|_| keep[1])]
    }
}
