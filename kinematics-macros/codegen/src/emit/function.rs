//! The functions every leg gets, as one table that emission, the `Leg`
//! impl, the stub after an error and the operation counts all read: each
//! function's name, what it takes, what it returns and which expressions it
//! is made of.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use syn::Path;

use crate::expr::ExprId;
use crate::expr::print::Symbols;
use crate::kin::LegExprs;
use crate::model::{Model, Space};

/// One generated function of a leg.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum LegFn {
    Pose,
    Jacobian,
    JacobianPartials,
    JacobianDot,
    PoseAndJacobian,
    Angles,
    PoseAndJacobianWith,
    JacobianDotWith,
    Kinematics,
}

/// What a function returns.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Output {
    /// The leg's pose.
    Pose,
    /// One `m × n` matrix.
    Matrix,
    /// `n` matrices `m × n`, `∂J/∂q_k`.
    Partials,
    /// An `n`-vector, one entry per joint.
    JointVector,
    /// The pose and `J`.
    PoseAndJacobian,
    /// Pose, `J` and `J̇` (the runtime's `LegKinematics`).
    Kinematics,
}

impl LegFn {
    /// Every function, in the order the leg type's inherent `impl` lists
    /// them.
    pub(crate) const ALL: [LegFn; 9] = [
        LegFn::Pose,
        LegFn::Jacobian,
        LegFn::JacobianPartials,
        LegFn::JacobianDot,
        LegFn::PoseAndJacobian,
        LegFn::Angles,
        LegFn::PoseAndJacobianWith,
        LegFn::JacobianDotWith,
        LegFn::Kinematics,
    ];

    /// Every function, in the order the runtime's `Leg` trait declares them
    /// (the order of the generated `impl Leg`).
    pub(crate) const IN_LEG_TRAIT: [LegFn; 9] = [
        LegFn::Pose,
        LegFn::Jacobian,
        LegFn::PoseAndJacobian,
        LegFn::JacobianPartials,
        LegFn::JacobianDot,
        LegFn::Angles,
        LegFn::PoseAndJacobianWith,
        LegFn::JacobianDotWith,
        LegFn::Kinematics,
    ];

    /// The function's name in generated code.
    pub(crate) fn name(self) -> &'static str {
        match self {
            LegFn::Pose => "pose",
            LegFn::Jacobian => "jacobian",
            LegFn::JacobianPartials => "jacobian_partials",
            LegFn::JacobianDot => "jacobian_dot",
            LegFn::PoseAndJacobian => "pose_and_jacobian",
            LegFn::Angles => "angles",
            LegFn::PoseAndJacobianWith => "pose_and_jacobian_with",
            LegFn::JacobianDotWith => "jacobian_dot_with",
            LegFn::Kinematics => "kinematics",
        }
    }

    /// The name as an identifier.
    pub(crate) fn ident(self) -> Ident {
        format_ident!("{}", self.name())
    }

    /// Whether it takes the joint rates `q_dot`.
    pub(crate) fn takes_rates(self) -> bool {
        matches!(
            self,
            LegFn::JacobianDot | LegFn::JacobianDotWith | LegFn::Kinematics
        )
    }

    /// Whether it takes the sines and cosines of the leg's angles
    /// (`trig: &JointTrig<T, N>`) instead of computing them.
    pub(crate) fn takes_trig(self) -> bool {
        matches!(self, LegFn::PoseAndJacobianWith | LegFn::JacobianDotWith)
    }

    /// What it returns.
    pub(crate) fn output(self) -> Output {
        match self {
            LegFn::Pose => Output::Pose,
            LegFn::Jacobian | LegFn::JacobianDot | LegFn::JacobianDotWith => Output::Matrix,
            LegFn::JacobianPartials => Output::Partials,
            LegFn::Angles => Output::JointVector,
            LegFn::PoseAndJacobian | LegFn::PoseAndJacobianWith => Output::PoseAndJacobian,
            LegFn::Kinematics => Output::Kinematics,
        }
    }

    /// The first paragraph of its rustdoc.
    pub(crate) fn summary(self, space: Space) -> &'static str {
        match (self, space) {
            (LegFn::Pose, _) => {
                "Forward kinematics `F(q)`: the pose of the leg's end frame in the base frame."
            }
            (LegFn::Jacobian, Space::Planar) => {
                "The Jacobian `J(q) = ∂(x, y, φ)/∂q`. Entries not listed are zero."
            }
            (LegFn::Jacobian, Space::Spatial) => {
                "The Jacobian `J(q)`: rows 1-3 `∂p/∂q`, rows 4-6 the world-frame angular velocity of each joint. Entries not listed are zero."
            }
            (LegFn::JacobianPartials, _) => {
                "The partial derivatives `∂J/∂q_k`, one matrix per joint `k`, in joint order."
            }
            (LegFn::JacobianDot, _) => {
                "The time derivative `J̇(q, q̇) = Σ_k ∂J/∂q_k q̇_k`, contracted symbolically: no `∂J/∂q_k` is formed."
            }
            (LegFn::PoseAndJacobian, _) => {
                "Pose and `J` in one call, sharing every subexpression (one `sin_cos` per angle, not two)."
            }
            (LegFn::Angles, Space::Planar) => {
                "The angle at each revolute joint whose sine and cosine the leg's functions take: the absolute angle of the frame the joint turns, constant rotations included (`0` at a prismatic joint). What the `_with` functions are given the sines and cosines of."
            }
            (LegFn::Angles, Space::Spatial) => {
                "The angle at each revolute joint whose sine and cosine the leg's functions take: the joint's own value (`0` at a prismatic joint). What the `_with` functions are given the sines and cosines of."
            }
            (LegFn::PoseAndJacobianWith, _) => {
                "[`pose_and_jacobian`](Self::pose_and_jacobian) with the sines and cosines of the leg's [`angles`](Self::angles) given in `trig`: no `sin_cos` of them is called."
            }
            (LegFn::JacobianDotWith, _) => {
                "[`jacobian_dot`](Self::jacobian_dot) with the sines and cosines of the leg's [`angles`](Self::angles) given in `trig`."
            }
            (LegFn::Kinematics, _) => "Pose, `J` and `J̇` in one call, sharing every subexpression.",
        }
    }

    /// The expressions it returns, in the order its value lists them.
    pub(crate) fn roots(self, e: &LegExprs) -> Vec<ExprId> {
        match self {
            LegFn::Pose => e.pose.clone(),
            LegFn::Jacobian => e.jacobian.clone(),
            LegFn::JacobianPartials => e.partials.iter().flatten().copied().collect(),
            LegFn::JacobianDot | LegFn::JacobianDotWith => e.jacobian_dot.clone(),
            LegFn::PoseAndJacobian | LegFn::PoseAndJacobianWith => {
                e.pose.iter().chain(&e.jacobian).copied().collect()
            }
            LegFn::Angles => e.angle_values.clone(),
            LegFn::Kinematics => e
                .pose
                .iter()
                .chain(&e.jacobian)
                .chain(&e.jacobian_dot)
                .copied()
                .collect(),
        }
    }

    /// The formulas its rustdoc shows (label, expression); none for the
    /// functions made of the others' parts, and for the big derivative
    /// tensors.
    pub(crate) fn formulas(
        self,
        model: &Model,
        e: &LegExprs,
        sym: &Symbols,
    ) -> Vec<(String, ExprId)> {
        match self {
            LegFn::Pose => pose_labels(model.space)
                .into_iter()
                .zip(e.pose.iter().copied())
                .collect(),
            LegFn::Jacobian => jacobian_formulas(model, e, sym),
            LegFn::Angles => e
                .angles
                .iter()
                .zip(&sym.joints)
                .filter_map(|(a, joint)| a.map(|a| (format!("φ[{joint}]"), a)))
                .collect(),
            _ => Vec::new(),
        }
    }
}

/// The labels of the pose's components in the docs.
fn pose_labels(space: Space) -> Vec<String> {
    match space {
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
    }
}

/// The non-zero entries of `J`, labelled by row and joint.
fn jacobian_formulas(model: &Model, e: &LegExprs, sym: &Symbols) -> Vec<(String, ExprId)> {
    let rows: Vec<String> = match model.space {
        Space::Planar => vec!["∂x".into(), "∂y".into(), "∂φ".into()],
        Space::Spatial => ["∂p_x", "∂p_y", "∂p_z", "ω_x", "ω_y", "ω_z"]
            .map(String::from)
            .to_vec(),
    };
    let m = rows.len();
    e.jacobian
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
        .collect()
}

/// The types of one leg's functions in generated code: what each takes and
/// returns.
pub(crate) struct Signatures {
    krate: Path,
    na: TokenStream,
    n: Literal,
    m: Literal,
    pose: TokenStream,
}

impl Signatures {
    /// For a leg of `joints` joints in `space`, generated against `krate`.
    pub(crate) fn new(krate: &Path, space: Space, joints: usize) -> Self {
        let pose = match space {
            Space::Planar => quote!(#krate::PlanarPose<T>),
            Space::Spatial => quote!(#krate::SpatialPose<T>),
        };
        Signatures {
            krate: krate.clone(),
            na: quote!(#krate::__private::nalgebra),
            n: Literal::usize_unsuffixed(joints),
            m: Literal::usize_unsuffixed(space.task_rows()),
            pose,
        }
    }

    /// An `m × n` matrix type.
    pub(crate) fn matrix(&self) -> TokenStream {
        let (na, m, n) = (&self.na, &self.m, &self.n);
        quote!(#na::SMatrix<T, #m, #n>)
    }

    /// What `f` returns.
    pub(crate) fn returns(&self, f: LegFn) -> TokenStream {
        let (krate, na, m, n, pose) = (&self.krate, &self.na, &self.m, &self.n, &self.pose);
        let mat = self.matrix();
        match f.output() {
            Output::Pose => pose.clone(),
            Output::Matrix => mat,
            Output::Partials => quote!([#mat; #n]),
            Output::JointVector => quote!(#na::SVector<T, #n>),
            Output::PoseAndJacobian => quote!((#pose, #mat)),
            Output::Kinematics => quote!(#krate::LegKinematics<T, #pose, #m, #n>),
        }
    }

    /// The arguments of `f` before `params`: `q`, then `trig` and `q_dot`
    /// where it takes them.
    pub(crate) fn args(&self, f: LegFn) -> TokenStream {
        let (krate, na, n) = (&self.krate, &self.na, &self.n);
        let trig = f
            .takes_trig()
            .then(|| quote!(trig: &#krate::JointTrig<T, #n>,));
        let rates = f
            .takes_rates()
            .then(|| quote!(q_dot: &#na::SVector<T, #n>,));
        quote!(q: &#na::SVector<T, #n>, #trig #rates)
    }

    /// The same arguments passed on, in a call.
    pub(crate) fn call(&self, f: LegFn) -> TokenStream {
        let trig = f.takes_trig().then(|| quote!(trig,));
        let rates = f.takes_rates().then(|| quote!(q_dot,));
        quote!(q, #trig #rates)
    }

    /// A value of what `f` returns with every entry zero (the base frame
    /// for a pose): the body of a stub.
    pub(crate) fn zero(&self, f: LegFn) -> TokenStream {
        let (krate, na, n) = (&self.krate, &self.na, &self.n);
        let pose = quote!(::core::default::Default::default());
        let mat = quote!(#na::SMatrix::zeros());
        match f.output() {
            Output::Pose => pose,
            Output::Matrix => mat,
            Output::Partials => quote!([#na::SMatrix::zeros(); #n]),
            Output::JointVector => quote!(#na::SVector::zeros()),
            Output::PoseAndJacobian => quote!((#pose, #mat)),
            Output::Kinematics => quote!(#krate::LegKinematics {
                pose: #pose,
                jacobian: #mat,
                jacobian_dot: #mat,
            }),
        }
    }
}
