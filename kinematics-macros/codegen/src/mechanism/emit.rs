//! The items of one mechanism: the struct, its parameters, its sizes, its
//! `Mechanism` description and the hidden `Layout` the runtime's algorithms
//! evaluate its legs through.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};
use syn::Index;

use super::parse::{MechanismDecl, Rows};
use crate::model::Space;

pub(crate) fn emit(decl: &MechanismDecl, rows: &Rows) -> TokenStream {
    let krate = &decl.krate;
    let na = quote!(#krate::__private::nalgebra);
    let pv = quote!(#krate::__private);
    let (name, vis, attrs) = (&decl.name, &decl.vis, &decl.attrs);
    let params = format_ident!("{}Params", name);
    let legs = &decl.legs;
    if legs.len() < 2 {
        // `check` refuses this first; the guard keeps the indexing below total.
        return syn::Error::new(name.span(), "a parallel mechanism needs at least two legs")
            .into_compile_error();
    }
    let nl = Literal::usize_unsuffixed(legs.len());
    let k = Literal::usize_unsuffixed(rows.closure.len());
    let nt = Literal::usize_unsuffixed(rows.task.len());
    let m = Literal::usize_unsuffixed(decl.space.task_rows());
    let (space, pose) = match decl.space {
        Space::Planar => (quote!(Planar), quote!(#krate::PlanarPose<T>)),
        Space::Spatial => (quote!(Spatial), quote!(#krate::SpatialPose<T>)),
    };
    let sizes = quote!({ #name::CLOSURE_ROWS }, { #name::N_JOINTS }, { #name::N_ACTIVE }, { #name::N_PASSIVE }, { #name::CLOSURE_EQUATIONS });
    let nc = quote!({ #name::N_JOINTS });
    let kk = quote!({ #name::CLOSURE_ROWS });
    let r = quote!({ #name::CLOSURE_EQUATIONS });
    let offsets: Vec<TokenStream> = (0..legs.len())
        .map(|i| {
            let before = &legs[..i];
            quote!(0 #(+ #before::N_JOINTS)*)
        })
        .collect();
    // Each leg's first joint in q_c, q_a and q_p, from the joints and
    // active joints of the legs before it.
    let slots: Vec<TokenStream> = (0..legs.len())
        .map(|i| {
            let before = &legs[..i];
            quote!(#pv::LegSlot::after(0 #(+ #before::N_JOINTS)*, 0 #(+ #before::N_ACTIVE)*))
        })
        .collect();
    let idx: Vec<Index> = (0..legs.len()).map(Index::from).collect();
    let leg_n: Vec<TokenStream> = legs.iter().map(|l| quote!({ #l::N_JOINTS })).collect();
    // Working modes set in the declaration, leg by leg, over the legs' own.
    let (mut mode_overrides, mut mode_checks) = (Vec::new(), Vec::new());
    for (j, modes) in decl.modes.iter().enumerate() {
        let (leg, offset, n) = (&legs[j], &offsets[j], &leg_n[j]);
        let leg_name = quote!(#leg).to_string().replace(' ', "");
        for (joint, sign) in modes {
            let branch = if sign == "negative" {
                quote!(#krate::Branch::Negative)
            } else {
                quote!(#krate::Branch::Positive)
            };
            let joint_name = joint.to_string();
            let missing = format!(
                "{name}: leg {} (`{leg_name}`) has no joint `{joint_name}`",
                j + 1
            );
            mode_overrides.push(quote! {
                joints = #pv::with_branch(joints, #offset, &<#leg as #krate::Leg<#m, #n>>::JOINTS, #joint_name, #branch);
            });
            mode_checks.push(quote_spanned! {joint.span()=>
                const _: () = if !#pv::has_joint(&<#leg as #krate::Leg<#m, #n>>::JOINTS, #joint_name) {
                    ::core::panic!("{}", #missing)
                };
            });
        }
    }
    let na_ = quote!({ #name::N_ACTIVE });
    let np_ = quote!({ #name::N_PASSIVE });
    let (first, rest) = (&legs[0], &legs[1..]);
    let first_n = &leg_n[0];
    let first_offset = &offsets[0];
    let first_slot = &slots[0];
    let rest_n = &leg_n[1..];
    let rest_offsets = &offsets[1..];
    let rest_slots = &slots[1..];
    let rest_idx = &idx[1..];
    let closure_rows = rows.closure.iter().map(|&t| Literal::usize_unsuffixed(t));
    let task_rows = rows.task.iter().map(|&t| Literal::usize_unsuffixed(t));
    // Whether the legs meet on position rows only (x, y, and in space z).
    let position = match decl.space {
        Space::Planar => 2,
        Space::Spatial => 3,
    };
    let position_rows = rows.closure.iter().all(|&r| r < position);
    let name_str = name.to_string();
    let aliases = aliases(decl, &sizes, &pose);
    let checks = checks(decl, &name_str, &pv);
    // Each leg's parameter type, spanned at the leg's name in `legs:`, so
    // that a leg of the wrong space is reported there.
    let param_fields = legs.iter().zip(&leg_n).map(|(leg, n)| {
        quote_spanned! {syn::spanned::Spanned::span(leg)=>
            pub <#leg as #krate::Leg<#m, #n>>::Params<T>
        }
    });
    let params_doc =
        format!(" Run-time geometry of [`{name}`]: each leg's parameters, in leg order.");
    let serde_params = serde_params(decl, &params, &idx);
    quote! {
        #(#attrs)*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;

        #[doc = #params_doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params<T: #na::RealField + Copy>(
            #(#param_fields),*
        );

        #serde_params

        impl #name {
            /// Number of legs.
            pub const N_LEGS: usize = #nl;
            /// All joints, `n_c`.
            pub const N_JOINTS: usize = 0 #(+ #legs::N_JOINTS)*;
            /// Active joints, `n_a`.
            pub const N_ACTIVE: usize = 0 #(+ #legs::N_ACTIVE)*;
            /// Passive joints, `n_p`.
            pub const N_PASSIVE: usize = Self::N_JOINTS - Self::N_ACTIVE;
            /// Closure rows: the rows of the platform pose the legs meet on
            /// (rows of `J_c`).
            pub const CLOSURE_ROWS: usize = #k;
            /// Closure equations: the closure rows for each leg after the first.
            pub const CLOSURE_EQUATIONS: usize = #k * (#nl - 1);
            /// Task rows: the closure rows the controller commands.
            pub const TASK_ROWS: usize = #nt;
            const ACTIVE_FLAGS: [bool; #name::N_JOINTS] = #pv::concat_flags::<{ #name::N_JOINTS }>(&[#(&#legs::ACTIVE),*]);
            const REVOLUTE_FLAGS: [bool; #name::N_JOINTS] = #pv::concat_flags::<{ #name::N_JOINTS }>(&[#(&#legs::REVOLUTE),*]);
        }

        #checks

        #aliases

        impl #pv::BlockColumns for #name {
            const COLUMNS: &'static [usize] = &[#(#legs::N_JOINTS.saturating_sub(#legs::N_ACTIVE)),*];
        }

        impl #krate::Mechanism<#sizes> for #name {
            type Params<T: #na::RealField + Copy> = #params<T>;
            type Pose<T: #na::RealField + Copy> = #pose;
            const NAME: &'static str = #name_str;
            const SPACE: #krate::SpaceKind = #krate::SpaceKind::#space;
            const N_LEGS: usize = #nl;
            const ACTIVE: [usize; #name::N_ACTIVE] = #pv::indices::<#nc, { #name::N_ACTIVE }>(&#name::ACTIVE_FLAGS, true);
            const PASSIVE: [usize; #name::N_PASSIVE] = #pv::indices::<#nc, { #name::N_PASSIVE }>(&#name::ACTIVE_FLAGS, false);
            const CLOSURE: [usize; #name::CLOSURE_ROWS] = [#(#closure_rows),*];
            const REVOLUTE: [bool; #name::N_JOINTS] = #name::REVOLUTE_FLAGS;
            const JOINTS: [#krate::Joint; #name::N_JOINTS] = {
                #[allow(unused_mut)]
                let mut joints = #pv::concat_joints::<{ #name::N_JOINTS }>(&[#(&<#legs as #krate::Leg<#m, #leg_n>>::JOINTS),*]);
                #(#mode_overrides)*
                joints
            };
            const LEG_OFFSETS: &'static [usize] = &[#(#offsets),*];
            const TASK_SPACE: bool = true #(&& #krate::closed_form::task_space_leg(
                &<#legs as #krate::Leg<#m, #leg_n>>::JOINTS,
                <#legs as #krate::Leg<#m, #leg_n>>::CLOSED_FORM,
                <#legs as #krate::Leg<#m, #leg_n>>::DISTANCE_JOINT,
                #kk,
                #position_rows,
            ))*;
        }

        #(#mode_checks)*

        impl #krate::Task<{ #name::TASK_ROWS }> for #name {
            const TASK: [usize; #name::TASK_ROWS] = [#(#task_rows),*];
        }

        impl #pv::Layout<#sizes> for #name {
            fn fill_closure<T: #na::RealField + Copy>(
                q_c: &#na::SVector<T, #nc>,
                trig: &#krate::JointTrig<T, #nc>,
                params: &#params<T>,
                c: &mut #krate::Closure<T, #pose, #kk, #na_, #np_, #r>,
            ) {
                let task = <Self as #krate::Mechanism<#sizes>>::CLOSURE;
                c.add_leg::<#first, #m, #first_n>(
                    0, &#pv::slice::<T, #first_n, #nc>(q_c, #first_offset), &#pv::slice_trig::<T, #first_n, #nc>(trig, #first_offset), #first_slot, &params.0, &task,
                );
                #(c.add_leg::<#rest, #m, #rest_n>(
                    #rest_idx, &#pv::slice::<T, #rest_n, #nc>(q_c, #rest_offsets), &#pv::slice_trig::<T, #rest_n, #nc>(trig, #rest_offsets), #rest_slots, &params.#rest_idx, &task,
                );)*
            }

            fn fill_rates<T: #na::RealField + Copy>(
                q_c: &#na::SVector<T, #nc>,
                trig: &#krate::JointTrig<T, #nc>,
                q_c_dot: &#na::SVector<T, #nc>,
                dq_c: &#na::SMatrix<T, #nc, #na_>,
                params: &#params<T>,
            ) -> #krate::ClosureRates<T, #kk, #na_, #r> {
                let task = <Self as #krate::Mechanism<#sizes>>::CLOSURE;
                type Rates<T> = #krate::ClosureRates<T, #kk, #na_, #r>;
                let first = Rates::<T>::leg_share::<#first, #m, #first_n, #nc>(q_c, trig, q_c_dot, dq_c, #first_offset, &params.0, &task);
                let others = [#(Rates::<T>::leg_share::<#rest, #m, #rest_n, #nc>(q_c, trig, q_c_dot, dq_c, #rest_offsets, &params.#rest_idx, &task)),*];
                Rates::<T>::assemble(&first, &others)
            }

            fn leg_angles<T: #na::RealField + Copy>(
                q_c: &#na::SVector<T, #nc>,
                params: &#params<T>,
            ) -> #na::SVector<T, #nc> {
                let mut angles = #na::SVector::<T, #nc>::zeros();
                #(#pv::put::<T, #leg_n, #nc>(
                    &mut angles, #offsets, &<#legs as #krate::Leg<#m, #leg_n>>::angles(&#pv::slice::<T, #leg_n, #nc>(q_c, #offsets), &params.#idx),
                );)*
                angles
            }

            fn closure_error<T: #na::RealField + Copy>(target: &#pose, actual: &#pose) -> #na::SVector<T, #kk> {
                let e = <#pose as #krate::TaskPose<T, #m>>::error(target, actual);
                let task = <Self as #krate::Mechanism<#sizes>>::CLOSURE;
                #na::SVector::from_fn(|i, _| e[task[i]])
            }

            type LegInverses<T: #na::RealField + Copy> =
                [::core::option::Option<#krate::closed_form::LegInverse<T>>; #nl];

            #[inline]
            fn leg_inverses<T: #na::RealField + Copy>(params: &#params<T>) -> Self::LegInverses<T> {
                [#(<#legs as #krate::Leg<#m, #leg_n>>::leg_inverse(&params.#idx)),*]
            }

            #[inline]
            fn actuators_at<T: #na::RealField + Copy>(
                pose: &#pose,
                q_a: &#na::SVector<T, #na_>,
                params: &#params<T>,
                inverses: &Self::LegInverses<T>,
                out: &mut [::core::option::Option<#krate::closed_form::Actuator<T>>; #na_],
            ) {
                let (position, rotation) = <#krate::#space as #krate::TaskSpace<#m>>::frame(pose);
                let joints = &<Self as #krate::Mechanism<#sizes>>::JOINTS;
                #(#krate::__private::leg_actuator::<#legs, T, #m, #leg_n, #nc, #na_>(
                    &position, &rotation, #slots, joints, &params.#idx, inverses[#idx].as_ref(), q_a, out,
                );)*
            }

            fn closure_moved<T: #na::RealField + Copy>(pose: &#pose, step: &#na::SVector<T, #kk>) -> #pose {
                let mut full = #na::SVector::<T, #m>::zeros();
                for (&row, &v) in <Self as #krate::Mechanism<#sizes>>::CLOSURE.iter().zip(step.iter()) {
                    if let ::core::option::Option::Some(slot) = full.get_mut(row) {
                        *slot = v;
                    }
                }
                <#pose as #krate::TaskPose<T, #m>>::moved(pose, &full)
            }

            fn closure_magnitudes<T: #na::RealField + Copy>(pose: &#pose) -> #na::SVector<T, #kk> {
                let full = <#pose as #krate::TaskPose<T, #m>>::magnitudes(pose);
                let rows = &<Self as #krate::Mechanism<#sizes>>::CLOSURE;
                #na::SVector::<T, #kk>::from_fn(|k, _| {
                    rows.get(k).and_then(|&row| full.get(row)).copied().unwrap_or_else(T::zero)
                })
            }

            fn pose_finite<T: #na::RealField + Copy>(pose: &#pose) -> bool {
                <#pose as #krate::TaskPose<T, #m>>::is_finite(pose)
            }

            fn solve_each_leg<T: #na::RealField + Copy>(
                target: &#pose,
                q_c: &mut #na::SVector<T, #nc>,
                params: &#params<T>,
                options: &#krate::IkOptions<T>,
            ) -> #krate::LegsIk<T> {
                let task = <Self as #krate::Mechanism<#sizes>>::CLOSURE;
                let mut summary = #krate::LegsIk::new();
                let joints = &<Self as #krate::Mechanism<#sizes>>::JOINTS;
                #(summary.add(#idx, &#pv::leg_ik::<#legs, T, #m, #leg_n, #nc, #kk>(target, q_c, #offsets, joints, &params.#idx, &task, options));)*
                summary
            }

            fn non_finite_parameter<T: #na::RealField + Copy>(
                params: &#params<T>,
            ) -> ::core::option::Option<(usize, &'static str)> {
                #(
                    if let ::core::option::Option::Some(name) =
                        <#legs as #krate::Leg<#m, #leg_n>>::non_finite_parameter::<T>(&params.#idx)
                    {
                        return ::core::option::Option::Some((#idx, name));
                    }
                )*
                ::core::option::Option::None
            }

            fn worst_leg<T: #na::RealField + Copy>(
                q_c: &#na::SVector<T, #nc>,
                params: &#params<T>,
            ) -> #krate::LegConditioning<T> {
                let task = <Self as #krate::Mechanism<#sizes>>::CLOSURE;
                let all = [#(#pv::leg_jacobian_conditioning::<#legs, T, #m, #leg_n, #nc, #kk>(q_c, #offsets, &params.#idx, &task)),*];
                #pv::worst_of(&all)
            }
        }
    }
}

/// The compile-time checks of the declaration's counts, each a constant
/// whose evaluation fails with the numbers that explain it, pointing at the
/// part of the declaration it is about.
///
/// With `R` closure equations for `NP` passive joints and `NA` actuators,
/// the passive joints are determined only if `R ≥ NP`, and the platform
/// has `NA − (R − NP)` degrees of freedom, which must cover the task rows.
/// `R > NP` is redundant actuation: more actuators than degrees of
/// freedom, which the runtime solves in least squares and reports.
/// `serde` for the parameters, with the runtime's `serde` feature: a list
/// of the legs' parameters, in leg order. The field types are not named
/// (the impls hold for each leg's own), so that a leg of the wrong space is
/// reported once, at the struct.
fn serde_params(decl: &MechanismDecl, params: &syn::Ident, idx: &[Index]) -> TokenStream {
    let krate = &decl.krate;
    let na = quote!(#krate::__private::nalgebra);
    let serde = quote!(#krate::__private::serde);
    let n = Literal::usize_unsuffixed(idx.len());
    let vars: Vec<syn::Ident> = (0..idx.len()).map(|i| format_ident!("leg{}", i)).collect();
    let at = (0..idx.len()).map(Literal::usize_unsuffixed);
    let expecting = format!("the parameters of {} legs", idx.len());
    quote! {
        #krate::__with_serde! {
            impl<T: #na::RealField + Copy + #serde::Serialize> #serde::Serialize for #params<T> {
                fn serialize<S: #serde::Serializer>(
                    &self,
                    serializer: S,
                ) -> ::core::result::Result<S::Ok, S::Error> {
                    use #serde::ser::SerializeTuple as _;
                    let mut legs = serializer.serialize_tuple(#n)?;
                    #(legs.serialize_element(&self.#idx)?;)*
                    legs.end()
                }
            }

            impl<'de, T: #na::RealField + Copy + #serde::Deserialize<'de>> #serde::Deserialize<'de>
                for #params<T>
            {
                fn deserialize<D: #serde::Deserializer<'de>>(
                    deserializer: D,
                ) -> ::core::result::Result<Self, D::Error> {
                    struct Legs<T>(::core::marker::PhantomData<T>);
                    impl<'de, T: #na::RealField + Copy + #serde::Deserialize<'de>> #serde::de::Visitor<'de>
                        for Legs<T>
                    {
                        type Value = #params<T>;
                        fn expecting(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                            f.write_str(#expecting)
                        }
                        fn visit_seq<A: #serde::de::SeqAccess<'de>>(
                            self,
                            mut seq: A,
                        ) -> ::core::result::Result<Self::Value, A::Error> {
                            #(
                                let #vars = seq.next_element()?.ok_or_else(|| {
                                    <A::Error as #serde::de::Error>::invalid_length(#at, &self)
                                })?;
                            )*
                            ::core::result::Result::Ok(#params(#(#vars),*))
                        }
                    }
                    deserializer.deserialize_tuple(#n, Legs(::core::marker::PhantomData))
                }
            }
        }
    }
}

fn checks(decl: &MechanismDecl, name: &str, pv: &TokenStream) -> TokenStream {
    let mechanism = &decl.name;
    let m = Literal::usize_unsuffixed(decl.space.task_rows());
    let space = decl.space.keyword();
    // The panic's span is where the compiler reports the failed constant.
    let fail = |span: proc_macro2::Span, parts: TokenStream| {
        quote_spanned! {span=>
            ::core::panic!("{}", #pv::Message::new() #parts .as_str())
        }
    };
    let legs_span = decl.legs_kw.span();
    let closure_span = decl.closure.as_ref().map_or(legs_span, |(kw, _)| kw.span());
    let undetermined = fail(
        closure_span,
        quote! {
            .text(#name).text(": ").number(equations).text(" closure equations for ").number(passive)
            .text(" passive joints (each leg after the first closes on the ").number(rows)
            .text(" closure rows), so the passive joints are not determined: each spare one is a")
            .text(" motion that moves nothing, such as a rod between two spherical joints spinning")
            .text(" about its own axis; declare one end of such a rod a universal joint (two")
            .text(" revolute joints across the rod)")
        },
    );
    let too_few = fail(
        decl.task_kw.span(),
        quote! {
            .text(#name).text(": ").number(freedom)
            .text(if freedom == 1 { " degree" } else { " degrees" }).text(" of freedom (")
            .number(active).text(" actuators, ").number(equations).text(" closure equations for ")
            .number(passive).text(" passive joints) for ").number(task).text(" task rows")
        },
    );
    // Counted only when every leg is of the mechanism's space: otherwise
    // that is the error, and the counts mean nothing.
    let legs = &decl.legs;
    let counts = quote! {
        let (equations, passive, active, task) = (
            #mechanism::CLOSURE_EQUATIONS,
            #mechanism::N_PASSIVE,
            #mechanism::N_ACTIVE,
            #mechanism::TASK_ROWS,
        );
        let rows = #mechanism::CLOSURE_ROWS;
        let freedom = (active + passive).saturating_sub(equations);
        let space_ok = true #(&& #legs::TASK_ROWS == #m)*;
    };
    let mut out = quote_spanned! {closure_span=>
        #[allow(unused_variables)]
        const _: () = {
            #counts
            if space_ok && equations < passive {
                #undetermined
            }
        };
    };
    out.extend(quote_spanned! {decl.task_kw.span()=>
        #[allow(unused_variables)]
        const _: () = {
            #counts
            if space_ok && equations >= passive && freedom < task {
                #too_few
            }
        };
    });
    let wrong_space = format!("{name}: every leg of a {space} mechanism must be {space}");
    for (j, leg) in decl.legs.iter().enumerate() {
        let span = syn::spanned::Spanned::span(leg);
        out.extend(quote_spanned! {span=>
            const _: () = assert!(#leg::TASK_ROWS == #m, #wrong_space);
        });
        if j == 0 {
            continue;
        }
        // Leg j > 1's passive columns of B_p are zero outside its own row
        // block: more of them than the block has rows are never determined.
        let leg_name = quote!(#leg).to_string().replace(' ', "");
        let crowded = fail(
            span,
            quote! {
                .text(#name).text(": leg ").number(#j + 1).text(" (`").text(#leg_name).text("`) has ")
                .number(passive).text(" passive joints for the ").number(rows)
                .text(" closure rows it meets the others on, so they are never determined")
            },
        );
        out.extend(quote_spanned! {span=>
            const _: () = {
                let (passive, rows) =
                    (#leg::N_JOINTS.saturating_sub(#leg::N_ACTIVE), #mechanism::CLOSURE_ROWS);
                if passive > rows {
                    #crowded
                }
            };
        });
    }
    out
}

/// The types sized for this mechanism, named after it (`ThreeRprJoints<T>`,
/// `ThreeRprTracker<T>`, …), so that no user spells a size list.
fn aliases(decl: &MechanismDecl, sizes: &TokenStream, pose: &TokenStream) -> TokenStream {
    let krate = &decl.krate;
    let (name, vis) = (&decl.name, &decl.vis);
    let na = quote!(#krate::__private::nalgebra);
    let (k, nc, na_, np) = (
        quote!({ #name::CLOSURE_ROWS }),
        quote!({ #name::N_JOINTS }),
        quote!({ #name::N_ACTIVE }),
        quote!({ #name::N_PASSIVE }),
    );
    let r = quote!({ #name::CLOSURE_EQUATIONS });
    let nt = quote!({ #name::TASK_ROWS });
    let table: [(&str, &str, TokenStream); 19] = [
        (
            "Joints",
            "All joints `q_c` (active and passive, leg by leg)",
            quote!(#na::SVector<T, #nc>),
        ),
        (
            "ActiveJoints",
            "The active joints `q_a` (or their rates, or torques)",
            quote!(#na::SVector<T, #na_>),
        ),
        (
            "PassiveJoints",
            "The passive joints `q_p`",
            quote!(#na::SVector<T, #np>),
        ),
        (
            "ClosureVector",
            "A vector on the closure rows (`ẋ` of the platform, `x ⊖ y`)",
            quote!(#na::SVector<T, #k>),
        ),
        (
            "TaskVector",
            "A vector on the task rows (the reference's `ẋ`, `Δx`, a weight per row)",
            quote!(#na::SVector<T, #nt>),
        ),
        (
            "Closure",
            "The loop closure (`r`, `B_a`, `B_p`, `W_a`, `W_p`)",
            quote!(#krate::Closure<T, #pose, #k, #na_, #np, #r>),
        ),
        (
            "ForwardKinematics",
            "A forward kinematics answer",
            quote!(#krate::ForwardKinematics<T, #pose, #nc>),
        ),
        (
            "TaskSpaceFk",
            "An answer of forward kinematics on the pose",
            quote!(#krate::TaskSpaceFk<T, #pose, #k, #na_>),
        ),
        (
            "TaskSpaceDifferential",
            "`J_c` and `J̇_c` from forward kinematics on the pose",
            quote!(#krate::TaskSpaceDifferential<T, #k, #na_>),
        ),
        (
            "InverseKinematics",
            "An inverse kinematics answer",
            quote!(#krate::InverseKinematics<T, #nc, #na_>),
        ),
        (
            "Differential",
            "`∂q_p/∂q_a`, `J_c` and `J̇_c`",
            quote!(#krate::Differential<T, #k, #na_, #np>),
        ),
        (
            "JointState",
            "The joint state `(q_a, q̇_a, q̈_a)` N1 takes",
            quote!(#krate::control::JointState<T, #na_>),
        ),
        (
            "Reference",
            "An operational-space reference `(x, ẋ, ẍ)`",
            quote!(#krate::control::Reference<T, #pose, #nt>),
        ),
        (
            "ControlOptions",
            "The settings of the control step",
            quote!(#krate::control::ControlOptions<T, #nt>),
        ),
        (
            "ForwardBlock",
            "N1's output",
            quote!(#krate::control::ForwardBlock<T, #pose, #k, #nc, #na_, #np>),
        ),
        (
            "ControlStep",
            "One control step's output",
            quote!(#krate::control::ControlStep<T, #pose, #k, #nc, #na_, #np, #nt>),
        ),
        (
            "Tracker",
            "N1 across the cycles of a control loop",
            quote!(#krate::Tracker<#name, T, #sizes>),
        ),
        (
            "PoseBlock",
            "N1's output on the pose",
            quote!(#krate::control::PoseBlock<T, #pose, #k, #na_>),
        ),
        (
            "PoseTracker",
            "N1 on the pose across the cycles of a control loop",
            quote!(#krate::control::PoseTracker<#name, T, #sizes>),
        ),
    ];
    let items = table.iter().map(|(suffix, what, ty)| {
        let alias = format_ident!("{}{}", name, suffix);
        let doc = format!(" {what}, sized for [`{name}`].");
        quote! {
            #[doc = #doc]
            #[allow(dead_code)]
            #vis type #alias<T> = #ty;
        }
    });
    quote!(#(#items)*)
}
