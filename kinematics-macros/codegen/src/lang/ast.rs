//! The parsed form of a leg declaration. Every node keeps the tokens it was
//! read from, so that later layers can point errors at them.

use proc_macro2::{Span, TokenStream};
use syn::{Attribute, Ident, Visibility};

/// One `leg!` invocation.
pub(crate) struct LegDecl {
    pub(crate) attrs: Vec<Attribute>,
    pub(crate) vis: Visibility,
    /// `planar` or `spatial`, as written.
    pub(crate) space: Ident,
    pub(crate) name: Ident,
    pub(crate) stmts: Vec<Stmt>,
    /// Statements that could not be read; parsing went on after each.
    pub(crate) syntax_errors: Vec<syn::Error>,
}

/// One `;`-terminated statement in the leg body.
pub(crate) enum Stmt {
    /// `param a, b;`
    Param(Vec<Ident>),
    /// `revolute q about z, active;`
    Joint(JointDecl),
    /// `translate(a, 0.0);`
    Translate {
        keyword: Ident,
        args: Vec<ConstExpr>,
        parens: Span,
    },
    /// `rotate(x, pi / 2);`
    Rotate { axis: AxisSpec, angle: ConstExpr },
}

/// A joint statement.
pub(crate) struct JointDecl {
    /// `revolute` or `prismatic`.
    pub(crate) kind: Ident,
    pub(crate) name: Ident,
    pub(crate) axis: AxisSpec,
    /// `active` or `passive`, when written.
    pub(crate) actuation: Option<Ident>,
}

/// An axis as written: a named unit axis (possibly negated) or a vector.
pub(crate) enum AxisSpec {
    Named {
        negated: bool,
        name: Ident,
        tokens: TokenStream,
    },
    Vector {
        components: Vec<ConstExpr>,
        tokens: TokenStream,
    },
}

impl AxisSpec {
    pub(crate) fn tokens(&self) -> &TokenStream {
        match self {
            AxisSpec::Named { tokens, .. } | AxisSpec::Vector { tokens, .. } => tokens,
        }
    }
}

/// A constant expression as written.
pub(crate) struct ConstExpr {
    pub(crate) kind: ExprKind,
    /// The tokens of the whole expression, for error spans.
    pub(crate) tokens: TokenStream,
}

pub(crate) enum ExprKind {
    /// A number, already read as `f64` (possibly infinite if it overflowed).
    Number(f64),
    /// A parameter name or a named constant such as `pi`.
    Name(Ident),
    /// A function of one argument such as `sqrt(3.0)`.
    Call(Ident, Box<ConstExpr>),
    Neg(Box<ConstExpr>),
    Binary(BinOp, Box<ConstExpr>, Box<ConstExpr>),
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}
