//! Emission: the Rust items of one leg type, from its model and expressions.
//!
//! A unit struct for the leg type, a parameter struct when the leg has
//! run-time geometry, an inherent `impl` with the documented closed-form
//! functions, and the `Leg` trait impl that forwards to them. Every path is
//! absolute through the facade crate, so the user needs nothing in scope.

mod actuator;
mod body;
mod closed_form;
mod docs;
mod function;
mod mechanism;
mod schedule;
mod solve;
mod stub;
mod written;

pub(crate) use function::LegFn;
pub(crate) use mechanism::{home, mechanism_items};
pub(crate) use schedule::{OpCounts, Schedule, naive_counts};
pub(crate) use stub::{Shape, stub};

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::expr::print::Symbols;
use crate::expr::{ExprId, Graph};
use crate::kin::LegExprs;
use crate::model::{Branch, JointKind, Model, Space};
use body::{Body, params_type};
use function::{Output, Signatures};

/// All items for one leg (without its `SOURCE` constant).
pub(crate) fn items(model: &Model, exprs: &LegExprs, symbols: &Symbols) -> TokenStream {
    let krate = &model.krate;
    let na = quote!(#krate::__private::nalgebra);
    let name = &model.name;
    let vis = &model.vis;
    let user_docs = &model.docs;
    let (n_joints, rows) = (model.joints.len(), model.space.task_rows());
    let sig = Signatures::new(krate, model.space, n_joints);
    let (n, m) = (
        Literal::usize_unsuffixed(n_joints),
        Literal::usize_unsuffixed(rows),
    );
    let space = match model.space {
        Space::Planar => quote!(#krate::Planar),
        Space::Spatial => quote!(#krate::Spatial),
    };
    let has_params = !model.params.is_empty();
    let params_ty = if has_params {
        let p = params_type(model);
        quote!(#p<T>)
    } else {
        quote!(())
    };

    let g = &exprs.graph;
    let mut fns = Vec::new();
    for f in LegFn::ALL {
        let roots = f.roots(exprs);
        let schedule = Schedule::plan(
            g,
            &roots,
            n_joints,
            model.params.len(),
            &exprs.angles,
            f.takes_trig(),
        );
        let body = Body {
            graph: g,
            schedule: &schedule,
            model,
            na: &na,
        };
        let prologue = body.prologue(f.takes_rates());
        let pose = || pose_value(model, &body, &exprs.pose, &na);
        let jacobian = || matrix_value(&body, &exprs.jacobian, rows, &na);
        let value = match f.output() {
            Output::Pose => pose(),
            Output::JointVector => matrix_value(&body, &roots, n_joints, &na),
            Output::Matrix => matrix_value(&body, &roots, rows, &na),
            Output::PoseAndJacobian => {
                let (pose, jac) = (pose(), jacobian());
                quote!((#pose, #jac))
            }
            Output::Partials => {
                let mats = roots
                    .chunks(rows * n_joints)
                    .map(|c| matrix_value(&body, c, rows, &na));
                quote!([#(#mats),*])
            }
            Output::Kinematics => {
                let (pose, jac) = (pose(), jacobian());
                let jac_dot = matrix_value(&body, &exprs.jacobian_dot, rows, &na);
                quote!(#krate::LegKinematics { pose: #pose, jacobian: #jac, jacobian_dot: #jac_dot })
            }
        };
        let mut doc = vec![f.summary(model.space).to_string()];
        let formulas = f.formulas(model, exprs, symbols);
        if !formulas.is_empty() {
            doc.push(String::new());
            doc.extend(docs::formulas(
                g,
                &schedule,
                symbols,
                &exprs.labels,
                &formulas,
            ));
        }
        doc.push(String::new());
        doc.push(docs::counts(&schedule.counts));
        let doc = spaced(&doc);
        let (fname, args, ret) = (f.ident(), sig.args(f), sig.returns(f));
        fns.push(quote! {
            #(#[doc = #doc])*
            #[inline]
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
            pub fn #fname<T: #na::RealField + Copy>(#args params: &#params_ty) -> #ret {
                #prologue
                #value
            }
        });
    }

    let params_item = has_params.then(|| params_struct(model));
    let joint_consts = model.joints.iter().map(|j| {
        let jname = j.name.to_string();
        let kind = match j.kind {
            JointKind::Revolute => quote!(Revolute),
            JointKind::Prismatic => quote!(Prismatic),
        };
        let active = j.active;
        let branch = match j.branch {
            None => quote!(::core::option::Option::None),
            Some(Branch::Positive) => quote!(::core::option::Option::Some(#krate::Branch::Positive)),
            Some(Branch::Negative) => quote!(::core::option::Option::Some(#krate::Branch::Negative)),
        };
        let limits = match j.limits {
            None => quote!(::core::option::Option::None),
            Some((lower, upper)) => {
                let (lower, upper) = (Literal::f64_unsuffixed(lower), Literal::f64_unsuffixed(upper));
                quote!(::core::option::Option::Some(#krate::Limits { lower: #lower, upper: #upper }))
            }
        };
        quote!(#krate::Joint {
            name: #jname,
            kind: #krate::JointKind::#kind,
            active: #active,
            branch: #branch,
            limits: #limits,
        })
    });
    let n_active = model.joints.iter().filter(|j| j.active).count();
    let active_flags = model.joints.iter().map(|j| j.active);
    let revolute_flags = model.joints.iter().map(|j| j.kind == JointKind::Revolute);
    let name_str = name.to_string();
    let leg_doc = spaced(&leg_summary(model, symbols));
    let fwd = LegFn::IN_LEG_TRAIT.map(|f| {
        let (fname, args, call, ret) = (f.ident(), sig.args(f), sig.call(f), sig.returns(f));
        quote! {
            #[inline]
            fn #fname<T: #na::RealField + Copy>(#args params: &Self::Params<T>) -> #ret {
                Self::#fname(#call params)
            }
        }
    });
    let non_finite = non_finite_parameter(&model.params, &na);
    // A closed-form inverse, for the chains that have one.
    let recognised = closed_form::inverse(model, &na);
    let shape_doc = recognised.as_ref().map(|c| {
        format!(
            " Inverse kinematics in closed form (`kinematics::closed_form`): {}.",
            c.shape
        )
    });
    let shape_doc = shape_doc.iter().flat_map(|d| [String::new(), d.clone()]);
    let closed_form = recognised.map(|c| {
        let (inverse, actuator, solve) = (c.inverse, c.actuator, c.solve);
        let solves = syn::Ident::new(c.solves, proc_macro2::Span::call_site());
        let distance = Literal::usize_unsuffixed(c.distance_joint);
        quote! {
            const CLOSED_FORM: ::core::option::Option<#krate::closed_form::Solves> =
                ::core::option::Option::Some(#krate::closed_form::Solves::#solves);
            const DISTANCE_JOINT: ::core::option::Option<usize> = ::core::option::Option::Some(#distance);
            #[inline]
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
            fn leg_inverse<T: #na::RealField + Copy>(
                params: &Self::Params<T>,
            ) -> ::core::option::Option<#krate::closed_form::LegInverse<T>> {
                let _ = params;
                ::core::option::Option::Some(#inverse)
            }
            #actuator
            #solve
        }
    });
    quote! {
        #(#user_docs)*
        #(#[doc = #leg_doc])*
        #(#[doc = #shape_doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;

        #params_item

        impl #name {
            /// Number of joints of the leg.
            pub const N_JOINTS: usize = #n;
            /// Number of active joints.
            pub const N_ACTIVE: usize = #n_active;
            /// Task rows of the leg's space: 3 planar, 6 spatial.
            pub const TASK_ROWS: usize = #m;
            /// Which joints are active, in chain order.
            pub const ACTIVE: [bool; #n] = [#(#active_flags),*];
            /// Which joints are revolute, in chain order.
            pub const REVOLUTE: [bool; #n] = [#(#revolute_flags),*];

            #(#fns)*
        }

        impl #krate::Leg<#m, #n> for #name {
            type Space = #space;
            type Params<T: #na::RealField + Copy> = #params_ty;
            const NAME: &'static str = #name_str;
            // (Travels as written, such as `limits(-3.14159265, 3.14159265)`
            // or a URDF file's, are the user's numbers.)
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
            const JOINTS: [#krate::Joint; #n] = [#(#joint_consts),*];
            const N_ACTIVE: usize = Self::N_ACTIVE;
            #(#fwd)*
            #non_finite
            #closed_form
        }
    }
}

fn pose_value(model: &Model, body: &Body<'_>, pose: &[ExprId], na: &TokenStream) -> TokenStream {
    let krate = &model.krate;
    let v: Vec<TokenStream> = pose.iter().map(|id| body.refer(*id)).collect();
    match model.space {
        Space::Planar => quote!(#krate::PlanarPose::new(#(#v),*)),
        Space::Spatial => {
            let (p, r) = v.split_at(3);
            quote!(#krate::SpatialPose::new(#na::Vector3::new(#(#p),*), #na::Matrix3::new(#(#r),*)))
        }
    }
}

/// A column-major list of entries as a fixed-size matrix, built from its
/// array storage (no bounds checks, no panics).
fn matrix_value(body: &Body<'_>, entries: &[ExprId], rows: usize, na: &TokenStream) -> TokenStream {
    let cols = entries.chunks(rows).map(|c| {
        let c = c.iter().map(|id| body.refer(*id));
        quote!([#(#c),*])
    });
    quote!(#na::SMatrix::from_array_storage(#na::ArrayStorage([#(#cols),*])))
}

/// The leg's `non_finite_parameter`: each parameter tested in declaration
/// order.
pub(crate) fn non_finite_parameter(params: &[syn::Ident], na: &TokenStream) -> TokenStream {
    let names = params.iter().map(|p| p.to_string());
    let unused = params.is_empty().then(|| quote!(let _ = params;));
    quote! {
        #[inline]
        fn non_finite_parameter<T: #na::RealField + Copy>(
            params: &Self::Params<T>,
        ) -> ::core::option::Option<&'static str> {
            #unused
            #(
                if !params.#params.is_finite() {
                    return ::core::option::Option::Some(#names);
                }
            )*
            ::core::option::Option::None
        }
    }
}

fn params_struct(model: &Model) -> TokenStream {
    let ty = params_type(model);
    let vis = &model.vis;
    let name = &model.name;
    let doc =
        format!(" Run-time geometry of [`{name}`]: one value per `param` of its declaration.");
    let fields = model.params.iter().map(|p| {
        let d = format!(" Parameter `{p}`.");
        quote!(#[doc = #d] pub #p: T,)
    });
    let names = &model.params;
    let krate = &model.krate;
    let serde = serde_path(krate);
    quote! {
        #[doc = #doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #ty<T> {
            #(#fields)*
        }

        #krate::__serde_params!(#serde, #ty { #(#names),* });
    }
}

/// The path to `serde` through the crate the generated code names, as the
/// string `#[serde(crate = "…")]` takes.
pub(crate) fn serde_path(krate: &syn::Path) -> String {
    let krate = quote!(#krate).to_string().replace(' ', "");
    format!("{krate}::__private::serde")
}

/// The generated part of the leg type's docs: its joints.
fn leg_summary(model: &Model, sym: &Symbols) -> Vec<String> {
    let space = match model.space {
        Space::Planar => "planar (SE(2), pose `(x, y, φ)`)",
        Space::Spatial => "spatial (SE(3), pose `(p, R)`)",
    };
    let mut lines = vec![
        String::new(),
        format!(
            "A {space} leg of {} joints, generated by `leg!`:",
            model.joints.len()
        ),
        String::new(),
    ];
    for (j, shown) in model.joints.iter().zip(&sym.joints) {
        let kind = j.kind.keyword();
        let act = if j.active { "active" } else { "passive" };
        let mut line = format!("- `{}` ({shown}): {kind}, {act}", j.name);
        let of = match j.kind {
            JointKind::Revolute => "its sine",
            JointKind::Prismatic => "its value",
        };
        match j.branch {
            Some(Branch::Positive) => line += &format!("; working mode: {of} positive"),
            Some(Branch::Negative) => line += &format!("; working mode: {of} negative"),
            None => {}
        }
        if let Some((lower, upper)) = j.limits {
            line += &format!("; travel {lower} to {upper}");
        }
        lines.push(line);
    }
    lines
}

/// Doc lines as `#[doc]` strings: `///` followed by a space, as written by hand.
fn spaced(lines: &[String]) -> Vec<String> {
    lines
        .iter()
        .map(|l| {
            if l.is_empty() {
                String::new()
            } else {
                format!(" {l}")
            }
        })
        .collect()
}

/// Rejects graphs whose folded constants overflowed `f64`.
pub(crate) fn check_constants(g: &Graph, model: &Model) -> syn::Result<()> {
    if g.ids()
        .any(|id| g.constant(id).is_some_and(|v| !v.is_finite()))
    {
        return Err(overflow_error(model));
    }
    Ok(())
}

/// The error of a leg whose constants overflow `f64` once multiplied out.
pub(crate) fn overflow_error(model: &Model) -> syn::Error {
    syn::Error::new_spanned(
        &model.name,
        "the constants of this leg overflow `f64` once multiplied out; use smaller numbers",
    )
}
