//! Leg kinematics as expressions: walks the model's chain of transforms on
//! the expression graph and differentiates the result.
//!
//! Produces, for one leg, the graph nodes of the pose `F`, the Jacobian `J`,
//! every `∂J/∂q_k` and `J̇ = Σ_k ∂J/∂q_k q̇_k`, all in one graph so that they
//! share subexpressions; and recognises the shape of a chain that has a
//! closed-form inverse ([`recognise`]). Knows the kinematics, not the Rust
//! that is emitted.

mod planar;
mod screw;
mod shape;
mod spatial;

use std::collections::HashMap;

pub(crate) use shape::{ChainShape, GroupShape, PlaceShape, WristShape, cut, recognise};

use crate::expr::diff::Var;
use crate::expr::print::Symbols;
use crate::expr::{ExprId, Graph};
use crate::model::{Const, JointKind, Model, Space};

/// The expressions of one leg, all in [`LegExprs::graph`].
pub(crate) struct LegExprs {
    pub(crate) graph: Graph,
    /// Planar `[x, y, φ]`; spatial `[px, py, pz]` then `R` row by row.
    pub(crate) pose: Vec<ExprId>,
    /// `J`, column-major: entry `(row, k)` at `k * rows + row`.
    pub(crate) jacobian: Vec<ExprId>,
    /// `∂J/∂q_k` for each joint `k`, each column-major like `jacobian`.
    pub(crate) partials: Vec<Vec<ExprId>>,
    /// `J̇`, column-major.
    pub(crate) jacobian_dot: Vec<ExprId>,
    /// For each revolute joint, the angle whose `sin`/`cos` the leg's
    /// functions take there: the joint's own value in space, the frame's
    /// absolute angle in the plane. What the `_with` functions are given
    /// the sines and cosines of.
    pub(crate) angles: Vec<Option<ExprId>>,
    /// `angles` as a vector of the leg's joints, `0` at a prismatic one.
    pub(crate) angle_values: Vec<ExprId>,
    /// Readable names for nodes in the docs, e.g. `cos(θ + 0.3)` for the
    /// cosine of an angle turned by a constant rotation.
    pub(crate) labels: HashMap<ExprId, String>,
}

/// Builds every expression of the leg, in one graph.
pub(crate) fn build(model: &Model, symbols: &Symbols) -> LegExprs {
    let mut graph = Graph::default();
    let mut labels = HashMap::new();
    let (pose, candidates, angles) = match model.space {
        Space::Planar => {
            let mut l = planar::Labels {
                names: &mut labels,
                symbols,
            };
            let (pose, jacobian, angles) = planar::walk(model, &mut graph, &mut l);
            (pose, vec![jacobian], angles)
        }
        Space::Spatial => {
            let (pose, forms) = spatial::walk(model, &mut graph);
            let angles = (0..model.joints.len())
                .map(|j| (model.joints[j].kind == JointKind::Revolute).then(|| graph.joint(j)))
                .collect();
            (pose, forms.to_vec(), angles)
        }
    };
    // Every form gives the same `J`, `J̇` and `∂J/∂q_k` up to rounding, at
    // different costs: `J̇` and the partials by differentiating `J`'s
    // entries or from its columns by the chain's identities ([`screw`]).
    // Keep the `J` and `J̇` whose fused pose + J + J̇ costs least, and, for
    // the partials (a function of their own), the cheapest set whichever
    // `J` it comes from. The nodes of the others stay in the graph but are
    // never emitted.
    let n = model.joints.len();
    let rows = model.space.task_rows();
    let revolute: Vec<bool> = model
        .joints
        .iter()
        .map(|j| j.kind == JointKind::Revolute)
        .collect();
    let mut rates = Vec::new();
    let mut partial_sets = Vec::new();
    for jacobian in candidates {
        let along = graph.derivatives(&jacobian, Var::AlongRates);
        let each = (0..n).map(|k| graph.derivatives(&jacobian, Var::Joint(k)));
        partial_sets.push(each.collect::<Vec<_>>());
        let (jacobian_dot, partials) = screw::rates(&mut graph, &jacobian, rows, &revolute);
        partial_sets.push(partials);
        rates.push((jacobian.clone(), along));
        rates.push((jacobian, jacobian_dot));
    }
    let fused_cost = |(jacobian, jacobian_dot): &(Vec<ExprId>, Vec<ExprId>)| {
        graph.live_operations(&[pose.as_slice(), jacobian, jacobian_dot].concat())
    };
    let (jacobian, jacobian_dot) = rates
        .iter()
        .min_by_key(|r| fused_cost(r))
        .cloned()
        .unwrap_or_default();
    let partials = partial_sets
        .into_iter()
        .min_by_key(|p| graph.live_operations(&p.concat()))
        .unwrap_or_default();
    let zero = graph.zero();
    let angle_values = angles.iter().map(|a| a.unwrap_or(zero)).collect();
    LegExprs {
        graph,
        pose,
        jacobian,
        partials,
        jacobian_dot,
        angles,
        angle_values,
        labels,
    }
}

/// Adds a constant translation to a frame's pending translation.
fn translate_pending(g: &mut Graph, pending: &mut [ExprId], t: &[Const; 3]) {
    for (slot, c) in pending.iter_mut().zip(t) {
        let v = constant(g, c);
        *slot = g.add(*slot, v);
    }
}

/// Adds a prismatic joint's travel `q · axis` to a frame's pending translation.
fn slide_pending(g: &mut Graph, pending: &mut [ExprId], axis: &[f64; 3], q: ExprId) {
    for (slot, a) in pending.iter_mut().zip(axis) {
        let ka = g.num(*a);
        let v = g.mul(ka, q);
        *slot = g.add(*slot, v);
    }
}

/// The graph node of a checked constant.
pub(crate) fn constant(graph: &mut Graph, c: &Const) -> ExprId {
    match c {
        Const::Number(v) => graph.num(*v),
        Const::Param(i) => graph.param(*i),
        Const::Neg(a) => {
            let a = constant(graph, a);
            graph.neg(a)
        }
        Const::Add(a, b) | Const::Sub(a, b) | Const::Mul(a, b) => {
            let (x, y) = (constant(graph, a), constant(graph, b));
            match c {
                Const::Add(..) => graph.add(x, y),
                Const::Sub(..) => graph.sub(x, y),
                _ => graph.mul(x, y),
            }
        }
        Const::Sin(a) => {
            let a = constant(graph, a);
            graph.sin(a)
        }
        Const::Cos(a) => {
            let a = constant(graph, a);
            graph.cos(a)
        }
    }
}
