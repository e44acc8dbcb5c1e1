//! The spatial chain: rotation `R` (3×3 nodes), position `p`, and the
//! world-frame axis of every revolute joint, transform by transform.
//!
//! As in the plane, consecutive translations in one frame are summed before
//! `R` rotates them. Joint rotations use Rodrigues' formula with the axis
//! folded in, so a coordinate axis gives the usual sparse matrix.

use super::{constant, slide_pending, translate_pending};
use crate::expr::diff::Var;
use crate::expr::{ExprId, Graph};
use crate::model::{Axis, Element, JointKind, Model};

type Mat = [[ExprId; 3]; 3];

struct Frame {
    rotation: Mat,
    position: [ExprId; 3],
    pending: [ExprId; 3],
}

impl Frame {
    fn flush(&mut self, g: &mut Graph) {
        let moved = mat_vec(g, &self.rotation, &self.pending);
        for (p, d) in self.position.iter_mut().zip(moved) {
            *p = g.add(*p, d);
        }
        self.pending = [g.zero(); 3];
    }

    fn rotate(&mut self, g: &mut Graph, axis: &Axis, angle: ExprId) {
        self.flush(g);
        let r = rodrigues(g, axis, angle);
        self.rotation = mat_mul(g, &self.rotation, &r);
    }
}

/// `R v`.
fn mat_vec(g: &mut Graph, m: &Mat, v: &[ExprId; 3]) -> [ExprId; 3] {
    m.map(|row| {
        let terms: Vec<ExprId> = row.iter().zip(v).map(|(&a, &b)| g.mul(a, b)).collect();
        g.sum(terms)
    })
}

fn mat_mul(g: &mut Graph, a: &Mat, b: &Mat) -> Mat {
    let mut out = [[g.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, slot) in row.iter_mut().enumerate() {
            let terms: Vec<ExprId> = (0..3).map(|k| g.mul(a[i][k], b[k][j])).collect();
            *slot = g.sum(terms);
        }
    }
    out
}

/// `R(a, θ) = c I + s [a]× + (1 − c) a aᵀ`, written entry by entry so that
/// zero axis components fold away: diagonal `a_i² + (1 − a_i²) c`, off the
/// diagonal `a_i a_j − a_i a_j c ± a_k s`.
fn rodrigues(g: &mut Graph, a: &Axis, angle: ExprId) -> Mat {
    let c = g.cos(angle);
    let s = g.sin(angle);
    let mut r = [[g.zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let aa = a[i] * a[j];
            r[i][j] = if i == j {
                let k0 = g.num(aa);
                let k1 = g.num(1.0 - aa);
                let kc = g.mul(k1, c);
                g.add(k0, kc)
            } else {
                let k = 3 - i - j;
                // ε_ijk for the cross-product matrix [a]×: entry (i, j) is −ε_ijk a_k.
                let sign = if (i + 1) % 3 == j { -1.0 } else { 1.0 };
                let k0 = g.num(aa);
                let kc = g.num(aa);
                let kc = g.mul(kc, c);
                let ks = g.num(sign * a[k]);
                let ks = g.mul(ks, s);
                let t = g.sub(k0, kc);
                g.add(t, ks)
            };
        }
    }
    r
}

/// Pose `[p; R row-major]` and the Jacobian (column-major, 6 rows: `∂p/∂q_k`
/// over the world-frame angular velocity `R_{k−1} a_k` of revolute joints).
/// The axis of joint `k` is `R_{k−1} a_k`, with `R_{k−1}` the rotation the
/// chain has reached just before it.
pub(super) fn walk(model: &Model, g: &mut Graph) -> (Vec<ExprId>, [Vec<ExprId>; 2]) {
    let zero = g.zero();
    let one = g.one();
    let identity = [[one, zero, zero], [zero, one, zero], [zero, zero, one]];
    let mut f = Frame {
        rotation: identity,
        position: [zero; 3],
        pending: [zero; 3],
    };
    // Per joint: its world axis and, for a revolute joint, where it is.
    let mut axes: Vec<([ExprId; 3], Option<[ExprId; 3]>)> =
        vec![([zero; 3], None); model.joints.len()];
    for element in &model.chain {
        match element {
            Element::Translate(t) => translate_pending(g, &mut f.pending, t),
            Element::Rotate { axis, angle } => {
                let a = constant(g, angle);
                f.rotate(g, axis, a);
            }
            Element::Joint { index, axis } => {
                let q = g.joint(*index);
                match model.joints[*index].kind {
                    JointKind::Revolute => {
                        let unit = axis.map(|v| g.num(v));
                        f.flush(g);
                        axes[*index] = (mat_vec(g, &f.rotation, &unit), Some(f.position));
                        f.rotate(g, axis, q);
                    }
                    JointKind::Prismatic => {
                        let unit = axis.map(|v| g.num(v));
                        axes[*index] = (mat_vec(g, &f.rotation, &unit), None);
                        slide_pending(g, &mut f.pending, axis, q);
                    }
                }
            }
        }
    }
    f.flush(g);
    let mut pose = f.position.to_vec();
    pose.extend(f.rotation.iter().flatten());
    // Two forms of the same Jacobian; the caller keeps the cheaper. The
    // symbolic one differentiates `p`; the geometric one moves the end point
    // by `ω_k × (p − o_k)` for a revolute joint, along the world axis for a
    // prismatic one. Which is cheaper depends on the chain.
    let mut symbolic = Vec::with_capacity(6 * model.joints.len());
    for (k, (axis, origin)) in axes.iter().enumerate() {
        symbolic.extend(g.derivatives(&f.position, Var::Joint(k)));
        symbolic.extend(if origin.is_some() { *axis } else { [zero; 3] });
    }
    let mut jacobian = Vec::with_capacity(6 * model.joints.len());
    for (axis, origin) in &axes {
        match origin {
            Some(o) => {
                let d = [0, 1, 2].map(|i| g.sub(f.position[i], o[i]));
                let cross = |g: &mut Graph, i: usize, j: usize| {
                    let a = g.mul(axis[i], d[j]);
                    let b = g.mul(axis[j], d[i]);
                    g.sub(a, b)
                };
                let v = [cross(g, 1, 2), cross(g, 2, 0), cross(g, 0, 1)];
                jacobian.extend(v);
                jacobian.extend(axis);
            }
            None => {
                jacobian.extend(axis);
                jacobian.extend([zero; 3]);
            }
        }
    }
    (pose, [symbolic, jacobian])
}
