//! The pipeline of `leg!`: parse → model → expressions → emit.

use proc_macro2::TokenStream;
use quote::quote;

use crate::expr::print::Symbols;
use crate::lang::ast::{LegDecl, Stmt};
use crate::{emit, kin, model};

/// Expands one `leg!` invocation. Errors become `compile_error!`s pointing
/// at the user's tokens, next to a stub of the leg as declared (its
/// parameters and joints, functions that return zeros), so that the
/// mechanisms and code that use it add no errors of their own.
pub(crate) fn leg(input: TokenStream) -> TokenStream {
    let decl: LegDecl = match syn::parse2(input) {
        Ok(decl) => decl,
        Err(e) => return e.into_compile_error(),
    };
    let shape = shape(&decl);
    // A leg read from a file: the build reruns when the file changes.
    let track = decl
        .source_file
        .as_ref()
        .filter(|file| file.is_file())
        .and_then(|file| file.to_str())
        .map(|file| {
            quote!(
                const _: &[u8] = ::core::include_bytes!(#file);
            )
        });
    match model::check(decl).and_then(|m| generate(&m)) {
        Ok((items, _)) => quote!(#track #items),
        Err(e) => {
            let errors = e.into_compile_error();
            let stub = emit::stub(&shape);
            quote!(#track #errors #stub)
        }
    }
}

/// What the stub of a declaration that did not check is made of: its
/// joints and parameters as written (each parameter once).
fn shape(decl: &LegDecl) -> emit::Shape {
    let mut params: Vec<syn::Ident> = Vec::new();
    let mut joints = Vec::new();
    for stmt in &decl.stmts {
        match stmt {
            Stmt::Param(names) => {
                for name in names {
                    if !params.contains(name) {
                        params.push(name.clone());
                    }
                }
            }
            Stmt::Joint(j) => joints.push((j.kind, j.active())),
            Stmt::Translate { .. } | Stmt::Rotate { .. } | Stmt::Frame { .. } => {}
        }
    }
    emit::Shape {
        vis: decl.vis.clone(),
        name: decl.name.clone(),
        krate: model::crate_path(&decl.attrs),
        space: decl.space,
        params,
        joints,
    }
}

/// The items of a checked leg, with its `SOURCE` constant, and that source.
pub(crate) fn generate(model: &model::Model) -> syn::Result<(TokenStream, String)> {
    let symbols = Symbols::new(model.joints.iter().map(|j| &j.name), &model.params);
    let exprs = kin::build(model, &symbols);
    emit::check_constants(&exprs.graph, model)?;
    let items = emit::items(model, &exprs, &symbols);
    let file: syn::File = syn::parse2(items.clone()).map_err(|e| {
        syn::Error::new_spanned(
            &model.name,
            format!("kinematics: internal error, generated code does not parse: {e}"),
        )
    })?;
    let source = prettyplease::unparse(&file);
    let name = &model.name;
    let items = quote! {
        #items
        impl #name {
            /// The code `leg!` generated for this leg, formatted (this constant aside).
            pub const SOURCE: &'static str = #source;
        }
    };
    Ok((items, source))
}

/// Every message of a (combined) error, one per line.
fn messages(e: syn::Error) -> String {
    e.into_iter()
        .map(|e| e.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

/// A declaration parsed and checked, or every error message.
fn checked(input: TokenStream) -> Result<model::Model, String> {
    let decl: LegDecl = syn::parse2(input).map_err(messages)?;
    model::check(decl).map_err(messages)
}

/// The formatted expansion of a declaration, for tests and inspection.
pub(crate) fn source(input: TokenStream) -> Result<String, String> {
    generate(&checked(input)?).map(|(_, s)| s).map_err(messages)
}

/// Generated and naive operation counts of each function of a leg.
pub(crate) fn op_counts(
    input: TokenStream,
) -> Result<Vec<(&'static str, crate::Ops, crate::Ops)>, String> {
    let model = checked(input)?;
    let symbols = Symbols::new(model.joints.iter().map(|j| &j.name), &model.params);
    let exprs = kin::build(&model, &symbols);
    let ops = |c: emit::OpCounts| crate::Ops {
        sin_cos: c.sin_cos,
        mul: c.mul,
        add: c.add,
        neg: c.neg,
    };
    Ok(emit::LegFn::ALL
        .into_iter()
        .map(|f| {
            let roots = f.roots(&exprs);
            let generated = emit::Schedule::plan(
                &exprs.graph,
                &roots,
                model.joints.len(),
                model.params.len(),
                &exprs.angles,
                f.takes_trig(),
            )
            .counts;
            let given: &[Option<_>] = if f.takes_trig() { &exprs.angles } else { &[] };
            let naive = emit::naive_counts(&exprs.graph, &roots, given);
            (f.name(), ops(generated), ops(naive))
        })
        .collect())
}
