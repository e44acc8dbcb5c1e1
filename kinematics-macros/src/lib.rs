//! The `leg!` procedural macro: a declarative description of a serial leg
//! in, specialised closed-form kinematics out.
//!
//! This file is only the door. Behind it, one module per layer: `lang`
//! reads the leg language, `model` checks it, `kin` builds the kinematics on
//! the expression graph of `expr`, and `emit` writes Rust. The pipeline
//! itself is `expand`.
//!
//! See the `kinematics` facade crate for the language and examples.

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
mod mechanism;
mod model;
#[cfg(test)]
mod tests;

use proc_macro::TokenStream;

/// Declares a serial leg and generates its closed-form kinematics.
///
/// ```ignore
/// kinematics::leg! {
///     /// The R-P-R leg of a 3-RPR robot.
///     pub planar leg Rpr {
///         param a, b, c;
///         revolute theta about z;
///         translate(a, 0.0);
///         prismatic rho along x, active;
///         translate(b, 0.0);
///         revolute psi about z;
///         translate(c, 0.0);
///     }
/// }
/// ```
///
/// The full language is documented on the `kinematics` crate.
#[proc_macro]
pub fn leg(input: TokenStream) -> TokenStream {
    expand::leg(input.into()).into()
}

/// Assembles legs declared with `leg!` into a parallel manipulator.
///
/// ```ignore
/// kinematics::mechanism! {
///     /// A 3-RPR planar parallel robot.
///     pub planar mechanism ThreeRpr {
///         legs: Rpr, Rpr, Rpr;
///         task: x, y, phi;
///     }
/// }
/// ```
///
/// See the `kinematics` crate for what it generates.
#[proc_macro]
pub fn mechanism(input: TokenStream) -> TokenStream {
    mechanism::expand(input.into()).into()
}
