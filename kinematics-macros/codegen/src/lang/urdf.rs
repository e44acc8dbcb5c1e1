//! A leg read from a URDF file: the chain of joints from a base link to a
//! tip link, written out as the leg language's own statements (a `frame`
//! for each `<origin>`, a joint for each movable `<joint>`), so that the
//! rest of the pipeline sees a leg as if it had been typed. Every token
//! written carries the span of the path literal, where any error points.

use proc_macro2::{Delimiter, Ident, Span, TokenStream, TokenTree};
use syn::LitStr;

use super::ast::Space;
use super::description::{
    group, identifier, list, number, number_tokens, numbers, numbers_of, parse_xml, place, punct,
    read_text, word,
};

/// Where the leg comes from: `from urdf("path", base = "…", tip = "…")`.
pub(crate) struct UrdfSource {
    pub(crate) path: LitStr,
    pub(crate) base: LitStr,
    pub(crate) tip: LitStr,
}

/// The kinds of joint a chain may have: one degree of freedom, or none.
enum Kind {
    Revolute,
    Prismatic,
    Fixed,
}

/// One `<joint>` of the chain, as read.
struct Joint {
    name: String,
    kind: Kind,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    limits: Option<(f64, f64)>,
}

/// Reads `source` (relative to the crate's manifest directory) and writes
/// the chain from its base to its tip as leg statements for `space`, with
/// the joints named in `active` marked active.
pub(crate) fn read(
    source: &UrdfSource,
    space: Space,
    active: &[Ident],
) -> syn::Result<TokenStream> {
    let at = source.path.span();
    let relative = source.path.value();
    let text = read_text(&source.path)?;
    let doc = parse_xml(&text, &source.path)?;
    let chain = chain(
        &doc,
        &relative,
        &source.base.value(),
        &source.tip.value(),
        at,
    )?;
    let mut statements = TokenStream::new();
    let mut joints = Vec::new();
    for joint in &chain {
        write_joint(joint, space, active, &relative, at, &mut statements)?;
        if !matches!(joint.kind, Kind::Fixed) {
            joints.push(joint.name.clone());
        }
    }
    for name in active {
        if !joints.iter().any(|j| name == j) {
            return Err(syn::Error::new(
                name.span(),
                format!(
                    "`{name}` is no movable joint of the chain from `{}` to `{}` in `{relative}`; its joints are {}",
                    source.base.value(),
                    source.tip.value(),
                    list(&joints),
                ),
            ));
        }
    }
    Ok(statements)
}

/// The joints from `base` to `tip`, base first.
fn chain(
    doc: &roxmltree::Document<'_>,
    file: &str,
    base: &str,
    tip: &str,
    at: Span,
) -> syn::Result<Vec<Joint>> {
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(syn::Error::new(
            at,
            format!(
                "{}: a URDF file's root element is <robot>",
                place(doc, robot, file)
            ),
        ));
    }
    let links: Vec<&str> = robot
        .children()
        .filter(|n| n.has_tag_name("link"))
        .filter_map(|n| n.attribute("name"))
        .collect();
    for (role, name) in [("base", base), ("tip", tip)] {
        if !links.contains(&name) {
            return Err(syn::Error::new(
                at,
                format!(
                    "`{file}` has no link `{name}` (the {role}); its links are {}",
                    list(&links.iter().map(|l| (*l).to_owned()).collect::<Vec<_>>()),
                ),
            ));
        }
    }
    let joints: Vec<roxmltree::Node<'_, '_>> = robot
        .children()
        .filter(|n| n.has_tag_name("joint"))
        .collect();
    let mut chain = Vec::new();
    let mut link = tip;
    let mut walked = vec![tip.to_owned()];
    while link != base {
        let Some(joint) = joints
            .iter()
            .copied()
            .find(|j| link_of(*j, "child") == Some(link))
        else {
            return Err(syn::Error::new(
                at,
                format!(
                    "in `{file}`, no chain of joints leads from `{base}` to `{tip}`: `{link}` is the child of no joint (walked up from the tip: {})",
                    walked.join(" ← "),
                ),
            ));
        };
        let Some(parent) = link_of(joint, "parent") else {
            return Err(syn::Error::new(
                at,
                format!(
                    "{}: a joint needs a <parent link=\"…\"/>",
                    place(doc, joint, file)
                ),
            ));
        };
        chain.push(read_joint(doc, joint, file, at)?);
        if walked.iter().any(|w| w == parent) {
            return Err(syn::Error::new(
                at,
                format!(
                    "{}: the joints loop back to `{parent}`",
                    place(doc, joint, file)
                ),
            ));
        }
        walked.push(parent.to_owned());
        link = parent;
    }
    chain.reverse();
    Ok(chain)
}

/// The link at a joint's `end` (`parent` or `child`).
fn link_of<'a>(joint: roxmltree::Node<'a, '_>, end: &str) -> Option<&'a str> {
    joint
        .children()
        .find(|n| n.has_tag_name(end))
        .and_then(|n| n.attribute("link"))
}

/// Three numbers of the child element `node` (an `<origin>` or `<axis>`),
/// or `default` where it or the attribute is absent.
fn triple(
    doc: &roxmltree::Document<'_>,
    node: Option<roxmltree::Node<'_, '_>>,
    attribute: &str,
    default: [f64; 3],
    file: &str,
    at: Span,
) -> syn::Result<[f64; 3]> {
    let Some(node) = node else {
        return Ok(default);
    };
    Ok(numbers_of::<3>(doc, node, attribute, file, at)?.unwrap_or(default))
}

/// A `<joint>` element, checked.
fn read_joint(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    file: &str,
    at: Span,
) -> syn::Result<Joint> {
    let here = place(doc, node, file);
    let fail = |what: String| syn::Error::new(at, format!("{here}: {what}"));
    let name = node
        .attribute("name")
        .ok_or_else(|| fail("a joint needs a name".into()))?;
    let child = |tag: &str| node.children().find(|n| n.has_tag_name(tag));
    if child("mimic").is_some() {
        return Err(fail(
            "a mimic joint follows another joint, which a leg's joints do not; model the coupling in the mechanism instead".into(),
        ));
    }
    let kind = match node.attribute("type") {
        Some("revolute" | "continuous") => Kind::Revolute,
        Some("prismatic") => Kind::Prismatic,
        Some("fixed") => Kind::Fixed,
        Some(other @ ("floating" | "planar")) => {
            return Err(fail(format!(
                "a {other} joint has more than one degree of freedom, which a leg's joints do not; write it as revolute and prismatic joints, or end the leg before it"
            )));
        }
        Some(other) => return Err(fail(format!("unknown joint type `{other}`"))),
        None => return Err(fail("a joint needs a type".into())),
    };
    // A continuous joint has no travel, whatever its <limit> says.
    let limit = child("limit").filter(|_| node.attribute("type") != Some("continuous"));
    let limits = match limit {
        Some(l) => match (
            number(doc, l, "lower", file, at)?,
            number(doc, l, "upper", file, at)?,
        ) {
            (Some(lower), Some(upper)) if lower < upper => Some((lower, upper)),
            (Some(lower), Some(upper)) if lower > upper => {
                return Err(fail(format!(
                    "its limits are in the wrong order: lower {lower} > upper {upper}"
                )));
            }
            _ => None,
        },
        None => None,
    };
    let origin = child("origin");
    let axis = triple(doc, child("axis"), "xyz", [1.0, 0.0, 0.0], file, at)?;
    if !matches!(kind, Kind::Fixed) && axis.iter().all(|v| *v == 0.0) {
        return Err(fail("its axis is zero".into()));
    }
    Ok(Joint {
        name: name.to_owned(),
        limits,
        kind,
        xyz: triple(doc, origin, "xyz", [0.0; 3], file, at)?,
        rpy: triple(doc, origin, "rpy", [0.0; 3], file, at)?,
        axis,
    })
}

/// The statements of one joint: its origin, then (unless fixed) the joint.
fn write_joint(
    joint: &Joint,
    space: Space,
    active: &[Ident],
    file: &str,
    at: Span,
    out: &mut TokenStream,
) -> syn::Result<()> {
    let norm = joint.axis.iter().map(|v| v * v).sum::<f64>().sqrt();
    let axis = joint.axis.map(|v| v / norm);
    match space {
        Space::Spatial => {
            let mut parts = TokenStream::new();
            parts.extend([word("xyz", at), punct('=', at), numbers(&joint.xyz, at)]);
            parts.extend([
                punct(',', at),
                word("rpy", at),
                punct('=', at),
                numbers(&joint.rpy, at),
            ]);
            out.extend([
                word("frame", at),
                group(Delimiter::Parenthesis, parts, at),
                punct(';', at),
            ]);
        }
        Space::Planar => {
            // (An offset along z, the plane's normal, moves nothing a planar
            // leg has: it is left out.)
            let [roll, pitch, yaw] = joint.rpy;
            let in_plane = roll == 0.0
                && pitch == 0.0
                && match joint.kind {
                    Kind::Revolute => axis[0] == 0.0 && axis[1] == 0.0,
                    Kind::Prismatic => axis[2] == 0.0,
                    Kind::Fixed => true,
                };
            if !in_plane {
                return Err(syn::Error::new(
                    at,
                    format!(
                        "`{file}`: joint `{}` leaves the plane of a planar leg: its origin turns by rpy=\"{roll} {pitch} {yaw}\" and its axis is {} {} {}; a planar leg's origins turn about z only, its revolute joints turn about z and its prismatic joints slide in x and y. Declare the leg `spatial`",
                        joint.name, joint.axis[0], joint.axis[1], joint.axis[2],
                    ),
                ));
            }
            out.extend([
                word("translate", at),
                numbers(&joint.xyz[..2], at),
                punct(';', at),
            ]);
            if yaw != 0.0 {
                let mut args = TokenStream::new();
                args.extend([word("z", at), punct(',', at)]);
                args.extend(number_tokens(yaw, at));
                out.extend([
                    word("rotate", at),
                    group(Delimiter::Parenthesis, args, at),
                    punct(';', at),
                ]);
            }
        }
    }
    let (keyword, preposition) = match joint.kind {
        Kind::Fixed => return Ok(()),
        Kind::Revolute => ("revolute", "about"),
        Kind::Prismatic => ("prismatic", "along"),
    };
    // A joint's name becomes the leg's name for it.
    let name = identifier(&joint.name, at).ok_or_else(|| {
        syn::Error::new(
            at,
            format!(
                "`{file}`: joint `{}` is not named as a Rust identifier is (letters, digits and `_`, not a keyword); rename it in the file",
                joint.name
            ),
        )
    })?;
    out.extend([
        word(keyword, at),
        TokenTree::Ident(name),
        word(preposition, at),
    ]);
    match (space, &joint.kind) {
        (Space::Planar, Kind::Revolute) if axis[2] > 0.0 => out.extend([word("z", at)]),
        (Space::Planar, Kind::Revolute) => out.extend([punct('-', at), word("z", at)]),
        (Space::Planar, _) => out.extend([numbers(&[axis[0], axis[1], 0.0], at)]),
        (Space::Spatial, _) => out.extend([numbers(&axis, at)]),
    }
    if active.iter().any(|a| a == &joint.name) {
        out.extend([punct(',', at), word("active", at)]);
    }
    if let Some((lower, upper)) = joint.limits {
        out.extend([
            punct(',', at),
            word("limits", at),
            numbers(&[lower, upper], at),
        ]);
    }
    out.extend([punct(';', at)]);
    Ok(())
}
