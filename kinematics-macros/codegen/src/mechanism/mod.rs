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

use proc_macro2::{Ident, TokenStream};
use quote::quote;
use syn::Path;

use crate::lang::{description, mjcf};

/// Expands one `mechanism!` invocation. Errors come back as
/// `compile_error!`s at the user's tokens, next to a bare mechanism type
/// when its name could be read, so that code using it does not add a
/// cascade of "cannot find type" errors.
pub(crate) fn expand(input: TokenStream) -> TokenStream {
    let stub = || {
        syn::parse2::<parse::Header>(input.clone())
            .map(|h| {
                let (vis, name) = (h.vis, h.name);
                quote!(#[allow(dead_code)] #vis struct #name;)
            })
            .unwrap_or_default()
    };
    let mut decl = match syn::parse2::<parse::MechanismDecl>(input.clone()) {
        Ok(decl) => decl,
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
                from_file(&mut decl, read, &mut legs);
                at_home = home(&decl, &home_values);
            }
            Err(e) => {
                let (errors, stub) = (e.into_compile_error(), stub());
                return quote!(#legs #errors #stub);
            }
        }
    }
    match parse::check(&decl) {
        Ok(rows) => {
            let items = emit::emit(&decl, &rows);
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
fn from_file(decl: &mut parse::MechanismDecl, read: mjcf::MjcfMechanism, items: &mut TokenStream) {
    let at = decl.legs_kw.span();
    let (vis, krate) = (&decl.vis, &decl.krate);
    let space = Ident::new(decl.space.keyword(), at);
    for leg in read.legs {
        let (name, doc, statements) = (&leg.name, &leg.doc, &leg.statements);
        items.extend(crate::expand::leg(quote! {
            #[doc = #doc]
            #[kinematics(crate = #krate)]
            #vis #space leg #name { #statements }
        }));
        decl.legs.push(Path::from(leg.name));
        decl.modes.push(Vec::new());
    }
    let rows = read.closure.iter().map(|r| Ident::new(r, at)).collect();
    decl.closure = Some((Ident::new("closure", at), rows));
}

/// `Name::home()`, the joints where the file draws the mechanism, and
/// the parameters (none) as `Default`.
fn home(decl: &parse::MechanismDecl, home: &[f64]) -> TokenStream {
    let (name, krate) = (&decl.name, &decl.krate);
    let na = quote!(#krate::__private::nalgebra);
    let joints = quote::format_ident!("{}Joints", name);
    let n = home.len();
    let params = quote::format_ident!("{}Params", name);
    let units = decl.legs.iter().map(|_| quote!(()));
    quote! {
        impl<T: #na::RealField + Copy> ::core::default::Default for #params<T> {
            /// No parameters: the geometry read from the file is
            /// constants.
            fn default() -> Self {
                Self(#(#units),*)
            }
        }

        impl #name {
            /// The joints where the file draws the mechanism (MuJoCo's
            /// `qpos0`): each hinge and slide at its reference value, each
            /// joint of a spherical one at zero; leg by leg, as in `q_c`.
            pub const HOME: [f64; #n] = [#(#home),*];

            /// [`Self::HOME`] in `T`: a seed for inverse kinematics.
            pub fn home<T: #na::RealField + Copy>() -> #joints<T> {
                #na::SVector::from_fn(|i, _| #na::convert(Self::HOME[i]))
            }
        }
    }
}
