//! The `leg!` and `mechanism!` procedural macros: a declarative description
//! of serial legs in, specialised closed-form kinematics out.
//!
//! This crate is only the door: the generator is the `kinematics-codegen`
//! library, which works on `proc_macro2` tokens and can be tested and
//! benchmarked on its own. See the `kinematics` facade crate for the
//! language and examples.

#![forbid(unsafe_code)]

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
    kinematics_codegen::leg(input.into()).into()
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
    kinematics_codegen::mechanism(input.into()).into()
}
