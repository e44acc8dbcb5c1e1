//! The arena and its simplifying constructors.

use std::collections::HashMap;

/// Index of a node in its [`Graph`]. Children always have smaller indices
/// than their parents.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub(crate) struct ExprId(u32);

impl ExprId {
    pub(crate) fn at(index: usize) -> ExprId {
        ExprId(index as u32)
    }

    pub(crate) fn index(self) -> usize {
        self.0 as usize
    }
}

/// One scalar operation. Constants are stored by their bits so that nodes
/// can be hashed; `-0.0` is stored as `0.0`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub(crate) enum Node {
    Const(u64),
    /// Run-time parameter `i` of the leg.
    Param(u16),
    /// Joint value `q_i`.
    Joint(u16),
    /// Joint rate `q̇_i`.
    Rate(u16),
    /// Input `i` of a function that is not of the joints (the end frame a
    /// closed form is solved for, a value it chose): named by its emitter.
    Input(u16),
    Sin(ExprId),
    Cos(ExprId),
    Add(ExprId, ExprId),
    Sub(ExprId, ExprId),
    Mul(ExprId, ExprId),
    Neg(ExprId),
}

/// A hash-consed expression arena.
#[derive(Default)]
pub(crate) struct Graph {
    nodes: Vec<Node>,
    /// Used only to find existing nodes; never iterated, so it cannot make
    /// the output depend on hashing order.
    dedup: HashMap<Node, ExprId>,
}

/// How close a folded `sin`/`cos` must be to 0 or ±1 to be snapped there, so
/// that `rotate(x, pi / 2)` yields exact zeros.
const SNAP: f64 = 4.0 * f64::EPSILON;

impl Graph {
    pub(crate) fn node(&self, id: ExprId) -> Node {
        self.nodes[id.index()]
    }

    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Every node id in construction order (children before parents).
    pub(crate) fn ids(&self) -> impl DoubleEndedIterator<Item = ExprId> + use<> {
        (0..self.nodes.len() as u32).map(ExprId)
    }

    fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.dedup.get(&node) {
            return id;
        }
        let id = ExprId(self.nodes.len() as u32);
        self.nodes.push(node);
        self.dedup.insert(node, id);
        id
    }

    /// The value of a constant node.
    pub(crate) fn constant(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    pub(crate) fn is_const(&self, id: ExprId, value: f64) -> bool {
        self.constant(id) == Some(value)
    }

    pub(crate) fn num(&mut self, value: f64) -> ExprId {
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    pub(crate) fn zero(&mut self) -> ExprId {
        self.num(0.0)
    }

    pub(crate) fn one(&mut self) -> ExprId {
        self.num(1.0)
    }

    pub(crate) fn param(&mut self, i: usize) -> ExprId {
        self.intern(Node::Param(i as u16))
    }

    pub(crate) fn joint(&mut self, i: usize) -> ExprId {
        self.intern(Node::Joint(i as u16))
    }

    pub(crate) fn rate(&mut self, i: usize) -> ExprId {
        self.intern(Node::Rate(i as u16))
    }

    pub(crate) fn input(&mut self, i: usize) -> ExprId {
        self.intern(Node::Input(i as u16))
    }

    pub(crate) fn sin(&mut self, a: ExprId) -> ExprId {
        match self.node(a) {
            Node::Const(bits) => self.num(snap(f64::from_bits(bits).sin())),
            Node::Neg(x) => {
                let s = self.sin(x);
                self.neg(s)
            }
            _ => self.intern(Node::Sin(a)),
        }
    }

    pub(crate) fn cos(&mut self, a: ExprId) -> ExprId {
        match self.node(a) {
            Node::Const(bits) => self.num(snap(f64::from_bits(bits).cos())),
            Node::Neg(x) => self.cos(x),
            _ => self.intern(Node::Cos(a)),
        }
    }

    pub(crate) fn neg(&mut self, a: ExprId) -> ExprId {
        match self.node(a) {
            Node::Const(bits) => self.num(-f64::from_bits(bits)),
            Node::Neg(x) => x,
            Node::Sub(x, y) => self.sub(y, x),
            _ => self.intern(Node::Neg(a)),
        }
    }

    pub(crate) fn add(&mut self, a: ExprId, b: ExprId) -> ExprId {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => self.num(f64::from_bits(x) + f64::from_bits(y)),
            _ if self.is_const(a, 0.0) => b,
            _ if self.is_const(b, 0.0) => a,
            (_, Node::Neg(y)) => self.sub(a, y),
            (Node::Neg(x), _) => self.sub(b, x),
            // Constants gather: (c₁ + x) + c₂ = (c₁ + c₂) + x, so that
            // `translate(a); prismatic ρ; translate(b)` is `(a + b) + ρ`.
            (Node::Const(c), Node::Add(p, r)) | (Node::Add(p, r), Node::Const(c))
                if self.constant(p).is_some() || self.constant(r).is_some() =>
            {
                let (k, x) = match self.constant(p) {
                    Some(k) => (k, r),
                    None => (self.constant(r).unwrap_or(0.0), p),
                };
                let sum = self.num(f64::from_bits(c) + k);
                self.add(sum, x)
            }
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let m = self.num(-f64::from_bits(y));
                self.sub(a, m)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let m = self.num(-f64::from_bits(x));
                self.sub(b, m)
            }
            _ => {
                let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Add(lo, hi))
            }
        }
    }

    pub(crate) fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if a == b {
            return self.zero();
        }
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => self.num(f64::from_bits(x) - f64::from_bits(y)),
            _ if self.is_const(b, 0.0) => a,
            _ if self.is_const(a, 0.0) => self.neg(b),
            (_, Node::Neg(y)) => self.add(a, y),
            (Node::Neg(x), _) => {
                let s = self.add(x, b);
                self.neg(s)
            }
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let m = self.num(-f64::from_bits(y));
                self.add(a, m)
            }
            _ => self.intern(Node::Sub(a, b)),
        }
    }

    pub(crate) fn mul(&mut self, a: ExprId, b: ExprId) -> ExprId {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => self.num(f64::from_bits(x) * f64::from_bits(y)),
            _ if self.is_const(a, 0.0) || self.is_const(b, 0.0) => self.zero(),
            _ if self.is_const(a, 1.0) => b,
            _ if self.is_const(b, 1.0) => a,
            _ if self.is_const(a, -1.0) => self.neg(b),
            _ if self.is_const(b, -1.0) => self.neg(a),
            (Node::Neg(x), _) => {
                let m = self.mul(x, b);
                self.neg(m)
            }
            (_, Node::Neg(y)) => {
                let m = self.mul(a, y);
                self.neg(m)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let c = self.num(-f64::from_bits(x));
                let m = self.mul(c, b);
                self.neg(m)
            }
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.num(-f64::from_bits(y));
                let m = self.mul(a, c);
                self.neg(m)
            }
            // A constant times a constant-scaled term folds the constants.
            (Node::Const(x), Node::Mul(p, r)) | (Node::Mul(p, r), Node::Const(x))
                if self.constant(p).is_some() =>
            {
                let c = self.num(f64::from_bits(x) * self.constant(p).unwrap_or(1.0));
                self.mul(c, r)
            }
            _ => {
                // Constants first, then by index: `2·x`, never `x·2`.
                let a_const = self.constant(a).is_some();
                let b_const = self.constant(b).is_some();
                let (lo, hi) = if b_const && !a_const || (a_const == b_const && b < a) {
                    (b, a)
                } else {
                    (a, b)
                };
                self.intern(Node::Mul(lo, hi))
            }
        }
    }

    /// `Σ terms`, left to right.
    pub(crate) fn sum(&mut self, terms: impl IntoIterator<Item = ExprId>) -> ExprId {
        let mut acc = self.zero();
        for t in terms {
            acc = self.add(acc, t);
        }
        acc
    }

    /// Nodes reachable from `roots`, as a mask over node indices.
    pub(crate) fn reachable(&self, roots: &[ExprId]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for r in roots {
            live[r.index()] = true;
        }
        for id in self.ids().rev() {
            if live[id.index()] {
                for c in self.children(id) {
                    live[c.index()] = true;
                }
            }
        }
        live
    }

    /// Operations a function computing `roots` performs: arithmetic nodes,
    /// plus one per distinct `sin`/`cos` argument.
    pub(crate) fn live_operations(&self, roots: &[ExprId]) -> usize {
        let live = self.reachable(roots);
        let mut trig_args = vec![false; self.nodes.len()];
        let mut ops = 0;
        for id in self.ids().filter(|id| live[id.index()]) {
            match self.node(id) {
                Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(_) => ops += 1,
                Node::Sin(u) | Node::Cos(u) if !trig_args[u.index()] => {
                    trig_args[u.index()] = true;
                    ops += 1;
                }
                _ => {}
            }
        }
        ops
    }

    /// The direct operands of a node.
    pub(crate) fn children(&self, id: ExprId) -> impl Iterator<Item = ExprId> + use<> {
        let (a, b) = match self.node(id) {
            Node::Const(_) | Node::Param(_) | Node::Joint(_) | Node::Rate(_) | Node::Input(_) => {
                (None, None)
            }
            Node::Sin(x) | Node::Cos(x) | Node::Neg(x) => (Some(x), None),
            Node::Add(x, y) | Node::Sub(x, y) | Node::Mul(x, y) => (Some(x), Some(y)),
        };
        a.into_iter().chain(b)
    }
}

fn snap(v: f64) -> f64 {
    if v.abs() < SNAP {
        0.0
    } else if (v - 1.0).abs() < SNAP {
        1.0
    } else if (v + 1.0).abs() < SNAP {
        -1.0
    } else {
        v
    }
}
