//! The parsed form of a leg declaration. Every node keeps the tokens it was
//! read from, so that later layers can point errors at them.

use proc_macro2::{Span, TokenStream};
use syn::{Attribute, Ident, Visibility};

/// Where a leg (or a mechanism) lives: the keyword `planar` or `spatial`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Space {
    /// SE(2), pose `(x, y, φ)`.
    Planar,
    /// SE(3), pose `(p, R)`.
    Spatial,
}

impl Space {
    /// The keyword, or `None` for any other word.
    pub(crate) fn from_keyword(word: &Ident) -> Option<Self> {
        match word.to_string().as_str() {
            "planar" => Some(Space::Planar),
            "spatial" => Some(Space::Spatial),
            _ => None,
        }
    }

    /// The keyword.
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            Space::Planar => "planar",
            Space::Spatial => "spatial",
        }
    }

    /// Rows of the task space: 3 planar, 6 spatial.
    pub(crate) fn task_rows(self) -> usize {
        match self {
            Space::Planar => 3,
            Space::Spatial => 6,
        }
    }
}

/// A joint's kind: the keyword `revolute` or `prismatic`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum JointKind {
    Revolute,
    Prismatic,
}

impl JointKind {
    /// The keyword.
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        }
    }

    /// The word between a joint's name and its axis.
    pub(crate) fn preposition(self) -> &'static str {
        match self {
            JointKind::Revolute => "about",
            JointKind::Prismatic => "along",
        }
    }
}

/// A joint's modifier after its axis, as written.
pub(crate) enum Modifier {
    /// `active`.
    Active(Ident),
    /// `passive`.
    Passive(Ident),
    /// `branch(positive)` or `branch(negative)`: the working mode.
    Branch {
        /// `branch`.
        word: Ident,
        /// The word in the parentheses.
        sign: Option<Ident>,
        /// The parentheses and what they hold.
        tokens: TokenStream,
    },
    /// `limits(lower, upper)`: the joint's travel.
    Limits {
        /// `limits`.
        word: Ident,
        /// The bounds as written.
        args: Vec<ConstExpr>,
        /// The parentheses and what they hold.
        tokens: TokenStream,
    },
    /// Any other word, refused by the checker.
    Unknown(Ident),
}

impl Modifier {
    /// The modifier a bare `word` stands for.
    pub(crate) fn from_word(word: Ident) -> Self {
        match word.to_string().as_str() {
            "active" => Modifier::Active(word),
            "passive" => Modifier::Passive(word),
            _ => Modifier::Unknown(word),
        }
    }
}

/// One `leg!` invocation.
pub(crate) struct LegDecl {
    pub(crate) attrs: Vec<Attribute>,
    pub(crate) vis: Visibility,
    pub(crate) space: Space,
    pub(crate) name: Ident,
    pub(crate) stmts: Vec<Stmt>,
    /// Statements that could not be read; parsing went on after each.
    pub(crate) syntax_errors: Vec<syn::Error>,
    /// The description file the statements were read from
    /// (`from urdf(…)`), absolute, for the build to track.
    pub(crate) source_file: Option<std::path::PathBuf>,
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
    /// `frame(xyz = (a, b, c), rpy = (r, p, y));` or `quat = (w, x, y, z)`:
    /// a rigid transform as URDF writes an origin, translation then
    /// rotation.
    Frame {
        keyword: Ident,
        /// Each `name = (…)` part: its name, values and tokens.
        parts: Vec<FramePart>,
    },
}

/// One `name = (…)` part of a `frame(…)` statement.
pub(crate) struct FramePart {
    pub(crate) name: Ident,
    pub(crate) values: Vec<ConstExpr>,
    /// The parentheses and what they hold.
    pub(crate) tokens: TokenStream,
}

/// A joint statement.
pub(crate) struct JointDecl {
    pub(crate) kind: JointKind,
    pub(crate) name: Ident,
    pub(crate) axis: AxisSpec,
    /// The modifiers after the axis, in order: `active` or `passive`,
    /// `branch(…)`, `limits(…)`.
    pub(crate) modifiers: Vec<Modifier>,
}

impl JointDecl {
    /// Whether the joint is declared active (passive unless marked).
    pub(crate) fn active(&self) -> bool {
        self.modifiers
            .iter()
            .any(|m| matches!(m, Modifier::Active(_)))
    }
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
