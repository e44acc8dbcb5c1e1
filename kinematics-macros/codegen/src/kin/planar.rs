//! The planar chain: a rotation `(cos φ, sin φ)`, the angle `φ` and the
//! position, updated transform by transform.
//!
//! Consecutive translations in one frame are summed before they are rotated
//! into the base frame, so `translate(a); prismatic ρ; translate(b)` costs
//! one rotation of `a + ρ + b`. At each revolute joint the chain takes the
//! `sin`/`cos` of the frame's absolute angle `φ = θ₁ + … + θ_k` (constant
//! rotations folded in), one `sin_cos` per joint, whose derivatives are
//! short: `d sin φ = cos φ dφ`. A constant rotation turns `(cos φ, sin φ)`
//! by angle addition with folded constants (the docs label such a node
//! `cos(θ + 0.3)`).

use std::collections::HashMap;

use super::{constant, slide_pending, translate_pending};
use crate::expr::diff::Var;
use crate::expr::print::{Symbols, math};
use crate::expr::{ExprId, Graph, Node};
use crate::model::{Element, JointKind, Model};

/// Where the labels of angle sums go, and the names to write them with.
pub(super) struct Labels<'a> {
    pub(super) names: &'a mut HashMap<ExprId, String>,
    pub(super) symbols: &'a Symbols,
}

struct Frame {
    cos: ExprId,
    sin: ExprId,
    phi: ExprId,
    position: [ExprId; 2],
    /// Translation in the current frame not yet rotated into the base.
    pending: [ExprId; 2],
}

impl Frame {
    fn flush(&mut self, g: &mut Graph) {
        let [tx, ty] = self.pending;
        let (c, s) = (self.cos, self.sin);
        let (ctx, sty, stx, cty) = (g.mul(c, tx), g.mul(s, ty), g.mul(s, tx), g.mul(c, ty));
        let dx = g.sub(ctx, sty);
        let dy = g.add(stx, cty);
        self.position = [g.add(self.position[0], dx), g.add(self.position[1], dy)];
        self.pending = [g.zero(), g.zero()];
    }

    /// Turns the frame by a joint's `angle` to the absolute angle `φ`, and
    /// takes the `sin`/`cos` of `φ` itself. Returns what they are of: `φ`,
    /// or `ψ` when `φ = −ψ` (the graph takes `sin(−ψ) = −sin ψ`).
    fn rotate_to(&mut self, g: &mut Graph, angle: ExprId) -> ExprId {
        self.flush(g);
        self.phi = g.add(self.phi, angle);
        (self.cos, self.sin) = (g.cos(self.phi), g.sin(self.phi));
        match g.node(self.phi) {
            Node::Neg(x) => x,
            _ => self.phi,
        }
    }

    /// Turns the frame by a constant `angle` (a graph node) by angle
    /// addition.
    fn rotate(&mut self, g: &mut Graph, angle: ExprId, labels: &mut Labels<'_>) {
        self.flush(g);
        let (ca, sa) = (g.cos(angle), g.sin(angle));
        let (c, s) = (self.cos, self.sin);
        let (cc, ss, sc, cs) = (g.mul(c, ca), g.mul(s, sa), g.mul(s, ca), g.mul(c, sa));
        self.cos = g.sub(cc, ss);
        self.sin = g.add(sc, cs);
        self.phi = g.add(self.phi, angle);
        let text = math(g, self.phi, labels.symbols, &|_| None);
        for (node, f) in [(self.cos, "cos"), (self.sin, "sin")] {
            if g.constant(node).is_none() && matches!(g.node(node), Node::Add(..) | Node::Sub(..)) {
                labels
                    .names
                    .entry(node)
                    .or_insert_with(|| format!("{f}({text})"));
            }
        }
    }
}

/// Pose `[x, y, φ]`, the Jacobian (column-major, 3 rows), and for each
/// revolute joint the angle whose `sin`/`cos` the chain takes there.
pub(super) fn walk(
    model: &Model,
    g: &mut Graph,
    labels: &mut Labels<'_>,
) -> (Vec<ExprId>, Vec<ExprId>, Vec<Option<ExprId>>) {
    let zero = g.zero();
    let one = g.one();
    let mut f = Frame {
        cos: one,
        sin: zero,
        phi: zero,
        position: [zero; 2],
        pending: [zero; 2],
    };
    let mut angles = vec![None; model.joints.len()];
    for element in &model.chain {
        match element {
            Element::Translate(t) => translate_pending(g, &mut f.pending, t),
            Element::Rotate { axis, angle } => {
                let a = constant(g, angle);
                let signed = if axis[2] < 0.0 { g.neg(a) } else { a };
                f.rotate(g, signed, labels);
            }
            Element::Joint { index, axis } => {
                let q = g.joint(*index);
                match model.joints[*index].kind {
                    JointKind::Revolute => {
                        let signed = if axis[2] < 0.0 { g.neg(q) } else { q };
                        angles[*index] = Some(f.rotate_to(g, signed));
                    }
                    JointKind::Prismatic => {
                        slide_pending(g, &mut f.pending, axis, q);
                    }
                }
            }
        }
    }
    f.flush(g);
    let pose = vec![f.position[0], f.position[1], f.phi];
    let mut jacobian = Vec::with_capacity(3 * model.joints.len());
    for k in 0..model.joints.len() {
        jacobian.extend(g.derivatives(&pose, Var::Joint(k)));
    }
    (pose, jacobian, angles)
}
