//! Closed-form inverse kinematics for the chains that have one.
//!
//! A leg is recognised by its shape, whatever its axes, offsets and
//! parameters (docs/math.md, "Closed-form leg inverses"): a *placement*
//! that puts one point where the target puts it, then a *wrist* at that
//! point. Consecutive revolute joints with no translation between them turn
//! about one point, and that is all the recognition needs:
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
//! The expansion writes the leg as a `closed_form::LegInverse` of constant
//! transforms (literal ones multiplied out here; those of parameters
//! evaluated from `params` at run time), which the runtime's subproblems
//! solve, and writes the same steps out for the chain with its constants
//! folded: the actuator at a pose ([`actuator`](super::actuator)) and the
//! whole inverse ([`solve`](super::solve)), both from the [`ChainShape`]
//! found here.

use proc_macro2::TokenStream;
use quote::quote;

use crate::model::{Axis, Const, Element, JointKind, Model, Space};

/// A recognised chain: the `closed_form::LegInverse` that describes it,
/// and what it solves (the name of a `closed_form::Solves` variant).
pub(crate) struct ClosedForm {
    pub(crate) inverse: TokenStream,
    /// The joint whose value alone sets the distance the placement
    /// reaches (a swing's first joint, a slide's prismatic one).
    pub(crate) distance_joint: usize,
    pub(crate) solves: &'static str,
    /// The shape recognised, in words, for the leg's documentation.
    pub(crate) shape: String,
    /// `Leg::actuator`, written out for the chain.
    pub(crate) actuator: TokenStream,
    /// `Leg::closed_form_inverse`, written out where no constant of the
    /// placement or the wrist takes a sine or cosine of a parameter.
    pub(crate) solve: Option<TokenStream>,
}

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

/// The chain cut at its joints: the constants before the first, and each
/// joint with the constants after it.
struct Cut<'a> {
    before: Vec<&'a Element>,
    joints: Vec<(JointKind, [f64; 3], Vec<&'a Element>)>,
}

fn cut(model: &Model) -> Cut<'_> {
    let mut before = Vec::new();
    let mut joints: Vec<(JointKind, [f64; 3], Vec<&Element>)> = Vec::new();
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

/// The closed-form inverse of `model`, when its chain is one of the shapes
/// above.
pub(crate) fn inverse(model: &Model, na: &TokenStream) -> Option<ClosedForm> {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let Cut { before, joints } = cut(model);
    let n = joints.len();
    let revolute = |i: usize| joints.get(i).is_some_and(|j| j.0 == JointKind::Revolute);
    let after = |i: usize| joints[i].2.as_slice();
    let (placing_joints, wrist, solves, wrist_words) = match (model.space, n) {
        (Space::Spatial, 5 | 6)
            if (n - 3..n).all(revolute) && turns_only(after(n - 3)) && turns_only(after(n - 2)) =>
        {
            let k2 = rotation(after(n - 3), model, na);
            let k3 = rotation(after(n - 2), model, na);
            let [a1, a2, a3] = [n - 3, n - 2, n - 1].map(|i| vector(joints[i].1, na));
            let wrist = quote!(#cf::Wrist::spherical(#a1, #k2, #a2, #k3, #a3));
            let words = "then a spherical wrist (its last three joints)";
            (
                n - 3,
                wrist,
                if n == 6 { "Pose" } else { "Reachable" },
                words,
            )
        }
        (Space::Planar, 3) if revolute(2) => (
            2,
            quote!(#cf::Wrist::Planar),
            "Pose",
            "then its last joint turning the end frame",
        ),
        (Space::Spatial, 3) | (Space::Planar, 2) => (
            n,
            quote!(#cf::Wrist::None),
            "Position",
            "placing its end point",
        ),
        _ => return None,
    };
    let last = placing_joints - 1;
    let group_of = |first: usize, count: usize| -> Option<TokenStream> {
        let a = vector(joints[first].1, na);
        match count {
            1 => Some(quote!(#cf::Group::one(#a))),
            2 if turns_only(after(first)) => {
                let between = rotation(after(first), model, na);
                let b = vector(joints[first + 1].1, na);
                Some(quote!(#cf::Group::two(#a, #between, #b)))
            }
            _ => None,
        }
    };
    let placement_words;
    let distance_joint;
    let place;
    let placement = if joints[last].0 == JointKind::Prismatic
        && (0..last).all(revolute)
        && (0..last).all(|i| turns_only(after(i)))
        && last >= 1
    {
        // Slide: the group, the prismatic joint, the offset to the point.
        let group = group_of(0, last)?;
        let between = rotation(after(last - 1), model, na);
        let axis = vector(joints[last].1, na);
        let offset = rigid(after(last), model, na);
        distance_joint = last;
        placement_words = format!(
            "a slide: {} revolute joint{} at one point turning the prismatic joint",
            if last == 1 { "one" } else { "two" },
            if last == 1 { "" } else { "s" },
        );
        place = PlaceShape::Slide {
            group: (joints[0].1, (last == 2).then(|| (after(0), joints[1].1))),
            between: after(last - 1),
            axis: joints[last].1,
            offset: after(last),
        };
        quote!(#cf::Placement::Slide { group: #group, between: #between, axis: #axis, offset: #offset })
    } else if (1..=last).all(revolute) && (1..last).all(|i| turns_only(after(i))) && last >= 1 {
        // Swing: the first joint, its offset, the group, the rod.
        let rod = after(last);
        if turns_only(rod) {
            return None;
        }
        let lead_axis = vector(joints[0].1, na);
        let lead = match joints[0].0 {
            JointKind::Revolute => quote!(#cf::Lead::Revolute(#lead_axis)),
            JointKind::Prismatic => quote!(#cf::Lead::Prismatic(#lead_axis)),
        };
        let offset = rigid(after(0), model, na);
        let group = group_of(1, last)?;
        place = PlaceShape::Swing {
            lead: joints[0].0,
            axis: joints[0].1,
            offset: after(0),
            group: (joints[1].1, (last == 2).then(|| (after(1), joints[2].1))),
            rod,
        };
        let rod = rigid(rod, model, na);
        distance_joint = 0;
        placement_words = format!(
            "a swing: the {} first joint, then {} revolute joint{} at one point swinging a rod",
            joints[0].0.keyword(),
            if last == 1 { "one" } else { "two" },
            if last == 1 { "" } else { "s" },
        );
        quote!(#cf::Placement::Swing { lead: #lead, offset: #offset, group: #group, rod: #rod })
    } else {
        return None;
    };
    let base = rigid(&before, model, na);
    let end = if placing_joints == n {
        quote!(#cf::Rigid::identity())
    } else {
        rigid(after(n - 1), model, na)
    };
    let inverse = quote! {
        #cf::LegInverse {
            base: #base,
            placement: #placement,
            wrist: #wrist,
            end: #end,
        }
    };
    let shape = format!("{placement_words}, {wrist_words}");
    let wrist = match (model.space, n - placing_joints) {
        (Space::Spatial, 3) => WristShape::Spherical {
            axes: [joints[n - 3].1, joints[n - 2].1, joints[n - 1].1],
            after_first: after(n - 3),
            after_second: after(n - 2),
        },
        (Space::Planar, 1) => WristShape::Planar,
        _ => WristShape::None,
    };
    let chain = ChainShape {
        base: &before,
        end: (placing_joints != n).then(|| after(n - 1)),
        placement: place,
        wrist,
    };
    let actuator = super::actuator::emit(model, &chain, distance_joint, na);
    let solve = super::solve::emit(model, &chain, model.space.task_rows(), n, na);
    Some(ClosedForm {
        inverse,
        distance_joint,
        solves,
        shape,
        actuator,
        solve,
    })
}

/// A unit axis as a vector expression.
fn vector(v: [f64; 3], na: &TokenStream) -> TokenStream {
    let unit = match v {
        [1.0, 0.0, 0.0] => Some(quote!(#na::Vector3::<T>::x())),
        [0.0, 1.0, 0.0] => Some(quote!(#na::Vector3::<T>::y())),
        [0.0, 0.0, 1.0] => Some(quote!(#na::Vector3::<T>::z())),
        [-1.0, 0.0, 0.0] => Some(quote!((-#na::Vector3::<T>::x()))),
        [0.0, -1.0, 0.0] => Some(quote!((-#na::Vector3::<T>::y()))),
        [0.0, 0.0, -1.0] => Some(quote!((-#na::Vector3::<T>::z()))),
        _ => None,
    };
    unit.unwrap_or_else(|| {
        let [x, y, z] = v.map(|c| number(c, na));
        quote!(#na::Vector3::<T>::new(#x, #y, #z))
    })
}

/// The rotation part of constants, as a `Matrix3<T>` expression.
fn rotation(elements: &[&Element], model: &Model, na: &TokenStream) -> TokenStream {
    if elements.iter().all(|e| matches!(e, Element::Translate(_))) {
        quote!(#na::Matrix3::<T>::identity())
    } else {
        let r = rigid(elements, model, na);
        quote!((#r).rotation)
    }
}

/// A number as an expression of type `T`.
fn number(v: f64, na: &TokenStream) -> TokenStream {
    let lit = proc_macro2::Literal::f64_unsuffixed(v.abs());
    if v < 0.0 {
        quote!((-#na::convert::<f64, T>(#lit)))
    } else {
        quote!(#na::convert::<f64, T>(#lit))
    }
}

/// A literal rigid transform: rotation then translation, `x ↦ R x + t`.
#[derive(Clone, Copy, PartialEq)]
struct Literal {
    r: [[f64; 3]; 3],
    t: [f64; 3],
}

impl Literal {
    const IDENTITY: Literal = Literal {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    fn then(&self, next: &Literal) -> Literal {
        let mut out = Literal {
            r: [[0.0; 3]; 3],
            t: self.t,
        };
        for i in 0..3 {
            for j in 0..3 {
                out.r[i][j] = (0..3).map(|k| self.r[i][k] * next.r[k][j]).sum();
            }
            out.t[i] += (0..3).map(|k| self.r[i][k] * next.t[k]).sum::<f64>();
        }
        out
    }

    fn about(axis: [f64; 3], angle: f64) -> Literal {
        let (s, c) = angle.sin_cos();
        let v = 1.0 - c;
        let [x, y, z] = axis;
        Literal {
            r: [
                [c + v * x * x, v * x * y - s * z, v * x * z + s * y],
                [v * x * y + s * z, c + v * y * y, v * y * z - s * x],
                [v * x * z - s * y, v * y * z + s * x, c + v * z * z],
            ],
            t: [0.0; 3],
        }
    }
}

/// Constants as one `Rigid<T>` expression: literal runs multiplied out at
/// expansion, parameterised elements evaluated at run time.
fn rigid(elements: &[&Element], model: &Model, na: &TokenStream) -> TokenStream {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let mut factors: Vec<TokenStream> = Vec::new();
    let mut pending = Literal::IDENTITY;
    let flush = |pending: &mut Literal, factors: &mut Vec<TokenStream>| {
        if *pending != Literal::IDENTITY {
            let r = pending.r.iter().flatten().map(|&v| number(v, na));
            let [x, y, z] = pending.t.map(|c| number(c, na));
            factors.push(quote!(#cf::Rigid { rotation: #na::Matrix3::new(#(#r),*), translation: #na::Vector3::new(#x, #y, #z) }));
        }
        *pending = Literal::IDENTITY;
    };
    for element in elements {
        match element {
            Element::Translate(t) => match [t[0].number(), t[1].number(), t[2].number()] {
                [Some(x), Some(y), Some(z)] => {
                    pending = pending.then(&Literal {
                        r: Literal::IDENTITY.r,
                        t: [x, y, z],
                    });
                }
                _ => {
                    flush(&mut pending, &mut factors);
                    let [x, y, z] = t.clone().map(|c| constant(&c, model, na));
                    factors.push(quote!(#cf::Rigid::translate(#x, #y, #z)));
                }
            },
            Element::Rotate { axis, angle } => match angle.number() {
                Some(a) => pending = pending.then(&Literal::about(*axis, a)),
                None => {
                    flush(&mut pending, &mut factors);
                    let [x, y, z] = axis.map(|c| number(c, na));
                    let a = constant(angle, model, na);
                    factors.push(quote!(#cf::Rigid::about([#x, #y, #z], #a)));
                }
            },
            Element::Joint { .. } => {}
        }
    }
    flush(&mut pending, &mut factors);
    let mut factors = factors.into_iter();
    match factors.next() {
        None => quote!(#cf::Rigid::<T>::identity()),
        Some(first) => factors.fold(first, |acc, f| quote!(#acc.then(&#f))),
    }
}

/// A checked constant as a Rust expression of `params`.
fn constant(c: &Const, model: &Model, na: &TokenStream) -> TokenStream {
    match c {
        Const::Number(v) => number(*v, na),
        Const::Param(i) => {
            let p = &model.params[*i];
            quote!(params.#p)
        }
        Const::Neg(a) => {
            let a = constant(a, model, na);
            quote!((-(#a)))
        }
        Const::Add(a, b) | Const::Sub(a, b) | Const::Mul(a, b) => {
            let (x, y) = (constant(a, model, na), constant(b, model, na));
            match c {
                Const::Add(..) => quote!((#x + #y)),
                Const::Sub(..) => quote!((#x - #y)),
                _ => quote!((#x * #y)),
            }
        }
        Const::Sin(a) => {
            let a = constant(a, model, na);
            quote!((#a).sin())
        }
        Const::Cos(a) => {
            let a = constant(a, model, na);
            quote!((#a).cos())
        }
    }
}
