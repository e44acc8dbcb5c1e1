//! The `mechanism!` language: what a user writes inside `mechanism! { … }`.
//!
//! ```text
//! mechanism := attr* vis ("planar" | "spatial") "mechanism" IDENT source? "{" body "}"
//! source    := "from" "mjcf" "(" STRING ("," IDENT "=" STRING)* ")"
//! body      := legs closure? task            (without a source)
//!            | task                          (with one: the file gives the legs)
//! legs      := "legs" ":" leg ("," leg)* ";"
//! leg       := PATH ("(" IDENT ":" IDENT ("," IDENT ":" IDENT)* ")")?
//! closure   := "closure" ":" IDENT ("," IDENT)* ";"
//! task      := "task" ":" IDENT ("," IDENT)* ";"
//! ```
//!
//! Like the leg language, this layer reads tokens only; the rows, the
//! working modes and the attributes are checked by the model layer.

use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, Path, Result, Token, Visibility, braced};

use super::ast::Space;
use super::description;
use super::mjcf::MjcfSource;

/// A mechanism declaration as written.
pub(crate) struct MechanismDecl {
    /// Its attributes, unchecked: doc comments and
    /// `#[kinematics(crate = path)]` are the only ones the model accepts.
    pub(crate) attrs: Vec<Attribute>,
    pub(crate) vis: Visibility,
    pub(crate) space: Space,
    pub(crate) name: Ident,
    /// The `legs` keyword, where leg-level compile-time checks point.
    pub(crate) legs_kw: Ident,
    pub(crate) legs: Vec<Path>,
    /// Each leg's working modes set here, `Arm(elbow: negative)`: the joint
    /// and the sign, for legs of one type bent different ways.
    pub(crate) modes: Vec<Vec<(Ident, Ident)>>,
    /// `closure: …;`, when written: its keyword and the rows the legs meet
    /// on (else they meet on the task rows).
    pub(crate) closure: Option<(Ident, Vec<Ident>)>,
    /// The `task` keyword, where the degree-of-freedom check points.
    pub(crate) task_kw: Ident,
    pub(crate) task: Vec<Ident>,
    /// `from mjcf(…)`: the file the legs and the closure are read from
    /// (the declaration then holds only its task).
    pub(crate) source: Option<MjcfSource>,
}

/// The head of a declaration, up to the mechanism's name: what an error
/// stub needs.
pub(crate) struct Header {
    pub(crate) vis: Visibility,
    pub(crate) name: Ident,
}

impl Parse for Header {
    fn parse(input: ParseStream) -> Result<Self> {
        input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let _space: Ident = input.parse()?;
        expect_word(input, "mechanism", "expected `mechanism` after the space")?;
        let name: Ident = input.parse()?;
        // The rest is the body's, whatever it holds.
        input.parse::<proc_macro2::TokenStream>()?;
        Ok(Header { vis, name })
    }
}

/// A `;`-terminated list of row names, `;` included.
fn rows(input: ParseStream) -> Result<Vec<Ident>> {
    let mut rows = Vec::new();
    while !input.peek(Token![;]) {
        rows.push(input.parse::<Ident>()?);
        if !input.peek(Token![;]) {
            input.parse::<Token![,]>()?;
        }
    }
    input.parse::<Token![;]>()?;
    Ok(rows)
}

fn expect_word(input: ParseStream, word: &str, hint: &str) -> Result<Ident> {
    let ident: Ident = input.parse().map_err(|e| syn::Error::new(e.span(), hint))?;
    if ident != word {
        return Err(syn::Error::new_spanned(&ident, hint));
    }
    Ok(ident)
}

impl Parse for MechanismDecl {
    fn parse(input: ParseStream) -> Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let space_kw: Ident = input.parse()?;
        let Some(space) = Space::from_keyword(&space_kw) else {
            return Err(syn::Error::new_spanned(
                &space_kw,
                format!("unknown mechanism space `{space_kw}`: expected `planar` or `spatial`"),
            ));
        };
        expect_word(input, "mechanism", "expected `mechanism` after the space")?;
        let name: Ident = input.parse()?;
        let source = if input.peek(syn::token::Brace) {
            None
        } else {
            Some(parse_source(input)?)
        };
        let content;
        braced!(content in input);
        // A mechanism read from a file takes its legs and closure from it.
        let (legs_kw, legs, modes, closure, task_hint) = match &source {
            Some(source) => (
                Ident::new("legs", source.path.span()),
                Vec::new(),
                Vec::new(),
                None,
                "expected `task: x, y, z;` (the rows the controller commands): a mechanism read from a file takes its legs and closure from it",
            ),
            None => {
                let (legs_kw, legs, modes) = parse_legs(&content)?;
                let closure =
                    if content.peek(Ident) && content.fork().parse::<Ident>()? == "closure" {
                        let keyword: Ident = content.parse()?;
                        content.parse::<Token![:]>()?;
                        Some((keyword, rows(&content)?))
                    } else {
                        None
                    };
                (
                    legs_kw,
                    legs,
                    modes,
                    closure,
                    "expected `task: x, y, phi;` (the rows the controller commands), after `legs: …;` and an optional `closure: …;`",
                )
            }
        };
        let task_kw = expect_word(&content, "task", task_hint)?;
        content.parse::<Token![:]>()?;
        let task = rows(&content)?;
        if !content.is_empty() {
            return Err(content.error("expected the end of the mechanism after `task: …;`"));
        }
        Ok(MechanismDecl {
            attrs,
            vis,
            space,
            name,
            legs_kw,
            legs,
            modes,
            closure,
            task_kw,
            task,
            source,
        })
    }
}

/// The legs' working modes as written: `(joint, sign)` pairs.
type Modes = Vec<(Ident, Ident)>;

/// `legs: A, B(joint: sign, …), …;`: the keyword, the legs and their
/// working modes.
fn parse_legs(content: ParseStream) -> Result<(Ident, Vec<Path>, Vec<Modes>)> {
    let legs_kw = expect_word(content, "legs", "expected `legs: LegA, LegB, …;`")?;
    content.parse::<Token![:]>()?;
    let mut legs = Vec::new();
    let mut modes = Vec::new();
    while !content.peek(Token![;]) {
        legs.push(content.parse::<Path>()?);
        let mut leg_modes = Vec::new();
        if content.peek(syn::token::Paren) {
            let inner;
            syn::parenthesized!(inner in content);
            while !inner.is_empty() {
                let joint: Ident = inner.parse()?;
                inner.parse::<Token![:]>()?;
                let sign: Ident = inner.parse()?;
                leg_modes.push((joint, sign));
                if !inner.is_empty() {
                    inner.parse::<Token![,]>()?;
                }
            }
        }
        modes.push(leg_modes);
        if !content.peek(Token![;]) {
            content.parse::<Token![,]>()?;
        }
    }
    content.parse::<Token![;]>()?;
    Ok((legs_kw, legs, modes))
}

/// `from mjcf("path", base = "body", platform = "body")`, both optional.
fn parse_source(input: ParseStream) -> Result<MjcfSource> {
    let (path, [base, platform]) = description::parse_source(
        input,
        "mjcf",
        ["base", "platform"],
        "a mechanism",
        "expected `{ … }` or `from mjcf(\"file\") { task: …; }` after the mechanism's name",
    )?;
    Ok(MjcfSource {
        path,
        base,
        platform,
    })
}
