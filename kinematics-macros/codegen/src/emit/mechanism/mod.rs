//! The items of one mechanism: the struct, its parameters, its sizes, the
//! types sized for it, its `Mechanism` and `Task` descriptions, the
//! compile-time checks of its counts and the hidden `Layout` the runtime's
//! algorithms evaluate its legs through. The algorithms live in the
//! runtime; the sizes are constant expressions of the legs' own constants,
//! checked by the compiler.

mod aliases;
mod checks;
mod layout;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use syn::{Ident, Index, Path};

use crate::model::{Mechanism, Space};

/// Every item of the mechanism `m`, in the order a reader meets them.
pub(crate) fn mechanism_items(m: &Mechanism<'_>) -> TokenStream {
    let decl = m.decl;
    if decl.legs.len() < 2 {
        // `check_mechanism` refuses this first; the guard keeps the
        // indexing below total.
        return syn::Error::new(
            decl.name.span(),
            "a parallel mechanism needs at least two legs",
        )
        .into_compile_error();
    }
    let c = Ctx::new(m);
    let (types, constants) = (c.types(), c.constants());
    let (checks, aliases) = (c.checks(), c.aliases());
    let (description, mode_checks) = (c.description(), c.mode_checks());
    let (task, layout) = (c.task(), c.layout());
    quote! {
        #types
        #constants
        #checks
        #aliases
        #description
        #mode_checks
        #task
        #layout
    }
}

/// What the items share: the paths, the mechanism's names and its sizes
/// as the constant expressions generated code writes them.
struct Ctx<'m> {
    mechanism: &'m Mechanism<'m>,
    krate: &'m Path,
    /// nalgebra and the runtime's hidden paths, through the crate.
    na: TokenStream,
    pv: TokenStream,
    name: &'m Ident,
    params: Ident,
    legs: &'m [Path],
    /// The pose rows of a leg (3 planar, 6 spatial).
    m: Literal,
    space: TokenStream,
    pose: TokenStream,
    /// `K, NC, NA, NP, R`, and each alone, as `{ Name::… }`.
    sizes: TokenStream,
    kk: TokenStream,
    nc: TokenStream,
    na_: TokenStream,
    np_: TokenStream,
    r: TokenStream,
    /// Each leg's first joint in `q_c`, and its slot in `q_c`, `q_a`, `q_p`.
    offsets: Vec<TokenStream>,
    slots: Vec<TokenStream>,
    idx: Vec<Index>,
    /// Each leg's joints, `{ Leg::N_JOINTS }`.
    leg_n: Vec<TokenStream>,
}

impl<'m> Ctx<'m> {
    fn new(m: &'m Mechanism<'m>) -> Self {
        let decl = m.decl;
        let krate = &m.krate;
        let pv = quote!(#krate::__private);
        let name = &decl.name;
        let legs = decl.legs.as_slice();
        let (space, pose) = match decl.space {
            Space::Planar => (quote!(Planar), quote!(#krate::PlanarPose<T>)),
            Space::Spatial => (quote!(Spatial), quote!(#krate::SpatialPose<T>)),
        };
        let offsets = (0..legs.len())
            .map(|i| {
                let before = &legs[..i];
                quote!(0 #(+ #before::N_JOINTS)*)
            })
            .collect();
        // Each leg's first joint in q_c, q_a and q_p, from the joints and
        // active joints of the legs before it.
        let slots = (0..legs.len())
            .map(|i| {
                let before = &legs[..i];
                quote!(#pv::LegSlot::after(0 #(+ #before::N_JOINTS)*, 0 #(+ #before::N_ACTIVE)*))
            })
            .collect();
        Ctx {
            mechanism: m,
            krate,
            na: quote!(#krate::__private::nalgebra),
            pv,
            name,
            params: format_ident!("{}Params", name),
            legs,
            m: Literal::usize_unsuffixed(decl.space.task_rows()),
            space,
            pose,
            sizes: quote!({ #name::CLOSURE_ROWS }, { #name::N_JOINTS }, { #name::N_ACTIVE }, { #name::N_PASSIVE }, { #name::CLOSURE_EQUATIONS }),
            kk: quote!({ #name::CLOSURE_ROWS }),
            nc: quote!({ #name::N_JOINTS }),
            na_: quote!({ #name::N_ACTIVE }),
            np_: quote!({ #name::N_PASSIVE }),
            r: quote!({ #name::CLOSURE_EQUATIONS }),
            offsets,
            slots,
            idx: (0..legs.len()).map(Index::from).collect(),
            leg_n: legs.iter().map(|l| quote!({ #l::N_JOINTS })).collect(),
        }
    }

    /// The mechanism's unit struct and its parameter tuple, each leg's
    /// parameter type spanned at the leg's name in `legs:`, so that a leg
    /// of the wrong space is reported there.
    fn types(&self) -> TokenStream {
        let (krate, na, name, params, m) = (self.krate, &self.na, self.name, &self.params, &self.m);
        let (vis, attrs) = (&self.mechanism.decl.vis, &self.mechanism.docs);
        let param_fields = self.legs.iter().zip(&self.leg_n).map(|(leg, n)| {
            quote::quote_spanned! {syn::spanned::Spanned::span(leg)=>
                pub <#leg as #krate::Leg<#m, #n>>::Params<T>
            }
        });
        let params_doc =
            format!(" Run-time geometry of [`{name}`]: each leg's parameters, in leg order.");
        let serde_params = self.serde_params();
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
        }
    }

    /// The mechanism's sizes as associated constants.
    fn constants(&self) -> TokenStream {
        let (name, legs, pv) = (self.name, self.legs, &self.pv);
        let nl = Literal::usize_unsuffixed(legs.len());
        let k = Literal::usize_unsuffixed(self.mechanism.rows.closure.len());
        let nt = Literal::usize_unsuffixed(self.mechanism.rows.task.len());
        quote! {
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
        }
    }

    /// `BlockColumns` (each leg's passive columns, for the block QR) and
    /// the `Mechanism` description: names, joints with the declaration's
    /// working modes, rows, and whether the task-space path serves it.
    fn description(&self) -> TokenStream {
        let (krate, na, pv, name, legs) = (self.krate, &self.na, &self.pv, self.name, self.legs);
        let (sizes, nc, kk, m, leg_n) = (&self.sizes, &self.nc, &self.kk, &self.m, &self.leg_n);
        let (params, pose, space, offsets) = (&self.params, &self.pose, &self.space, &self.offsets);
        let nl = Literal::usize_unsuffixed(legs.len());
        let name_str = name.to_string();
        let closure_rows = self
            .mechanism
            .rows
            .closure
            .iter()
            .map(|&t| Literal::usize_unsuffixed(t));
        // Whether the legs meet on position rows only (x, y, and in space z).
        let position = match self.mechanism.decl.space {
            Space::Planar => 2,
            Space::Spatial => 3,
        };
        let position_rows = self.mechanism.rows.closure.iter().all(|&r| r < position);
        let mode_overrides = self.mode_overrides();
        quote! {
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
        }
    }

    /// The rows the controller commands.
    fn task(&self) -> TokenStream {
        let (krate, name) = (self.krate, self.name);
        let task_rows = self
            .mechanism
            .rows
            .task
            .iter()
            .map(|&t| Literal::usize_unsuffixed(t));
        quote! {
            impl #krate::Task<{ #name::TASK_ROWS }> for #name {
                const TASK: [usize; #name::TASK_ROWS] = [#(#task_rows),*];
            }
        }
    }
}

/// `Name::home()`, the joints where the file draws the mechanism, and
/// the parameters (none) as `Default`.
pub(crate) fn home(
    decl: &crate::lang::mechanism::MechanismDecl,
    krate: &Path,
    home: &[f64],
) -> TokenStream {
    let name = &decl.name;
    let na = quote!(#krate::__private::nalgebra);
    let joints = format_ident!("{}Joints", name);
    let n = home.len();
    let params = format_ident!("{}Params", name);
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
