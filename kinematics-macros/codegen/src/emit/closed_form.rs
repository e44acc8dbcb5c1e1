//! Closed-form inverse kinematics for the chains that have one, of the
//! shapes the kinematics layer recognises ([`recognise`](crate::kin)).
//!
//! The expansion writes the leg as a `closed_form::LegInverse` of constant
//! transforms (literal ones multiplied out here; those of parameters
//! evaluated from `params` at run time), which the runtime's subproblems
//! solve, and writes the same steps out for the chain with its constants
//! folded: the actuator at a pose ([`actuator`](super::actuator)) and the
//! whole inverse ([`solve`](super::solve)), both from the chain's shape.

use proc_macro2::TokenStream;
use quote::quote;

use crate::kin::{ChainShape, GroupShape, PlaceShape, WristShape, cut, recognise};
use crate::model::{Const, Element, JointKind, Model};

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

/// The closed-form inverse of `model`, when its chain is of a shape the
/// kinematics layer recognises.
pub(crate) fn inverse(model: &Model, na: &TokenStream) -> Option<ClosedForm> {
    let cut = cut(model);
    let recognised = recognise(model.space, &cut)?;
    let shape = &recognised.shape;
    let n = model.joints.len();
    Some(ClosedForm {
        inverse: leg_inverse(model, shape, na),
        distance_joint: recognised.distance_joint,
        solves: recognised.solves,
        actuator: super::actuator::emit(model, shape, recognised.distance_joint, na),
        solve: super::solve::emit(model, shape, model.space.task_rows(), n, na),
        shape: recognised.words,
    })
}

/// The `closed_form::LegInverse` of the chain `shape`: its constants as
/// `Rigid`s and rotations, its axes as vectors.
fn leg_inverse(model: &Model, shape: &ChainShape<'_>, na: &TokenStream) -> TokenStream {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let group = |(a, second): &GroupShape<'_>| {
        let a = vector(*a, na);
        match second {
            None => quote!(#cf::Group::one(#a)),
            Some((between, b)) => {
                let (between, b) = (rotation(between, model, na), vector(*b, na));
                quote!(#cf::Group::two(#a, #between, #b))
            }
        }
    };
    let placement = match &shape.placement {
        PlaceShape::Slide {
            group: g,
            between,
            axis,
            offset,
        } => {
            let (group, between) = (group(g), rotation(between, model, na));
            let (axis, offset) = (vector(*axis, na), rigid(offset, model, na));
            quote!(#cf::Placement::Slide { group: #group, between: #between, axis: #axis, offset: #offset })
        }
        PlaceShape::Swing {
            lead,
            axis,
            offset,
            group: g,
            rod,
        } => {
            let lead_axis = vector(*axis, na);
            let lead = match lead {
                JointKind::Revolute => quote!(#cf::Lead::Revolute(#lead_axis)),
                JointKind::Prismatic => quote!(#cf::Lead::Prismatic(#lead_axis)),
            };
            let (offset, group, rod) = (rigid(offset, model, na), group(g), rigid(rod, model, na));
            quote!(#cf::Placement::Swing { lead: #lead, offset: #offset, group: #group, rod: #rod })
        }
    };
    let wrist = match &shape.wrist {
        WristShape::Spherical {
            axes,
            after_first,
            after_second,
        } => {
            let k2 = rotation(after_first, model, na);
            let k3 = rotation(after_second, model, na);
            let [a1, a2, a3] = axes.map(|a| vector(a, na));
            quote!(#cf::Wrist::spherical(#a1, #k2, #a2, #k3, #a3))
        }
        WristShape::Planar => quote!(#cf::Wrist::Planar),
        WristShape::None => quote!(#cf::Wrist::None),
    };
    let base = rigid(shape.base, model, na);
    let end = match shape.end {
        None => quote!(#cf::Rigid::identity()),
        Some(end) => rigid(end, model, na),
    };
    quote! {
        #cf::LegInverse {
            base: #base,
            placement: #placement,
            wrist: #wrist,
            end: #end,
        }
    }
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
