//! The reference legs of the snapshot tests and the expansion benchmark:
//! the very declarations the examples and the integration tests compile,
//! read from their files as tokens.

use proc_macro2::TokenStream;

/// The tokens of the `leg!` invocation declaring `name` in `source`.
fn declaration(source: &str, name: &str) -> TokenStream {
    let file = syn::parse_file(source).unwrap_or_else(|e| panic!("fixture file: {e}"));
    file.items
        .into_iter()
        .find_map(|item| match item {
            syn::Item::Macro(m)
                if m.mac.path.segments.last().is_some_and(|s| s.ident == "leg")
                    && m.mac.tokens.to_string().contains(&format!("leg {name} {{")) =>
            {
                Some(m.mac.tokens)
            }
            _ => None,
        })
        .unwrap_or_else(|| panic!("no `leg {name}` in the fixture file"))
}

const EXAMPLE_LEGS: &str = include_str!("../../../../tests/fixtures/src/three_rpr.rs");
const FIXTURE_LEGS: &str = include_str!("../../../../tests/fixtures/src/reference_legs.rs");

pub(crate) fn paper_rpr() -> TokenStream {
    declaration(EXAMPLE_LEGS, "PaperRpr")
}

pub(crate) fn ups() -> TokenStream {
    declaration(FIXTURE_LEGS, "Ups")
}

pub(crate) fn ur5() -> TokenStream {
    declaration(FIXTURE_LEGS, "Ur5")
}
