//! The placement's part of a written-out inverse: each placement's
//! values offered to the choice, and the frame its group turns in.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::turns::{Turn, both_signs, two_turns};
use super::{identity, transpose};
use crate::emit::written::{Code, M, V};
use crate::kin::{GroupShape, PlaceShape};
use crate::model::JointKind;

/// A group's first axis, and for two joints the constant rotation `K`
/// after the first and the second axis turned by it (`K k₂`).
pub(super) type Group = (V, Option<(M, V)>);

/// A placement's constants on the graph.
pub(super) enum Placement {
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
    pub(super) fn new(c: &mut Code<'_>, shape: &PlaceShape<'_>) -> Placement {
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
    pub(super) fn offer(
        &self,
        c: &mut Code<'_>,
        cf: &TokenStream,
        u: &V,
    ) -> Option<(M, Group, M, usize)> {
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
