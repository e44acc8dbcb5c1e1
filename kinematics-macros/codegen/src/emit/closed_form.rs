//! Closed-form inverse kinematics for the chains that have one.
//!
//! Recognised: the U-P-S leg of a Stewart-Gough platform, written as
//! `[translate(b);] revolute about x; revolute about y; prismatic along z;
//! revolute about x; revolute about y; revolute about z; [translate(t);]`.
//! Its inverse is the leg vector from the base point to the platform point:
//! its length is the prismatic joint, its direction the universal joint,
//! and the spherical joint takes up the remaining rotation. Every `asin`
//! argument is clamped to `[−1, 1]` against rounding.

use proc_macro2::TokenStream;
use quote::quote;

use crate::model::{Const, Element, JointKind, Model, Space};

/// The closed-form inverse of `model`, as the body of a function of
/// `target: &SpatialPose<T>` and `params` returning `Option<SVector<T, 6>>`,
/// or `None` when the chain is not one this module knows.
pub(crate) fn ups_inverse(model: &Model, na: &TokenStream) -> Option<TokenStream> {
    if model.space != Space::Spatial {
        return None;
    }
    let chain = &model.chain;
    let (base, rest) = match chain.first() {
        Some(Element::Translate(t)) => (Some(t), &chain[1..]),
        _ => (None, &chain[..]),
    };
    let (joints, tail) = rest.split_at(rest.len().min(6));
    let platform = match tail {
        [] => None,
        [Element::Translate(t)] => Some(t),
        _ => return None,
    };
    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const Z: [f64; 3] = [0.0, 0.0, 1.0];
    let pattern = [
        (JointKind::Revolute, X),
        (JointKind::Revolute, Y),
        (JointKind::Prismatic, Z),
        (JointKind::Revolute, X),
        (JointKind::Revolute, Y),
        (JointKind::Revolute, Z),
    ];
    if joints.len() != 6 {
        return None;
    }
    for (element, (kind, axis)) in joints.iter().zip(pattern) {
        match element {
            Element::Joint { index, axis: a }
                if model.joints[*index].kind == kind && *a == axis => {}
            _ => return None,
        }
    }
    let vec3 = |t: Option<&[Const; 3]>| match t {
        Some([x, y, z]) => {
            let (x, y, z) = (
                constant(x, model, na),
                constant(y, model, na),
                constant(z, model, na),
            );
            quote!(#na::Vector3::new(#x, #y, #z))
        }
        None => quote!(#na::Vector3::<T>::zeros()),
    };
    let (b, t) = (vec3(base), vec3(platform));
    Some(quote! {
        let one = #na::one::<T>();
        let r = *target.rotation.matrix();
        // The platform point in the base frame: origin = point + R t.
        let (base, tool) = (#b, #t);
        let leg = target.position - r * tool - base;
        let d = leg.norm();
        // A leg of (rounding-level) zero length has no direction: singular.
        let tiny = T::default_epsilon() * #na::convert::<f64, T>(16.0) * (one + target.position.norm() + base.norm() + tool.norm());
        if !(d > tiny) {
            return ::core::option::Option::None;
        }
        let n = leg / d;
        // n = Rx(u1) Ry(u2) ẑ = (sin u2, −sin u1 cos u2, cos u1 cos u2).
        let u2 = n.x.max(-one).min(one).asin();
        let u1 = (-n.y).atan2(n.z);
        let universal = *(#na::Rotation3::from_axis_angle(&#na::Vector3::x_axis(), u1)
            * #na::Rotation3::from_axis_angle(&#na::Vector3::y_axis(), u2))
        .matrix();
        // S = Rx(s1) Ry(s2) Rz(s3) = (Rx(u1) Ry(u2))ᵀ R.
        let s = universal.transpose() * r;
        let s2 = s[(0, 2)].max(-one).min(one).asin();
        let s1 = (-s[(1, 2)]).atan2(s[(2, 2)]);
        let s3 = (-s[(0, 1)]).atan2(s[(0, 0)]);
        ::core::option::Option::Some(#na::SVector::<T, 6>::from_column_slice(&[u1, u2, d, s1, s2, s3]))
    })
}

/// A checked constant as a Rust expression of `params`.
fn constant(c: &Const, model: &Model, na: &TokenStream) -> TokenStream {
    match c {
        Const::Number(v) => {
            let lit = proc_macro2::Literal::f64_unsuffixed(v.abs());
            if *v < 0.0 {
                quote!(-#na::convert::<f64, T>(#lit))
            } else {
                quote!(#na::convert::<f64, T>(#lit))
            }
        }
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
