//! The planar chain: a rotation `(cos φ, sin φ)`, the angle `φ` and the
//! position, updated transform by transform.
//!
//! Consecutive translations in one frame are summed before they are rotated
//! into the base frame, so `translate(a); prismatic ρ; translate(b)` costs
//! one rotation of `a + ρ + b`. Two ways with the angles, one `sin_cos` per
//! revolute joint either way:
//!
//! - [`Angles::Absolute`]: at each revolute joint the `sin`/`cos` of the
//!   frame's absolute angle `φ = θ₁ + … + θ_k` (constant rotations folded
//!   in), whose derivatives are short: `d sin φ = cos φ dφ`. What the
//!   functions of `q` alone use.
//! - [`Angles::Joint`]: each joint angle enters only through its own
//!   `sin`/`cos`, the cosine of an angle sum built as `c₁c₂ − s₁s₂` (the
//!   docs label that node `cos(θ₁ + θ₂)`): what the `_with` functions use,
//!   whose caller hands them each joint's sine and cosine.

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

/// Whose sines and cosines the chain takes.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Angles {
    /// Of the frame's absolute angle at each revolute joint.
    Absolute,
    /// Of each joint's own angle.
    Joint,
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
    /// takes the `sin`/`cos` of `φ` itself.
    fn rotate_to(&mut self, g: &mut Graph, angle: ExprId) {
        self.flush(g);
        self.phi = g.add(self.phi, angle);
        (self.cos, self.sin) = (g.cos(self.phi), g.sin(self.phi));
    }

    /// Turns the frame by `angle` (a graph node), keeping one `sin`/`cos`
    /// per angle.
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

/// Pose `[x, y, φ]` and the Jacobian (column-major, 3 rows).
pub(super) fn walk(
    model: &Model,
    g: &mut Graph,
    labels: &mut Labels<'_>,
    angles: Angles,
) -> (Vec<ExprId>, Vec<ExprId>) {
    let zero = g.zero();
    let one = g.one();
    let mut f = Frame {
        cos: one,
        sin: zero,
        phi: zero,
        position: [zero; 2],
        pending: [zero; 2],
    };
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
                        match angles {
                            Angles::Absolute => f.rotate_to(g, signed),
                            Angles::Joint => f.rotate(g, signed, labels),
                        }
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
    (pose, jacobian)
}
