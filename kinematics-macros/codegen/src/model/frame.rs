//! A `frame(…)` statement checked and lowered to the chain's elementary
//! transforms.

use syn::Ident;

use super::consts::lower;
use super::{Const, Element, Errors, Space};
use crate::lang::ast::FramePart;

/// `frame(xyz = (…), rpy = (…))` or `frame(xyz = (…), quat = (w, x, y, z))`:
/// the translation, then the rotation, as URDF writes an origin. `rpy`
/// turns about the fixed base axes, roll about x, pitch about y, yaw about
/// z, so `R = R_z(yaw) R_y(pitch) R_x(roll)`: in the chain, about z, then
/// y, then x. A quaternion must be numbers; it becomes one rotation about
/// its axis. A planar leg's frame turns about z only.
pub(super) fn frame(
    keyword: &Ident,
    parts: &[FramePart],
    space: Space,
    params: &[Ident],
    chain: &mut Vec<Element>,
    errors: &mut Errors,
) {
    if !parts_valid(keyword, parts, errors) {
        return;
    }
    let find = |name: &str| parts.iter().find(|p| p.name == name);
    if let Some(xyz) = find("xyz")
        && !translation(xyz, space, params, chain, errors)
    {
        return;
    }
    if let Some(rpy) = find("rpy")
        && !roll_pitch_yaw(rpy, space, params, chain, errors)
    {
        return;
    }
    if let Some(quat) = find("quat") {
        quaternion(quat, space, chain, errors);
    }
}

/// Whether the frame's parts are `xyz`, `rpy` and `quat`, each once with
/// its number of values, not both rotations, and not none.
fn parts_valid(keyword: &Ident, parts: &[FramePart], errors: &mut Errors) -> bool {
    for p in parts {
        let name = p.name.to_string();
        if !matches!(name.as_str(), "xyz" | "rpy" | "quat") {
            errors.at(
                &p.name,
                format!("unknown frame part `{name}`: expected `xyz = (x, y, z)`, `rpy = (roll, pitch, yaw)` or `quat = (w, x, y, z)`"),
            );
            return false;
        }
        let want = if name == "quat" { 4 } else { 3 };
        if p.values.len() != want {
            errors.at(
                &p.tokens,
                format!("`{name}` takes {want} values; found {}", p.values.len()),
            );
            return false;
        }
        if parts.iter().filter(|q| q.name == p.name).count() > 1 {
            errors.at(&p.name, format!("`{name}` is given twice in this frame"));
            return false;
        }
    }
    let find = |name: &str| parts.iter().find(|p| p.name == name);
    if let (Some(_), Some(q)) = (find("rpy"), find("quat")) {
        errors.at(
            &q.name,
            "a frame's rotation is `rpy = (…)` or `quat = (…)`, not both",
        );
        return false;
    }
    if parts.is_empty() {
        errors.at(
            keyword,
            "an empty frame: expected `frame(xyz = (x, y, z), rpy = (roll, pitch, yaw))`",
        );
        return false;
    }
    true
}

fn is_zero(c: &Const) -> bool {
    c.number() == Some(0.0)
}

/// `xyz = (x, y, z)` as a translation (z zero in a planar leg); whether
/// the frame's checks go on.
fn translation(
    xyz: &FramePart,
    space: Space,
    params: &[Ident],
    chain: &mut Vec<Element>,
    errors: &mut Errors,
) -> bool {
    let lowered: Vec<Option<Const>> = xyz
        .values
        .iter()
        .map(|v| lower(v, params, errors))
        .collect();
    if let [Some(x), Some(y), Some(z)] = lowered.as_slice() {
        if space == Space::Planar && !is_zero(z) {
            errors.at(
                &xyz.values[2].tokens,
                "a planar leg's frame lies in the plane: its z must be 0",
            );
            return false;
        }
        chain.push(Element::Translate([x.clone(), y.clone(), z.clone()]));
    }
    true
}

/// `rpy = (roll, pitch, yaw)` as rotations about z, y and x (roll and
/// pitch zero in a planar leg); whether the frame's checks go on.
fn roll_pitch_yaw(
    rpy: &FramePart,
    space: Space,
    params: &[Ident],
    chain: &mut Vec<Element>,
    errors: &mut Errors,
) -> bool {
    let lowered: Vec<Option<Const>> = rpy
        .values
        .iter()
        .map(|v| lower(v, params, errors))
        .collect();
    let [Some(roll), Some(pitch), Some(yaw)] = lowered.as_slice() else {
        return false;
    };
    if space == Space::Planar {
        for (c, e) in [(roll, &rpy.values[0]), (pitch, &rpy.values[1])] {
            if !is_zero(c) {
                errors.at(
                    &e.tokens,
                    "a planar leg's frame turns about z only: its roll and pitch must be 0",
                );
                return false;
            }
        }
    }
    for (axis, angle) in [
        ([0.0, 0.0, 1.0], yaw),
        ([0.0, 1.0, 0.0], pitch),
        ([1.0, 0.0, 0.0], roll),
    ] {
        if !is_zero(angle) {
            chain.push(Element::Rotate {
                axis,
                angle: angle.clone(),
            });
        }
    }
    true
}

/// `quat = (w, x, y, z)`, numbers, as one rotation about its axis (about
/// z in a planar leg).
fn quaternion(quat: &FramePart, space: Space, chain: &mut Vec<Element>, errors: &mut Errors) {
    let mut q = [0.0; 4];
    for (slot, v) in q.iter_mut().zip(&quat.values) {
        match lower(v, &[], &mut Errors::default()).and_then(|c| c.number()) {
            Some(n) => *slot = n,
            None => {
                errors.at(&v.tokens, "a quaternion's components must be numbers");
                return;
            }
        }
    }
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm == 0.0 || !norm.is_finite() {
        errors.at(&quat.tokens, "a quaternion of zero length is no rotation");
        return;
    }
    let [w, x, y, z] = q.map(|v| v / norm);
    let s = (x * x + y * y + z * z).sqrt();
    if s > 0.0 {
        let axis = [x / s, y / s, z / s];
        if space == Space::Planar && (axis[0] != 0.0 || axis[1] != 0.0) {
            errors.at(
                &quat.tokens,
                "a planar leg's frame turns about z only: the quaternion's x and y must be 0",
            );
            return;
        }
        chain.push(Element::Rotate {
            axis,
            angle: Const::Number(2.0 * s.atan2(w)),
        });
    }
}
