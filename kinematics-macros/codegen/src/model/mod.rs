//! The validated model of a leg: its space, parameters, joints and the chain
//! of elementary transforms, with every axis a unit vector and every constant
//! checked. Built from the AST by [`check`](mod@check); it holds no tokens but names.
//!
//! This layer knows what is meaningful, not how kinematics is computed.

mod attributes;
mod check;
mod consts;
mod errors;
mod frame;
mod joint;
mod mechanism;

use syn::{Attribute, Ident, Path, Visibility};

pub(crate) use crate::lang::ast::{JointKind, Space};
pub(crate) use attributes::{attributes, crate_path};
pub(crate) use check::check;
pub(crate) use consts::Const;
pub(crate) use errors::Errors;
pub(crate) use mechanism::{Mechanism, check_mechanism, mechanism_attributes};

/// One joint of the leg, in chain order.
pub(crate) struct Joint {
    pub(crate) name: Ident,
    pub(crate) kind: JointKind,
    pub(crate) active: bool,
    /// The working mode the joint keeps, when declared.
    pub(crate) branch: Option<Branch>,
    /// Its travel `(lower, upper)`, when declared.
    pub(crate) limits: Option<(f64, f64)>,
}

/// A declared working mode: the joint's value (prismatic) or sine
/// (revolute) keeps this sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Branch {
    Positive,
    Negative,
}

/// A unit axis, fixed at expansion.
pub(crate) type Axis = [f64; 3];

/// One elementary transform of the chain, applied in the frame the previous
/// ones leave.
pub(crate) enum Element {
    /// Joint `index` of [`Model::joints`] about or along `axis`.
    Joint { index: usize, axis: Axis },
    /// A constant translation (`z` is zero for planar legs).
    Translate([Const; 3]),
    /// A constant rotation about `axis` by `angle`.
    Rotate { axis: Axis, angle: Const },
}

/// A leg declaration that passed every check.
pub(crate) struct Model {
    pub(crate) name: Ident,
    pub(crate) vis: Visibility,
    /// The user's doc comments, passed through to the leg type.
    pub(crate) docs: Vec<Attribute>,
    /// Path of the facade (or runtime) crate in generated code.
    pub(crate) krate: Path,
    pub(crate) space: Space,
    pub(crate) params: Vec<Ident>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) chain: Vec<Element>,
}

/// The most joints one leg may have: beyond this the generated partials grow
/// past what is reasonable to compile, and no real leg needs more.
pub(crate) const MAX_JOINTS: usize = 12;
