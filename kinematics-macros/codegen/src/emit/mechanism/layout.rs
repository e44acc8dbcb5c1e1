//! The hidden `Layout` of a mechanism: the few functions, written for its
//! legs, through which the runtime's algorithms evaluate them in place.

use proc_macro2::TokenStream;
use quote::quote;

use super::Ctx;

impl Ctx<'_> {
    /// `impl Layout for Name`.
    pub(super) fn layout(&self) -> TokenStream {
        let Ctx {
            pv, name, sizes, ..
        } = self;
        let (closure, actuators) = (self.closure_fns(), self.actuator_fns());
        let (poses, legs) = (self.pose_fns(), self.leg_fns());
        quote! {
            impl #pv::Layout<#sizes> for #name {
                #closure
                #actuators
                #poses
                #legs
            }
        }
    }

    /// The closure and its rates, assembled leg by leg, and the legs' angles.
    fn closure_fns(&self) -> TokenStream {
        let Ctx {
            krate,
            na,
            pv,
            params,
            legs,
            sizes,
            nc,
            kk,
            r,
            na_,
            np_,
            m,
            pose,
            offsets,
            slots,
            idx,
            leg_n,
            ..
        } = self;
        let (first, rest) = (&legs[0], &legs[1..]);
        let (first_n, first_offset, first_slot) = (&leg_n[0], &offsets[0], &slots[0]);
        let (rest_n, rest_offsets, rest_idx) = (&leg_n[1..], &offsets[1..], &idx[1..]);
        let rest_slots = &slots[1..];
        quote! {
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

        }
    }

    /// The closure error, and the actuators at a platform pose from the legs' closed forms.
    fn actuator_fns(&self) -> TokenStream {
        let Ctx {
            krate,
            na,
            params,
            legs,
            sizes,
            nc,
            kk,
            na_,
            m,
            pose,
            space,
            slots,
            idx,
            leg_n,
            ..
        } = self;
        let nl = proc_macro2::Literal::usize_unsuffixed(legs.len());
        quote! {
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

        }
    }

    /// The platform pose moved along the closure rows, their magnitudes, and whether a pose is finite.
    fn pose_fns(&self) -> TokenStream {
        let Ctx {
            krate,
            na,
            sizes,
            kk,
            m,
            pose,
            ..
        } = self;
        quote! {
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

        }
    }

    /// Each leg's own inverse kinematics, its first non-finite parameter, and the worst-conditioned leg.
    fn leg_fns(&self) -> TokenStream {
        let Ctx {
            krate,
            na,
            pv,
            params,
            legs,
            sizes,
            nc,
            kk,
            m,
            pose,
            offsets,
            idx,
            leg_n,
            ..
        } = self;
        quote! {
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
