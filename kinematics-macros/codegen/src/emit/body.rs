//! Rust tokens for one function body: the `let`s of its [`Schedule`] and
//! the expressions they bind, with the fewest parentheses that keep the
//! graph's evaluation order.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{ToTokens, format_ident, quote};

use super::schedule::{Let, Name, Schedule, Stem};
use crate::expr::print::Prec;
use crate::expr::{ExprId, Graph, Node};
use crate::model::Model;

/// Emits the body of one function of a leg.
pub(crate) struct Body<'a> {
    pub(crate) graph: &'a Graph,
    pub(crate) schedule: &'a Schedule,
    pub(crate) model: &'a Model,
    /// Path to nalgebra in generated code.
    pub(crate) na: &'a TokenStream,
}

impl Body<'_> {
    /// The `let`s that read the inputs and compute every bound node.
    /// `rates` says whether the function takes `q_dot`.
    pub(crate) fn prologue(&self, rates: bool) -> TokenStream {
        let s = self.schedule;
        let joint_pats = self
            .model
            .joints
            .iter()
            .zip(&s.joints_used)
            .map(|(j, &used)| {
                let name = &j.name;
                if used { quote!(#name) } else { quote!(_) }
            });
        let mut out = quote!(let [[#(#joint_pats),*]] = q.data.0;);
        if rates {
            let rate_pats = (0..self.model.joints.len()).map(|i| {
                if s.rates_used[i] {
                    self.rate(i).into_token_stream()
                } else {
                    quote!(_)
                }
            });
            out.extend(quote!(let [[#(#rate_pats),*]] = q_dot.data.0;));
        }
        if s.trig_given {
            // The sines and cosines given at the joints that the body reads,
            // from `trig`.
            let read = |sine: bool, j: usize| {
                let (sin, cos) = s.trig_used[j];
                if sine { sin } else { cos }
            };
            let n = self.model.joints.len();
            if !(0..n).any(|j| read(true, j) || read(false, j)) {
                out.extend(quote!(let _ = trig;));
            }
            for (sine, field) in [(true, quote!(sin)), (false, quote!(cos))] {
                if (0..n).any(|j| read(sine, j)) {
                    let pats = (0..n).map(|j| {
                        if read(sine, j) {
                            self.trig(sine, s.trig_stems[j]).into_token_stream()
                        } else {
                            quote!(_)
                        }
                    });
                    out.extend(quote!(let [[#(#pats),*]] = trig.#field.data.0;));
                }
            }
        }
        let used: Vec<&Ident> = self
            .model
            .params
            .iter()
            .zip(&s.params_used)
            .filter(|(_, u)| **u)
            .map(|(p, _)| p)
            .collect();
        if used.is_empty() {
            out.extend(quote!(let _ = params;));
        } else {
            let ty = params_type(self.model);
            let rest = (used.len() < self.model.params.len()).then(|| quote!(, ..));
            out.extend(quote!(let #ty { #(#used),* #rest } = *params;));
        }
        let na = self.na;
        for l in &s.lets {
            out.extend(match l {
                Let::Const { id, name } => {
                    let name = format_ident!("{}", name);
                    let v = self.graph.constant(*id).unwrap_or(0.0);
                    match v {
                        0.0 => quote!(let #name = #na::zero::<T>();),
                        1.0 => quote!(let #name = #na::one::<T>();),
                        _ => {
                            let lit = number(v);
                            quote!(let #name = #na::convert::<f64, T>(#lit);)
                        }
                    }
                }
                Let::Trig {
                    angle,
                    sin,
                    cos,
                    stem,
                } => {
                    let a = self.refer(*angle);
                    let (sn, cn) = (self.trig(true, *stem), self.trig(false, *stem));
                    match (sin, cos) {
                        // (The runtime's: single-precision polynomials in
                        // `f32`, the platform's otherwise.)
                        (true, true) => {
                            let krate = &self.model.krate;
                            quote!(let (#sn, #cn) = #krate::scalar::sin_cos(#a);)
                        }
                        (true, false) => quote!(let #sn = #a.sin();),
                        _ => quote!(let #cn = #a.cos();),
                    }
                }
                Let::Temp { id, index } => {
                    let name = format_ident!("t{}", index);
                    let e = self.inline(*id).0;
                    quote!(let #name = #e;)
                }
            });
        }
        out
    }

    /// A node as an expression: its name when bound, else written inline.
    pub(crate) fn refer(&self, id: ExprId) -> TokenStream {
        self.expr(id).0
    }

    fn expr(&self, id: ExprId) -> (TokenStream, Prec) {
        match self.schedule.name(id) {
            Some(name) => (self.name(name), Prec::Atom),
            None => self.inline(id),
        }
    }

    fn inline(&self, id: ExprId) -> (TokenStream, Prec) {
        let wrap = |id: ExprId, min: Prec| {
            let (t, p) = self.expr(id);
            if p < min { quote!((#t)) } else { t }
        };
        match self.graph.node(id) {
            Node::Add(a, b) => {
                let (a, b) = (wrap(a, Prec::Sum), wrap(b, Prec::Product));
                (quote!(#a + #b), Prec::Sum)
            }
            Node::Sub(a, b) => {
                let (a, b) = (wrap(a, Prec::Sum), wrap(b, Prec::Product));
                (quote!(#a - #b), Prec::Sum)
            }
            Node::Mul(a, b) => {
                let (a, b) = (wrap(a, Prec::Product), wrap(b, Prec::Unary));
                (quote!(#a * #b), Prec::Product)
            }
            Node::Neg(a) => {
                let a = wrap(a, Prec::Atom);
                (quote!(-#a), Prec::Unary)
            }
            // Leaves, constants and trig values are always bound by name.
            _ => match self.schedule.name(id) {
                Some(name) => (self.name(name), Prec::Atom),
                // Unreachable: the schedule names every leaf. Reported at
                // compile time rather than by a panic in the macro.
                None => (
                    quote!(::core::compile_error!(
                        "kinematics: internal error, unnamed leaf"
                    )),
                    Prec::Atom,
                ),
            },
        }
    }

    fn name(&self, name: &Name) -> TokenStream {
        match name {
            Name::Joint(i) => self.model.joints[*i].name.to_token_stream(),
            Name::Rate(i) => self.rate(*i).into_token_stream(),
            Name::Param(i) => self.model.params[*i].to_token_stream(),
            Name::Const(n) => format_ident!("{}", n).into_token_stream(),
            Name::Trig { sine, stem } => self.trig(*sine, *stem).into_token_stream(),
            Name::Temp(i) => format_ident!("t{}", i).into_token_stream(),
        }
    }

    fn rate(&self, i: usize) -> Ident {
        format_ident!("{}_dot", self.model.joints[i].name)
    }

    fn trig(&self, sine: bool, stem: Stem) -> Ident {
        let f = if sine { "sin" } else { "cos" };
        match stem {
            Stem::Joint(j) => format_ident!("{}_{}", f, self.model.joints[j].name),
            Stem::Param(p) => format_ident!("{}_{}", f, self.model.params[p]),
            Stem::Temp(t) => format_ident!("{}_t{}", f, t),
            Stem::Given(j) => format_ident!("{}_phi_{}", f, self.model.joints[j].name),
        }
    }
}

/// The name of the generated parameter struct.
pub(crate) fn params_type(model: &Model) -> Ident {
    format_ident!("{}Params", model.name)
}

/// A finite `f64` as tokens: an unsuffixed literal, negated if needed.
fn number(v: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(v.abs());
    if v < 0.0 { quote!(-#lit) } else { quote!(#lit) }
}
