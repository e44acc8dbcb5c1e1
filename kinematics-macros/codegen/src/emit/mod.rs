//! Emission: the Rust items of one leg type, from its model and expressions.
//!
//! A unit struct for the leg type, a parameter struct when the leg has
//! run-time geometry, an inherent `impl` with the documented closed-form
//! functions, and the `Leg` trait impl that forwards to them. Every path is
//! absolute through the facade crate, so the user needs nothing in scope.

mod body;
mod closed_form;
mod docs;
mod schedule;

pub(crate) use schedule::{OpCounts, Schedule, naive_counts};

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::expr::print::Symbols;
use crate::expr::{ExprId, Graph};
use crate::kin::LegExprs;
use crate::model::{JointKind, Model, Space};
use body::{Body, params_type};

/// One generated function: what it returns and what it is made of.
pub(crate) struct Function {
    pub(crate) name: &'static str,
    summary: &'static str,
    pub(crate) roots: Vec<ExprId>,
    rates: bool,
    /// Takes the joints' sines and cosines (`trig: &JointTrig<T, N>`).
    pub(crate) trig_given: bool,
    /// Formulas shown in the docs, or none for the big derivative tensors.
    formulas: Vec<(String, ExprId)>,
}

/// All items for one leg (without its `SOURCE` constant).
pub(crate) fn items(model: &Model, exprs: &LegExprs, symbols: &Symbols) -> TokenStream {
    let krate = &model.krate;
    let na = quote!(#krate::__private::nalgebra);
    let name = &model.name;
    let vis = &model.vis;
    let user_docs = &model.docs;
    let n = Literal::usize_unsuffixed(model.joints.len());
    let m = Literal::usize_unsuffixed(model.space.task_rows());
    let (n_joints, rows) = (model.joints.len(), model.space.task_rows());
    let (space, pose_ty) = match model.space {
        Space::Planar => (quote!(#krate::Planar), quote!(#krate::PlanarPose<T>)),
        Space::Spatial => (quote!(#krate::Spatial), quote!(#krate::SpatialPose<T>)),
    };
    let has_params = !model.params.is_empty();
    let params_ty = if has_params {
        let p = params_type(model);
        quote!(#p<T>)
    } else {
        quote!(())
    };
    let mat_ty = quote!(#na::SMatrix<T, #m, #n>);
    let sig_q = quote!(q: &#na::SVector<T, #n>);
    let sig_qd = quote!(q_dot: &#na::SVector<T, #n>);
    let sig_trig = quote!(trig: &#krate::JointTrig<T, #n>);

    let g = &exprs.graph;
    let mut fns = Vec::new();
    for f in functions(model, exprs, symbols) {
        let schedule = Schedule::plan(
            g,
            &f.roots,
            n_joints,
            model.params.len(),
            &exprs.angles,
            f.trig_given,
        );
        let body = Body {
            graph: g,
            schedule: &schedule,
            model,
            na: &na,
        };
        let prologue = body.prologue(f.rates);
        let (ret_ty, value) = match f.name {
            "pose" => (pose_ty.clone(), pose_value(model, &body, &exprs.pose, &na)),
            "angles" => (
                quote!(#na::SVector<T, #n>),
                matrix_value(&body, &f.roots, n_joints, &na),
            ),
            "jacobian" | "jacobian_dot" | "jacobian_dot_with" => {
                (mat_ty.clone(), matrix_value(&body, &f.roots, rows, &na))
            }
            "pose_and_jacobian" | "pose_and_jacobian_with" => {
                let pose = pose_value(model, &body, &exprs.pose, &na);
                let jac = matrix_value(&body, &exprs.jacobian, rows, &na);
                (quote!((#pose_ty, #mat_ty)), quote!((#pose, #jac)))
            }
            "jacobian_partials" => {
                let mats = f
                    .roots
                    .chunks(rows * n_joints)
                    .map(|c| matrix_value(&body, c, rows, &na));
                (quote!([#mat_ty; #n]), quote!([#(#mats),*]))
            }
            _ => {
                let pose = pose_value(model, &body, &exprs.pose, &na);
                let jac = matrix_value(&body, &exprs.jacobian, rows, &na);
                let jac_dot = matrix_value(&body, &exprs.jacobian_dot, rows, &na);
                (
                    quote!(#krate::LegKinematics<T, #pose_ty, #m, #n>),
                    quote!(#krate::LegKinematics { pose: #pose, jacobian: #jac, jacobian_dot: #jac_dot }),
                )
            }
        };
        let mut doc = vec![f.summary.to_string()];
        if !f.formulas.is_empty() {
            doc.push(String::new());
            doc.extend(docs::formulas(
                g,
                &schedule,
                symbols,
                &exprs.labels,
                &f.formulas,
            ));
        }
        doc.push(String::new());
        doc.push(docs::counts(&schedule.counts));
        let doc = spaced(&doc);
        let fname = format_ident!("{}", f.name);
        let trig = f.trig_given.then(|| quote!(#sig_trig,));
        let args = if f.rates {
            quote!(#sig_q, #trig #sig_qd,)
        } else {
            quote!(#sig_q, #trig)
        };
        fns.push(quote! {
            #(#[doc = #doc])*
            #[inline]
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
            pub fn #fname<T: #na::RealField + Copy>(#args params: &#params_ty) -> #ret_ty {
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
        quote!(#krate::Joint { name: #jname, kind: #krate::JointKind::#kind, active: #active })
    });
    let n_active = model.joints.iter().filter(|j| j.active).count();
    let active_flags = model.joints.iter().map(|j| j.active);
    let revolute_flags = model.joints.iter().map(|j| j.kind == JointKind::Revolute);
    let name_str = name.to_string();
    let leg_doc = spaced(&leg_summary(model, symbols));
    let forward = |f: &str, rates: bool, ret: TokenStream| {
        let (trig, trig_call) = if f.ends_with("_with") {
            (quote!(#sig_trig,), quote!(trig,))
        } else {
            (TokenStream::new(), TokenStream::new())
        };
        let f = format_ident!("{}", f);
        let (args, call) = if rates {
            (quote!(#sig_q, #trig #sig_qd,), quote!(q, #trig_call q_dot,))
        } else {
            (quote!(#sig_q, #trig), quote!(q, #trig_call))
        };
        quote! {
            #[inline]
            fn #f<T: #na::RealField + Copy>(#args params: &Self::Params<T>) -> #ret {
                Self::#f(#call params)
            }
        }
    };
    let fwd = [
        forward("pose", false, pose_ty.clone()),
        forward("jacobian", false, mat_ty.clone()),
        forward("pose_and_jacobian", false, quote!((#pose_ty, #mat_ty))),
        forward("jacobian_partials", false, quote!([#mat_ty; #n])),
        forward("jacobian_dot", true, mat_ty.clone()),
        forward("angles", false, quote!(#na::SVector<T, #n>)),
        forward("pose_and_jacobian_with", false, quote!((#pose_ty, #mat_ty))),
        forward("jacobian_dot_with", true, mat_ty.clone()),
        forward(
            "kinematics",
            true,
            quote!(#krate::LegKinematics<T, #pose_ty, #m, #n>),
        ),
    ];
    // A closed-form inverse, for the chains that have one.
    let (closed_form, closed_form_fwd) = match closed_form::ups_inverse(model, &na) {
        Some(body) => (
            quote! {
                /// Inverse kinematics in closed form (a U-P-S chain): the
                /// joints that put the end frame at `target`, or `None` when
                /// the platform point is on the base point.
                #[inline]
                #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
                pub fn inverse_closed_form<T: #na::RealField + Copy>(
                    target: &#pose_ty,
                    params: &#params_ty,
                ) -> ::core::option::Option<#na::SVector<T, #n>> {
                    let _ = params;
                    #body
                }
            },
            quote! {
                #[inline]
                fn closed_form_inverse<T: #na::RealField + Copy>(
                    target: &#pose_ty,
                    params: &Self::Params<T>,
                ) -> ::core::option::Option<#na::SVector<T, #n>> {
                    Self::inverse_closed_form(target, params)
                }
            },
        ),
        None => (TokenStream::new(), TokenStream::new()),
    };
    quote! {
        #(#user_docs)*
        #(#[doc = #leg_doc])*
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
            #closed_form
        }

        impl #krate::Leg<#m, #n> for #name {
            type Space = #space;
            type Params<T: #na::RealField + Copy> = #params_ty;
            const NAME: &'static str = #name_str;
            const JOINTS: [#krate::Joint; #n] = [#(#joint_consts),*];
            const N_ACTIVE: usize = Self::N_ACTIVE;
            #(#fwd)*
            #closed_form_fwd
        }
    }
}

/// The functions of a leg, with their roots and doc formulas.
pub(crate) fn functions(model: &Model, e: &LegExprs, sym: &Symbols) -> Vec<Function> {
    let pose_labels: Vec<String> = match model.space {
        Space::Planar => vec!["x".into(), "y".into(), "φ".into()],
        Space::Spatial => {
            let mut l: Vec<String> = ["p_x", "p_y", "p_z"].map(String::from).to_vec();
            for i in 1..=3 {
                for j in 1..=3 {
                    l.push(format!("R_{i}{j}"));
                }
            }
            l
        }
    };
    let rows: Vec<String> = match model.space {
        Space::Planar => vec!["∂x".into(), "∂y".into(), "∂φ".into()],
        Space::Spatial => ["∂p_x", "∂p_y", "∂p_z", "ω_x", "ω_y", "ω_z"]
            .map(String::from)
            .to_vec(),
    };
    let m = rows.len();
    let jac_formulas: Vec<(String, ExprId)> = e
        .jacobian
        .iter()
        .enumerate()
        .filter(|(_, id)| !e.graph.is_const(**id, 0.0))
        .map(|(i, id)| {
            let (row, col) = (i % m, i / m);
            let joint = &sym.joints[col];
            let label = if row < 3 || model.space == Space::Planar {
                format!("{}/∂{joint}", rows[row])
            } else {
                format!("{}[{joint}]", rows[row])
            };
            (label, *id)
        })
        .collect();
    let mut pose_jacobian = e.pose.clone();
    pose_jacobian.extend(&e.jacobian);
    let mut fused = pose_jacobian.clone();
    fused.extend(&e.jacobian_dot);
    vec![
        Function {
            name: "pose",
            summary: "Forward kinematics `F(q)`: the pose of the leg's end frame in the base frame.",
            roots: e.pose.clone(),
            rates: false,
            trig_given: false,
            formulas: pose_labels
                .into_iter()
                .zip(e.pose.iter().copied())
                .collect(),
        },
        Function {
            name: "jacobian",
            summary: match model.space {
                Space::Planar => {
                    "The Jacobian `J(q) = ∂(x, y, φ)/∂q`. Entries not listed are zero."
                }
                Space::Spatial => {
                    "The Jacobian `J(q)`: rows 1-3 `∂p/∂q`, rows 4-6 the world-frame angular velocity of each joint. Entries not listed are zero."
                }
            },
            roots: e.jacobian.clone(),
            rates: false,
            trig_given: false,
            formulas: jac_formulas,
        },
        Function {
            name: "jacobian_partials",
            summary: "The partial derivatives `∂J/∂q_k`, one matrix per joint `k`, in joint order.",
            roots: e.partials.iter().flatten().copied().collect(),
            rates: false,
            trig_given: false,
            formulas: Vec::new(),
        },
        Function {
            name: "jacobian_dot",
            summary: "The time derivative `J̇(q, q̇) = Σ_k ∂J/∂q_k q̇_k`, contracted symbolically: no `∂J/∂q_k` is formed.",
            roots: e.jacobian_dot.clone(),
            rates: true,
            trig_given: false,
            formulas: Vec::new(),
        },
        Function {
            name: "pose_and_jacobian",
            summary: "Pose and `J` in one call, sharing every subexpression (one `sin_cos` per angle, not two).",
            roots: pose_jacobian.clone(),
            rates: false,
            trig_given: false,
            formulas: Vec::new(),
        },
        Function {
            name: "angles",
            summary: match model.space {
                Space::Planar => {
                    "The angle at each revolute joint whose sine and cosine the leg's functions take: the absolute angle of the frame the joint turns, constant rotations included (`0` at a prismatic joint). What the `_with` functions are given the sines and cosines of."
                }
                Space::Spatial => {
                    "The angle at each revolute joint whose sine and cosine the leg's functions take: the joint's own value (`0` at a prismatic joint). What the `_with` functions are given the sines and cosines of."
                }
            },
            roots: e.angle_values.clone(),
            rates: false,
            trig_given: false,
            formulas: e
                .angles
                .iter()
                .zip(&sym.joints)
                .filter_map(|(a, joint)| a.map(|a| (format!("φ[{joint}]"), a)))
                .collect(),
        },
        Function {
            name: "pose_and_jacobian_with",
            summary: "[`pose_and_jacobian`](Self::pose_and_jacobian) with the sines and cosines of the leg's [`angles`](Self::angles) given in `trig`: no `sin_cos` of them is called.",
            roots: pose_jacobian.clone(),
            rates: false,
            trig_given: true,
            formulas: Vec::new(),
        },
        Function {
            name: "jacobian_dot_with",
            summary: "[`jacobian_dot`](Self::jacobian_dot) with the sines and cosines of the leg's [`angles`](Self::angles) given in `trig`.",
            roots: e.jacobian_dot.clone(),
            rates: true,
            trig_given: true,
            formulas: Vec::new(),
        },
        Function {
            name: "kinematics",
            summary: "Pose, `J` and `J̇` in one call, sharing every subexpression.",
            roots: fused,
            rates: true,
            trig_given: false,
            formulas: Vec::new(),
        },
    ]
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
    quote! {
        #[doc = #doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #ty<T> {
            #(#fields)*
        }
    }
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
        let kind = if j.kind == JointKind::Revolute {
            "revolute"
        } else {
            "prismatic"
        };
        let act = if j.active { "active" } else { "passive" };
        lines.push(format!("- `{}` ({shown}): {kind}, {act}", j.name));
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
        return Err(syn::Error::new_spanned(
            &model.name,
            "the constants of this leg overflow `f64` once multiplied out; use smaller numbers",
        ));
    }
    Ok(())
}
