//! Constant expressions after checking: literal parts are folded to numbers,
//! names resolved to parameter indices.

use crate::lang::ast::{BinOp, ConstExpr, ExprKind};

use super::Errors;

/// A checked constant: a folded number, or an expression of parameters.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Const {
    Number(f64),
    Param(usize),
    Neg(Box<Const>),
    Add(Box<Const>, Box<Const>),
    Sub(Box<Const>, Box<Const>),
    Mul(Box<Const>, Box<Const>),
    Sin(Box<Const>),
    Cos(Box<Const>),
}

impl Const {
    pub(crate) const ZERO: Const = Const::Number(0.0);

    /// The folded value, when the constant involves no parameter.
    pub(crate) fn number(&self) -> Option<f64> {
        match self {
            Const::Number(v) => Some(*v),
            _ => None,
        }
    }
}

/// Resolves names against `params` and folds literal parts. Returns `None`
/// (with the reasons recorded in `errors`) when the expression is invalid.
pub(crate) fn lower(expr: &ConstExpr, params: &[syn::Ident], errors: &mut Errors) -> Option<Const> {
    let c = match &expr.kind {
        ExprKind::Number(v) => {
            if !v.is_finite() {
                errors.at(&expr.tokens, "this number does not fit in an `f64`");
                return None;
            }
            Const::Number(*v)
        }
        ExprKind::Name(name) => {
            if name == "pi" {
                Const::Number(core::f64::consts::PI)
            } else if let Some(i) = params.iter().position(|p| p == name) {
                Const::Param(i)
            } else {
                errors.at(
                    name,
                    format!("undeclared parameter `{name}`: declare it with `param {name};` at the top of the leg"),
                );
                return None;
            }
        }
        ExprKind::Call(func, arg) => {
            let arg = lower(arg, params, errors)?;
            let name = func.to_string();
            match (name.as_str(), arg.number()) {
                ("sin", Some(v)) => Const::Number(v.sin()),
                ("cos", Some(v)) => Const::Number(v.cos()),
                ("tan", Some(v)) => Const::Number(v.tan()),
                ("sqrt", Some(v)) if v >= 0.0 => Const::Number(v.sqrt()),
                ("sqrt", Some(v)) => {
                    errors.at(&expr.tokens, format!("`sqrt` of a negative number ({v})"));
                    return None;
                }
                ("sin", None) => Const::Sin(Box::new(arg)),
                ("cos", None) => Const::Cos(Box::new(arg)),
                ("tan" | "sqrt", None) => {
                    errors.at(
                        &expr.tokens,
                        format!("`{name}` of a run-time parameter is not supported: only `sin` and `cos` take parameters"),
                    );
                    return None;
                }
                _ => {
                    errors.at(
                        func,
                        format!(
                            "unknown function `{name}`: expected `sin`, `cos`, `tan` or `sqrt`"
                        ),
                    );
                    return None;
                }
            }
        }
        ExprKind::Neg(a) => match lower(a, params, errors)? {
            Const::Number(v) => Const::Number(-v),
            other => Const::Neg(Box::new(other)),
        },
        ExprKind::Binary(op, a, b) => {
            let la = lower(a, params, errors);
            let lb = lower(b, params, errors);
            let (la, lb) = (la?, lb?);
            match (op, la.number(), lb.number()) {
                (BinOp::Add, Some(x), Some(y)) => Const::Number(x + y),
                (BinOp::Sub, Some(x), Some(y)) => Const::Number(x - y),
                (BinOp::Mul, Some(x), Some(y)) => Const::Number(x * y),
                (BinOp::Div, _, Some(0.0)) => {
                    errors.at(&b.tokens, "division by zero");
                    return None;
                }
                (BinOp::Div, Some(x), Some(y)) => Const::Number(x / y),
                (BinOp::Div, None, Some(y)) => {
                    Const::Mul(Box::new(la), Box::new(Const::Number(1.0 / y)))
                }
                (BinOp::Div, _, None) => {
                    errors.at(
                        &b.tokens,
                        "division by a run-time parameter is not supported: divide by a number",
                    );
                    return None;
                }
                (BinOp::Add, ..) => Const::Add(Box::new(la), Box::new(lb)),
                (BinOp::Sub, ..) => Const::Sub(Box::new(la), Box::new(lb)),
                (BinOp::Mul, ..) => Const::Mul(Box::new(la), Box::new(lb)),
            }
        }
    };
    if let Const::Number(v) = c
        && !v.is_finite()
    {
        errors.at(&expr.tokens, "this constant overflows an `f64`");
        return None;
    }
    Some(c)
}
