//! The types sized for a mechanism, and `serde` for its parameters.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::Ctx;

impl Ctx<'_> {
    /// The types sized for this mechanism, named after it (`ThreeRprJoints<T>`,
    /// `ThreeRprTracker<T>`, …), so that no user spells a size list.
    pub(super) fn aliases(&self) -> TokenStream {
        let (krate, na, sizes, pose) = (self.krate, &self.na, &self.sizes, &self.pose);
        let (name, vis) = (self.name, &self.mechanism.decl.vis);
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

    /// `serde` for the parameters, with the runtime's `serde` feature: a list
    /// of the legs' parameters, in leg order. The field types are not named
    /// (the impls hold for each leg's own), so that a leg of the wrong space is
    /// reported once, at the struct.
    pub(super) fn serde_params(&self) -> TokenStream {
        let (krate, na, params, idx) = (self.krate, &self.na, &self.params, &self.idx);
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
}
