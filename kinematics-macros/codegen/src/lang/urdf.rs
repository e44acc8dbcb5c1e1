//! A leg read from a URDF file: the chain of joints from a base link to a
//! tip link, written out as the leg language's own statements (a `frame`
//! for each `<origin>`, a joint for each movable `<joint>`), so that the
//! rest of the pipeline sees a leg as if it had been typed. Every token
//! written carries the span of the path literal, where any error points.

use std::path::PathBuf;

use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use syn::LitStr;

use super::ast::Space;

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
    let file = file_of(source);
    let text = std::fs::read_to_string(&file).map_err(|e| {
        syn::Error::new(
            at,
            format!(
                "cannot read `{}` (relative to the crate's manifest directory): {e}",
                file.display()
            ),
        )
    })?;
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| syn::Error::new(at, format!("`{relative}` is not well-formed XML: {e}")))?;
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

/// The file `source` names, relative to the crate's manifest directory, and
/// absolute where it exists.
pub(crate) fn file_of(source: &UrdfSource) -> PathBuf {
    let dir = std::env::var_os("CARGO_MANIFEST_DIR").map_or_else(PathBuf::new, PathBuf::from);
    let file = dir.join(source.path.value());
    std::fs::canonicalize(&file).unwrap_or(file)
}

/// `a`, `b` and `c`.
fn list(names: &[String]) -> String {
    if names.is_empty() {
        return "none".to_owned();
    }
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `file:line: <tag name="…">`, for an error about `node`.
fn place(doc: &roxmltree::Document<'_>, node: roxmltree::Node<'_, '_>, file: &str) -> String {
    let pos = doc.text_pos_at(node.range().start);
    let name = node
        .attribute("name")
        .map(|n| format!(" name=\"{n}\""))
        .unwrap_or_default();
    format!("{file}:{}: <{}{name}>", pos.row, node.tag_name().name())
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

/// The `N` numbers of an attribute such as `xyz="0 0 0.1"`, if present.
fn numbers_of<const N: usize>(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attribute: &str,
    file: &str,
    at: Span,
) -> syn::Result<Option<[f64; N]>> {
    let Some(text) = node.attribute(attribute) else {
        return Ok(None);
    };
    let values: Vec<f64> = text
        .split_whitespace()
        .map_while(|w| w.parse().ok())
        .filter(|v: &f64| v.is_finite())
        .collect();
    let wanted = if N == 1 {
        "a finite number".to_owned()
    } else {
        format!("{N} finite numbers")
    };
    <[f64; N]>::try_from(values.as_slice())
        .map(Some)
        .map_err(|_| {
            syn::Error::new(
                at,
                format!(
                    "{}: {attribute}=\"{text}\" is not {wanted}",
                    place(doc, node, file)
                ),
            )
        })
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

/// One number attribute of `node`, if present.
fn number(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attribute: &str,
    file: &str,
    at: Span,
) -> syn::Result<Option<f64>> {
    Ok(numbers_of::<1>(doc, node, attribute, file, at)?.map(|[v]| v))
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
    // A joint's name becomes the leg's name for it: a Rust identifier, not
    // a keyword and not raw (`r#…`).
    let name = syn::parse_str::<Ident>(&joint.name)
        .ok()
        .filter(|name| *name == joint.name && !joint.name.starts_with("r#"))
        .ok_or_else(|| {
            syn::Error::new(
                at,
                format!(
                    "`{file}`: joint `{}` is not named as a Rust identifier is (letters, digits and `_`, not a keyword); rename it in the file",
                    joint.name
                ),
            )
        })?;
    let name = Ident::new(&name.to_string(), at);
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

/// A word at `at`.
fn word(text: &str, at: Span) -> TokenTree {
    TokenTree::Ident(Ident::new(text, at))
}

/// A punctuation character at `at`.
fn punct(c: char, at: Span) -> TokenTree {
    let mut p = Punct::new(c, Spacing::Alone);
    p.set_span(at);
    TokenTree::Punct(p)
}

/// `stream` in delimiters, at `at`.
fn group(delimiter: Delimiter, stream: TokenStream, at: Span) -> TokenTree {
    let mut g = Group::new(delimiter, stream);
    g.set_span(at);
    TokenTree::Group(g)
}

/// A number as tokens: a literal, negated when negative.
fn number_tokens(v: f64, at: Span) -> Vec<TokenTree> {
    let mut lit = Literal::f64_unsuffixed(v.abs());
    lit.set_span(at);
    let lit = TokenTree::Literal(lit);
    if v.is_sign_negative() && v != 0.0 {
        vec![punct('-', at), lit]
    } else {
        vec![lit]
    }
}

/// `(a, b, …)`.
fn numbers(values: &[f64], at: Span) -> TokenTree {
    let mut stream = TokenStream::new();
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            stream.extend([punct(',', at)]);
        }
        stream.extend(number_tokens(*v, at));
    }
    group(Delimiter::Parenthesis, stream, at)
}
