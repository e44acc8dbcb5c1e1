//! A joint statement checked: its name, its modifiers and its axis; and
//! the names a declaration may not use.

use quote::ToTokens;
use syn::Ident;

use super::consts::lower;
use super::{Axis, Branch, Const, Errors, Joint, JointKind, Space};
use crate::lang::ast::{AxisSpec, ConstExpr, JointDecl, Modifier};

/// A joint statement checked: its name, kind, modifiers (`active`,
/// `passive`, `branch(…)`, `limits(…)`, each once) and unit axis; `None`
/// when it has errors (in `errors`).
pub(super) fn joint(
    decl: &JointDecl,
    space: Space,
    params: &[Ident],
    earlier: &[Ident],
    errors: &mut Errors,
) -> Option<(Joint, Axis)> {
    let mut ok = true;
    let name = &decl.name;
    if earlier.contains(name) {
        errors.at(name, format!("joint `{name}` is declared twice"));
        ok = false;
    } else if params.contains(name) {
        errors.at(name, format!("`{name}` names both a parameter and a joint"));
        ok = false;
    } else if let Some(why) = reserved(name) {
        errors.at(name, format!("`{name}` cannot name a joint: {why}"));
        ok = false;
    }
    let kind = decl.kind;
    let (mut active, mut branch, mut limits) = (None, None, None);
    for modifier in &decl.modifiers {
        ok &= match modifier {
            Modifier::Active(word) | Modifier::Passive(word) => {
                let is_active = matches!(modifier, Modifier::Active(_));
                once(
                    &mut active,
                    word,
                    is_active,
                    "`active` or `passive`",
                    errors,
                )
            }
            Modifier::Branch { word, sign, tokens } => match sign.as_ref().map(|s| s.to_string()) {
                Some(s) if s == "positive" || s == "negative" => {
                    let b = if s == "positive" {
                        Branch::Positive
                    } else {
                        Branch::Negative
                    };
                    once(&mut branch, word, b, "`branch(…)`", errors)
                }
                _ => {
                    let what = match kind {
                        JointKind::Revolute => "its sine",
                        JointKind::Prismatic => "its value",
                    };
                    errors.at(
                        tokens,
                        format!(
                            "expected `branch(positive)` or `branch(negative)`: the working mode in which {what} keeps that sign"
                        ),
                    );
                    false
                }
            },
            Modifier::Limits { word, args, tokens } => {
                match joint_limits(args, params, tokens, kind, errors) {
                    Some(l) => once(&mut limits, word, l, "`limits(…)`", errors),
                    None => false,
                }
            }
            Modifier::Unknown(word) => {
                errors.at(
                    word,
                    format!(
                        "unknown joint modifier `{word}`: expected `active`, `passive`, `branch(…)` or `limits(…)`"
                    ),
                );
                false
            }
        };
    }
    let active = active.unwrap_or(false);
    let axis = resolve_axis(&decl.axis, space, kind == JointKind::Revolute, errors);
    match (ok, axis) {
        (true, Some(axis)) => Some((
            Joint {
                name: name.clone(),
                kind,
                active,
                branch,
                limits,
            },
            axis,
        )),
        _ => None,
    }
}

/// Records `value` in `slot`, or an error at `word` when the joint already
/// has one (`what` names the modifier). Whether it was recorded.
fn once<V>(slot: &mut Option<V>, word: &Ident, value: V, what: &str, errors: &mut Errors) -> bool {
    if slot.is_some() {
        errors.at(
            word,
            format!("this joint already has {what}: one is enough"),
        );
        return false;
    }
    *slot = Some(value);
    true
}

/// `limits(lower, upper)`: two numbers (radians for a revolute joint,
/// lengths for a prismatic one), lower under upper.
fn joint_limits(
    args: &[ConstExpr],
    params: &[Ident],
    tokens: &proc_macro2::TokenStream,
    kind: JointKind,
    errors: &mut Errors,
) -> Option<(f64, f64)> {
    let unit = match kind {
        JointKind::Revolute => "radians",
        JointKind::Prismatic => "lengths",
    };
    let [low, high] = args else {
        errors.at(
            tokens,
            format!(
                "expected `limits(lower, upper)`, two numbers ({unit}); found {} value{}",
                args.len(),
                if args.len() == 1 { "" } else { "s" }
            ),
        );
        return None;
    };
    let number = |e: &ConstExpr, errors: &mut Errors| {
        let value = lower(e, params, errors)?.number();
        if value.is_none() {
            errors.at(
                &e.tokens,
                format!("a joint limit must be a number ({unit}), not a parameter"),
            );
        }
        value
    };
    let (lo, hi) = (number(low, errors)?, number(high, errors)?);
    if lo >= hi {
        errors.at(
            tokens,
            format!("the lower limit {lo} is not under the upper limit {hi}"),
        );
        return None;
    }
    Some((lo, hi))
}

/// Turns an axis into a unit vector and checks it against the space: planar
/// rotations are about `z` only, planar translations lie in the plane.
/// `rotation` says whether the statement turns about the axis (else it
/// moves along it).
pub(super) fn resolve_axis(
    spec: &AxisSpec,
    space: Space,
    rotation: bool,
    errors: &mut Errors,
) -> Option<Axis> {
    let axis = match spec {
        AxisSpec::Named { negated, name, .. } => {
            let mut a = match name.to_string().as_str() {
                "x" => [1.0, 0.0, 0.0],
                "y" => [0.0, 1.0, 0.0],
                "z" => [0.0, 0.0, 1.0],
                other => {
                    errors.at(
                        spec.tokens(),
                        format!("unknown axis `{other}`: expected `x`, `y`, `z`, a negated one such as `-z`, or a vector `(ax, ay, az)`"),
                    );
                    return None;
                }
            };
            if *negated {
                a = a.map(|v: f64| -v);
            }
            a
        }
        AxisSpec::Vector { components, .. } => vector_axis(spec, components, errors)?,
    };
    match space {
        Space::Planar if rotation && (axis[0] != 0.0 || axis[1] != 0.0) => {
            errors.at(
                spec.tokens(),
                "a planar leg rotates only about `z` (or `-z`)",
            );
            None
        }
        Space::Planar if !rotation && axis[2] != 0.0 => {
            errors.at(
                spec.tokens(),
                "a planar leg translates only in the plane: the axis needs a zero `z` component",
            );
            None
        }
        _ => Some(axis),
    }
}

fn vector_axis(spec: &AxisSpec, components: &[ConstExpr], errors: &mut Errors) -> Option<Axis> {
    if components.len() != 3 {
        errors.at(
            spec.tokens(),
            format!(
                "an axis vector has three components `(ax, ay, az)`; found {}",
                components.len()
            ),
        );
        return None;
    }
    let mut a = [0.0; 3];
    for (slot, c) in a.iter_mut().zip(components) {
        match lower(c, &[], &mut Errors::default()) {
            Some(Const::Number(v)) => *slot = v,
            _ => {
                errors.at(
                    c.to_token_stream(),
                    "axis components must be numbers known at expansion (axes are normalised then), not run-time parameters",
                );
                return None;
            }
        }
    }
    let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    if !norm.is_finite() {
        errors.at(spec.tokens(), "this axis is too long to normalise in `f64`");
        return None;
    }
    if norm < 1e-12 {
        errors.at(spec.tokens(), "the zero vector is not an axis");
        return None;
    }
    Some(a.map(|v| v / norm))
}

/// Names generated code uses for itself; a user name must not shadow them.
pub(super) fn reserved(name: &Ident) -> Option<&'static str> {
    let s = name.to_string();
    let digits_after = |prefix: &str| {
        s.strip_prefix(prefix)
            .is_some_and(|rest| !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()))
    };
    if matches!(
        s.as_str(),
        "q" | "q_dot" | "params" | "zero" | "one" | "pi" | "T"
    ) {
        Some("the name is reserved by the generated code")
    } else if digits_after("t") || digits_after("k") {
        Some("names `t0`, `t1`, … and `k0`, `k1`, … are the generated code's temporaries")
    } else if s.starts_with("sin_") || s.starts_with("cos_") || s.ends_with("_dot") {
        Some("names starting `sin_`/`cos_` or ending `_dot` are the generated code's")
    } else if s.starts_with('_') {
        Some("names starting with `_` are reserved")
    } else {
        None
    }
}
