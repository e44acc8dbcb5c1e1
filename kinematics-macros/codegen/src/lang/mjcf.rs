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

use std::collections::HashMap;

use proc_macro2::{Delimiter, Ident, Span, TokenStream, TokenTree};
use syn::LitStr;

use super::ast::Space;
use super::description::{
    group, identifier, list, number_tokens, numbers, numbers_of, parse_xml, place, punct,
    read_text, word,
};
use super::rigid::{self, Rigid};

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

type Node<'a, 'i> = roxmltree::Node<'a, 'i>;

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

/// One `<default>` class: the class it inherits from and its `<joint>`.
struct Class<'a, 'i> {
    parent: Option<&'a str>,
    joint: Option<Node<'a, 'i>>,
}

/// The file, with the `<compiler>` settings and `<default>` classes that
/// the reading of its elements depends on.
struct Reader<'a, 'i> {
    doc: &'a roxmltree::Document<'i>,
    file: String,
    at: Span,
    /// `<compiler angle="degree">` (MuJoCo's default) or `"radian"`.
    degrees: bool,
    /// `<compiler eulerseq>`: lower case about the moving axes, upper case
    /// about the fixed ones.
    eulerseq: [char; 3],
    /// `<compiler autolimits>`: a joint with a `range` is limited.
    autolimits: bool,
    classes: HashMap<&'a str, Class<'a, 'i>>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Motion {
    Hinge,
    Slide,
    Ball,
    Free,
}

/// A `<joint>` (or `<freejoint>`), in its body's frame.
struct Joint<'a, 'i> {
    name: Option<&'a str>,
    motion: Motion,
    pos: [f64; 3],
    axis: [f64; 3],
    /// The travel, in radians or lengths.
    range: Option<(f64, f64)>,
    /// The value at which the body is where the file places it.
    reference: f64,
    node: Node<'a, 'i>,
}

/// A `<body>` (the first, index 0, is the world).
struct Body<'a, 'i> {
    name: Option<&'a str>,
    node: Node<'a, 'i>,
    parent: Option<usize>,
    /// Its frame in its parent's, where the file places it.
    place: Rigid,
    joints: Vec<Joint<'a, 'i>>,
    /// Its named `<site>`s, in its frame.
    sites: Vec<(&'a str, Rigid)>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Constraint {
    Connect,
    Weld,
}

/// One `<connect>` or `<weld>`: a frame on each of two bodies, which
/// coincide (`weld`) or whose origins do (`connect`).
struct Loop<'a, 'i> {
    kind: Constraint,
    node: Node<'a, 'i>,
    sides: [(usize, Rigid); 2],
}

impl<'a, 'i> Reader<'a, 'i> {
    fn new(doc: &'a roxmltree::Document<'i>, path: &LitStr) -> syn::Result<Self> {
        let mut reader = Reader {
            doc,
            file: path.value(),
            at: path.span(),
            degrees: true,
            eulerseq: ['x', 'y', 'z'],
            autolimits: true,
            classes: HashMap::new(),
        };
        let root = doc.root_element();
        if !root.has_tag_name("mujoco") {
            return Err(reader.fail(root, "an MJCF file's root element is <mujoco>"));
        }
        for node in root.children().filter(|n| n.is_element()) {
            match node.tag_name().name() {
                "compiler" => reader.compiler(node)?,
                "default" => reader.class(node, None)?,
                "include" => {
                    return Err(reader.fail(
                        node,
                        "included files are not read: write the model out in one file",
                    ));
                }
                _ => {}
            }
        }
        Ok(reader)
    }

    /// An error about `node`: `file:line: <tag name="…">: what`.
    fn fail(&self, node: Node<'_, '_>, what: impl std::fmt::Display) -> syn::Error {
        syn::Error::new(
            self.at,
            format!("{}: {what}", place(self.doc, node, &self.file)),
        )
    }

    /// The value of `attribute` on `node`, which must be one of `choices`.
    fn choice(
        &self,
        node: Node<'_, '_>,
        attribute: &str,
        choices: &[&'static str],
    ) -> syn::Result<Option<&'static str>> {
        let Some(value) = node.attribute(attribute) else {
            return Ok(None);
        };
        match choices.iter().find(|c| **c == value) {
            Some(c) => Ok(Some(*c)),
            None => Err(self.fail(
                node,
                format!(
                    "{attribute}=\"{value}\" is not one of {}",
                    choices
                        .iter()
                        .map(|c| format!("\"{c}\""))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )),
        }
    }

    fn compiler(&mut self, node: Node<'a, 'i>) -> syn::Result<()> {
        if let Some(angle) = self.choice(node, "angle", &["degree", "radian"])? {
            self.degrees = angle == "degree";
        }
        if let Some(seq) = node.attribute("eulerseq") {
            let chars: Vec<char> = seq.chars().collect();
            match <[char; 3]>::try_from(chars.as_slice()) {
                Ok(c) if c.iter().all(|c| "xyzXYZ".contains(*c)) => self.eulerseq = c,
                _ => {
                    return Err(self.fail(
                        node,
                        format!("eulerseq=\"{seq}\" is not three of x, y, z, X, Y, Z"),
                    ));
                }
            }
        }
        if let Some(autolimits) = self.choice(node, "autolimits", &["true", "false"])? {
            self.autolimits = autolimits == "true";
        }
        Ok(())
    }

    /// A `<default>` element and the classes nested in it.
    fn class(&mut self, node: Node<'a, 'i>, parent: Option<&'a str>) -> syn::Result<()> {
        let name = node.attribute("class").unwrap_or("main");
        let joint = node.children().find(|n| n.has_tag_name("joint"));
        if self.classes.insert(name, Class { parent, joint }).is_some() {
            return Err(self.fail(node, format!("class `{name}` is defined twice")));
        }
        for child in node.children().filter(|n| n.has_tag_name("default")) {
            self.class(child, Some(name))?;
        }
        Ok(())
    }

    /// The `N` numbers of `attribute` on `node`, if it has it.
    fn numbers<const N: usize>(
        &self,
        node: Node<'_, '_>,
        attribute: &str,
    ) -> syn::Result<Option<[f64; N]>> {
        numbers_of::<N>(self.doc, node, attribute, &self.file, self.at)
    }

    /// An angle as the file writes it, in radians.
    fn angle(&self, value: f64) -> f64 {
        if self.degrees {
            value.to_radians()
        } else {
            value
        }
    }

    /// The frame `node` (a body, frame or site) places in its parent's:
    /// `pos` and one of `quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`.
    fn pose(&self, node: Node<'_, '_>) -> syn::Result<Rigid> {
        let p = self.numbers::<3>(node, "pos")?.unwrap_or([0.0; 3]);
        let given: Vec<&str> = ["quat", "axisangle", "euler", "xyaxes", "zaxis"]
            .into_iter()
            .filter(|a| node.attribute(*a).is_some())
            .collect();
        if given.len() > 1 {
            return Err(self.fail(
                node,
                format!(
                    "its orientation is given {} ways ({}): give one",
                    given.len(),
                    given.join(", ")
                ),
            ));
        }
        let zero = |what: &str| self.fail(node, format!("its {what} is zero"));
        let r = match given.first().copied() {
            None => Rigid::IDENTITY.r,
            Some("quat") => {
                let q = self
                    .numbers::<4>(node, "quat")?
                    .unwrap_or([1.0, 0.0, 0.0, 0.0]);
                rigid::from_quaternion(q).ok_or_else(|| zero("quat"))?
            }
            Some("axisangle") => {
                let [x, y, z, a] = self.numbers::<4>(node, "axisangle")?.unwrap_or_default();
                let axis = rigid::unit([x, y, z]).ok_or_else(|| zero("axisangle's axis"))?;
                rigid::about(axis, self.angle(a))
            }
            Some("euler") => {
                let angles = self.numbers::<3>(node, "euler")?.unwrap_or_default();
                let mut r = Rigid::IDENTITY.r;
                for (c, a) in self.eulerseq.iter().zip(angles) {
                    let axis = match c.to_ascii_lowercase() {
                        'x' => [1.0, 0.0, 0.0],
                        'y' => [0.0, 1.0, 0.0],
                        _ => [0.0, 0.0, 1.0],
                    };
                    let turn = rigid::about(axis, self.angle(a));
                    r = if c.is_ascii_lowercase() {
                        rigid::mul(&r, &turn)
                    } else {
                        rigid::mul(&turn, &r)
                    };
                }
                r
            }
            Some("xyaxes") => {
                let v = self.numbers::<6>(node, "xyaxes")?.unwrap_or_default();
                let x = rigid::unit([v[0], v[1], v[2]]).ok_or_else(|| zero("x axis"))?;
                let y = [v[3], v[4], v[5]];
                let along = rigid::dot(x, y);
                let y = rigid::unit([
                    y[0] - along * x[0],
                    y[1] - along * x[1],
                    y[2] - along * x[2],
                ])
                .ok_or_else(|| self.fail(node, "its y axis is zero or along its x axis"))?;
                rigid::from_columns(x, y, rigid::cross(x, y))
            }
            Some(_) => {
                let z = self.numbers::<3>(node, "zaxis")?.unwrap_or_default();
                let z = rigid::unit(z).ok_or_else(|| zero("zaxis"))?;
                // The least rotation that takes z to it.
                let axis = rigid::cross([0.0, 0.0, 1.0], z);
                match rigid::unit(axis) {
                    Some(axis) => rigid::about(
                        axis,
                        rigid::norm(&rigid::cross([0.0, 0.0, 1.0], z)).atan2(z[2]),
                    ),
                    None if z[2] > 0.0 => Rigid::IDENTITY.r,
                    None => rigid::about([1.0, 0.0, 0.0], std::f64::consts::PI),
                }
            }
        };
        Ok(Rigid { r, p })
    }

    /// `attribute` of a joint, from the joint or else its class and the
    /// classes that one inherits from; with the element that gave it.
    fn joint_attribute(
        &self,
        joint: Node<'a, 'i>,
        class: &'a str,
        attribute: &str,
    ) -> Option<Node<'a, 'i>> {
        if joint.attribute(attribute).is_some() {
            return Some(joint);
        }
        let mut class = Some(class);
        while let Some(name) = class {
            let c = self.classes.get(name)?;
            if let Some(j) = c.joint.filter(|j| j.attribute(attribute).is_some()) {
                return Some(j);
            }
            class = c.parent;
        }
        None
    }

    /// The `N` numbers of a joint's `attribute`, from the joint or its
    /// classes (`joint_attribute`).
    fn joint_numbers<const N: usize>(
        &self,
        joint: Node<'a, 'i>,
        class: &'a str,
        attribute: &str,
    ) -> syn::Result<Option<[f64; N]>> {
        match self.joint_attribute(joint, class, attribute) {
            Some(node) => self.numbers::<N>(node, attribute),
            None => Ok(None),
        }
    }

    /// The elements in each `<tag>` section of the file (`<equality>`,
    /// `<actuator>`).
    fn section(&self, tag: &'static str) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
        self.doc
            .root_element()
            .children()
            .filter(move |n| n.has_tag_name(tag))
            .flat_map(|e| e.children().filter(|n| n.is_element()))
    }

    /// A `<joint>` or `<freejoint>` under `frame` in its body.
    fn joint(
        &self,
        node: Node<'a, 'i>,
        class: &'a str,
        frame: &Rigid,
    ) -> syn::Result<Joint<'a, 'i>> {
        let class = node.attribute("class").unwrap_or(class);
        if !self.classes.contains_key(class) && class != "main" {
            return Err(self.fail(node, format!("no <default class=\"{class}\"> is defined")));
        }
        let value = |attribute: &str| {
            self.joint_attribute(node, class, attribute)
                .and_then(|n| n.attribute(attribute).map(|v| (v, n)))
        };
        let motion = if node.has_tag_name("freejoint") {
            Motion::Free
        } else {
            match value("type").map_or("hinge", |(v, _)| v) {
                "hinge" => Motion::Hinge,
                "slide" => Motion::Slide,
                "ball" => Motion::Ball,
                "free" => Motion::Free,
                other => return Err(self.fail(node, format!("unknown joint type `{other}`"))),
            }
        };
        let numbers = |attribute| self.joint_numbers(node, class, attribute);
        let pos = numbers("pos")?.unwrap_or([0.0; 3]);
        let axis = numbers("axis")?.unwrap_or([0.0, 0.0, 1.0]);
        let axis = match motion {
            Motion::Hinge | Motion::Slide => {
                rigid::unit(axis).ok_or_else(|| self.fail(node, "its axis is zero"))?
            }
            Motion::Ball | Motion::Free => axis,
        };
        let in_angles = |v: f64| {
            if motion == Motion::Hinge {
                self.angle(v)
            } else {
                v
            }
        };
        let reference = self
            .joint_numbers::<1>(node, class, "ref")?
            .map_or(0.0, |[v]| in_angles(v));
        let range = self
            .joint_numbers::<2>(node, class, "range")?
            .map(|[lower, upper]| (in_angles(lower), in_angles(upper)));
        let limited = match value("limited") {
            Some((_, n)) => self.choice(n, "limited", &["true", "false", "auto"])?,
            None => None,
        };
        let limited = match limited {
            Some("true") => true,
            Some("false") => false,
            _ => self.autolimits && range.is_some(),
        };
        let range = match (limited, range, motion) {
            (false, _, _) | (_, _, Motion::Ball | Motion::Free) => None,
            (true, None, _) => return Err(self.fail(node, "it is limited but gives no range")),
            (true, Some((lower, upper)), _) if lower >= upper => {
                return Err(self.fail(
                    node,
                    format!("its range is empty or in the wrong order: {lower} ≥ {upper}"),
                ));
            }
            (true, range, _) => range,
        };
        Ok(Joint {
            name: node.attribute("name"),
            motion,
            pos: frame.apply(pos),
            axis: frame.apply_rotation(axis),
            range,
            reference,
            node,
        })
    }

    /// Every body of the file, the world first.
    fn bodies(&self) -> syn::Result<Vec<Body<'a, 'i>>> {
        let root = self.doc.root_element();
        let worlds: Vec<Node<'a, 'i>> = root
            .children()
            .filter(|n| n.has_tag_name("worldbody"))
            .collect();
        let Some(&first) = worlds.first() else {
            return Err(self.fail(root, "the file has no <worldbody>"));
        };
        let mut bodies = vec![Body {
            name: Some("world"),
            node: first,
            parent: None,
            place: Rigid::IDENTITY,
            joints: Vec::new(),
            sites: Vec::new(),
        }];
        for world in worlds {
            self.walk(world, 0, Rigid::IDENTITY, "main", &mut bodies)?;
        }
        Ok(bodies)
    }

    /// The elements under `node`, which belong to body `body`, placed by
    /// `frame` in it (the `<frame>`s between them).
    fn walk(
        &self,
        node: Node<'a, 'i>,
        body: usize,
        frame: Rigid,
        childclass: &'a str,
        bodies: &mut Vec<Body<'a, 'i>>,
    ) -> syn::Result<()> {
        for child in node.children().filter(|n| n.is_element()) {
            let class = child.attribute("childclass").unwrap_or(childclass);
            match child.tag_name().name() {
                "body" => {
                    let place = frame.then(&self.pose(child)?);
                    bodies.push(Body {
                        name: child.attribute("name"),
                        node: child,
                        parent: Some(body),
                        place,
                        joints: Vec::new(),
                        sites: Vec::new(),
                    });
                    self.walk(child, bodies.len() - 1, Rigid::IDENTITY, class, bodies)?;
                }
                "frame" => {
                    let inner = frame.then(&self.pose(child)?);
                    self.walk(child, body, inner, class, bodies)?;
                }
                "joint" | "freejoint" if body == 0 => {
                    return Err(self.fail(child, "the world body has no joints"));
                }
                "joint" | "freejoint" => {
                    let joint = self.joint(child, childclass, &frame)?;
                    bodies[body].joints.push(joint);
                }
                "site" => {
                    if let Some(name) = child.attribute("name") {
                        let at = frame.then(&self.pose(child)?);
                        bodies[body].sites.push((name, at));
                    }
                }
                tag @ ("include" | "replicate" | "attach") => {
                    return Err(self.fail(
                        child,
                        format!("<{tag}> is not read: write the model out in one file"),
                    ));
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// The body named `name`, or an error listing the bodies: at `node`,
    /// the element that names it, or (`None`) at the declaration's.
    fn body_named(
        &self,
        bodies: &[Body<'_, '_>],
        name: &str,
        node: Option<Node<'_, '_>>,
        role: &str,
    ) -> syn::Result<usize> {
        bodies
            .iter()
            .position(|b| b.name == Some(name))
            .ok_or_else(|| {
                let what = format!(
                    "no body is named `{name}` (the {role}); the bodies are {}",
                    body_list(bodies)
                );
                match node {
                    Some(node) => self.fail(node, what),
                    None => syn::Error::new(self.at, format!("in `{}`, {what}", self.file)),
                }
            })
    }

    /// The body a site named `name` is on, and its frame there.
    fn site_named(
        &self,
        bodies: &[Body<'_, '_>],
        name: &str,
        node: Node<'_, '_>,
    ) -> syn::Result<(usize, Rigid)> {
        bodies
            .iter()
            .enumerate()
            .find_map(|(i, b)| {
                b.sites
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map(|(_, at)| (i, *at))
            })
            .ok_or_else(|| self.fail(node, format!("no site is named `{name}`")))
    }

    /// The `<connect>` and `<weld>` constraints, with the frames that
    /// coincide on each side.
    fn loops(&self, bodies: &[Body<'a, 'i>]) -> syn::Result<Vec<Loop<'a, 'i>>> {
        let mut loops = Vec::new();
        for node in self.section("equality") {
            let kind = match node.tag_name().name() {
                "connect" => Constraint::Connect,
                "weld" => Constraint::Weld,
                tag @ ("joint" | "tendon" | "flex" | "distance") => {
                    return Err(self.fail(
                        node,
                        format!(
                            "a <{tag}> equality couples {tag}s, which a mechanism's loops do not: its loops are <connect> and <weld> constraints between bodies"
                        ),
                    ));
                }
                _ => continue,
            };
            if node.attribute("active") == Some("false") {
                continue;
            }
            let sides = if let Some(site1) = node.attribute("site1") {
                let Some(site2) = node.attribute("site2") else {
                    return Err(self.fail(node, "it names site1 but no site2"));
                };
                let (a, at_a) = self.site_named(bodies, site1, node)?;
                let (b, at_b) = self.site_named(bodies, site2, node)?;
                [(a, at_a), (b, at_b)]
            } else {
                let Some(body1) = node.attribute("body1") else {
                    return Err(self.fail(node, "it names no body1 (or site1 and site2)"));
                };
                let a = self.body_named(bodies, body1, Some(node), "body1")?;
                let b = match node.attribute("body2") {
                    Some(name) => self.body_named(bodies, name, Some(node), "body2")?,
                    None => 0,
                };
                // Where the file places the two bodies: `b` in `a`'s frame.
                let a_to_b = world_pose(bodies, a).inverse().then(&world_pose(bodies, b));
                match kind {
                    Constraint::Connect => {
                        // The anchor on body1, and the point of body2 that
                        // coincides with it where the file places them.
                        let anchor = self.numbers::<3>(node, "anchor")?.unwrap_or([0.0; 3]);
                        let on_b = a_to_b.inverse().apply(anchor);
                        [
                            (a, Rigid::translation(anchor)),
                            (b, Rigid::translation(on_b)),
                        ]
                    }
                    Constraint::Weld => {
                        // body2's frame in body1's: `relpose`, unless its
                        // quaternion is zero (MuJoCo's default), else where
                        // the file places them.
                        let relpose = self.numbers::<7>(node, "relpose")?.and_then(|v| {
                            let r = rigid::from_quaternion([v[3], v[4], v[5], v[6]])?;
                            Some(Rigid {
                                r,
                                p: [v[0], v[1], v[2]],
                            })
                        });
                        [(a, relpose.unwrap_or(a_to_b)), (b, Rigid::IDENTITY)]
                    }
                }
            };
            if sides[0].0 == sides[1].0 {
                return Err(self.fail(node, "it constrains a body to itself"));
            }
            loops.push(Loop { kind, node, sides });
        }
        if loops.is_empty() {
            return Err(syn::Error::new(
                self.at,
                format!(
                    "`{}` closes no loop: a mechanism's loops are <equality> <connect> or <weld> constraints between bodies",
                    self.file
                ),
            ));
        }
        Ok(loops)
    }

    /// The joints an `<actuator>` drives, by name, with the actuator.
    fn actuated(&self, bodies: &[Body<'a, 'i>]) -> syn::Result<Vec<(&'a str, Node<'a, 'i>)>> {
        let mut actuated = Vec::new();
        for node in self.section("actuator") {
            let joint = node
                .attribute("joint")
                .or_else(|| node.attribute("jointinparent"));
            let Some(name) = joint else {
                let what = ["tendon", "site", "body", "cranksite"]
                    .into_iter()
                    .find(|a| node.attribute(*a).is_some())
                    .unwrap_or("nothing");
                return Err(self.fail(
                    node,
                    format!(
                        "it drives a {what}, not a joint: a mechanism's actuators drive its joints"
                    ),
                ));
            };
            let joint = bodies
                .iter()
                .flat_map(|b| &b.joints)
                .find(|j| j.name == Some(name));
            match joint {
                None => {
                    return Err(
                        self.fail(node, format!("it drives `{name}`, which no joint is named"))
                    );
                }
                Some(j) if matches!(j.motion, Motion::Ball | Motion::Free) => {
                    return Err(self.fail(
                        node,
                        format!(
                            "it drives `{name}`, a joint of several degrees of freedom: an actuated joint is a hinge or a slide"
                        ),
                    ));
                }
                Some(_) => actuated.push((name, node)),
            }
        }
        if actuated.is_empty() {
            return Err(syn::Error::new(
                self.at,
                format!(
                    "`{}` has no <actuator> that drives a joint: the actuators say which joints are active",
                    self.file
                ),
            ));
        }
        Ok(actuated)
    }
}

/// `body`'s frame in the world's, where the file places it.
fn world_pose(bodies: &[Body<'_, '_>], body: usize) -> Rigid {
    let mut pose = bodies[body].place;
    let mut at = bodies[body].parent;
    while let Some(i) = at {
        pose = bodies[i].place.then(&pose);
        at = bodies[i].parent;
    }
    pose
}

/// The bodies' names, for a message.
fn body_list(bodies: &[Body<'_, '_>]) -> String {
    list(
        &bodies
            .iter()
            .filter_map(|b| b.name.map(str::to_owned))
            .collect::<Vec<_>>(),
    )
}

/// The file read: bodies, loops, and the checks and legs made of them.
struct Model<'m, 'a, 'i> {
    reader: &'m Reader<'a, 'i>,
    bodies: &'m [Body<'a, 'i>],
    loops: &'m [Loop<'a, 'i>],
}

/// Where a leg ends on the platform.
enum End {
    /// At the platform's own frame, on the tree (the platform's leg).
    Platform,
    /// At a point of the leg's last body, in its frame: the closure is the
    /// point's position.
    Point([f64; 3]),
    /// At the platform's frame through `frame` (a weld's), from the leg's
    /// last body.
    Welded(Rigid),
    /// At the platform's frame through a spherical joint at a point of the
    /// leg's last body, then the constant to the platform's frame.
    Spherical {
        point: [f64; 3],
        to_platform: Rigid,
        name: String,
    },
}

impl<'a, 'i> Model<'_, 'a, 'i> {
    fn name(&self, body: usize) -> String {
        self.bodies[body].name.map_or_else(
            || {
                format!(
                    "(the unnamed body on line {})",
                    self.line(self.bodies[body].node)
                )
            },
            str::to_owned,
        )
    }

    fn line(&self, node: Node<'_, '_>) -> u32 {
        self.reader.doc.text_pos_at(node.range().start).row
    }

    /// The bodies from below `base` down to `body`, or `None` if `base` is
    /// not above it.
    fn path(&self, base: usize, body: usize) -> Option<Vec<usize>> {
        let mut path = Vec::new();
        let mut at = body;
        while at != base {
            path.push(at);
            at = self.bodies[at].parent?;
        }
        path.reverse();
        Some(path)
    }

    fn joints_on<'p>(&'p self, path: &'p [usize]) -> impl Iterator<Item = &'p Joint<'a, 'i>> + 'p {
        path.iter().flat_map(|&b| self.bodies[b].joints.iter())
    }

    fn mechanism(
        &self,
        source: &MjcfSource,
        mechanism: &Ident,
        space: Space,
        actuated: &[(&str, Node<'_, '_>)],
    ) -> syn::Result<MjcfMechanism> {
        let reader = self.reader;
        let base = match &source.base {
            Some(name) => reader.body_named(self.bodies, &name.value(), None, "base")?,
            None => 0,
        };
        let platform = self.platform(source)?;
        let below = |body: usize, what: &str, node: Node<'_, '_>| {
            self.path(base, body).ok_or_else(|| {
                reader.fail(
                    node,
                    format!(
                        "{what} `{}` is not below the base `{}` in the body tree",
                        self.name(body),
                        self.name(base)
                    ),
                )
            })
        };
        let platform_path = below(platform, "the platform", self.bodies[platform].node)?;
        let free = self
            .joints_on(&platform_path)
            .any(|j| j.motion == Motion::Free);
        let moving = self
            .joints_on(&platform_path)
            .filter(|j| j.motion != Motion::Free)
            .count();
        if free && moving > 0 {
            return Err(reader.fail(
                self.bodies[platform].node,
                "the platform floats on a free joint and also moves by the joints above it: give it one or the other",
            ));
        }
        if !free && moving == 0 {
            return Err(reader.fail(
                self.bodies[platform].node,
                format!(
                    "the platform `{}` is fixed to the base: its loops leave nothing to move",
                    self.name(platform)
                ),
            ));
        }
        // The platform's side of each loop, and the leg's.
        let sides: Vec<((usize, Rigid), (usize, Rigid))> = self
            .loops
            .iter()
            .map(|l| {
                if l.sides[1].0 == platform {
                    (l.sides[1], l.sides[0])
                } else {
                    (l.sides[0], l.sides[1])
                }
            })
            .collect();
        // One point of the platform for every loop, all connects: the
        // closure is its position.
        let first = sides[0].0.1.p;
        let scale = rigid::norm(&first).max(1.0);
        let at_one_point = self.loops.iter().all(|l| l.kind == Constraint::Connect)
            && sides.iter().all(|((_, on_p), _)| {
                rigid::norm(&[
                    on_p.p[0] - first[0],
                    on_p.p[1] - first[1],
                    on_p.p[2] - first[2],
                ]) <= 1e-9 * scale
            });
        let platform_world = world_pose(self.bodies, platform);
        let mut ends = Vec::new();
        if !free {
            let end = if at_one_point {
                End::Point(first)
            } else {
                End::Platform
            };
            ends.push((
                platform,
                platform_path.clone(),
                end,
                self.bodies[platform].node,
            ));
        }
        for (l, ((_, on_platform), (leg_body, on_leg))) in self.loops.iter().zip(&sides) {
            let path = below(*leg_body, "the constrained body", l.node)?;
            if let Some(j) = self.joints_on(&path).find(|j| j.motion == Motion::Free) {
                return Err(reader.fail(
                    j.node,
                    format!(
                        "a free joint on the leg to `{}`: a leg's joints are hinges, slides and balls",
                        self.name(*leg_body)
                    ),
                ));
            }
            let end = if at_one_point {
                End::Point(on_leg.p)
            } else {
                match l.kind {
                    Constraint::Weld => End::Welded(on_leg.then(&on_platform.inverse())),
                    Constraint::Connect => {
                        // The spherical joint's zero: the platform turned as
                        // the file places it, relative to the leg's body.
                        let leg_world = world_pose(self.bodies, *leg_body);
                        let turn = Rigid::rotation(leg_world.inverse().then(&platform_world).r);
                        let to_platform = turn.then(&Rigid::translation(on_platform.p.map(|v| -v)));
                        let name = l
                            .node
                            .attribute("name")
                            .filter(|n| identifier(n, reader.at).is_some())
                            .unwrap_or("connect")
                            .to_owned();
                        End::Spherical {
                            point: on_leg.p,
                            to_platform,
                            name,
                        }
                    }
                }
            };
            ends.push((*leg_body, path, end, l.node));
        }
        self.check_disjoint(&ends)?;
        let turn = self.plane(space, &ends);
        let mut legs: Vec<MjcfLeg> = Vec::new();
        for (i, (body, path, end, node)) in ends.iter().enumerate() {
            let leg = self.leg(
                mechanism,
                i,
                *body,
                path,
                end,
                (space, &turn),
                actuated,
                *node,
            )?;
            legs.push(leg);
        }
        // Each actuator drives a joint of a leg.
        for (name, node) in actuated {
            let on_a_leg = ends
                .iter()
                .any(|(_, path, _, _)| self.joints_on(path).any(|j| j.name == Some(name)));
            if !on_a_leg {
                return Err(reader.fail(
                    *node,
                    format!(
                        "it drives `{name}`, which is on no leg: the legs are the paths from the base `{}` to the platform `{}` and to the bodies constrained to it",
                        self.name(base),
                        self.name(platform)
                    ),
                ));
            }
        }
        let closure: &'static [&'static str] = match (space, at_one_point) {
            (Space::Planar, true) => &["x", "y"],
            (Space::Planar, false) => &["x", "y", "phi"],
            (Space::Spatial, true) => &["x", "y", "z"],
            (Space::Spatial, false) => &["x", "y", "z", "rx", "ry", "rz"],
        };
        Ok(MjcfMechanism { legs, closure })
    }

    /// The platform: the body named `platform = "…"`, else the one body
    /// every loop involves.
    fn platform(&self, source: &MjcfSource) -> syn::Result<usize> {
        let reader = self.reader;
        if let Some(name) = &source.platform {
            let platform = reader.body_named(self.bodies, &name.value(), None, "platform")?;
            if let Some(l) = self
                .loops
                .iter()
                .find(|l| l.sides.iter().all(|(b, _)| *b != platform))
            {
                return Err(reader.fail(
                    l.node,
                    format!(
                        "it does not involve the platform `{}`: each loop of a parallel mechanism closes on its platform",
                        name.value()
                    ),
                ));
            }
            return Ok(platform);
        }
        // In every loop; of a single loop's two bodies, body2.
        let first = &self.loops[0];
        let common: Vec<usize> = [first.sides[1].0, first.sides[0].0]
            .into_iter()
            .filter(|&b| b != 0)
            .filter(|&b| {
                self.loops
                    .iter()
                    .all(|l| l.sides.iter().any(|(s, _)| *s == b))
            })
            .collect();
        common.first().copied().ok_or_else(|| {
            let described: Vec<String> = self
                .loops
                .iter()
                .map(|l| {
                    format!(
                        "line {}: `{}`–`{}`",
                        self.line(l.node),
                        self.name(l.sides[0].0),
                        self.name(l.sides[1].0)
                    )
                })
                .collect();
            syn::Error::new(
                reader.at,
                format!(
                    "in `{}`, no body other than the world is in every loop ({}), so the loops do not close on one platform: a parallel mechanism's constraints each join a leg to its platform",
                    reader.file,
                    described.join("; ")
                ),
            )
        })
    }

    /// The turn that takes a planar mechanism's plane to the leg language's
    /// `x`-`y` plane: none when its hinges turn about `z`; when they all
    /// turn about `y` (MuJoCo's habit), the one that takes `(x, z)` to
    /// `(x, y)` and `−y` to `z`; about `x`, the one that takes `(y, z)` to
    /// `(x, y)` and `x` to `z`.
    fn plane(&self, space: Space, ends: &[(usize, Vec<usize>, End, Node<'_, '_>)]) -> Rigid {
        if space == Space::Spatial {
            return Rigid::IDENTITY;
        }
        let hinges: Vec<[f64; 3]> = ends
            .iter()
            .flat_map(|(_, path, _, _)| path)
            .flat_map(|&b| {
                let turned = world_pose(self.bodies, b);
                self.bodies[b]
                    .joints
                    .iter()
                    .filter(|j| j.motion == Motion::Hinge)
                    .map(move |j| turned.apply_rotation(j.axis))
            })
            .collect();
        let along = |k: usize| {
            !hinges.is_empty() && hinges.iter().all(|a| (a[k].abs() - 1.0).abs() <= PLANAR)
        };
        if along(1) {
            Rigid::rotation([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
        } else if along(0) && !along(2) {
            Rigid::rotation([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
        } else {
            Rigid::IDENTITY
        }
    }

    /// No joint is on two legs.
    fn check_disjoint(&self, ends: &[(usize, Vec<usize>, End, Node<'_, '_>)]) -> syn::Result<()> {
        for (i, (a, path_a, _, _)) in ends.iter().enumerate() {
            for (b, path_b, _, _) in &ends[i + 1..] {
                let shared = path_a
                    .iter()
                    .filter(|body| path_b.contains(body))
                    .find_map(|&body| self.bodies[body].joints.first());
                if let Some(joint) = shared {
                    return Err(self.reader.fail(
                        joint.node,
                        format!(
                            "this joint is on the legs to both `{}` and `{}`: the legs of a parallel mechanism share no joint (join them with a constraint instead)",
                            self.name(*a),
                            self.name(*b)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// The leg from the base along `path`, ending as `end` says.
    #[allow(clippy::too_many_arguments)]
    fn leg(
        &self,
        mechanism: &Ident,
        index: usize,
        body: usize,
        path: &[usize],
        end: &End,
        (space, turn): (Space, &Rigid),
        actuated: &[(&str, Node<'_, '_>)],
        node: Node<'_, '_>,
    ) -> syn::Result<MjcfLeg> {
        let reader = self.reader;
        if self.joints_on(path).next().is_none() {
            return Err(reader.fail(
                node,
                format!(
                    "the leg to `{}` has no joints: the body is fixed to the base",
                    self.name(body)
                ),
            ));
        }
        let mut w = Writer {
            reader,
            space,
            turn: *turn,
            pending: Rigid::IDENTITY,
            out: TokenStream::new(),
            names: Vec::new(),
            home: Vec::new(),
        };
        for &b in path {
            w.constant(&self.bodies[b].place);
            for joint in &self.bodies[b].joints {
                let name = match joint.name {
                    Some(name) => name.to_owned(),
                    None => format!("joint{}", w.names.len()),
                };
                let active = joint
                    .name
                    .is_some_and(|n| actuated.iter().any(|(a, _)| *a == n));
                match joint.motion {
                    Motion::Hinge => {
                        // Turned by `q − ref` about the axis through `pos`.
                        let about = rigid::about(joint.axis, -joint.reference);
                        w.constant(&Rigid::translation(joint.pos).then(&Rigid::rotation(about)));
                        w.joint(
                            &name,
                            Motion::Hinge,
                            joint.axis,
                            active,
                            joint.range,
                            joint.node,
                        )?;
                        w.home.push(joint.reference);
                        w.constant(&Rigid::translation(joint.pos.map(|v| -v)));
                    }
                    Motion::Slide => {
                        w.constant(&Rigid::translation(
                            joint.axis.map(|v| -v * joint.reference),
                        ));
                        w.joint(
                            &name,
                            Motion::Slide,
                            joint.axis,
                            active,
                            joint.range,
                            joint.node,
                        )?;
                        w.home.push(joint.reference);
                    }
                    Motion::Ball if space == Space::Planar => {
                        return Err(reader.fail(
                            joint.node,
                            "a ball joint leaves the plane of a planar mechanism. Declare the mechanism `spatial`",
                        ));
                    }
                    Motion::Ball => {
                        w.constant(&Rigid::translation(joint.pos));
                        w.spherical(&name, joint.node)?;
                        w.constant(&Rigid::translation(joint.pos.map(|v| -v)));
                    }
                    Motion::Free => {
                        // (`mechanism` refuses a free joint on a leg first.)
                        return Err(reader.fail(joint.node, "a free joint on a leg"));
                    }
                }
            }
        }
        match end {
            End::Platform => {}
            End::Point(p) => w.constant(&Rigid::translation(*p)),
            End::Welded(frame) => w.constant(frame),
            End::Spherical {
                point,
                to_platform,
                name,
            } => {
                w.constant(&Rigid::translation(*point));
                w.spherical(name, node)?;
                w.constant(to_platform);
            }
        }
        w.flush(node)?;
        let names = path
            .iter()
            .map(|&b| format!("`{}`", self.name(b)))
            .collect::<Vec<_>>()
            .join(" → ");
        let doc = format!(
            "Leg {index} of `{mechanism}`, read from `{}`: the bodies {names}{}.",
            reader.file,
            match end {
                End::Platform => ", ending at the platform's frame",
                End::Point(_) => ", ending at the point its loop joins",
                End::Welded(_) => ", welded to the platform",
                End::Spherical { .. } => ", joined to the platform by a spherical joint",
            }
        );
        let name = leg_type_name(mechanism, self.bodies[body].name, index);
        Ok(MjcfLeg {
            name,
            doc,
            statements: w.out,
            home: w.home,
        })
    }
}

/// `{Mechanism}{Body}` in upper camel case, or `{Mechanism}Leg{index}`
/// when the body's name does not make an identifier.
fn leg_type_name(mechanism: &Ident, body: Option<&str>, index: usize) -> Ident {
    let camel = body.map(|b| {
        b.split(|c: char| !c.is_ascii_alphanumeric())
            .map(|part| {
                let mut chars = part.chars();
                chars.next().map_or_else(String::new, |c| {
                    c.to_ascii_uppercase().to_string() + chars.as_str()
                })
            })
            .collect::<String>()
    });
    let at = mechanism.span();
    camel
        .filter(|c| !c.is_empty() && !c.starts_with(|c: char| c.is_ascii_digit()))
        .and_then(|c| identifier(&format!("{mechanism}{c}"), at))
        .unwrap_or_else(|| Ident::new(&format!("{mechanism}Leg{index}"), at))
}

/// Writes a leg's statements: constants gathered into one `frame(…)` (or,
/// planar, `translate` and `rotate`) before each joint.
struct Writer<'r, 'a, 'i> {
    reader: &'r Reader<'a, 'i>,
    space: Space,
    /// What a planar mechanism's plane is turned by (`Model::plane`):
    /// every constant and axis is written turned.
    turn: Rigid,
    pending: Rigid,
    out: TokenStream,
    /// The joints written, by name.
    names: Vec<String>,
    /// Their values where the file draws the mechanism.
    home: Vec<f64>,
}

/// Below this, a component of a unit vector or rotation is taken for zero
/// when a planar leg is checked: what `cos 90°` leaves in `f64`.
const PLANAR: f64 = 1e-12;

impl Writer<'_, '_, '_> {
    fn constant(&mut self, t: &Rigid) {
        let turned = self.turn.then(t).then(&self.turn.inverse());
        self.pending = self.pending.then(&turned);
    }

    /// The constants gathered since the last joint, as statements.
    fn flush(&mut self, node: Node<'_, '_>) -> syn::Result<()> {
        let t = std::mem::replace(&mut self.pending, Rigid::IDENTITY);
        if t.is_identity() {
            return Ok(());
        }
        let at = self.reader.at;
        match self.space {
            Space::Spatial => {
                let q = rigid::quaternion(&t.r);
                let mut parts = TokenStream::new();
                parts.extend([word("xyz", at), punct('=', at), numbers(&t.p, at)]);
                parts.extend([
                    punct(',', at),
                    word("quat", at),
                    punct('=', at),
                    numbers(&q, at),
                ]);
                self.out.extend([
                    word("frame", at),
                    group(Delimiter::Parenthesis, parts, at),
                    punct(';', at),
                ]);
            }
            Space::Planar => {
                let r = &t.r;
                let flat = [r[0][2], r[1][2], r[2][0], r[2][1]]
                    .iter()
                    .all(|v| v.abs() <= PLANAR)
                    && r[2][2] > 0.0;
                if !flat {
                    return Err(self.reader.fail(
                        node,
                        "the chain leaves the plane of a planar mechanism here: a frame turns about an axis other than the plane's normal (z, or y or x when every hinge turns about it). Declare the mechanism `spatial`",
                    ));
                }
                self.out.extend([
                    word("translate", at),
                    numbers(&t.p[..2], at),
                    punct(';', at),
                ]);
                let angle = r[1][0].atan2(r[0][0]);
                if angle != 0.0 {
                    let mut args = TokenStream::new();
                    args.extend([word("z", at), punct(',', at)]);
                    args.extend(number_tokens(angle, at));
                    self.out.extend([
                        word("rotate", at),
                        group(Delimiter::Parenthesis, args, at),
                        punct(';', at),
                    ]);
                }
            }
        }
        Ok(())
    }

    /// A hinge (`revolute`) or slide (`prismatic`) joint.
    fn joint(
        &mut self,
        name: &str,
        motion: Motion,
        axis: [f64; 3],
        active: bool,
        limits: Option<(f64, f64)>,
        node: Node<'_, '_>,
    ) -> syn::Result<()> {
        self.flush(node)?;
        let (written, axis) = (axis, self.turn.apply_rotation(axis));
        let at = self.reader.at;
        let ident = identifier(name, at).ok_or_else(|| {
            self.reader.fail(
                node,
                format!(
                    "joint `{name}` is not named as a Rust identifier is (letters, digits and `_`, not a keyword); rename it in the file"
                ),
            )
        })?;
        let (keyword, preposition) = match motion {
            Motion::Slide => ("prismatic", "along"),
            _ => ("revolute", "about"),
        };
        self.out.extend([
            word(keyword, at),
            TokenTree::Ident(ident),
            word(preposition, at),
        ]);
        let named = ["x", "y", "z"]
            .into_iter()
            .enumerate()
            .find(|(i, _)| axis[*i].abs() == 1.0);
        match (self.space, motion) {
            (Space::Planar, Motion::Slide) if axis[2].abs() <= PLANAR => {
                self.out.extend([numbers(&[axis[0], axis[1], 0.0], at)]);
            }
            (Space::Planar, Motion::Hinge)
                if axis[0].abs() <= PLANAR && axis[1].abs() <= PLANAR =>
            {
                if axis[2] < 0.0 {
                    self.out.extend([punct('-', at)]);
                }
                self.out.extend([word("z", at)]);
            }
            (Space::Planar, _) => {
                return Err(self.reader.fail(
                    node,
                    format!(
                        "joint `{name}` leaves the plane of a planar mechanism: its axis is {} {} {}; a planar mechanism's hinges all turn about z (or all about y, or all about x) and its slides move in their plane. Declare the mechanism `spatial`",
                        written[0], written[1], written[2]
                    ),
                ));
            }
            (Space::Spatial, _) => match named {
                Some((i, n)) => {
                    if axis[i] < 0.0 {
                        self.out.extend([punct('-', at)]);
                    }
                    self.out.extend([word(n, at)]);
                }
                None => self.out.extend([numbers(&axis, at)]),
            },
        }
        if active {
            self.out.extend([punct(',', at), word("active", at)]);
        }
        if let Some((lower, upper)) = limits {
            self.out.extend([
                punct(',', at),
                word("limits", at),
                numbers(&[lower, upper], at),
            ]);
        }
        self.out.extend([punct(';', at)]);
        self.names.push(name.to_owned());
        Ok(())
    }

    /// A spherical joint: passive revolute joints `name_x`, `name_y`,
    /// `name_z` about the moving axes (planar: `name_z` alone).
    fn spherical(&mut self, name: &str, node: Node<'_, '_>) -> syn::Result<()> {
        let axes: &[(&str, [f64; 3])] = match self.space {
            Space::Planar => &[("z", [0.0, 0.0, 1.0])],
            Space::Spatial => &[
                ("x", [1.0, 0.0, 0.0]),
                ("y", [0.0, 1.0, 0.0]),
                ("z", [0.0, 0.0, 1.0]),
            ],
        };
        for (suffix, axis) in axes {
            // (About the plane's normal, turned back: `joint` turns it.)
            let axis = self.turn.inverse().apply_rotation(*axis);
            self.joint(
                &format!("{name}_{suffix}"),
                Motion::Hinge,
                axis,
                false,
                None,
                node,
            )?;
            self.home.push(0.0);
        }
        Ok(())
    }
}
