//! The file's elements read: `<compiler>` settings, `<default>` classes,
//! frames, joints and the body tree.

use std::collections::HashMap;

use proc_macro2::Span;
use syn::LitStr;

use super::{Body, Joint, Motion, Node, body_list};
use crate::lang::description::{numbers_of, place};
use crate::lang::rigid::{self, Rigid};

/// One `<default>` class: the class it inherits from and its `<joint>`.
pub(super) struct Class<'a, 'i> {
    pub(super) parent: Option<&'a str>,
    pub(super) joint: Option<Node<'a, 'i>>,
}

/// The file, with the `<compiler>` settings and `<default>` classes that
/// the reading of its elements depends on.
pub(super) struct Reader<'a, 'i> {
    pub(super) doc: &'a roxmltree::Document<'i>,
    pub(super) file: String,
    pub(super) at: Span,
    /// `<compiler angle="degree">` (MuJoCo's default) or `"radian"`.
    pub(super) degrees: bool,
    /// `<compiler eulerseq>`: lower case about the moving axes, upper case
    /// about the fixed ones.
    pub(super) eulerseq: [char; 3],
    /// `<compiler autolimits>`: a joint with a `range` is limited.
    pub(super) autolimits: bool,
    pub(super) classes: HashMap<&'a str, Class<'a, 'i>>,
}

impl<'a, 'i> Reader<'a, 'i> {
    pub(super) fn new(doc: &'a roxmltree::Document<'i>, path: &LitStr) -> syn::Result<Self> {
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
    pub(super) fn fail(&self, node: Node<'_, '_>, what: impl std::fmt::Display) -> syn::Error {
        syn::Error::new(
            self.at,
            format!("{}: {what}", place(self.doc, node, &self.file)),
        )
    }

    /// The value of `attribute` on `node`, which must be one of `choices`.
    pub(super) fn choice(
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

    pub(super) fn compiler(&mut self, node: Node<'a, 'i>) -> syn::Result<()> {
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
    pub(super) fn class(&mut self, node: Node<'a, 'i>, parent: Option<&'a str>) -> syn::Result<()> {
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
    pub(super) fn numbers<const N: usize>(
        &self,
        node: Node<'_, '_>,
        attribute: &str,
    ) -> syn::Result<Option<[f64; N]>> {
        numbers_of::<N>(self.doc, node, attribute, &self.file, self.at)
    }

    /// An angle as the file writes it, in radians.
    pub(super) fn angle(&self, value: f64) -> f64 {
        if self.degrees {
            value.to_radians()
        } else {
            value
        }
    }

    /// The frame `node` (a body, frame or site) places in its parent's:
    /// `pos` and one of `quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`.
    pub(super) fn pose(&self, node: Node<'_, '_>) -> syn::Result<Rigid> {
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
    pub(super) fn joint_attribute(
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
    pub(super) fn joint_numbers<const N: usize>(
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
    pub(super) fn section(&self, tag: &'static str) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
        self.doc
            .root_element()
            .children()
            .filter(move |n| n.has_tag_name(tag))
            .flat_map(|e| e.children().filter(|n| n.is_element()))
    }

    /// A `<joint>` or `<freejoint>` under `frame` in its body.
    pub(super) fn joint(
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
    pub(super) fn bodies(&self) -> syn::Result<Vec<Body<'a, 'i>>> {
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
    pub(super) fn walk(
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
    pub(super) fn body_named(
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
    pub(super) fn site_named(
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
}
