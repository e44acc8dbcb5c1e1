//! From the AST to the [`Model`]: resolves names and axes, folds constants
//! and checks everything a leg must satisfy. Every semantic error is
//! collected and reported together.

use quote::ToTokens;
use syn::{Attribute, Ident, Path};

use super::consts::lower;
use super::{Axis, Branch, Const, Element, Errors, Joint, JointKind, MAX_JOINTS, Model, Space};
use crate::lang::ast::{
    AxisSpec, ConstExpr, ExprKind, FramePart, JointDecl, LegDecl, Modifier, Stmt,
};

/// Checks a parsed declaration. All errors, syntax ones first, come back
/// combined into one `syn::Error`.
pub(crate) fn check(decl: LegDecl) -> syn::Result<Model> {
    let mut errors = Errors::default();
    for e in &decl.syntax_errors {
        errors.push(e.clone());
    }
    let (docs, krate) = attributes(decl.attrs, "a leg declaration", &mut errors);
    let space = decl.space;

    let params = declare_params(&decl.stmts, &mut errors);
    let mut joints: Vec<Joint> = Vec::new();
    let mut joint_names: Vec<Ident> = Vec::new();
    let mut chain = Vec::new();
    let used = params_named(&decl.stmts, &params);

    for stmt in &decl.stmts {
        match stmt {
            Stmt::Param(_) => {}
            Stmt::Joint(j) => {
                let valid = joint(j, space, &params, &joint_names, &mut errors);
                joint_names.push(j.name.clone());
                if let Some((joint, axis)) = valid {
                    chain.push(Element::Joint {
                        index: joints.len(),
                        axis,
                    });
                    joints.push(joint);
                }
            }
            Stmt::Translate {
                keyword,
                args,
                parens,
            } => {
                let want = if space == Space::Planar { 2 } else { 3 };
                if args.len() != want {
                    let form = if want == 2 {
                        "translate(x, y)"
                    } else {
                        "translate(x, y, z)"
                    };
                    let space_name = space.keyword();
                    errors.push(syn::Error::new(
                        *parens,
                        format!("`{keyword}` in a {space_name} leg takes {want} components, `{form}`; found {}", args.len()),
                    ));
                    continue;
                }
                let lowered: Vec<Option<Const>> = args
                    .iter()
                    .map(|a| lower(a, &params, &mut errors))
                    .collect();
                if let [Some(x), Some(y), rest @ ..] = lowered.as_slice() {
                    let z = match rest {
                        [Some(z)] => z.clone(),
                        [None] => continue,
                        _ => Const::ZERO,
                    };
                    chain.push(Element::Translate([x.clone(), y.clone(), z]));
                }
            }
            Stmt::Rotate { axis, angle, .. } => {
                let axis = resolve_axis(axis, space, true, &mut errors);
                let angle = lower(angle, &params, &mut errors);
                if let (Some(axis), Some(angle)) = (axis, angle) {
                    chain.push(Element::Rotate { axis, angle });
                }
            }
            Stmt::Frame { keyword, parts } => {
                frame(keyword, parts, space, &params, &mut chain, &mut errors);
            }
        }
    }

    // A statement that did not parse may have been a joint.
    if joint_names.is_empty() && decl.syntax_errors.is_empty() {
        errors.at(
            &decl.name,
            "a leg needs at least one joint: add `revolute q about z;` or `prismatic d along x;`",
        );
    }
    if joints.len() > MAX_JOINTS {
        errors.at(
            &decl.name,
            format!(
                "this leg has {} joints; a leg may have at most {MAX_JOINTS}",
                joints.len()
            ),
        );
    }
    for (p, used) in params.iter().zip(&used) {
        if !used {
            errors.at(p, format!("parameter `{p}` is declared but never used"));
        }
    }
    errors.finish()?;
    Ok(Model {
        name: decl.name,
        vis: decl.vis,
        docs,
        krate,
        space,
        params,
        joints,
        chain,
    })
}

/// Which parameters some expression names, valid or not: a parameter used
/// in a rejected expression is not also reported as unused.
fn params_named(stmts: &[Stmt], params: &[Ident]) -> Vec<bool> {
    fn visit(e: &ConstExpr, params: &[Ident], used: &mut [bool]) {
        match &e.kind {
            ExprKind::Number(_) => {}
            ExprKind::Name(n) => {
                if let Some(i) = params.iter().position(|p| p == n) {
                    used[i] = true;
                }
            }
            ExprKind::Call(_, a) | ExprKind::Neg(a) => visit(a, params, used),
            ExprKind::Binary(_, a, b) => {
                visit(a, params, used);
                visit(b, params, used);
            }
        }
    }
    let mut used = vec![false; params.len()];
    for stmt in stmts {
        let exprs: Vec<&ConstExpr> = match stmt {
            Stmt::Translate { args, .. } => args.iter().collect(),
            Stmt::Rotate { axis, angle, .. } => axis_exprs(axis).chain([angle]).collect(),
            Stmt::Joint(j) => axis_exprs(&j.axis).collect(),
            Stmt::Frame { parts, .. } => parts.iter().flat_map(|p| p.values.iter()).collect(),
            Stmt::Param(_) => Vec::new(),
        };
        for e in exprs {
            visit(e, params, &mut used);
        }
    }
    used
}

fn axis_exprs(axis: &AxisSpec) -> impl Iterator<Item = &ConstExpr> {
    match axis {
        AxisSpec::Vector { components, .. } => components.iter(),
        AxisSpec::Named { .. } => [].iter(),
    }
}

/// The attributes of a declaration (`what`: "a leg declaration", "a
/// mechanism"): keeps doc comments, reads `#[kinematics(crate = path)]`,
/// refuses the rest.
pub(crate) fn attributes(
    attrs: Vec<Attribute>,
    what: &str,
    errors: &mut Errors,
) -> (Vec<Attribute>, Path) {
    let mut docs = Vec::new();
    let mut krate = default_crate();
    for attr in attrs {
        if attr.path().is_ident("doc") {
            docs.push(attr);
        } else if attr.path().is_ident("kinematics") {
            match crate_option(&attr) {
                Ok(path) => krate = path,
                Err(e) => errors.push(e),
            }
        } else {
            errors.at(
                attr.path(),
                format!(
                    "only doc comments and `#[kinematics(crate = path)]` are accepted on {what}"
                ),
            );
        }
    }
    (docs, krate)
}

/// The crate path a declaration's `#[kinematics(crate = path)]` names, or
/// the facade's; a malformed option is the checker's to report.
pub(crate) fn crate_path(attrs: &[Attribute]) -> Path {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("kinematics"))
        .filter_map(|a| crate_option(a).ok())
        .next_back()
        .unwrap_or_else(default_crate)
}

fn default_crate() -> Path {
    syn::parse_quote!(::kinematics)
}

/// The path of one `#[kinematics(crate = path)]`.
fn crate_option(attr: &Attribute) -> syn::Result<Path> {
    let mut krate = None;
    attr.parse_nested_meta(|meta| {
        if meta.path.is_ident("crate") {
            krate = Some(meta.value()?.parse()?);
            Ok(())
        } else {
            Err(meta.error("unknown `kinematics` option: expected `crate = path`"))
        }
    })?;
    Ok(krate.unwrap_or_else(default_crate))
}

/// Collects the `param` statements, refusing duplicates and reserved names.
fn declare_params(stmts: &[Stmt], errors: &mut Errors) -> Vec<Ident> {
    let mut params: Vec<Ident> = Vec::new();
    for stmt in stmts {
        if let Stmt::Param(names) = stmt {
            for name in names {
                if params.contains(name) {
                    errors.at(name, format!("parameter `{name}` is declared twice"));
                } else if let Some(why) = reserved(name) {
                    errors.at(name, format!("`{name}` cannot name a parameter: {why}"));
                } else {
                    params.push(name.clone());
                }
            }
        }
    }
    params
}

fn joint(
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

/// `frame(xyz = (…), rpy = (…))` or `frame(xyz = (…), quat = (w, x, y, z))`:
/// the translation, then the rotation, as URDF writes an origin. `rpy`
/// turns about the fixed base axes, roll about x, pitch about y, yaw about
/// z, so `R = R_z(yaw) R_y(pitch) R_x(roll)`: in the chain, about z, then
/// y, then x. A quaternion must be numbers; it becomes one rotation about
/// its axis. A planar leg's frame turns about z only.
fn frame(
    keyword: &Ident,
    parts: &[FramePart],
    space: Space,
    params: &[Ident],
    chain: &mut Vec<Element>,
    errors: &mut Errors,
) {
    let find = |name: &str| parts.iter().find(|p| p.name == name);
    for p in parts {
        let name = p.name.to_string();
        if !matches!(name.as_str(), "xyz" | "rpy" | "quat") {
            errors.at(
                &p.name,
                format!("unknown frame part `{name}`: expected `xyz = (x, y, z)`, `rpy = (roll, pitch, yaw)` or `quat = (w, x, y, z)`"),
            );
            return;
        }
        let want = if name == "quat" { 4 } else { 3 };
        if p.values.len() != want {
            errors.at(
                &p.tokens,
                format!("`{name}` takes {want} values; found {}", p.values.len()),
            );
            return;
        }
        if parts.iter().filter(|q| q.name == p.name).count() > 1 {
            errors.at(&p.name, format!("`{name}` is given twice in this frame"));
            return;
        }
    }
    if let (Some(_), Some(q)) = (find("rpy"), find("quat")) {
        errors.at(
            &q.name,
            "a frame's rotation is `rpy = (…)` or `quat = (…)`, not both",
        );
        return;
    }
    if parts.is_empty() {
        errors.at(
            keyword,
            "an empty frame: expected `frame(xyz = (x, y, z), rpy = (roll, pitch, yaw))`",
        );
        return;
    }
    let is_zero = |c: &Const| c.number() == Some(0.0);
    if let Some(xyz) = find("xyz") {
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
                return;
            }
            chain.push(Element::Translate([x.clone(), y.clone(), z.clone()]));
        }
    }
    if let Some(rpy) = find("rpy") {
        let lowered: Vec<Option<Const>> = rpy
            .values
            .iter()
            .map(|v| lower(v, params, errors))
            .collect();
        let [Some(roll), Some(pitch), Some(yaw)] = lowered.as_slice() else {
            return;
        };
        if space == Space::Planar {
            for (c, e) in [(roll, &rpy.values[0]), (pitch, &rpy.values[1])] {
                if !is_zero(c) {
                    errors.at(
                        &e.tokens,
                        "a planar leg's frame turns about z only: its roll and pitch must be 0",
                    );
                    return;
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
    }
    if let Some(quat) = find("quat") {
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
fn resolve_axis(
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
fn reserved(name: &Ident) -> Option<&'static str> {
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
