//! Constant expressions: numbers, parameters, `pi`, `+ - * /`, unary minus,
//! parentheses and one-argument functions. A small precedence-climbing
//! parser, so that every node keeps its own tokens.

use proc_macro2::{Delimiter, Group, TokenStream};
use quote::{ToTokens, quote};
use syn::parse::{Parse, ParseStream};
use syn::{Ident, LitFloat, LitInt, Result, Token, parenthesized};

use super::ast::{BinOp, ConstExpr, ExprKind};

impl Parse for ConstExpr {
    fn parse(input: ParseStream) -> Result<Self> {
        let mut lhs = parse_term(input)?;
        loop {
            let op = if input.peek(Token![+]) {
                BinOp::Add
            } else if input.peek(Token![-]) {
                BinOp::Sub
            } else {
                return Ok(lhs);
            };
            let op_tokens: TokenStream = input.parse::<proc_macro2::Punct>()?.into_token_stream();
            let rhs = parse_term(input)?;
            lhs = binary(op, op_tokens, lhs, rhs);
        }
    }
}

fn parse_term(input: ParseStream) -> Result<ConstExpr> {
    let mut lhs = parse_unary(input)?;
    loop {
        let op = if input.peek(Token![*]) {
            BinOp::Mul
        } else if input.peek(Token![/]) {
            BinOp::Div
        } else {
            return Ok(lhs);
        };
        let op_tokens: TokenStream = input.parse::<proc_macro2::Punct>()?.into_token_stream();
        let rhs = parse_unary(input)?;
        lhs = binary(op, op_tokens, lhs, rhs);
    }
}

fn binary(op: BinOp, op_tokens: TokenStream, lhs: ConstExpr, rhs: ConstExpr) -> ConstExpr {
    let (l, r) = (&lhs.tokens, &rhs.tokens);
    ConstExpr {
        tokens: quote!(#l #op_tokens #r),
        kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
    }
}

fn parse_unary(input: ParseStream) -> Result<ConstExpr> {
    if input.peek(Token![-]) {
        let minus: Token![-] = input.parse()?;
        let inner = parse_unary(input)?;
        let t = &inner.tokens;
        return Ok(ConstExpr {
            tokens: quote!(#minus #t),
            kind: ExprKind::Neg(Box::new(inner)),
        });
    }
    parse_atom(input)
}

fn parse_atom(input: ParseStream) -> Result<ConstExpr> {
    if input.peek(LitFloat) {
        let lit: LitFloat = input.parse()?;
        check_suffix(lit.suffix(), &lit)?;
        let value = lit.base10_parse::<f64>()?;
        Ok(ConstExpr {
            tokens: lit.into_token_stream(),
            kind: ExprKind::Number(value),
        })
    } else if input.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        check_suffix(lit.suffix(), &lit)?;
        let value = lit.base10_parse::<f64>()?;
        Ok(ConstExpr {
            tokens: lit.into_token_stream(),
            kind: ExprKind::Number(value),
        })
    } else if input.peek(Ident) {
        let name: Ident = input.parse()?;
        if input.peek(syn::token::Paren) {
            let content;
            let parens = parenthesized!(content in input);
            let arg: ConstExpr = content.parse()?;
            if !content.is_empty() {
                return Err(content.error("expected `)`: functions take one argument"));
            }
            let mut group = Group::new(Delimiter::Parenthesis, arg.tokens.clone());
            group.set_span(parens.span.join());
            return Ok(ConstExpr {
                tokens: quote!(#name #group),
                kind: ExprKind::Call(name, Box::new(arg)),
            });
        }
        Ok(ConstExpr {
            tokens: name.to_token_stream(),
            kind: ExprKind::Name(name),
        })
    } else if input.peek(syn::token::Paren) {
        let content;
        let parens = parenthesized!(content in input);
        let inner: ConstExpr = content.parse()?;
        if !content.is_empty() {
            return Err(content.error("expected `)` or an operator"));
        }
        let mut group = Group::new(Delimiter::Parenthesis, inner.tokens.clone());
        group.set_span(parens.span.join());
        Ok(ConstExpr {
            tokens: group.into_token_stream(),
            kind: inner.kind,
        })
    } else {
        Err(input.error("expected a constant: a number, a parameter name, `pi`, a function such as `sqrt(…)`, or `(`"))
    }
}

fn check_suffix(suffix: &str, lit: &dyn ToTokens) -> Result<()> {
    if suffix.is_empty() {
        Ok(())
    } else {
        Err(syn::Error::new_spanned(
            lit,
            format!(
                "numbers in a leg take no type suffix (`{suffix}`): write the plain number; the scalar type is chosen by the caller"
            ),
        ))
    }
}
