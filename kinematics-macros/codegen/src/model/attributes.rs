//! The attributes a declaration may carry: its doc comments, passed
//! through, and `#[kinematics(crate = path)]`, the path generated code
//! names the facade (or the runtime) by.

use syn::{Attribute, Path};

use super::Errors;

/// The attributes of a declaration (`what`: "a leg declaration", "a
/// mechanism"): keeps doc comments, reads `#[kinematics(crate = path)]`,
/// refuses the rest.
pub(crate) fn attributes(
    attrs: Vec<Attribute>,
    what: &str,
    errors: &mut Errors,
) -> (Vec<Attribute>, Path) {
    let mut docs = Vec::new();
    let mut krate = default_crate();
    for attr in attrs {
        if attr.path().is_ident("doc") {
            docs.push(attr);
        } else if attr.path().is_ident("kinematics") {
            match crate_option(&attr) {
                Ok(path) => krate = path,
                Err(e) => errors.push(e),
            }
        } else {
            errors.at(
                attr.path(),
                format!(
                    "only doc comments and `#[kinematics(crate = path)]` are accepted on {what}"
                ),
            );
        }
    }
    (docs, krate)
}

/// The crate path a declaration's `#[kinematics(crate = path)]` names, or
/// the facade's; a malformed option is the checker's to report.
pub(crate) fn crate_path(attrs: &[Attribute]) -> Path {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("kinematics"))
        .filter_map(|a| crate_option(a).ok())
        .next_back()
        .unwrap_or_else(default_crate)
}

pub(super) fn default_crate() -> Path {
    syn::parse_quote!(::kinematics)
}

/// The path of one `#[kinematics(crate = path)]`.
fn crate_option(attr: &Attribute) -> syn::Result<Path> {
    let mut krate = None;
    attr.parse_nested_meta(|meta| {
        if meta.path.is_ident("crate") {
            krate = Some(meta.value()?.parse()?);
            Ok(())
        } else {
            Err(meta.error("unknown `kinematics` option: expected `crate = path`"))
        }
    })?;
    Ok(krate.unwrap_or_else(default_crate))
}
