//! What `leg!` emits after an error, next to the error: the leg type as
//! declared (its parameters, its joints' count and kinds, a `Leg` impl whose
//! functions return zeros), so that a mechanism and the code that use the
//! leg compile on and add no errors of their own. The stub is never run:
//! the build has already failed at the error.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use syn::{Ident, Path, Visibility};

use super::function::{LegFn, Signatures};
use crate::model::{JointKind, Space};

/// What is known of a leg whose declaration did not check: enough to give
/// it the shape the rest of the user's code expects.
pub(crate) struct Shape {
    pub(crate) vis: Visibility,
    pub(crate) name: Ident,
    pub(crate) krate: Path,
    pub(crate) space: Space,
    /// Each parameter once, in declaration order.
    pub(crate) params: Vec<Ident>,
    /// Each joint's kind and whether it is active, in chain order.
    pub(crate) joints: Vec<(JointKind, bool)>,
}

/// The stub items of a leg of this shape.
pub(crate) fn stub(shape: &Shape) -> TokenStream {
    let Shape {
        vis,
        name,
        krate,
        space,
        params,
        joints,
    } = shape;
    let na = quote!(#krate::__private::nalgebra);
    let sig = Signatures::new(krate, *space, joints.len());
    let n = Literal::usize_unsuffixed(joints.len());
    let m = Literal::usize_unsuffixed(space.task_rows());
    let space_ty = match space {
        Space::Planar => quote!(#krate::Planar),
        Space::Spatial => quote!(#krate::Spatial),
    };
    let (params_item, params_ty) = if params.is_empty() {
        (TokenStream::new(), quote!(()))
    } else {
        let ty = format_ident!("{}Params", name);
        let serde = super::serde_path(krate);
        (
            quote! {
                #[allow(dead_code, missing_docs)]
                #[derive(Clone, Copy, Debug, PartialEq)]
                #vis struct #ty<T> { #(pub #params: T,)* }

                #krate::__serde_params!(#serde, #ty { #(#params),* });
            },
            quote!(#ty<T>),
        )
    };
    let n_active = joints.iter().filter(|(_, active)| *active).count();
    let active = joints.iter().map(|(_, active)| active);
    let revolute = joints.iter().map(|(kind, _)| *kind == JointKind::Revolute);
    let joint_consts = joints.iter().enumerate().map(|(i, (kind, active))| {
        let kind = match kind {
            JointKind::Revolute => quote!(Revolute),
            JointKind::Prismatic => quote!(Prismatic),
        };
        let joint = format!("q{i}");
        quote!(#krate::Joint {
            name: #joint,
            kind: #krate::JointKind::#kind,
            active: #active,
            branch: ::core::option::Option::None,
            limits: ::core::option::Option::None,
        })
    });
    let name_str = name.to_string();
    let non_finite = super::non_finite_parameter(params, &na);
    let fns = LegFn::IN_LEG_TRAIT.map(|f| {
        let (fname, args, ret, zero) = (f.ident(), sig.args(f), sig.returns(f), sig.zero(f));
        quote! {
            fn #fname<T: #na::RealField + Copy>(#args params: &Self::Params<T>) -> #ret {
                let _ = (q, params);
                #zero
            }
        }
    });
    quote! {
        #[allow(dead_code, missing_docs)]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;

        #params_item

        #[allow(dead_code, missing_docs)]
        impl #name {
            pub const N_JOINTS: usize = #n;
            pub const N_ACTIVE: usize = #n_active;
            pub const TASK_ROWS: usize = #m;
            pub const ACTIVE: [bool; #n] = [#(#active),*];
            pub const REVOLUTE: [bool; #n] = [#(#revolute),*];
        }

        #[allow(unused_variables)]
        impl #krate::Leg<#m, #n> for #name {
            type Space = #space_ty;
            type Params<T: #na::RealField + Copy> = #params_ty;
            const NAME: &'static str = #name_str;
            const JOINTS: [#krate::Joint; #n] = [#(#joint_consts),*];
            const N_ACTIVE: usize = #n_active;
            #(#fns)*
            #non_finite
        }
    }
}
