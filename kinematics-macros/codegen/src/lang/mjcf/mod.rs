//! A mechanism read from an MJCF (MuJoCo) file. MuJoCo writes a closed
//! loop as a tree of bodies plus `<equality>` constraints that join two of
//! its bodies: `<connect>` makes a point of each coincide, `<weld>` their
//! frames. A parallel mechanism's constraints all involve one body, its
//! platform; each leg is the tree's path from the base to a body
//! constrained to the platform (and, when the platform is itself on the
//! tree, the path to it). Each leg is written out as the leg language's
//! statements, as a typed leg would be, and the loops give the closure:
//!
//! - constraints that are all `connect`s at one point of the platform close
//!   on that point's position (`x, y, z`; planar `x, y`), and each leg ends
//!   at the point;
//! - otherwise the legs close on the platform's whole pose, and each leg
//!   ends at the platform's frame: through the weld's relative pose, or,
//!   for a `connect`, through a spherical joint at the point (three passive
//!   revolute joints about `x`, `y`, `z`; planar, one about `z`), which is
//!   the rotation the constraint leaves free.
//!
//! The active joints are those an `<actuator>` drives (docs/math.md, "A
//! mechanism from a body tree and its constraints"). Every token written
//! carries the span of the path literal, where any error points.

mod constraints;
mod legs;
mod reader;
mod tree;
mod writer;

use proc_macro2::{Ident, TokenStream};
use syn::LitStr;

use super::ast::Space;
use super::description::{list, parse_xml, read_text};
use super::rigid::Rigid;
use reader::Reader;
use tree::Model;

/// Where the mechanism comes from:
/// `from mjcf("path", base = "…", platform = "…")`, the last two optional.
pub(crate) struct MjcfSource {
    pub(crate) path: LitStr,
    pub(crate) base: Option<LitStr>,
    pub(crate) platform: Option<LitStr>,
}

/// One leg of the mechanism, as the leg language's statements.
pub(crate) struct MjcfLeg {
    pub(crate) name: Ident,
    /// What the leg is, for its doc comment.
    pub(crate) doc: String,
    pub(crate) statements: TokenStream,
    /// Each joint's value where the file draws the mechanism (MuJoCo's
    /// `qpos0`): a hinge's or slide's reference value, zero for the
    /// joints of a spherical one.
    pub(crate) home: Vec<f64>,
}

/// The legs and the closure rows they meet on.
pub(crate) struct MjcfMechanism {
    pub(crate) legs: Vec<MjcfLeg>,
    pub(crate) closure: &'static [&'static str],
}

pub(super) type Node<'a, 'i> = roxmltree::Node<'a, 'i>;

/// Reads `source` (relative to the crate's manifest directory) as the
/// mechanism `mechanism` in `space`.
pub(crate) fn read(
    source: &MjcfSource,
    mechanism: &Ident,
    space: Space,
) -> syn::Result<MjcfMechanism> {
    let text = read_text(&source.path)?;
    let doc = parse_xml(&text, &source.path)?;
    let reader = Reader::new(&doc, &source.path)?;
    let bodies = reader.bodies()?;
    let loops = reader.loops(&bodies)?;
    let actuated = reader.actuated(&bodies)?;
    let model = Model {
        reader: &reader,
        bodies: &bodies,
        loops: &loops,
    };
    model.mechanism(source, mechanism, space, &actuated)
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Motion {
    Hinge,
    Slide,
    Ball,
    Free,
}

/// A `<joint>` (or `<freejoint>`), in its body's frame.
pub(super) struct Joint<'a, 'i> {
    pub(super) name: Option<&'a str>,
    pub(super) motion: Motion,
    pub(super) pos: [f64; 3],
    pub(super) axis: [f64; 3],
    /// The travel, in radians or lengths.
    pub(super) range: Option<(f64, f64)>,
    /// The value at which the body is where the file places it.
    pub(super) reference: f64,
    pub(super) node: Node<'a, 'i>,
}

/// A `<body>` (the first, index 0, is the world).
pub(super) struct Body<'a, 'i> {
    pub(super) name: Option<&'a str>,
    pub(super) node: Node<'a, 'i>,
    pub(super) parent: Option<usize>,
    /// Its frame in its parent's, where the file places it.
    pub(super) place: Rigid,
    pub(super) joints: Vec<Joint<'a, 'i>>,
    /// Its named `<site>`s, in its frame.
    pub(super) sites: Vec<(&'a str, Rigid)>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Constraint {
    Connect,
    Weld,
}

/// One `<connect>` or `<weld>`: a frame on each of two bodies, which
/// coincide (`weld`) or whose origins do (`connect`).
pub(super) struct Loop<'a, 'i> {
    pub(super) kind: Constraint,
    pub(super) node: Node<'a, 'i>,
    pub(super) sides: [(usize, Rigid); 2],
}

/// `body`'s frame in the world's, where the file places it.
pub(super) fn world_pose(bodies: &[Body<'_, '_>], body: usize) -> Rigid {
    let mut pose = bodies[body].place;
    let mut at = bodies[body].parent;
    while let Some(i) = at {
        pose = bodies[i].place.then(&pose);
        at = bodies[i].parent;
    }
    pose
}

/// The bodies' names, for a message.
pub(super) fn body_list(bodies: &[Body<'_, '_>]) -> String {
    list(
        &bodies
            .iter()
            .filter_map(|b| b.name.map(str::to_owned))
            .collect::<Vec<_>>(),
    )
}
