//! A leg's closed-form inverse, written out (docs/math.md, "Closed-form
//! leg inverses"): `Leg::closed_form_inverse` for every shape the
//! recognition knows (slides: U-P-S, R-P-S, U-P, planar R-P-R; swings:
//! R-U-S, P-U-S, P-R-S, the Delta's arm, planar R-R-R, P-R-R, two-joint
//! arms), the runtime's `LegInverse::solve` with the chain's constants
//! folded in, as [`actuator`](super::actuator) does for the actuator alone.
//!
//! The same steps in the same order, so that the same solution is chosen:
//! the first joint's or the strut's two values (in the declared mode), for
//! each the group's turns (subproblem 1 for one joint, 2 for two), each
//! offered to the choice on the placement's joints; then, for the best
//! placement, the wrist's solutions (subproblem 2 and 1 again, or the
//! planar wrist's one angle), each offered on all joints. Square roots on
//! the edge of reach, the angles' cosines and sines from their two
//! products, and the choice itself are the runtime's functions.
//!
//! Written out where no constant of the placement or the wrist takes a
//! sine or cosine of a parameter (the runtime's solve serves those); the
//! base and the end may (those entries are read from the leg's
//! `LegInverse`).

mod placement;
mod turns;

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::actuator::{end_frame, placed_point};
use super::written::{self, Code, M, V};
use crate::kin::{ChainShape, WristShape};
use crate::model::Model;
use placement::Placement;
use turns::{Turn, both_signs, two_turns};

/// The `fn closed_form_inverse` of the `Leg` impl, or `None` where a
/// constant of its placement or wrist takes a sine or cosine of a
/// parameter (the runtime's solve serves those).
pub(crate) fn emit(
    model: &Model,
    shape: &ChainShape<'_>,
    m: usize,
    n: usize,
    na: &TokenStream,
) -> Option<TokenStream> {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let mut c = Code::new(model, na);
    let (p, r) = end_frame(&mut c, model.space);
    let reads = c.inputs_len();
    let (b_r, b_t) = c.rigid(shape.base, &quote!(inverse.base));
    let end = shape.end.map(|e| c.rigid(e, &quote!(inverse.end)));
    let reads_inverse = c.inputs_len() > reads;
    // The placement's and the wrist's constants: none read from the
    // `LegInverse` (none takes a sine or cosine of a parameter).
    let literal = c.inputs_len();
    let placement = Placement::new(&mut c, &shape.placement);
    let wrist = match &shape.wrist {
        WristShape::Spherical {
            axes,
            after_first,
            after_second,
        } => {
            let (k_1, _) = c.rigid(after_first, &quote!(wrist));
            let (k_2, _) = c.rigid(after_second, &quote!(wrist));
            let [w1, w2, w3] = axes.map(|x| c.constant3(&x));
            let w2 = c.mv(&k_1, &w2);
            let k12 = c.mm(&k_1, &k_2);
            let w3 = c.mv(&k12, &w3);
            Some(([w1, w2, w3], k12))
        }
        _ => None,
    };
    if c.inputs_len() > literal {
        return None;
    }
    if reads_inverse {
        c.raw(quote! {
            let ::core::option::Option::Some(inverse) = <Self as #krate::Leg<#m, #n>>::leg_inverse(params) else {
                return;
            };
        });
    }
    c.raw(quote! {
        let _ = params;
        let (position, rotation) = <<Self as #krate::Leg<#m, #n>>::Space as #krate::TaskSpace<#m>>::frame(target);
        let mut best: ::core::option::Option<(#cf::Score<T>, #cf::Values<T>, [#cf::Angle<T>; 3])> =
            ::core::option::Option::None;
    });
    let (u, _) = placed_point(&mut c, (&p, &r), (&b_r, &b_t), end.as_ref());
    // Every placement, each offered on its joints; the frame the best's
    // group turns in, and what follows the group.
    let (frame, group, tail, count) = placement.offer(&mut c, &cf, &u)?;
    c.raw(quote! {
        let ::core::option::Option::Some((placement, mut values, angles)) = best else {
            return;
        };
    });
    // The rotation left to the wrist: (F G(angles) tail)ᵀ Bᵀ R Eᵀ.
    let (k1, second) = group;
    let g1 = {
        let (cos, sin) = (
            c.input(quote!(angles[0].cos)),
            c.input(quote!(angles[0].sin)),
        );
        c.rodrigues(&k1, cos, sin)
    };
    let g = match &second {
        None => g1,
        Some((k, k2)) => {
            let (cos, sin) = (
                c.input(quote!(angles[1].cos)),
                c.input(quote!(angles[1].sin)),
            );
            let g2 = c.rodrigues(k2, cos, sin);
            let g12 = c.mm(&g1, &g2);
            c.mm(&g12, k)
        }
    };
    let fg = c.mm(&frame, &g);
    let placed = c.mm(&fg, &tail);
    let placed_t = transpose(&placed);
    let b_t_r = {
        let bt = transpose(&b_r);
        c.mm(&bt, &r)
    };
    let mut left = c.mm(&placed_t, &b_t_r);
    if let Some((e_r, _)) = &end {
        let et = transpose(e_r);
        left = c.mm(&left, &et);
    }
    let slots = [0, 1, 2].map(|k| Literal::usize_unsuffixed(count + k));
    let count = Literal::usize_unsuffixed(count);
    match (&shape.wrist, wrist) {
        (WristShape::Spherical { .. }, Some((axes, k12))) => {
            let k12t = transpose(&k12);
            let rw = c.mm(&left, &k12t);
            let rw = bind33(&mut c, "left", &rw);
            let [w1, w2, w3] = axes;
            let rk3 = c.mv(&rw, &w3);
            // A direction across k₃, on which the third rotation is read.
            let basis = if literal_x(&c, &w3).abs() < 0.5 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let basis = c.constant3(&basis);
            let across_k3 = c.cross(&w3, &basis);
            let r_across = c.mv(&rw, &across_k3);
            let (gamma, [first, second]) = two_turns(&mut c, &cf, &w1, &w2, &w3, &rk3, "wrist")?;
            let (ca, sa) = (c.input(quote!(a1.cos)), c.input(quote!(a1.sin)));
            let (cb, sb) = (c.input(quote!(a2.cos)), c.input(quote!(a2.sin)));
            let r1 = c.rodrigues(&w1, ca, sa);
            let r2 = c.rodrigues(&w2, cb, sb);
            let first_turns = c.mm(&r1, &r2);
            let first_t = transpose(&first_turns);
            let back = c.mv(&first_t, &r_across);
            let third = c.turn_to(&w3, &across_k3, &back);
            let turns = [
                Turn::new(first, Some((ca, sa))),
                Turn::new(second, Some((cb, sb))),
                Turn::new(third, None),
            ];
            both_signs(&mut c, &cf, gamma, &turns, false, |c| {
                let [first, second, third] = &slots;
                c.raw(quote! {
                    values[#first] = v1;
                    values[#second] = v2;
                    values[#third] = v3;
                    choice.take_after(&values, &placement, #count);
                });
            });
            c.close();
        }
        (WristShape::Planar, _) => {
            let (x, y) = (c.named("x", left[0][0]), c.named("y", left[1][0]));
            c.raw(quote! {
                if let ::core::option::Option::Some(v) = values.get_mut(#count) {
                    *v = #cf::Angle::of(#x, #y).value();
                }
                choice.take_after(&values, &placement, #count);
            });
        }
        _ => {
            c.raw(quote!(choice.take_after(&values, &placement, #count);));
        }
    }
    let body = c.render();
    let allow = written::allow();
    Some(quote! {
        #[inline]
        #allow
        fn closed_form_inverse<T: #na::RealField + Copy>(
            target: &#krate::PoseOf<Self, T, #m, #n>,
            params: &Self::Params<T>,
            choice: &mut #cf::Choice<'_, T, #n>,
        ) {
            #body
        }
    })
}

pub(super) fn identity(c: &mut Code<'_>) -> M {
    let (zero, one) = (c.g.zero(), c.g.one());
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| if i == j { one } else { zero }))
}

pub(super) fn transpose(m: &M) -> M {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[j][i]))
}

pub(super) fn bind33(c: &mut Code<'_>, name: &str, m: &M) -> M {
    let mut out = *m;
    for (i, row) in out.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = c.bind(&format!("{name}_{}{}", i + 1, j + 1), *e);
        }
    }
    out
}

/// A literal vector's `x` (zero where it is not a constant).
pub(super) fn literal_x(c: &Code<'_>, v: &V) -> f64 {
    c.g.constant(v[0]).unwrap_or(0.0)
}
