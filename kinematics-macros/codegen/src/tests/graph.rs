//! The simplifications and sharing the expression graph promises.

use crate::expr::diff::Var;
use crate::expr::{Graph, Node};

#[test]
fn folds_the_identities_that_matter() {
    let mut g = Graph::default();
    let x = g.joint(0);
    let (zero, one) = (g.zero(), g.one());
    assert_eq!(g.mul(zero, x), zero);
    assert_eq!(g.mul(x, one), x);
    assert_eq!(g.add(x, zero), x);
    assert_eq!(g.sub(x, x), zero);
    let nx = g.neg(x);
    assert_eq!(g.neg(nx), x);
    let (two, three) = (g.num(2.0), g.num(3.0));
    let six = g.mul(two, three);
    assert_eq!(g.constant(six), Some(6.0));
    let two_x = g.mul(two, x);
    let six_x = g.mul(three, two_x);
    assert_eq!(g.node(six_x), Node::Mul(six, x));
    assert_eq!(g.add(x, nx), zero);
}

#[test]
fn shares_commuted_operands_and_negations() {
    let mut g = Graph::default();
    let (a, b) = (g.joint(0), g.param(0));
    assert_eq!(g.mul(a, b), g.mul(b, a));
    assert_eq!(g.add(a, b), g.add(b, a));
    let nb = g.neg(b);
    assert_eq!(g.add(a, nb), g.sub(a, b));
    let sub = g.sub(a, b);
    assert_eq!(g.neg(sub), g.sub(b, a));
    let before = g.len();
    let _ = g.mul(b, a);
    assert_eq!(g.len(), before, "an existing node is returned, not rebuilt");
}

#[test]
fn trigonometry_of_constants_is_exact_at_right_angles() {
    let mut g = Graph::default();
    let half_pi = g.num(core::f64::consts::FRAC_PI_2);
    let c = g.cos(half_pi);
    assert_eq!(g.constant(c), Some(0.0));
    let s = g.sin(half_pi);
    assert_eq!(g.constant(s), Some(1.0));
}

#[test]
fn differentiates_products_and_trigonometry() {
    let mut g = Graph::default();
    let (q0, q1) = (g.joint(0), g.joint(1));
    let s0 = g.sin(q0);
    let f = g.mul(s0, q1); // q1 sin q0
    let d0 = g.derivatives(&[f], Var::Joint(0))[0];
    let c0 = g.cos(q0);
    assert_eq!(d0, g.mul(c0, q1));
    let d1 = g.derivatives(&[f], Var::Joint(1))[0];
    assert_eq!(d1, s0);
    // Along the rates: q̇0 q1 cos q0 + q̇1 sin q0.
    let dt = g.derivatives(&[f], Var::AlongRates)[0];
    let (r0, r1) = (g.rate(0), g.rate(1));
    let c0r0 = g.mul(c0, r0);
    let t0 = g.mul(c0r0, q1);
    let t1 = g.mul(s0, r1);
    assert_eq!(dt, g.add(t0, t1));
}
