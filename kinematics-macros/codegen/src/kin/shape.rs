//! The shape of a chain that has a closed-form inverse (docs/math.md,
//! "Closed-form leg inverses").
//!
//! A leg is recognised by its shape, whatever its axes, offsets and
//! parameters: a *placement* that puts one point where the target puts
//! it, then a *wrist* at that point. Consecutive revolute joints with no
//! translation between them turn about one point, and that is all the
//! recognition needs:
//!
//! - wrist: spatial, the last three joints revolute through one point (a
//!   spherical joint), in legs of six or five joints; planar, the last
//!   joint revolute, in legs of three; none in spatial legs of three joints
//!   and planar legs of two, which place their end point;
//! - placement, the joints before the wrist (three, or two):
//!   - *swing*: a first joint of either kind, then one or two revolute
//!     joints through one point swinging a rod of constant length to the
//!     placed point (R-U-S, P-U-S, the Delta's R-U arm, P-R-S, planar R-R,
//!     P-R);
//!   - *slide*: one or two revolute joints through one point turning a
//!     prismatic joint (U-P-S, R-P-S, planar R-P).
//!
//! The generator writes out the inverse of each shape
//! (`emit::closed_form`, `emit::actuator`, `emit::solve`).

use crate::model::{Axis, Element, JointKind, Model, Space};

/// A leg's chain, as the recognition cut it.
pub(crate) struct ChainShape<'a> {
    /// The constants before the first joint.
    pub(crate) base: &'a [&'a Element],
    /// The constants after the wrist's last joint; `None` without a wrist.
    pub(crate) end: Option<&'a [&'a Element]>,
    pub(crate) placement: PlaceShape<'a>,
    pub(crate) wrist: WristShape<'a>,
}

/// A group of one or two revolute joints at one point: the first axis,
/// and for two the constants after it and the second axis.
pub(crate) type GroupShape<'a> = (Axis, Option<(&'a [&'a Element], Axis)>);

/// The placement, by its joints and constants.
pub(crate) enum PlaceShape<'a> {
    /// The group turns the prismatic joint along `axis`.
    Slide {
        group: GroupShape<'a>,
        /// From the group's last joint to the prismatic one.
        between: &'a [&'a Element],
        axis: Axis,
        /// From the prismatic joint to the placed point.
        offset: &'a [&'a Element],
    },
    /// The first joint (`lead`, about or along `axis`) carries the group,
    /// which swings the rod to the placed point.
    Swing {
        lead: JointKind,
        axis: Axis,
        /// From the first joint to the group.
        offset: &'a [&'a Element],
        group: GroupShape<'a>,
        /// From the group's last joint to the placed point.
        rod: &'a [&'a Element],
    },
}

/// The wrist, by its axes and the constants between them.
pub(crate) enum WristShape<'a> {
    None,
    Planar,
    Spherical {
        axes: [Axis; 3],
        after_first: &'a [&'a Element],
        after_second: &'a [&'a Element],
    },
}

/// A recognised chain: its shape, what its closed form solves, and in
/// words what it is.
pub(crate) struct Recognised<'a> {
    pub(crate) shape: ChainShape<'a>,
    /// The joint whose value alone sets the distance the placement
    /// reaches (a swing's first joint, a slide's prismatic one).
    pub(crate) distance_joint: usize,
    /// The name of the `closed_form::Solves` variant: `Pose`, `Reachable`
    /// (five joints for six rows) or `Position`.
    pub(crate) solves: &'static str,
    /// The shape recognised, in words, for the leg's documentation.
    pub(crate) words: String,
}

/// The chain cut at its joints: the constants before the first, and each
/// joint with the constants after it.
pub(crate) struct Cut<'a> {
    before: Vec<&'a Element>,
    joints: Vec<(JointKind, Axis, Vec<&'a Element>)>,
}

/// `model`'s chain cut at its joints.
pub(crate) fn cut(model: &Model) -> Cut<'_> {
    let mut before = Vec::new();
    let mut joints: Vec<(JointKind, Axis, Vec<&Element>)> = Vec::new();
    for element in &model.chain {
        match element {
            Element::Joint { index, axis } => {
                joints.push((model.joints[*index].kind, *axis, Vec::new()));
            }
            other => match joints.last_mut() {
                Some((_, _, after)) => after.push(other),
                None => before.push(other),
            },
        }
    }
    Cut { before, joints }
}

/// Whether constants move no point: rotations only.
fn turns_only(elements: &[&Element]) -> bool {
    elements.iter().all(|e| match e {
        Element::Translate(t) => t.iter().all(|c| c.number() == Some(0.0)),
        _ => true,
    })
}

/// The shape of the chain `cut` (of a leg in `space`), when it is one of
/// those above.
pub(crate) fn recognise<'a>(space: Space, cut: &'a Cut<'a>) -> Option<Recognised<'a>> {
    let joints = &cut.joints;
    let n = joints.len();
    let revolute = |i: usize| joints.get(i).is_some_and(|j| j.0 == JointKind::Revolute);
    let after = |i: usize| joints[i].2.as_slice();
    let (placing_joints, solves, wrist_words) = match (space, n) {
        (Space::Spatial, 5 | 6)
            if (n - 3..n).all(revolute) && turns_only(after(n - 3)) && turns_only(after(n - 2)) =>
        {
            let solves = if n == 6 { "Pose" } else { "Reachable" };
            (
                n - 3,
                solves,
                "then a spherical wrist (its last three joints)",
            )
        }
        (Space::Planar, 3) if revolute(2) => {
            (2, "Pose", "then its last joint turning the end frame")
        }
        (Space::Spatial, 3) | (Space::Planar, 2) => (n, "Position", "placing its end point"),
        _ => return None,
    };
    let last = placing_joints - 1;
    // One or two revolute joints at one point, from `first`.
    let group = |first: usize, count: usize| -> Option<GroupShape<'a>> {
        match count {
            1 => Some((joints[first].1, None)),
            2 if turns_only(after(first)) => {
                Some((joints[first].1, Some((after(first), joints[first + 1].1))))
            }
            _ => None,
        }
    };
    let count = if last == 1 { "one" } else { "two" };
    let plural = if last == 1 { "" } else { "s" };
    let (placement, distance_joint, placement_words) = if joints[last].0 == JointKind::Prismatic
        && (0..last).all(revolute)
        && (0..last).all(|i| turns_only(after(i)))
        && last >= 1
    {
        let place = PlaceShape::Slide {
            group: group(0, last)?,
            between: after(last - 1),
            axis: joints[last].1,
            offset: after(last),
        };
        let words = format!(
            "a slide: {count} revolute joint{plural} at one point turning the prismatic joint"
        );
        (place, last, words)
    } else if (1..=last).all(revolute) && (1..last).all(|i| turns_only(after(i))) && last >= 1 {
        let rod = after(last);
        if turns_only(rod) {
            return None;
        }
        let place = PlaceShape::Swing {
            lead: joints[0].0,
            axis: joints[0].1,
            offset: after(0),
            group: group(1, last)?,
            rod,
        };
        let words = format!(
            "a swing: the {} first joint, then {count} revolute joint{plural} at one point swinging a rod",
            joints[0].0.keyword(),
        );
        (place, 0, words)
    } else {
        return None;
    };
    let wrist = match (space, n - placing_joints) {
        (Space::Spatial, 3) => WristShape::Spherical {
            axes: [joints[n - 3].1, joints[n - 2].1, joints[n - 1].1],
            after_first: after(n - 3),
            after_second: after(n - 2),
        },
        (Space::Planar, 1) => WristShape::Planar,
        _ => WristShape::None,
    };
    Some(Recognised {
        shape: ChainShape {
            base: &cut.before,
            end: (placing_joints != n).then(|| after(n - 1)),
            placement,
            wrist,
        },
        distance_joint,
        solves,
        words: format!("{placement_words}, {wrist_words}"),
    })
}
