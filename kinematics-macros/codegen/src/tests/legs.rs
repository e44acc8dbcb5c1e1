//! The reference legs of the snapshot tests and the expansion benchmark.

use quote::quote;

pub(crate) fn paper_rpr() -> proc_macro2::TokenStream {
    quote! {
        /// The paper's R-P-R leg (docs/math.md, "The paper's example").
        pub planar leg PaperRpr {
            param bx, by, x1, x2, x3;
            translate(bx, by);
            revolute theta about z;
            translate(x1, 0.0);
            prismatic rho along x, active;
            translate(x2, 0.0);
            revolute psi about z;
            translate(x3, 0.0);
        }
    }
}

pub(crate) fn ups() -> proc_macro2::TokenStream {
    quote! {
        /// The U-P-S leg of a Stewart-Gough platform.
        pub spatial leg Ups {
            param bx, by, bz, px, py, pz;
            translate(bx, by, bz);
            revolute u1 about x;
            revolute u2 about y;
            prismatic d along z, active;
            revolute s1 about x;
            revolute s2 about y;
            revolute s3 about z;
            translate(-px, -py, -pz);
        }
    }
}

pub(crate) fn ur5() -> proc_macro2::TokenStream {
    quote! {
        /// A 6R arm with UR5 constants (standard DH, metres).
        pub spatial leg Ur5 {
            revolute q1 about z, active;
            translate(0, 0, 0.089159);
            rotate(x, pi / 2);
            revolute q2 about z, active;
            translate(-0.425, 0, 0);
            revolute q3 about z, active;
            translate(-0.39225, 0, 0);
            revolute q4 about z, active;
            translate(0, 0, 0.10915);
            rotate(x, pi / 2);
            revolute q5 about z, active;
            translate(0, 0, 0.09465);
            rotate(x, -pi / 2);
            revolute q6 about z, active;
            translate(0, 0, 0.0823);
        }
    }
}
