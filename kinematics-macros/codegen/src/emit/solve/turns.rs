//! Two turns about axes through one point, written out: the subproblem's
//! solutions, and when the second is the first turned.

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::emit::written::{Code, V};
use crate::expr::{ExprId, Graph, Node};

/// Subproblem 2, `Rot(k₁, θ₁) Rot(k₂, θ₂) p = q`, written out, its axes
/// literal: opens the block where `γ`, from the runtime's square root on
/// the edge of reach, is in scope (the caller closes it), and gives `γ`
/// and each angle's two products, for `+γ`. `None` when the axes are
/// parallel.
pub(super) fn two_turns(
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
pub(super) struct Turn {
    x: ExprId,
    y: ExprId,
    stands_for: Option<(ExprId, ExprId)>,
}

impl Turn {
    pub(super) fn new((x, y): (ExprId, ExprId), stands_for: Option<(ExprId, ExprId)>) -> Turn {
        Turn { x, y, stands_for }
    }
}

/// How an expression changes with the sign of `γ`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Parity {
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
pub(super) fn parity(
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
pub(super) fn both_signs(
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
