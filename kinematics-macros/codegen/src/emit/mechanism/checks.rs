//! The compile-time checks of a mechanism: its counts, its legs' space,
//! and the working modes it sets.

use proc_macro2::TokenStream;
use quote::{quote, quote_spanned};

use super::Ctx;

impl Ctx<'_> {
    /// The compile-time checks of the declaration's counts, each a constant
    /// whose evaluation fails with the numbers that explain it, pointing at the
    /// part of the declaration it is about.
    ///
    /// With `R` closure equations for `NP` passive joints and `NA` actuators,
    /// the passive joints are determined only if `R ≥ NP`, and the platform
    /// has `NA − (R − NP)` degrees of freedom, which must cover the task rows.
    /// `R > NP` is redundant actuation: more actuators than degrees of
    /// freedom, which the runtime solves in least squares and reports.
    pub(super) fn checks(&self) -> TokenStream {
        let decl = self.mechanism.decl;
        let (pv, m) = (&self.pv, &self.m);
        let name = &decl.name.to_string();
        let mechanism = &decl.name;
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

    /// The working modes the declaration sets, leg by leg, over the legs'
    /// own: a statement each for `Mechanism::JOINTS`.
    pub(super) fn mode_overrides(&self) -> Vec<TokenStream> {
        let (krate, pv, m) = (self.krate, &self.pv, &self.m);
        let mut overrides = Vec::new();
        for (j, modes) in self.mechanism.decl.modes.iter().enumerate() {
            let (leg, offset, n) = (&self.legs[j], &self.offsets[j], &self.leg_n[j]);
            for (joint, sign) in modes {
                let branch = if sign == "negative" {
                    quote!(#krate::Branch::Negative)
                } else {
                    quote!(#krate::Branch::Positive)
                };
                let joint_name = joint.to_string();
                overrides.push(quote! {
                    joints = #pv::with_branch(joints, #offset, &<#leg as #krate::Leg<#m, #n>>::JOINTS, #joint_name, #branch);
                });
            }
        }
        overrides
    }

    /// A compile-time check for each working mode the declaration sets:
    /// its leg has the joint it names.
    pub(super) fn mode_checks(&self) -> TokenStream {
        let (krate, pv, m, name) = (self.krate, &self.pv, &self.m, self.name);
        let mut checks = Vec::new();
        for (j, modes) in self.mechanism.decl.modes.iter().enumerate() {
            let (leg, n) = (&self.legs[j], &self.leg_n[j]);
            let leg_name = quote!(#leg).to_string().replace(' ', "");
            for (joint, _) in modes {
                let joint_name = joint.to_string();
                let missing = format!(
                    "{name}: leg {} (`{leg_name}`) has no joint `{joint_name}`",
                    j + 1
                );
                checks.push(quote_spanned! {joint.span()=>
                    const _: () = if !#pv::has_joint(&<#leg as #krate::Leg<#m, #n>>::JOINTS, #joint_name) {
                        ::core::panic!("{}", #missing)
                    };
                });
            }
        }
        quote!(#(#checks)*)
    }
}
