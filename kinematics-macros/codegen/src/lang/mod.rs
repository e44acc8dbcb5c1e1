//! The leg language: what a user writes inside `leg! { … }`.
//!
//! This layer only reads tokens into [`ast`] nodes that keep the user's
//! tokens for error spans. It knows the grammar, not the meaning: axes,
//! names and constants are checked by the model layer.
//!
//! ```text
//! leg      := attr* vis ("planar" | "spatial") "leg" IDENT "{" stmt* "}"
//! stmt     := "param" IDENT ("," IDENT)* ";"
//!           | ("revolute" | "prismatic") IDENT ("about" | "along") axis ("," ("active" | "passive"))? ";"
//!           | "translate" "(" expr ("," expr)* ")" ";"
//!           | "rotate" "(" axis "," expr ")" ";"
//! axis     := "-"? IDENT | "(" expr "," expr "," expr ")"
//! expr     := term (("+" | "-") term)*
//! term     := unary (("*" | "/") unary)*
//! unary    := "-" unary | atom
//! atom     := NUMBER | IDENT | IDENT "(" expr ")" | "(" expr ")"
//! ```

pub(crate) mod ast;
pub(crate) mod description;
mod expr;
pub(crate) mod mechanism;
pub(crate) mod mjcf;
mod parse;
mod rigid;
pub(crate) mod urdf;
