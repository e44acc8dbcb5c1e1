//! Symbolic differentiation on the graph, one forward pass per variable.
//!
//! The derivative of every node reachable from the roots is built in index
//! order (children first), so no recursion is needed and the derivatives of
//! shared subexpressions are themselves shared.

use super::graph::{ExprId, Graph, Node};

/// What to differentiate by.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Var {
    /// `∂/∂q_k`.
    Joint(usize),
    /// The directional derivative `Σ_k q̇_k ∂/∂q_k`, the rates held fixed:
    /// applied to `J(q)` it gives `J̇(q, q̇)` without forming any `∂J/∂q_k`.
    AlongRates,
}

impl Graph {
    /// The derivatives of `roots` by `var`, in the same order.
    pub(crate) fn derivatives(&mut self, roots: &[ExprId], var: Var) -> Vec<ExprId> {
        let live = self.reachable(roots);
        let zero = self.zero();
        let mut d: Vec<ExprId> = vec![zero; live.len()];
        for (index, &is_live) in live.iter().enumerate() {
            if !is_live {
                continue;
            }
            let id = ExprId::at(index);
            let dx = |e: ExprId| d[e.index()];
            d[index] = match self.node(id) {
                Node::Const(_) | Node::Param(_) | Node::Rate(_) | Node::Input(_) => zero,
                Node::Joint(i) => match var {
                    Var::Joint(k) if k == i as usize => self.one(),
                    Var::Joint(_) => zero,
                    Var::AlongRates => self.rate(i as usize),
                },
                Node::Sin(u) => {
                    let du = dx(u);
                    let c = self.cos(u);
                    self.mul(c, du)
                }
                Node::Cos(u) => {
                    let du = dx(u);
                    let s = self.sin(u);
                    let m = self.mul(s, du);
                    self.neg(m)
                }
                Node::Add(a, b) => {
                    let (da, db) = (dx(a), dx(b));
                    self.add(da, db)
                }
                Node::Sub(a, b) => {
                    let (da, db) = (dx(a), dx(b));
                    self.sub(da, db)
                }
                Node::Mul(a, b) => {
                    let (da, db) = (dx(a), dx(b));
                    let l = self.mul(da, b);
                    let r = self.mul(a, db);
                    self.add(l, r)
                }
                Node::Neg(a) => {
                    let da = dx(a);
                    self.neg(da)
                }
            };
        }
        roots.iter().map(|r| d[r.index()]).collect()
    }
}
