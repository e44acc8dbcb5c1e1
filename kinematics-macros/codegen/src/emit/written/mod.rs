//! Straight-line code on the expression graph, for what `leg!` writes out
//! of a closed form (`actuator`, `solve`): `let`s of graph nodes, with their
//! shared subexpressions bound once, between the runtime's own statements
//! (a root chosen, a square root on the edge of reach) and inside the
//! blocks those open. Nodes are of the leg's parameters and of inputs
//! ([`Node::Input`]), each an atom of the generated code: a field of the
//! end frame, a value the runtime chose.

mod algebra;

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

use crate::expr::{ExprId, Graph, Node};
use crate::model::Model;

/// A vector of nodes.
pub(crate) type V = [ExprId; 3];
/// A matrix of nodes, row by row.
pub(crate) type M = [[ExprId; 3]; 3];

/// One statement of the function, in order.
enum Stmt {
    /// `let name = <node>;`
    Let(Ident, ExprId),
    /// Tokens as they are: the runtime's decisions.
    Raw(TokenStream),
    /// `head { body }`: a loop or a branch the runtime decides.
    Block(TokenStream, Vec<Stmt>),
}

/// The function being written: its graph, its inputs and its statements.
pub(crate) struct Code<'m> {
    pub(crate) g: Graph,
    model: &'m Model,
    /// Input `i`'s tokens, an atom (`position.x`, `s`, `inverse_scale`).
    inputs: Vec<TokenStream>,
    /// The statements of each open block, the function's body first.
    frames: Vec<Vec<Stmt>>,
    na: &'m TokenStream,
}

impl<'m> Code<'m> {
    pub(crate) fn new(model: &'m Model, na: &'m TokenStream) -> Self {
        Code {
            g: Graph::default(),
            model,
            inputs: Vec::new(),
            frames: vec![Vec::new()],
            na,
        }
    }

    fn push(&mut self, stmt: Stmt) {
        if let Some(frame) = self.frames.last_mut() {
            frame.push(stmt);
        }
    }

    /// Opens `head { … }`: what follows is its body, until [`close`](Code::close).
    pub(crate) fn open(&mut self, head: TokenStream) {
        self.frames.push(vec![Stmt::Raw(head)]);
    }

    pub(crate) fn close(&mut self) {
        if self.frames.len() > 1
            && let Some(mut body) = self.frames.pop()
        {
            let head = match body.first() {
                Some(Stmt::Raw(head)) => head.clone(),
                _ => TokenStream::new(),
            };
            body.remove(0);
            self.push(Stmt::Block(head, body));
        }
    }

    /// How many inputs there are so far: those after a mark were read.
    pub(crate) fn inputs_len(&self) -> usize {
        self.inputs.len()
    }

    pub(crate) fn input(&mut self, tokens: TokenStream) -> ExprId {
        let i = self.inputs.len();
        self.inputs.push(tokens);
        self.g.input(i)
    }

    pub(crate) fn raw(&mut self, tokens: TokenStream) {
        self.push(Stmt::Raw(tokens));
    }

    /// `let name = id;`, when `id` is not a leaf; the node either way.
    pub(crate) fn bind(&mut self, name: &str, id: ExprId) -> ExprId {
        if self.is_interior(id) {
            self.push(Stmt::Let(format_ident!("{}", name), id));
        }
        id
    }

    pub(crate) fn bind3(&mut self, name: &str, v: &V) -> V {
        let mut out = *v;
        for (axis, e) in ["x", "y", "z"].iter().zip(out.iter_mut()) {
            *e = self.bind(&format!("{name}_{axis}"), *e);
        }
        out
    }

    fn is_interior(&self, id: ExprId) -> bool {
        matches!(
            self.g.node(id),
            Node::Add(..)
                | Node::Sub(..)
                | Node::Mul(..)
                | Node::Neg(_)
                | Node::Sin(_)
                | Node::Cos(_)
        )
    }

    /// A node's tokens where it is used after its `let`: its name when
    /// bound, else the leaf itself.
    pub(crate) fn name(&self, id: ExprId) -> TokenStream {
        for frame in self.frames.iter().rev() {
            for stmt in frame.iter().rev() {
                if let Stmt::Let(name, bound) = stmt
                    && *bound == id
                {
                    return quote!(#name);
                }
            }
        }
        self.leaf(id)
    }

    /// `let name = id;` and its tokens where it is used after.
    pub(crate) fn named(&mut self, name: &str, id: ExprId) -> TokenStream {
        let id = self.bind(name, id);
        self.name(id)
    }

    /// A vector's nodes as a `Vector3`.
    pub(crate) fn vector(&self, v: &V) -> TokenStream {
        let na = self.na;
        let [x, y, z] = v.map(|e| self.name(e));
        quote!(#na::Vector3::new(#x, #y, #z))
    }

    fn leaf(&self, id: ExprId) -> TokenStream {
        let na = self.na;
        match self.g.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                if !v.is_finite() {
                    // `render` refuses the whole function; no literal for it.
                    overflow(self.model)
                } else if v == 0.0 {
                    quote!(#na::zero::<T>())
                } else if v == 1.0 {
                    quote!(#na::one::<T>())
                } else {
                    let lit = Literal::f64_unsuffixed(v);
                    quote!(#na::convert::<f64, T>(#lit))
                }
            }
            Node::Param(i) => {
                let p = &self.model.params[i as usize];
                quote!(params.#p)
            }
            Node::Input(i) => self.inputs[i as usize].clone(),
            // Only leaves are asked for.
            _ => quote!(::core::compile_error!(
                "kinematics: internal error, an actuator's node is not a leaf"
            )),
        }
    }

    pub(crate) fn has_trig(&self, id: ExprId) -> bool {
        let live = self.g.reachable(&[id]);
        self.g
            .ids()
            .any(|n| live[n.index()] && matches!(self.g.node(n), Node::Sin(_) | Node::Cos(_)))
    }

    /// The statements, each `let`'s shared subexpressions bound first as
    /// temporaries (`t0`, `t1`, …).
    pub(crate) fn render(&self) -> TokenStream {
        // Constants folded past `f64` (a leg's offsets near `1e308`, squared)
        // have no literal: the leg is refused at its name.
        if self
            .g
            .ids()
            .any(|id| self.g.constant(id).is_some_and(|v| !v.is_finite()))
        {
            return overflow(self.model);
        }
        let mut roots = Vec::new();
        if let Some(body) = self.frames.first() {
            lets(body, &mut roots);
        }
        let live = self.g.reachable(&roots);
        let mut uses = vec![0usize; self.g.len()];
        for id in self.g.ids().filter(|id| live[id.index()]) {
            for child in self.g.children(id) {
                uses[child.index()] += 1;
            }
        }
        // A node a `let` binds is used there too.
        for root in &roots {
            uses[root.index()] += 1;
        }
        let mut temps = 0usize;
        match self.frames.first() {
            Some(body) => self.render_block(body, &uses, &mut HashMap::new(), &mut temps),
            None => TokenStream::new(),
        }
    }

    fn render_block(
        &self,
        stmts: &[Stmt],
        uses: &[usize],
        names: &mut HashMap<ExprId, TokenStream>,
        temps: &mut usize,
    ) -> TokenStream {
        let mut out = TokenStream::new();
        for stmt in stmts {
            match stmt {
                Stmt::Raw(tokens) => out.extend(tokens.clone()),
                Stmt::Block(head, body) => {
                    // What the block binds is its own.
                    let mut inner = names.clone();
                    let body = self.render_block(body, uses, &mut inner, temps);
                    out.extend(quote!(#head { #body }));
                }
                Stmt::Let(name, id) => {
                    // The shared nodes under it not yet bound, children first.
                    let mut shared = Vec::new();
                    let mut stack: Vec<ExprId> = self.g.children(*id).collect();
                    let mut seen = vec![false; self.g.len()];
                    while let Some(n) = stack.pop() {
                        if seen[n.index()] || names.contains_key(&n) || !self.is_interior(n) {
                            continue;
                        }
                        seen[n.index()] = true;
                        if uses[n.index()] >= 2 {
                            shared.push(n);
                        }
                        stack.extend(self.g.children(n));
                    }
                    shared.sort();
                    for n in shared {
                        let temp = format_ident!("t{}", *temps);
                        *temps += 1;
                        let e = self.inline(n, names).0;
                        out.extend(quote!(let #temp = #e;));
                        names.insert(n, quote!(#temp));
                    }
                    let e = match names.get(id) {
                        Some(bound) => bound.clone(),
                        None => self.inline(*id, names).0,
                    };
                    out.extend(quote!(let #name = #e;));
                    names.insert(*id, quote!(#name));
                }
            }
        }
        out
    }

    /// A node as an expression, with the fewest parentheses that keep the
    /// graph's order: `(tokens, precedence)`, loosest first.
    fn inline(&self, id: ExprId, names: &HashMap<ExprId, TokenStream>) -> (TokenStream, u8) {
        const SUM: u8 = 0;
        const PRODUCT: u8 = 1;
        const UNARY: u8 = 2;
        const ATOM: u8 = 3;
        if let Some(name) = names.get(&id) {
            return (name.clone(), ATOM);
        }
        let wrap = |id: ExprId, min: u8| {
            let (t, p) = self.inline(id, names);
            if p < min { quote!((#t)) } else { t }
        };
        match self.g.node(id) {
            Node::Add(a, b) => {
                let (a, b) = (wrap(a, SUM), wrap(b, PRODUCT));
                (quote!(#a + #b), SUM)
            }
            Node::Sub(a, b) => {
                let (a, b) = (wrap(a, SUM), wrap(b, PRODUCT));
                (quote!(#a - #b), SUM)
            }
            Node::Mul(a, b) => {
                let (a, b) = (wrap(a, PRODUCT), wrap(b, UNARY));
                (quote!(#a * #b), PRODUCT)
            }
            Node::Neg(a) => {
                let a = wrap(a, ATOM);
                (quote!(-#a), UNARY)
            }
            Node::Sin(a) => {
                let a = wrap(a, ATOM);
                (quote!(#a.sin()), ATOM)
            }
            Node::Cos(a) => {
                let a = wrap(a, ATOM);
                (quote!(#a.cos()), ATOM)
            }
            _ => (self.leaf(id), ATOM),
        }
    }
}

/// The nodes the `let`s of `stmts` bind, blocks included.
fn lets(stmts: &[Stmt], out: &mut Vec<ExprId>) {
    for stmt in stmts {
        match stmt {
            Stmt::Let(_, id) => out.push(*id),
            Stmt::Block(_, body) => lets(body, out),
            Stmt::Raw(_) => {}
        }
    }
}

/// The refusal of a leg whose constants overflow `f64` once multiplied out.
fn overflow(model: &Model) -> TokenStream {
    super::overflow_error(model).to_compile_error()
}

/// The lints a written-out function allows: its literals are the chain's
/// constants as the user wrote them or as they multiply out, and its
/// `let`s name each step.
pub(crate) fn allow() -> TokenStream {
    quote! {
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::unreadable_literal,
            clippy::let_and_return,
            clippy::needless_borrow,
            unused_variables,
            unused_mut
        )]
    }
}
