//! The `mechanism!` macro: legs on one platform, laid out at compile time.
//!
//! Parses `vis (planar | spatial) mechanism Name { legs: A, B, C; task: x, y, phi; }`
//! and emits the struct, its parameter tuple, its sizes as constants and the
//! `Mechanism` impl whose few required methods evaluate each leg. The
//! algorithms live in the runtime; the sizes are constant expressions of
//! the legs' own constants, checked by the compiler.

mod emit;
mod parse;

use proc_macro2::TokenStream;

/// Expands one `mechanism!` invocation.
pub(crate) fn expand(input: TokenStream) -> TokenStream {
    match syn::parse2::<parse::MechanismDecl>(input)
        .and_then(|decl| parse::check(&decl).map(|task| (decl, task)))
    {
        Ok((decl, task)) => emit::emit(&decl, &task),
        Err(e) => e.into_compile_error(),
    }
}
