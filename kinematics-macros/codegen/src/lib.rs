//! The code generator behind `leg!` and `mechanism!`, as a library on
//! `proc_macro2` tokens, so that it can be tested, fuzzed and benchmarked
//! outside a compiler. The `kinematics-macros` crate is only its door.
//!
//! One module per layer: `lang` reads the leg language (and the robot
//! description files, URDF and MJCF, which it writes out in that language),
//! `model` checks it, `kin` builds the kinematics on the expression graph of
//! `expr`, and `emit` writes Rust; `expand` is the pipeline of each macro.
//! `mechanism!` goes through the same layers: its grammar in `lang`, its
//! rows in `model`, its items in `emit`.

#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod emit;
mod expand;
mod expr;
mod kin;
mod lang;
mod model;
#[cfg(test)]
mod tests;

use proc_macro2::TokenStream;

/// Expands the body of a `leg!` invocation. Errors come back as
/// `compile_error!` tokens pointing at the offending input tokens.
pub fn leg(input: TokenStream) -> TokenStream {
    expand::leg(input)
}

/// Expands the body of a `mechanism!` invocation.
pub fn mechanism(input: TokenStream) -> TokenStream {
    expand::mechanism(input)
}

/// The formatted code a leg declaration expands to (without its `SOURCE`
/// constant), or every error message, one per line.
pub fn leg_source(input: TokenStream) -> Result<String, String> {
    expand::source(input)
}

/// Operation counts of one generated function.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ops {
    /// `sin_cos` calls (one per distinct angle).
    pub sin_cos: usize,
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
    /// Negations.
    pub neg: usize,
}

impl Ops {
    /// All arithmetic operations, `sin_cos` aside.
    pub fn arithmetic(&self) -> usize {
        self.mul + self.add + self.neg
    }
}

/// For each generated function (`pose`, `jacobian`, `jacobian_partials`,
/// `jacobian_dot`, `kinematics`): its operation counts as generated (shared
/// subexpressions once) and as a naive expansion of the same expressions
/// would count them (every use of a subexpression recomputed).
pub fn leg_op_counts(input: TokenStream) -> Result<Vec<(&'static str, Ops, Ops)>, String> {
    expand::op_counts(input)
}
