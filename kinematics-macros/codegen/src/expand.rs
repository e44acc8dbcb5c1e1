//! The pipelines of `leg!` (parse → model → expressions → emit) and of
//! `mechanism!` (parse → its file's legs, if it is read from one → model →
//! emit).

use proc_macro2::{Ident, TokenStream};
use quote::quote;
use syn::Path;

use crate::expr::print::Symbols;
use crate::lang::ast::{LegDecl, Stmt};
use crate::lang::mechanism::{Header, MechanismDecl};
use crate::lang::{description, mjcf};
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

/// Expands one `mechanism!` invocation. Errors come back as
/// `compile_error!`s at the user's tokens, next to a bare mechanism type
/// when its name could be read, so that code using it does not add a
/// cascade of "cannot find type" errors.
pub(crate) fn mechanism(input: TokenStream) -> TokenStream {
    let stub = || {
        syn::parse2::<Header>(input.clone())
            .map(|h| {
                let (vis, name) = (h.vis, h.name);
                quote!(#[allow(dead_code)] #vis struct #name;)
            })
            .unwrap_or_default()
    };
    let checked = syn::parse2::<MechanismDecl>(input.clone()).and_then(|mut decl| {
        let attrs = std::mem::take(&mut decl.attrs);
        Ok((model::mechanism_attributes(attrs)?, decl))
    });
    let (attributes, mut decl) = match checked {
        Ok(checked) => checked,
        Err(e) => {
            let (errors, stub) = (e.into_compile_error(), stub());
            return quote!(#errors #stub);
        }
    };
    // A mechanism read from a file: its legs first, and the build reruns
    // when the file changes.
    let (mut legs, mut at_home) = (TokenStream::new(), TokenStream::new());
    if let Some(source) = &decl.source {
        let file = description::file_of(&source.path);
        if let Some(file) = file.to_str().filter(|_| file.is_file()) {
            legs.extend(quote!(
                const _: &[u8] = ::core::include_bytes!(#file);
            ));
        }
        match mjcf::read(source, &decl.name, decl.space) {
            Ok(read) => {
                let home_values: Vec<f64> = read
                    .legs
                    .iter()
                    .flat_map(|l| l.home.iter().copied())
                    .collect();
                from_file(&mut decl, &attributes.1, read, &mut legs);
                at_home = emit::home(&decl, &attributes.1, &home_values);
            }
            Err(e) => {
                let (errors, stub) = (e.into_compile_error(), stub());
                return quote!(#legs #errors #stub);
            }
        }
    }
    match model::check_mechanism(&decl, attributes) {
        Ok(checked) => {
            let items = emit::mechanism_items(&checked);
            quote!(#legs #items #at_home)
        }
        Err(e) => {
            let (errors, stub) = (e.into_compile_error(), stub());
            quote!(#legs #errors #stub)
        }
    }
}

/// The legs read from a file declared, each as `leg!` would (into
/// `items`), and named in `decl` with the closure rows they meet on.
fn from_file(
    decl: &mut MechanismDecl,
    krate: &Path,
    read: mjcf::MjcfMechanism,
    items: &mut TokenStream,
) {
    let at = decl.legs_kw.span();
    let vis = &decl.vis;
    let space = Ident::new(decl.space.keyword(), at);
    for read_leg in read.legs {
        let (name, doc, statements) = (&read_leg.name, &read_leg.doc, &read_leg.statements);
        items.extend(leg(quote! {
            #[doc = #doc]
            #[kinematics(crate = #krate)]
            #vis #space leg #name { #statements }
        }));
        decl.legs.push(Path::from(read_leg.name));
        decl.modes.push(Vec::new());
    }
    let rows = read.closure.iter().map(|r| Ident::new(r, at)).collect();
    decl.closure = Some((Ident::new("closure", at), rows));
}
