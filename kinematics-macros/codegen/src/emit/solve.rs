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

use std::collections::HashMap;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::actuator::{end_frame, placed_point};
use super::written::{self, Code, M, V};
use crate::expr::{ExprId, Graph, Node};
use crate::kin::{ChainShape, GroupShape, PlaceShape, WristShape};
use crate::model::{JointKind, Model};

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

/// A group's first axis, and for two joints the constant rotation `K`
/// after the first and the second axis turned by it (`K k₂`).
type Group = (V, Option<(M, V)>);

/// A placement's constants on the graph.
enum Placement {
    Slide {
        group: Group,
        between: M,
        axis: V,
        offset: (M, V),
    },
    Swing {
        lead: JointKind,
        axis: V,
        offset: (M, V),
        group: Group,
        rod: (M, V),
    },
}

impl Placement {
    fn new(c: &mut Code<'_>, shape: &PlaceShape<'_>) -> Placement {
        let group = |c: &mut Code<'_>, (first, second): &GroupShape<'_>| -> Group {
            let k1 = c.constant3(first);
            let second = second.map(|(after, axis)| {
                let (between, _) = c.rigid(after, &quote!(group));
                let second = c.constant3(&axis);
                (between, c.mv(&between, &second))
            });
            (k1, second)
        };
        match shape {
            PlaceShape::Slide {
                group: g,
                between,
                axis,
                offset,
            } => Placement::Slide {
                group: group(c, g),
                between: c.rigid(between, &quote!(between)).0,
                axis: c.constant3(axis),
                offset: c.rigid(offset, &quote!(offset)),
            },
            PlaceShape::Swing {
                lead,
                axis,
                offset,
                group: g,
                rod,
            } => Placement::Swing {
                lead: *lead,
                axis: c.constant3(axis),
                offset: c.rigid(offset, &quote!(offset)),
                group: group(c, g),
                rod: c.rigid(rod, &quote!(rod)),
            },
        }
    }

    /// Writes out every placement for the placed point `u`, each offered
    /// to `best` on the placement's joints; returns the frame the best's
    /// group turns in (of `values[0]` for a swing), its group, the
    /// rotation after the group, and the placement's joints.
    fn offer(&self, c: &mut Code<'_>, cf: &TokenStream, u: &V) -> Option<(M, Group, M, usize)> {
        // `lead` and `angles`: each value's tokens and its angle's.
        let offer = |c: &mut Code<'_>,
                     count: usize,
                     lead: Option<(TokenStream, TokenStream)>,
                     angles: [(TokenStream, TokenStream); 2]| {
            let [(first, first_angle), (second, second_angle)] = angles;
            let count_lit = Literal::usize_unsuffixed(count);
            let (set, third_angle) = match lead {
                // A swing: its first joint, then the group's.
                Some((lead, lead_angle)) => (
                    quote! {
                        values[0] = #lead;
                        values[1] = #first;
                        values[2] = #second;
                    },
                    lead_angle,
                ),
                // A slide: the group's, then the strut.
                None => {
                    let strut = Literal::usize_unsuffixed(count - 1);
                    (
                        quote! {
                            values[0] = #first;
                            values[1] = #second;
                            values[#strut] = s.cos;
                        },
                        quote!(s),
                    )
                }
            };
            c.raw(quote! {
                let mut values = [T::zero(); 6];
                #set
                let score = choice.score(&values, 0, #count_lit);
                if best.as_ref().is_none_or(|(b, _, _)| score.better_than(b)) {
                    best = ::core::option::Option::Some((score, values, [#first_angle, #second_angle, #third_angle]));
                }
            });
        };
        // The group's turns of `p` (in its last frame) onto `q`, offered.
        let turns = |c: &mut Code<'_>,
                     group: &Group,
                     p: &V,
                     q: &V,
                     count,
                     lead: Option<(TokenStream, TokenStream)>| {
            let (k1, second) = group;
            match second {
                None => {
                    // Subproblem 1: the turn about k₁ that points p at q.
                    let (x, y) = c.turn_to(k1, p, q);
                    let (x, y) = (c.named("x", x), c.named("y", y));
                    c.raw(quote! {
                        let a = #cf::Angle::of(#x, #y);
                        let v = a.value();
                    });
                    let a = (quote!(v), quote!(a));
                    offer(c, count, lead, [a.clone(), a]);
                    Some(())
                }
                Some((k, k2)) => {
                    let pk = c.mv(k, p);
                    let (gamma, [first, second]) = two_turns(c, cf, k1, k2, &pk, q, "group")?;
                    let turns = [Turn::new(first, None), Turn::new(second, None)];
                    both_signs(c, cf, gamma, &turns, true, |c| {
                        let (v1, a1, v2, a2) = (quote!(v1), quote!(a1), quote!(v2), quote!(a2));
                        offer(c, count, lead.clone(), [(v1, a1), (v2, a2)]);
                    });
                    c.close();
                    Some(())
                }
            }
        };
        match self {
            Placement::Slide {
                group,
                between,
                axis,
                offset: (offset_r, o),
            } => {
                let count = 1 + group.1.as_ref().map_or(1, |_| 2);
                // The strut's two lengths, those in the declared mode.
                let (along, across) = c.slide(axis, o);
                let uu = c.dot(u, u);
                let uu = c.named("uu", uu);
                let strut = Literal::usize_unsuffixed(count - 1);
                c.raw(quote! {
                    let lengths = #cf::slide_roots(#along, #across, #uu);
                    let lengths = choice.in_mode(#strut, [lengths[0].map(#cf::length), lengths[1].map(#cf::length)], |v| *v);
                });
                c.open(quote!(for s in lengths.into_iter().flatten()));
                let s = c.input(quote!(s.cos));
                // The point the group turns: between (s a + o).
                let sa = c.scale3(axis, s);
                let along_strut = c.add3(&sa, o);
                let w = c.mv(between, &along_strut);
                turns(c, group, &w, u, count, None)?;
                c.close();
                let identity = identity(c);
                let tail = c.mm(between, offset_r);
                Some((identity, *group, tail, count))
            }
            Placement::Swing {
                lead,
                axis: k,
                offset: (offset_r, o),
                group,
                rod: (rod_r, rod_t),
            } => {
                let count = 1 + group.1.as_ref().map_or(1, |_| 2);
                let rod2 = c.dot(rod_t, rod_t);
                let rod2 = c.named("rod2", rod2);
                match lead {
                    JointKind::Revolute => {
                        // Subproblem 3 by its dot products.
                        let across = c.across(cf, k, o, u);
                        c.raw(quote! {
                            let leads = #across.turns_to_distance(#rod2);
                            let leads = choice.in_mode(0, leads, |a| *a);
                        });
                        c.open(quote!(for lead in leads.into_iter().flatten()));
                        c.raw(quote!(let lead_value = lead.value();));
                        let (ca, sa) = (c.input(quote!(lead.cos)), c.input(quote!(lead.sin)));
                        let turn = c.rodrigues(k, ca, sa);
                        let frame = c.mm(&turn, offset_r);
                        let at = c.mv(&turn, o);
                        let to = c.sub3(u, &at);
                        let frame_t = transpose(&frame);
                        let toward = c.mv(&frame_t, &to);
                        let lead = (quote!(lead_value), quote!(lead));
                        turns(c, group, rod_t, &toward, count, Some(lead))?;
                        c.close();
                        // The best's frame, of its first joint.
                        let (ca, sa) = (
                            c.input(quote!(angles[2].cos)),
                            c.input(quote!(angles[2].sin)),
                        );
                        let turn = c.rodrigues(k, ca, sa);
                        let frame = c.mm(&turn, offset_r);
                        Some((frame, *group, *rod_r, count))
                    }
                    JointKind::Prismatic => {
                        let w = c.sub3(o, u);
                        let (along, across) = c.slide(k, &w);
                        c.raw(quote! {
                            let leads = #cf::slide_roots(#along, #across, #rod2);
                            let leads = choice.in_mode(0, [leads[0].map(#cf::length), leads[1].map(#cf::length)], |v| *v);
                        });
                        c.open(quote!(for lead in leads.into_iter().flatten()));
                        let s = c.input(quote!(lead.cos));
                        let ks = c.scale3(k, s);
                        let at = c.add3(&ks, o);
                        let to = c.sub3(u, &at);
                        let frame_t = transpose(offset_r);
                        let toward = c.mv(&frame_t, &to);
                        let lead = (quote!(lead.cos), quote!(lead));
                        turns(c, group, rod_t, &toward, count, Some(lead))?;
                        c.close();
                        Some((*offset_r, *group, *rod_r, count))
                    }
                }
            }
        }
    }
}

fn identity(c: &mut Code<'_>) -> M {
    let (zero, one) = (c.g.zero(), c.g.one());
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| if i == j { one } else { zero }))
}

/// Subproblem 2, `Rot(k₁, θ₁) Rot(k₂, θ₂) p = q`, written out, its axes
/// literal: opens the block where `γ`, from the runtime's square root on
/// the edge of reach, is in scope (the caller closes it), and gives `γ`
/// and each angle's two products, for `+γ`. `None` when the axes are
/// parallel.
fn two_turns(
    c: &mut Code<'_>,
    cf: &TokenStream,
    k1: &V,
    k2: &V,
    p: &V,
    q: &V,
    name: &str,
) -> Option<(ExprId, [(ExprId, ExprId); 2])> {
    let literal = |c: &Code<'_>, v: &V| v.map(|e| c.g.constant(e));
    let (Some(l1), Some(l2)) = (
        literal(c, k1).into_iter().collect::<Option<Vec<f64>>>(),
        literal(c, k2).into_iter().collect::<Option<Vec<f64>>>(),
    ) else {
        return None;
    };
    let c12 = l1[0] * l2[0] + l1[1] * l2[1] + l1[2] * l2[2];
    let cross = [
        l1[1] * l2[2] - l1[2] * l2[1],
        l1[2] * l2[0] - l1[0] * l2[2],
        l1[0] * l2[1] - l1[1] * l2[0],
    ];
    let den = cross.iter().map(|x| x * x).sum::<f64>();
    // The runtime's `slack`: 1000 ε, here in f64.
    if den <= 1000.0 * f64::EPSILON {
        return None;
    }
    let (c12n, inverse_den) = (c.g.num(c12), c.g.num(1.0 / den));
    let cross = c.constant3(&cross);
    // z = Rot(k₂, θ₂) p = Rot(k₁, −θ₁) q: along k₁ it is q's, along k₂ p's.
    let (a1, a2) = (c.dot(k1, q), c.dot(k2, p));
    // α = (a₁ − c a₂) / (1 − c²), β = (a₂ − c a₁) / (1 − c²).
    let mut coefficient = |x: ExprId, y: ExprId, which: &str| {
        let cy = c.g.mul(c12n, y);
        let d = c.g.sub(x, cy);
        let e = c.g.mul(d, inverse_den);
        c.bind(&format!("{name}_{which}"), e)
    };
    let alpha = coefficient(a1, a2, "alpha");
    let beta = coefficient(a2, a1, "beta");
    let pp = c.dot(p, p);
    let aa = c.g.mul(alpha, alpha);
    let bb = c.g.mul(beta, beta);
    let two = c.g.num(2.0);
    let ab = c.g.mul(alpha, beta);
    let ab = c.g.mul(ab, c12n);
    let ab = c.g.mul(two, ab);
    let left = c.g.sub(pp, aa);
    let left = c.g.sub(left, bb);
    let left = c.g.sub(left, ab);
    let left = c.g.mul(left, inverse_den);
    let scale = c.g.mul(pp, inverse_den);
    let (left, scale) = (
        c.named(&format!("{name}_left"), left),
        c.named(&format!("{name}_scale"), scale),
    );
    c.open(quote! {
        if let ::core::option::Option::Some(gamma) = #cf::sqrt_within(#left, #scale)
    });
    let gamma = c.input(quote!(gamma));
    let ka = c.scale3(k1, alpha);
    let kb = c.scale3(k2, beta);
    let kg = c.scale3(&cross, gamma);
    let z = c.add3(&ka, &kb);
    let z = c.add3(&z, &kg);
    let first = c.turn_to(k1, &z, q);
    let second = c.turn_to(k2, p, &z);
    Some((gamma, [first, second]))
}

/// One angle of a pair of solutions that differ in the sign of `γ`: its
/// two products `(x, y)` (`Angle::of(x, y)`), and the inputs that stand
/// for its cosine and sine in the angles after it.
struct Turn {
    x: ExprId,
    y: ExprId,
    stands_for: Option<(ExprId, ExprId)>,
}

impl Turn {
    fn new((x, y): (ExprId, ExprId), stands_for: Option<(ExprId, ExprId)>) -> Turn {
        Turn { x, y, stands_for }
    }
}

/// How an expression changes with the sign of `γ`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Parity {
    /// Zero whatever `γ`.
    Zero,
    /// The same for `−γ`.
    Even,
    /// Negated for `−γ`.
    Odd,
    /// Neither.
    Mixed,
}

/// The parity of `id` in the inputs whose parities `known` gives (every
/// other input, and every leaf, is even).
fn parity(
    g: &Graph,
    id: ExprId,
    known: &HashMap<ExprId, Parity>,
    memo: &mut HashMap<ExprId, Parity>,
) -> Parity {
    if let Some(&p) = known.get(&id).or_else(|| memo.get(&id)) {
        return p;
    }
    use Parity::{Even, Mixed, Odd, Zero};
    let mut of = |child: ExprId| parity(g, child, known, memo);
    let p = match g.node(id) {
        Node::Const(_) if g.is_const(id, 0.0) => Zero,
        Node::Const(_) | Node::Param(_) | Node::Joint(_) | Node::Rate(_) | Node::Input(_) => Even,
        Node::Neg(a) | Node::Sin(a) => of(a),
        Node::Cos(a) => match of(a) {
            Mixed => Mixed,
            _ => Even,
        },
        Node::Add(a, b) | Node::Sub(a, b) => match (of(a), of(b)) {
            (Zero, p) | (p, Zero) => p,
            (p, q) if p == q => p,
            _ => Mixed,
        },
        Node::Mul(a, b) => match (of(a), of(b)) {
            (Zero, _) | (_, Zero) => Zero,
            (Mixed, _) | (_, Mixed) => Mixed,
            (p, q) if p == q => Even,
            _ => Odd,
        },
    };
    memo.insert(id, p);
    p
}

/// Offers the two solutions of `±γ`; `offer` reads angle `k` (counted
/// from one) as its value `vk` and, where `reads_angles`, as `ak`.
///
/// Where each angle's products are even or odd in `γ` (a universal joint,
/// a spherical wrist of orthogonal axes), the second solution's angles are
/// the first's turned, `θ + π`, `π − θ` or `−θ`, with no `atan2` of their
/// own; otherwise the same steps are taken for each sign.
fn both_signs(
    c: &mut Code<'_>,
    cf: &TokenStream,
    gamma: ExprId,
    turns: &[Turn],
    reads_angles: bool,
    offer: impl Fn(&mut Code<'_>),
) {
    let mut known = HashMap::from([(gamma, Parity::Odd)]);
    let mut memo = HashMap::new();
    let mut flips = Vec::new();
    for turn in turns {
        let (px, py) = (
            parity(&c.g, turn.x, &known, &mut memo),
            parity(&c.g, turn.y, &known, &mut memo),
        );
        flips.push(
            (px != Parity::Mixed && py != Parity::Mixed)
                .then_some((px == Parity::Odd, py == Parity::Odd)),
        );
        if let Some((cos, sin)) = turn.stands_for {
            // `Angle::of` divides by the length, which is even.
            known.insert(cos, px);
            known.insert(sin, py);
        }
    }
    let angles = |c: &mut Code<'_>| {
        for (k, turn) in turns.iter().enumerate() {
            let (x, y) = (
                c.named(&format!("x{}", k + 1), turn.x),
                c.named(&format!("y{}", k + 1), turn.y),
            );
            let (a, v) = (format_ident!("a{}", k + 1), format_ident!("v{}", k + 1));
            c.raw(quote! {
                let #a = #cf::Angle::of(#x, #y);
                let #v = #a.value();
            });
        }
    };
    let related: Option<Vec<(bool, bool)>> = flips.into_iter().collect();
    match related {
        Some(flips) => {
            angles(c);
            offer(c);
            for (k, (cos, sin)) in flips.into_iter().enumerate() {
                let (a, v) = (format_ident!("a{}", k + 1), format_ident!("v{}", k + 1));
                c.raw(quote!(let #v = #cf::turned(#v, #cos, #sin);));
                if reads_angles {
                    c.raw(quote!(let #a = #a.turned(#cos, #sin);));
                }
            }
            offer(c);
        }
        None => {
            c.open(quote!(for gamma in [gamma, -gamma]));
            angles(c);
            offer(c);
            c.close();
        }
    }
}

fn transpose(m: &M) -> M {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[j][i]))
}

fn bind33(c: &mut Code<'_>, name: &str, m: &M) -> M {
    let mut out = *m;
    for (i, row) in out.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = c.bind(&format!("{name}_{}{}", i + 1, j + 1), *e);
        }
    }
    out
}

/// A literal vector's `x` (zero where it is not a constant).
fn literal_x(c: &Code<'_>, v: &V) -> f64 {
    c.g.constant(v[0]).unwrap_or(0.0)
}
