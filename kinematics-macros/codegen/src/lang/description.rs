//! What the readers of robot description files share (legs from URDF,
//! mechanisms from MJCF): finding and reading the file, naming an element
//! in an error (`file:line: <tag name="…">`), reading numbers from
//! attributes, and writing the leg language's tokens, every one at the
//! span of the path literal where errors point.

use std::path::PathBuf;

use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use syn::parse::ParseStream;
use syn::{LitStr, Token, parenthesized};

/// `from FORMAT("path", key = "value", …)` after a declaration's name,
/// each key one of `keys` and given at most once: the path, and each key's
/// value in `keys`' order. `what` is what is read (`a leg`), `hint` what
/// else may follow the name.
pub(crate) fn parse_source<const N: usize>(
    input: ParseStream,
    format: &str,
    keys: [&str; N],
    what: &str,
    hint: &str,
) -> syn::Result<(LitStr, [Option<LitStr>; N])> {
    let from: Ident = input.parse()?;
    if from != "from" {
        return Err(syn::Error::new_spanned(&from, hint));
    }
    let written: Ident = input.parse()?;
    if written != format {
        return Err(syn::Error::new_spanned(
            &written,
            format!("unknown description format `{written}`: {what} is read `from {format}(…)`"),
        ));
    }
    let content;
    parenthesized!(content in input);
    let path: LitStr = content.parse()?;
    let mut values = [const { None }; N];
    while !content.is_empty() {
        content.parse::<Token![,]>()?;
        if content.is_empty() {
            break;
        }
        let key: Ident = content.parse()?;
        content.parse::<Token![=]>()?;
        let value: LitStr = content.parse()?;
        let Some(slot) = keys.iter().position(|k| key == k) else {
            let expected: Vec<String> = keys.iter().map(|k| format!("`{k} = \"…\"`")).collect();
            return Err(syn::Error::new_spanned(
                &key,
                format!(
                    "unknown argument `{key}`: expected {}",
                    expected.join(" or ")
                ),
            ));
        };
        if values[slot].replace(value).is_some() {
            return Err(syn::Error::new_spanned(
                &key,
                format!("`{key}` is given twice"),
            ));
        }
    }
    Ok((path, values))
}

/// The text of the file `path` names (relative to the crate's manifest
/// directory).
pub(crate) fn read_text(path: &LitStr) -> syn::Result<String> {
    let file = file_of(path);
    std::fs::read_to_string(&file).map_err(|e| {
        syn::Error::new(
            path.span(),
            format!(
                "cannot read `{}` (relative to the crate's manifest directory): {e}",
                file.display()
            ),
        )
    })
}

/// `text` as an XML document, or an error naming the file.
pub(crate) fn parse_xml<'a>(text: &'a str, path: &LitStr) -> syn::Result<roxmltree::Document<'a>> {
    roxmltree::Document::parse(text).map_err(|e| {
        syn::Error::new(
            path.span(),
            format!("`{}` is not well-formed XML: {e}", path.value()),
        )
    })
}

/// `name` as the name of a joint of a leg: a Rust identifier, not a
/// keyword and not raw (`r#…`), at `at`; `None` if it is not one.
pub(crate) fn identifier(name: &str, at: Span) -> Option<Ident> {
    syn::parse_str::<Ident>(name)
        .ok()
        .filter(|ident| *ident == name && !name.starts_with("r#"))
        .map(|_| Ident::new(name, at))
}

/// The file `path` names, relative to the crate's manifest directory, and
/// absolute where it exists.
pub(crate) fn file_of(path: &LitStr) -> PathBuf {
    let dir = std::env::var_os("CARGO_MANIFEST_DIR").map_or_else(PathBuf::new, PathBuf::from);
    let file = dir.join(path.value());
    std::fs::canonicalize(&file).unwrap_or(file)
}

/// `a`, `b` and `c`.
pub(crate) fn list(names: &[String]) -> String {
    if names.is_empty() {
        return "none".to_owned();
    }
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `file:line: <tag name="…">`, for an error about `node`.
pub(crate) fn place(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    file: &str,
) -> String {
    let pos = doc.text_pos_at(node.range().start);
    let name = node
        .attribute("name")
        .map(|n| format!(" name=\"{n}\""))
        .unwrap_or_default();
    format!("{file}:{}: <{}{name}>", pos.row, node.tag_name().name())
}

/// The `N` numbers of an attribute such as `xyz="0 0 0.1"`, if present.
pub(crate) fn numbers_of<const N: usize>(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attribute: &str,
    file: &str,
    at: Span,
) -> syn::Result<Option<[f64; N]>> {
    let Some(text) = node.attribute(attribute) else {
        return Ok(None);
    };
    let values: Vec<f64> = text
        .split_whitespace()
        .map_while(|w| w.parse().ok())
        .filter(|v: &f64| v.is_finite())
        .collect();
    let wanted = if N == 1 {
        "a finite number".to_owned()
    } else {
        format!("{N} finite numbers")
    };
    <[f64; N]>::try_from(values.as_slice())
        .map(Some)
        .map_err(|_| {
            syn::Error::new(
                at,
                format!(
                    "{}: {attribute}=\"{text}\" is not {wanted}",
                    place(doc, node, file)
                ),
            )
        })
}

/// One number attribute of `node`, if present.
pub(crate) fn number(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attribute: &str,
    file: &str,
    at: Span,
) -> syn::Result<Option<f64>> {
    Ok(numbers_of::<1>(doc, node, attribute, file, at)?.map(|[v]| v))
}

/// A word at `at`.
pub(crate) fn word(text: &str, at: Span) -> TokenTree {
    TokenTree::Ident(Ident::new(text, at))
}

/// A punctuation character at `at`.
pub(crate) fn punct(c: char, at: Span) -> TokenTree {
    let mut p = Punct::new(c, Spacing::Alone);
    p.set_span(at);
    TokenTree::Punct(p)
}

/// `stream` in delimiters, at `at`.
pub(crate) fn group(delimiter: Delimiter, stream: TokenStream, at: Span) -> TokenTree {
    let mut g = Group::new(delimiter, stream);
    g.set_span(at);
    TokenTree::Group(g)
}

/// A number as tokens: a literal, negated when negative.
pub(crate) fn number_tokens(v: f64, at: Span) -> Vec<TokenTree> {
    let mut lit = Literal::f64_unsuffixed(v.abs());
    lit.set_span(at);
    let lit = TokenTree::Literal(lit);
    if v.is_sign_negative() && v != 0.0 {
        vec![punct('-', at), lit]
    } else {
        vec![lit]
    }
}

/// `(a, b, …)`.
pub(crate) fn numbers(values: &[f64], at: Span) -> TokenTree {
    let mut stream = TokenStream::new();
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            stream.extend([punct(',', at)]);
        }
        stream.extend(number_tokens(*v, at));
    }
    group(Delimiter::Parenthesis, stream, at)
}
