//! A leg's actuator at a platform pose, written out (docs/math.md,
//! "Task-space forward kinematics"): `Leg::actuator` for a chain whose
//! closed form was recognised, the runtime's `LegInverse::actuator` with
//! the chain's constants folded in.
//!
//! The runtime's version multiplies by the leg's axes, identity rotations
//! and zero offsets as general vectors and matrices, which under IEEE
//! arithmetic the compiler may not drop (`x · 0` and `x + 0` are not `0` and
//! `x` for every `x`). Written out on the expression graph, they fold: a
//! planar R-P-R leg's strut is a few products of the pose's coordinates.
//!
//! Constants that take a sine or cosine of a parameter (a motor frame
//! turned by a parameter angle) are read from the `LegInverse` the
//! mechanism builds once per solve instead of being taken again at every
//! evaluation; so are, through the runtime, a swing's group and its
//! declared mode, which only the rarer legs with such a mode need. What
//! the closed form decides (which of two roots, out of reach) stays in the
//! runtime's functions (`closed_form::slide_roots`,
//! `Across::turns_to_distance`, `pick`, `pick_length`).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::written::{self, Code, M, V};
use crate::kin::{ChainShape, PlaceShape};
use crate::model::{JointKind, Model, Space};

/// The `fn actuator` of the `Leg` impl for the chain `shape`, whose
/// distance joint is `distance_joint`.
pub(crate) fn emit(
    model: &Model,
    shape: &ChainShape<'_>,
    distance_joint: usize,
    na: &TokenStream,
) -> TokenStream {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let mut c = Code::new(model, na);
    let (p, r) = end_frame(&mut c, model.space);
    // The constants, before any statement: which read the placement.
    let (b_r, b_t) = c.rigid(shape.base, &quote!(inverse.base));
    let end = shape.end.map(|e| c.rigid(e, &quote!(inverse.end)));
    // The offset to the placed point (slide) or to the group (swing), and
    // the swing's rod; whether either is read from the placement.
    let (variant, o, rod, reads_placement) = match &shape.placement {
        PlaceShape::Slide { offset, .. } => {
            let before = c.inputs_len();
            let (_, o) = c.rigid(offset, &quote!(offset));
            let zero = c.g.zero();
            (quote!(Slide), o, [zero; 3], c.inputs_len() > before)
        }
        PlaceShape::Swing { offset, rod, .. } => {
            let before = c.inputs_len();
            let (_, o) = c.rigid(offset, &quote!(offset));
            let (_, t) = c.rigid(rod, &quote!(rod));
            (quote!(Swing), o, t, c.inputs_len() > before)
        }
    };
    let distance = Literal::usize_unsuffixed(distance_joint);
    c.raw(quote! {
        let _ = (params, inverse, rotation);
        let joint = joints.get(#distance)?;
    });
    if reads_placement {
        let fields = match &shape.placement {
            PlaceShape::Slide { .. } => quote!(offset),
            PlaceShape::Swing { .. } => quote!(offset, rod),
        };
        c.raw(quote! {
            let #cf::Placement::#variant { #fields, .. } = &inverse.placement else {
                return inverse.actuator(position, rotation, joints, seed);
            };
        });
    }
    let (u, lever) = placed_point(&mut c, (&p, &r), (&b_r, &b_t), end.as_ref());
    // v, then C, C', C'' and the Hessian's `κ m` from it.
    let (value, to, c1, curvature_m, m) = match &shape.placement {
        PlaceShape::Slide { axis, .. } => {
            let a = c.constant3(axis);
            let (along, across) = c.slide(&a, &o);
            let uu = c.dot(&u, &u);
            let uu = c.named("uu", uu);
            c.raw(quote! {
                let s = #cf::pick_length(#cf::slide_roots(#along, #across, #uu), joint, seed)?;
            });
            let s = c.input(quote!(s));
            // D = s a + o, D' = a; C = 0.
            let sa = c.scale3(&a, s);
            let d = c.add3(&sa, &o);
            let m = c.dot(&d, &a);
            let aa = c.dot(&a, &a);
            let zero = c.g.zero();
            let curvature_m = c.g.neg(aa);
            (quote!(s), u, [zero; 3], curvature_m, m)
        }
        PlaceShape::Swing { lead, axis, .. } => {
            let rod2 = c.dot(&rod, &rod);
            let rod2 = c.bind("rod2", rod2);
            let rod2_name = c.name(rod2);
            let k = c.constant3(axis);
            let u_vector = c.vector(&u);
            match lead {
                JointKind::Revolute => {
                    // Subproblem 3 by its dot products.
                    let across = c.across(&cf, &k, &o, &u);
                    c.raw(quote! {
                        let mut pair = #across.turns_to_distance(#rod2_name);
                        if let ::core::option::Option::Some(telling) = inverse.telling(joints) {
                            pair = inverse.turns_in_group_mode(&#u_vector, telling, pair);
                        }
                        let angle = #cf::pick(pair, joint, seed)?;
                        let value = #cf::on_seed_turn(angle, seed);
                    });
                    let (ca, sa) = (c.input(quote!(angle.cos)), c.input(quote!(angle.sin)));
                    // C = Rot(k, θ) o, C' = k × C, C'' = k × C'.
                    let rot = c.rodrigues(&k, ca, sa);
                    let cc = c.mv(&rot, &o);
                    let c1 = c.cross(&k, &cc);
                    let c2 = c.cross(&k, &c1);
                    let to = c.sub3(&u, &cc);
                    let m = c.dot(&to, &c1);
                    let c1c1 = c.dot(&c1, &c1);
                    let toc2 = c.dot(&to, &c2);
                    let curvature_m = c.g.sub(c1c1, toc2);
                    (quote!(value), to, c1, curvature_m, m)
                }
                JointKind::Prismatic => {
                    let w = c.sub3(&o, &u);
                    let (along, across) = c.slide(&k, &w);
                    c.raw(quote! {
                        let mut pair = #cf::slide_roots(#along, #across, #rod2_name);
                        if let ::core::option::Option::Some(telling) = inverse.telling(joints) {
                            pair = inverse.slides_in_group_mode(&#u_vector, telling, pair);
                        }
                        let s = #cf::pick_length(pair, joint, seed)?;
                    });
                    let s = c.input(quote!(s));
                    // C = o + s a, C' = a, C'' = 0.
                    let sa = c.scale3(&k, s);
                    let cc = c.add3(&o, &sa);
                    let to = c.sub3(&u, &cc);
                    let m = c.dot(&to, &k);
                    let curvature_m = c.dot(&k, &k);
                    (quote!(s), to, k, curvature_m, m)
                }
            }
        }
    };
    let m = c.bind("m", m);
    let m_name = c.name(m);
    c.raw(quote!(let inverse_scale = T::one() / #m_name;));
    let inverse_scale = c.input(quote!(inverse_scale));
    let scaled = c.scale3(&to, inverse_scale);
    let gradient = c.mv(&b_r, &scaled);
    let sweep = c.mv(&b_r, &c1);
    let curvature = c.g.mul(curvature_m, inverse_scale);
    let gradient = c.bind3("gradient", &gradient);
    let lever = c.bind3("lever", &lever);
    let sweep = c.bind3("sweep", &sweep);
    let curvature = c.bind("curvature", curvature);
    let vector = |c: &Code<'_>, v: &V| {
        let [x, y, z] = v.map(|e| c.name(e));
        quote!(#na::Vector3::new(#x, #y, #z))
    };
    let (gradient, lever, sweep) = (
        vector(&c, &gradient),
        vector(&c, &lever),
        vector(&c, &sweep),
    );
    let curvature = c.name(curvature);
    c.raw(quote! {
        #cf::Actuator::from_parts(#value, #gradient, #lever, #sweep, #curvature, inverse_scale)
    });
    let body = c.render();
    let allow = written::allow();
    quote! {
        #[inline]
        #allow
        fn actuator<T: #na::RealField + Copy>(
            position: &#na::Vector3<T>,
            rotation: &#na::Matrix3<T>,
            params: &Self::Params<T>,
            inverse: &#cf::LegInverse<T>,
            joints: &[#krate::Joint],
            seed: T,
        ) -> ::core::option::Option<#cf::Actuator<T>> {
            #body
        }
    }
}

/// The end frame the closed form is solved for, as inputs: `position`
/// and `rotation` (planar: `(x, y, 0)` and the turn by φ about `z`, its
/// cosine and sine read from the rotation).
pub(crate) fn end_frame(c: &mut Code<'_>, space: Space) -> (V, M) {
    match space {
        Space::Spatial => {
            let p = [quote!(x), quote!(y), quote!(z)].map(|f| c.input(quote!(position.#f)));
            let r = [0usize, 1, 2].map(|i| {
                [0usize, 1, 2].map(|j| {
                    let f = format_ident!("m{}{}", i + 1, j + 1);
                    c.input(quote!(rotation.#f))
                })
            });
            (p, r)
        }
        Space::Planar => {
            let (cos, sin) = (c.input(quote!(rotation.m11)), c.input(quote!(rotation.m21)));
            let (zero, one) = (c.g.zero(), c.g.one());
            let minus_sin = c.g.neg(sin);
            let p = [
                c.input(quote!(position.x)),
                c.input(quote!(position.y)),
                zero,
            ];
            (
                p,
                [[cos, minus_sin, zero], [sin, cos, zero], [zero, zero, one]],
            )
        }
    }
}

/// The placed point `u` in the placement's frame, bound, and the lever
/// `P − p = −R Eᵀ t_E` from the end frame's origin to it (zero without a
/// wrist), for the end frame `(p, R)`, the base `(B, b)` and the end
/// `(E, t_E)`: `u = Bᵀ (p + lever − b)`.
pub(crate) fn placed_point(
    c: &mut Code<'_>,
    (p, r): (&V, &M),
    (b_r, b_t): (&M, &V),
    end: Option<&(M, V)>,
) -> (V, V) {
    let lever = match end {
        None => [c.g.zero(); 3],
        Some((e_r, e_t)) => {
            let e = c.mtv(e_r, e_t);
            let turned = c.mv(r, &e);
            turned.map(|x| c.g.neg(x))
        }
    };
    let point = c.add3(p, &lever);
    let from_base = c.sub3(&point, b_t);
    let u = c.mtv(b_r, &from_base);
    (c.bind3("u", &u), lever)
}
