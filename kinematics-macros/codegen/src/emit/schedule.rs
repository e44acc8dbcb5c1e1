//! Which nodes of one generated function get a `let`, under what name, and
//! in which order. The body emitter and the docs both follow this plan, so
//! the docs name the same temporaries as the code.
//!
//! A node gets a temporary when it is an output, is used more than once, or
//! is the argument of a `sin`/`cos`; every other operation is written inline
//! where it is used. Each angle gets one `sin_cos`.

use crate::expr::{ExprId, Graph, Node};

/// How generated code refers to a node.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Name {
    /// Joint value, by the joint's name.
    Joint(usize),
    /// Joint rate, `<joint>_dot`.
    Rate(usize),
    /// Parameter, by its name.
    Param(usize),
    /// A constant bound once: `zero`, `one` or `k<i>`.
    Const(String),
    /// `sin_<angle>` (`sine`) or `cos_<angle>`.
    Trig { sine: bool, stem: Stem },
    /// `t<i>`.
    Temp(usize),
}

/// What a `sin`/`cos` is named after: its angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Stem {
    Joint(usize),
    Param(usize),
    Temp(usize),
    /// The angle given at a joint that is not the joint's own value (a
    /// planar frame's absolute angle): `sin_phi_<joint>`.
    Given(usize),
}

/// One `let` of the function, in order.
pub(crate) enum Let {
    Const {
        id: ExprId,
        name: String,
    },
    /// `let (sin_a, cos_a) = a.sin_cos();` (or only one of them when only one is used).
    /// A given angle's, in a function that takes them, is read from its `trig` argument instead.
    Trig {
        angle: ExprId,
        sin: bool,
        cos: bool,
        stem: Stem,
    },
    Temp {
        id: ExprId,
        index: usize,
    },
}

/// Operation counts of one function. As counted by [`Schedule::plan`],
/// shared subexpressions count once; [`naive_counts`] counts every use.
#[derive(Clone, Copy, Default, Debug, PartialEq, Eq)]
pub(crate) struct OpCounts {
    pub(crate) sin_cos: usize,
    pub(crate) mul: usize,
    pub(crate) add: usize,
    pub(crate) neg: usize,
}

pub(crate) struct Schedule {
    pub(crate) lets: Vec<Let>,
    names: Vec<Option<Name>>,
    pub(crate) counts: OpCounts,
    /// Joints and rates the function reads.
    pub(crate) joints_used: Vec<bool>,
    pub(crate) rates_used: Vec<bool>,
    pub(crate) params_used: Vec<bool>,
    /// Whether the angles' sines and cosines are given (the `_with`
    /// functions): then no `sin_cos` of a given angle is called, and what
    /// only feeds a given sine or cosine is not computed.
    pub(crate) trig_given: bool,
    /// Per joint: whether the function reads the sine (`.0`) and cosine
    /// (`.1`) given at it from `trig`, and under which name.
    pub(crate) trig_used: Vec<(bool, bool)>,
    pub(crate) trig_stems: Vec<Stem>,
}

impl Schedule {
    /// Plans the function computing `roots`. `angles` is the angle the leg
    /// takes the sine and cosine of at each joint
    /// ([`LegExprs::angles`](crate::kin::LegExprs), named `sin_phi_<joint>`
    /// when not the joint's own value); `trig_given` when the function is
    /// given those sines and cosines.
    pub(crate) fn plan(
        g: &Graph,
        roots: &[ExprId],
        n_joints: usize,
        n_params: usize,
        angles: &[Option<ExprId>],
        trig_given: bool,
    ) -> Schedule {
        let angle_at = |u: ExprId| angles.iter().position(|a| *a == Some(u));
        let given_at = |u: ExprId| angle_at(u).filter(|_| trig_given);
        let is_given =
            |id: ExprId| matches!(g.node(id), Node::Sin(u) | Node::Cos(u) if given_at(u).is_some());
        // Live: reachable from the roots, except through a given sine or
        // cosine, whose angle is not computed.
        let mut live = vec![false; g.len()];
        for r in roots {
            live[r.index()] = true;
        }
        for id in g.ids().rev() {
            if live[id.index()] && !is_given(id) {
                for c in g.children(id) {
                    live[c.index()] = true;
                }
            }
        }
        let mut uses = vec![0usize; g.len()];
        let mut trig_arg = vec![false; g.len()];
        for id in g.ids().filter(|id| live[id.index()]) {
            if is_given(id) {
                continue;
            }
            for c in g.children(id) {
                uses[c.index()] += 1;
            }
            if let Node::Sin(u) | Node::Cos(u) = g.node(id) {
                trig_arg[u.index()] = true;
            }
        }
        for r in roots {
            uses[r.index()] += 2;
        }

        let mut s = Schedule {
            lets: Vec::new(),
            names: vec![None; g.len()],
            counts: OpCounts::default(),
            joints_used: vec![false; n_joints],
            rates_used: vec![false; n_joints],
            params_used: vec![false; n_params],
            trig_given,
            trig_used: vec![(false, false); n_joints],
            trig_stems: (0..n_joints)
                .map(
                    |j| match angles.get(j).copied().flatten().map(|a| g.node(a)) {
                        Some(Node::Joint(i)) if i as usize == j => Stem::Joint(j),
                        _ => Stem::Given(j),
                    },
                )
                .collect(),
        };
        let mut n_consts = 0;
        let mut n_temps = 0;
        for id in g.ids().filter(|id| live[id.index()]) {
            let i = id.index();
            match g.node(id) {
                Node::Joint(j) => {
                    s.joints_used[j as usize] = true;
                    s.names[i] = Some(Name::Joint(j as usize));
                }
                Node::Rate(j) => {
                    s.rates_used[j as usize] = true;
                    s.names[i] = Some(Name::Rate(j as usize));
                }
                Node::Param(p) => {
                    s.params_used[p as usize] = true;
                    s.names[i] = Some(Name::Param(p as usize));
                }
                Node::Const(bits) => {
                    let v = f64::from_bits(bits);
                    let name = if v == 0.0 {
                        "zero".to_string()
                    } else if v == 1.0 {
                        "one".to_string()
                    } else {
                        n_consts += 1;
                        format!("k{}", n_consts - 1)
                    };
                    s.names[i] = Some(Name::Const(name.clone()));
                    s.lets.push(Let::Const { id, name });
                }
                Node::Sin(u) | Node::Cos(u) => {
                    if s.names[i].is_none() {
                        s.trig(g, u, &live, angle_at(u), trig_given);
                    }
                }
                Node::Add(..) | Node::Sub(..) => s.counts.add += 1,
                Node::Mul(..) => s.counts.mul += 1,
                Node::Neg(_) => s.counts.neg += 1,
                // A leg's own functions are of its joints: no input of
                // another kind reaches them.
                Node::Input(_) => {}
            }
            let arithmetic = matches!(
                g.node(id),
                Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(_)
            );
            if arithmetic && (uses[i] >= 2 || trig_arg[i]) {
                s.names[i] = Some(Name::Temp(n_temps));
                s.lets.push(Let::Temp { id, index: n_temps });
                n_temps += 1;
            }
        }
        s
    }

    /// Binds the `sin` and `cos` of `angle` (whichever are live) together,
    /// or, when `given`, reads them from `trig`; `at` is the joint it is
    /// the leg's angle at.
    fn trig(&mut self, g: &Graph, angle: ExprId, live: &[bool], at: Option<usize>, given: bool) {
        let find = |want_sin: bool| {
            g.ids().find(|&id| {
                live[id.index()]
                    && match g.node(id) {
                        Node::Sin(u) => want_sin && u == angle,
                        Node::Cos(u) => !want_sin && u == angle,
                        _ => false,
                    }
            })
        };
        let (sin, cos) = (find(true), find(false));
        let stem = match (at, &self.names[angle.index()]) {
            (Some(j), _) => self.trig_stems[j],
            (None, Some(Name::Joint(j))) => Stem::Joint(*j),
            (None, Some(Name::Param(p))) => Stem::Param(*p),
            (None, Some(Name::Temp(t))) => Stem::Temp(*t),
            // Constant angles are folded and other leaves are never angles;
            // name it after the node so the code still compiles.
            _ => Stem::Temp(angle.index()),
        };
        for (id, sine) in [(sin, true), (cos, false)] {
            if let Some(id) = id {
                self.names[id.index()] = Some(Name::Trig { sine, stem });
            }
        }
        if let (Some(j), true) = (at, given) {
            // Read from the `trig` argument at the top of the function.
            self.trig_used[j] = (sin.is_some(), cos.is_some());
            return;
        }
        self.counts.sin_cos += 1;
        self.lets.push(Let::Trig {
            angle,
            sin: sin.is_some(),
            cos: cos.is_some(),
            stem,
        });
    }

    /// The name of a node, when it is not written inline.
    pub(crate) fn name(&self, id: ExprId) -> Option<&Name> {
        self.names.get(id.index()).and_then(Option::as_ref)
    }
}

/// The counts of a naive expansion of `roots`: every use of a
/// subexpression recomputed, every `sin` and `cos` a call of its own
/// (except those of the angles `given`, as in [`Schedule::plan`]).
pub(crate) fn naive_counts(g: &Graph, roots: &[ExprId], given: &[Option<ExprId>]) -> OpCounts {
    // Per node, the operations of its whole tree (saturating: trees of the
    // larger legs are astronomically big when unshared).
    let mut tree: Vec<OpCounts> = vec![OpCounts::default(); g.len()];
    let live = g.reachable(roots);
    for id in g.ids().filter(|id| live[id.index()]) {
        let mut c = OpCounts::default();
        for child in g.children(id) {
            let t = tree[child.index()];
            c.sin_cos = c.sin_cos.saturating_add(t.sin_cos);
            c.mul = c.mul.saturating_add(t.mul);
            c.add = c.add.saturating_add(t.add);
            c.neg = c.neg.saturating_add(t.neg);
        }
        match g.node(id) {
            // A joint's sine and cosine are free when given.
            // A given sine or cosine is read, not computed, nor its angle.
            Node::Sin(u) | Node::Cos(u) if given.contains(&Some(u)) => c = OpCounts::default(),
            Node::Sin(_) | Node::Cos(_) => c.sin_cos = c.sin_cos.saturating_add(1),
            Node::Add(..) | Node::Sub(..) => c.add = c.add.saturating_add(1),
            Node::Mul(..) => c.mul = c.mul.saturating_add(1),
            Node::Neg(_) => c.neg = c.neg.saturating_add(1),
            _ => {}
        }
        tree[id.index()] = c;
    }
    roots.iter().fold(OpCounts::default(), |mut acc, r| {
        let t = tree[r.index()];
        acc.sin_cos = acc.sin_cos.saturating_add(t.sin_cos);
        acc.mul = acc.mul.saturating_add(t.mul);
        acc.add = acc.add.saturating_add(t.add);
        acc.neg = acc.neg.saturating_add(t.neg);
        acc
    })
}
