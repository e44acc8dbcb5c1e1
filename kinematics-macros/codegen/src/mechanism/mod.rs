//! The `mechanism!` macro: legs on one platform, laid out at compile time.
//!
//! Parses `vis (planar | spatial) mechanism Name { legs: A, B, C; [closure: …;] task: x, y, phi; }`
//! and emits the struct, its parameter tuple, its sizes as constants, the
//! types sized for it, its `Mechanism` description and the hidden `Layout`
//! whose few functions evaluate each leg. The algorithms live in the
//! runtime; the sizes are constant expressions of the legs' own constants,
//! checked by the compiler.

mod emit;
mod parse;

use proc_macro2::TokenStream;
use quote::quote;

/// Expands one `mechanism!` invocation. Errors come back as
/// `compile_error!`s at the user's tokens, next to a bare mechanism type
/// when its name could be read, so that code using it does not add a
/// cascade of "cannot find type" errors.
pub(crate) fn expand(input: TokenStream) -> TokenStream {
    let result = syn::parse2::<parse::MechanismDecl>(input.clone())
        .and_then(|decl| parse::check(&decl).map(|rows| (decl, rows)));
    match result {
        Ok((decl, rows)) => emit::emit(&decl, &rows),
        Err(e) => {
            let errors = e.into_compile_error();
            let stub = syn::parse2::<parse::Header>(input)
                .map(|h| {
                    let (vis, name) = (h.vis, h.name);
                    quote!(#[allow(dead_code)] #vis struct #name;)
                })
                .unwrap_or_default();
            quote!(#errors #stub)
        }
    }
}
