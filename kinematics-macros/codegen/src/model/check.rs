//! From the AST to the [`Model`]: resolves names and axes, folds constants
//! and checks everything a leg must satisfy. Every semantic error is
//! collected and reported together.

use syn::Ident;

use super::attributes::attributes;
use super::consts::lower;
use super::frame::frame;
use super::joint::{joint, reserved, resolve_axis};
use super::{Const, Element, Errors, Joint, MAX_JOINTS, Model, Space};
use crate::lang::ast::{AxisSpec, ConstExpr, ExprKind, LegDecl, Stmt};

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
            } => translate(
                keyword,
                args,
                *parens,
                space,
                &params,
                &mut chain,
                &mut errors,
            ),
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

/// `translate(x, y)` (planar) or `translate(x, y, z)` as a translation of
/// the chain.
fn translate(
    keyword: &Ident,
    args: &[ConstExpr],
    parens: proc_macro2::Span,
    space: Space,
    params: &[Ident],
    chain: &mut Vec<Element>,
    errors: &mut Errors,
) {
    let want = if space == Space::Planar { 2 } else { 3 };
    if args.len() != want {
        let form = if want == 2 {
            "translate(x, y)"
        } else {
            "translate(x, y, z)"
        };
        let space_name = space.keyword();
        errors.push(syn::Error::new(
            parens,
            format!(
                "`{keyword}` in a {space_name} leg takes {want} components, `{form}`; found {}",
                args.len()
            ),
        ));
        return;
    }
    let lowered: Vec<Option<Const>> = args.iter().map(|a| lower(a, params, errors)).collect();
    if let [Some(x), Some(y), rest @ ..] = lowered.as_slice() {
        let z = match rest {
            [Some(z)] => z.clone(),
            [None] => return,
            _ => Const::ZERO,
        };
        chain.push(Element::Translate([x.clone(), y.clone(), z]));
    }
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
