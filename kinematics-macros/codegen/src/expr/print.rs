//! Math text for the generated docs: `(a + ρ)·cos θ + c·cos(θ + ψ)`.
//!
//! Joint and parameter names are shown as written, except that the names of
//! Greek letters are shown as the letters. Nodes the caller names (shared
//! temporaries, labelled angle sums) are printed by that name.

use super::graph::{ExprId, Graph, Node};

/// Display names of the leaves.
pub(crate) struct Symbols {
    pub(crate) joints: Vec<String>,
    pub(crate) params: Vec<String>,
}

impl Symbols {
    pub(crate) fn new<'a>(
        joints: impl IntoIterator<Item = &'a syn::Ident>,
        params: impl IntoIterator<Item = &'a syn::Ident>,
    ) -> Symbols {
        Symbols {
            joints: joints
                .into_iter()
                .map(|j| display_name(&j.to_string()))
                .collect(),
            params: params
                .into_iter()
                .map(|p| display_name(&p.to_string()))
                .collect(),
        }
    }

    /// `θ̇` for the rate of joint `θ`: a dot over the first letter.
    pub(crate) fn rate(&self, i: usize) -> String {
        let name = self.joints.get(i).map_or("q", String::as_str);
        let mut chars = name.chars();
        let first = chars.next().unwrap_or('q');
        format!("{first}\u{307}{}", chars.as_str())
    }
}

/// A name is shown as its Greek letter when it spells one.
pub(crate) fn display_name(name: &str) -> String {
    const GREEK: [(&str, &str); 24] = [
        ("alpha", "α"),
        ("beta", "β"),
        ("gamma", "γ"),
        ("delta", "δ"),
        ("epsilon", "ε"),
        ("zeta", "ζ"),
        ("eta", "η"),
        ("theta", "θ"),
        ("iota", "ι"),
        ("kappa", "κ"),
        ("lambda", "λ"),
        ("mu", "μ"),
        ("nu", "ν"),
        ("xi", "ξ"),
        ("omicron", "ο"),
        ("rho", "ρ"),
        ("sigma", "σ"),
        ("tau", "τ"),
        ("upsilon", "υ"),
        ("phi", "φ"),
        ("chi", "χ"),
        ("psi", "ψ"),
        ("omega", "ω"),
        ("varphi", "φ"),
    ];
    // `theta1` → `θ1`, `theta_2` → `θ_2`.
    for (word, letter) in GREEK {
        if let Some(rest) = name.strip_prefix(word)
            && (rest.is_empty() || rest.starts_with(|c: char| c.is_ascii_digit() || c == '_'))
        {
            return format!("{letter}{rest}");
        }
    }
    name.to_string()
}

/// Binding strength, loosest first: of the math in the docs and of the
/// Rust that is emitted alike.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

/// `id` as math text. `named` gives the text of nodes printed by name.
pub(crate) fn math(
    g: &Graph,
    id: ExprId,
    sym: &Symbols,
    named: &dyn Fn(ExprId) -> Option<String>,
) -> String {
    render(g, id, sym, named).0
}

fn render(
    g: &Graph,
    id: ExprId,
    sym: &Symbols,
    named: &dyn Fn(ExprId) -> Option<String>,
) -> (String, Prec) {
    if let Some(name) = named(id) {
        return (name, Prec::Atom);
    }
    let sub = |e: ExprId| render(g, e, sym, named);
    let wrap = |(text, prec): (String, Prec), min: Prec| {
        if prec < min {
            format!("({text})")
        } else {
            text
        }
    };
    match g.node(id) {
        Node::Const(bits) => {
            let v = f64::from_bits(bits);
            if v < 0.0 {
                (format!("−{}", -v), Prec::Unary)
            } else {
                (format!("{v}"), Prec::Atom)
            }
        }
        Node::Param(i) => (
            sym.params.get(i as usize).cloned().unwrap_or_default(),
            Prec::Atom,
        ),
        Node::Joint(i) => (
            sym.joints.get(i as usize).cloned().unwrap_or_default(),
            Prec::Atom,
        ),
        Node::Rate(i) => (sym.rate(i as usize), Prec::Atom),
        Node::Input(i) => (format!("x{i}"), Prec::Atom),
        Node::Sin(u) | Node::Cos(u) => {
            let f = if matches!(g.node(id), Node::Sin(_)) {
                "sin"
            } else {
                "cos"
            };
            let (arg, prec) = sub(u);
            if prec == Prec::Atom && !arg.contains('(') {
                (format!("{f} {arg}"), Prec::Atom)
            } else {
                (format!("{f}({arg})"), Prec::Atom)
            }
        }
        Node::Add(a, b) => (
            format!("{} + {}", sub(a).0, wrap(sub(b), Prec::Product)),
            Prec::Sum,
        ),
        Node::Sub(a, b) => (
            format!("{} − {}", sub(a).0, wrap(sub(b), Prec::Product)),
            Prec::Sum,
        ),
        Node::Mul(a, b) => {
            // Coefficients before trigonometric factors: `c·cos θ`.
            let (l, r) = (sub(a), sub(b));
            let trig = |t: &str| t.starts_with("sin") || t.starts_with("cos");
            let (l, r) = if trig(&l.0) && !trig(&r.0) {
                (r, l)
            } else {
                (l, r)
            };
            (
                format!("{}·{}", wrap(l, Prec::Product), wrap(r, Prec::Atom)),
                Prec::Product,
            )
        }
        Node::Neg(a) => (format!("−{}", wrap(sub(a), Prec::Product)), Prec::Unary),
    }
}
