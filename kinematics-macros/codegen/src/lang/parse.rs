//! `syn::Parse` for the leg declaration and its statements.
//!
//! The body is read one `;`-terminated statement at a time. A statement that
//! does not parse is recorded and skipped, so that one build reports every
//! malformed statement, not only the first.

use proc_macro2::{Delimiter, Group, TokenStream, TokenTree};
use quote::{ToTokens, quote};
use syn::parse::{Parse, ParseStream, Parser};
use syn::punctuated::Punctuated;
use syn::{Attribute, Ident, Result, Token, Visibility, braced, parenthesized};

use super::ast::{
    AxisSpec, ConstExpr, FramePart, JointDecl, JointKind, LegDecl, Modifier, Space, Stmt,
};
use super::{description, urdf};

impl Parse for LegDecl {
    fn parse(input: ParseStream) -> Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let space_kw: Ident = input.parse().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected `planar leg Name { … }` or `spatial leg Name { … }`",
            )
        })?;
        let Some(space) = Space::from_keyword(&space_kw) else {
            return Err(syn::Error::new_spanned(
                &space_kw,
                format!("unknown leg space `{space_kw}`: expected `planar` or `spatial`"),
            ));
        };
        let leg_kw: Ident = input.parse()?;
        if leg_kw != "leg" {
            return Err(syn::Error::new_spanned(
                &leg_kw,
                format!("expected `leg` after `{space_kw}`"),
            ));
        }
        let name: Ident = input.parse()?;
        let source = if input.peek(Ident) {
            Some(parse_source(input)?)
        } else {
            None
        };
        let content;
        braced!(content in input);
        if !input.is_empty() {
            return Err(input.error("expected one leg declaration per `leg!` invocation"));
        }
        let mut body: TokenStream = content.parse()?;
        let mut stmts = Vec::new();
        let mut syntax_errors = Vec::new();
        // A leg read from a file: its statements written from the file. The
        // file is tracked even when it has an error, so that the build
        // reruns once it is fixed.
        let source_file = source.as_ref().map(|s| description::file_of(&s.path));
        if let Some(source) = &source {
            body = match parse_active
                .parse2(body)
                .and_then(|active| urdf::read(source, space, &active))
            {
                Ok(statements) => statements,
                Err(e) => {
                    syntax_errors.push(e);
                    TokenStream::new()
                }
            };
        }
        for stmt_tokens in split_statements(body) {
            match Stmt::parse.parse2(stmt_tokens) {
                Ok(stmt) => stmts.push(stmt),
                Err(err) => syntax_errors.push(err),
            }
        }
        Ok(LegDecl {
            attrs,
            vis,
            space,
            name,
            stmts,
            syntax_errors,
            source_file,
        })
    }
}

/// `from urdf("path", base = "link", tip = "link")`.
fn parse_source(input: ParseStream) -> Result<urdf::UrdfSource> {
    let (path, [base, tip]) = description::parse_source(
        input,
        "urdf",
        ["base", "tip"],
        "a leg",
        "expected `{ … }` or `from urdf(\"file\", base = \"link\", tip = \"link\") { … }` after the leg's name",
    )?;
    let missing = |what: &str| {
        syn::Error::new(
            path.span(),
            format!("`from urdf(…)` needs `{what} = \"link\"`: the chain's {what} link"),
        )
    };
    Ok(urdf::UrdfSource {
        base: base.ok_or_else(|| missing("base"))?,
        tip: tip.ok_or_else(|| missing("tip"))?,
        path,
    })
}

/// The body of a leg read from a file: `active a, b;` (or nothing).
fn parse_active(input: ParseStream) -> Result<Vec<Ident>> {
    let mut active = Vec::new();
    while !input.is_empty() {
        let word: Ident = input.parse()?;
        if word != "active" {
            return Err(syn::Error::new_spanned(
                &word,
                "a leg read from a file says only which of its joints are active: `active a, b;`",
            ));
        }
        let names = Punctuated::<Ident, Token![,]>::parse_separated_nonempty(input)?;
        input.parse::<Token![;]>()?;
        active.extend(names);
    }
    Ok(active)
}

/// Cuts the body after each top-level `;`. The `;` stays with its statement,
/// so that a statement cut short reports the error at its `;`.
fn split_statements(body: TokenStream) -> Vec<TokenStream> {
    let mut out = Vec::new();
    let mut current = Vec::new();
    for tt in body {
        let end = matches!(&tt, TokenTree::Punct(p) if p.as_char() == ';');
        current.push(tt);
        if end {
            out.push(current.drain(..).collect());
        }
    }
    if !current.is_empty() {
        out.push(current.into_iter().collect());
    }
    out
}

impl Stmt {
    fn parse(input: ParseStream) -> Result<Self> {
        let keyword: Ident = input.parse().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected a statement: `param`, `revolute`, `prismatic`, `translate` or `rotate`",
            )
        })?;
        let stmt = match keyword.to_string().as_str() {
            "param" => {
                let names = Punctuated::<Ident, Token![,]>::parse_separated_nonempty(input)?;
                Stmt::Param(names.into_iter().collect())
            }
            "revolute" => Stmt::Joint(parse_joint(JointKind::Revolute, input)?),
            "prismatic" => Stmt::Joint(parse_joint(JointKind::Prismatic, input)?),
            "translate" => {
                let content;
                let parens = parenthesized!(content in input);
                let args = Punctuated::<ConstExpr, Token![,]>::parse_terminated(&content)?;
                Stmt::Translate {
                    keyword: keyword.clone(),
                    args: args.into_iter().collect(),
                    parens: parens.span.join(),
                }
            }
            "rotate" => {
                let content;
                parenthesized!(content in input);
                let axis = parse_axis(&content)?;
                content.parse::<Token![,]>()?;
                let angle: ConstExpr = content.parse()?;
                if !content.is_empty() {
                    return Err(
                        content.error("expected `)`: `rotate(axis, angle)` takes two arguments")
                    );
                }
                Stmt::Rotate { axis, angle }
            }
            "frame" => {
                let content;
                parenthesized!(content in input);
                let mut parts = Vec::new();
                while !content.is_empty() {
                    let name: Ident = content.parse()?;
                    content.parse::<Token![=]>()?;
                    let inner;
                    let parens = parenthesized!(inner in content);
                    let tokens_inner: TokenStream = inner.fork().parse()?;
                    let mut group = Group::new(Delimiter::Parenthesis, tokens_inner);
                    group.set_span(parens.span.join());
                    let values = Punctuated::<ConstExpr, Token![,]>::parse_terminated(&inner)?;
                    parts.push(FramePart {
                        name,
                        values: values.into_iter().collect(),
                        tokens: group.into_token_stream(),
                    });
                    if !content.is_empty() {
                        content.parse::<Token![,]>()?;
                    }
                }
                Stmt::Frame {
                    keyword: keyword.clone(),
                    parts,
                }
            }
            other => {
                return Err(syn::Error::new_spanned(
                    &keyword,
                    format!(
                        "unknown statement `{other}`: expected `param`, `revolute`, `prismatic`, `translate`, `rotate` or `frame`"
                    ),
                ));
            }
        };
        if input.is_empty() {
            return Err(syn::Error::new_spanned(
                &keyword,
                "expected `;` at the end of this statement",
            ));
        }
        input.parse::<Token![;]>()?;
        if !input.is_empty() {
            return Err(input.error("unexpected tokens after `;`"));
        }
        Ok(stmt)
    }
}

fn parse_joint(kind: JointKind, input: ParseStream) -> Result<JointDecl> {
    let name: Ident = input.parse()?;
    let expected = kind.preposition();
    let preposition: Ident = input.parse().map_err(|e| {
        syn::Error::new(
            e.span(),
            format!("expected `{expected}` and an axis after the joint name"),
        )
    })?;
    if preposition != expected {
        return Err(syn::Error::new_spanned(
            &preposition,
            format!(
                "expected `{expected}`: a {kind} joint is written `{kind} {name} {expected} z`",
                kind = kind.keyword()
            ),
        ));
    }
    let axis = parse_axis(input)?;
    let mut modifiers = Vec::new();
    while input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        modifiers.push(parse_modifier(input)?);
    }
    Ok(JointDecl {
        kind,
        name,
        axis,
        modifiers,
    })
}

/// One modifier after a joint's axis: a word, or a word and parentheses.
fn parse_modifier(input: ParseStream) -> Result<Modifier> {
    let word: Ident = input.parse()?;
    if !input.peek(syn::token::Paren) {
        return Ok(Modifier::from_word(word));
    }
    let content;
    let parens = parenthesized!(content in input);
    let inner: TokenStream = content.fork().parse()?;
    let mut group = Group::new(Delimiter::Parenthesis, inner);
    group.set_span(parens.span.join());
    let tokens = group.into_token_stream();
    Ok(match word.to_string().as_str() {
        "branch" => {
            let sign = content.parse::<Ident>().ok();
            let _: TokenStream = content.parse()?;
            Modifier::Branch { word, sign, tokens }
        }
        "limits" => {
            let args = Punctuated::<ConstExpr, Token![,]>::parse_terminated(&content)?;
            Modifier::Limits {
                word,
                args: args.into_iter().collect(),
                tokens,
            }
        }
        _ => {
            let _: TokenStream = content.parse()?;
            Modifier::Unknown(word)
        }
    })
}

fn parse_axis(input: ParseStream) -> Result<AxisSpec> {
    if input.peek(syn::token::Paren) {
        let content;
        let parens = parenthesized!(content in input);
        let components = Punctuated::<ConstExpr, Token![,]>::parse_terminated(&content)?;
        let inner = components.to_token_stream();
        let mut group = Group::new(Delimiter::Parenthesis, inner);
        group.set_span(parens.span.join());
        return Ok(AxisSpec::Vector {
            components: components.into_iter().collect(),
            tokens: group.into_token_stream(),
        });
    }
    let minus: Option<Token![-]> = input.parse()?;
    let name: Ident = input.parse().map_err(|e| {
        syn::Error::new(
            e.span(),
            "expected an axis: `x`, `y`, `z`, `-x`, … or `(ax, ay, az)`",
        )
    })?;
    Ok(AxisSpec::Named {
        negated: minus.is_some(),
        tokens: quote!(#minus #name),
        name,
    })
}

impl ToTokens for ConstExpr {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        tokens.extend(self.tokens.clone());
    }
}
