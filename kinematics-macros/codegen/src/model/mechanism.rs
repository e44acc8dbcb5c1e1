//! The checked mechanism: its attributes, its working modes, and the rows
//! its legs meet on and its controller commands, resolved.

use syn::{Attribute, Ident, Path, Result};

use super::{Errors, Space, attributes};
use crate::lang::mechanism::MechanismDecl;

/// A mechanism declaration that passed every check, with what the checks
/// resolved.
pub(crate) struct Mechanism<'d> {
    pub(crate) decl: &'d MechanismDecl,
    /// The user's doc comments, passed through to the mechanism type.
    pub(crate) docs: Vec<Attribute>,
    /// Path of the facade (or runtime) crate in generated code.
    pub(crate) krate: Path,
    pub(crate) rows: Rows,
}

/// A declaration's attributes (taken out of it: nothing reads them after)
/// as its doc comments and crate path; anything else is an error. Checked
/// before a file is read, so that its errors come first.
pub(crate) fn mechanism_attributes(attrs: Vec<Attribute>) -> Result<(Vec<Attribute>, Path)> {
    let mut errors = Errors::default();
    let (docs, krate) = attributes(attrs, "a mechanism", &mut errors);
    errors.finish()?;
    Ok((docs, krate))
}

/// The rows a declaration names, resolved: the closure rows as indices
/// into the legs' pose rows (planar `x, y, phi`; spatial `x, y, z`, then
/// `rx, ry, rz` of the rotation), and the task rows as indices into the
/// closure rows.
pub(crate) struct Rows {
    pub(crate) closure: Vec<usize>,
    pub(crate) task: Vec<usize>,
}

/// Resolves and checks the working modes, the closure and task rows.
pub(crate) fn check_mechanism(
    decl: &MechanismDecl,
    (docs, krate): (Vec<Attribute>, Path),
) -> Result<Mechanism<'_>> {
    let mut errors = Errors::default();
    for (joint, sign) in decl.modes.iter().flatten() {
        if sign != "positive" && sign != "negative" {
            errors.at(
                sign,
                format!(
                    "expected `{joint}: positive` or `{joint}: negative`: the working mode in which the joint's sine (or value, if prismatic) keeps that sign"
                ),
            );
        }
    }
    if decl.legs.len() < 2 {
        errors.at(&decl.name, "a parallel mechanism needs at least two legs");
    }
    let names: &[&str] = match decl.space {
        Space::Planar => &["x", "y", "phi"],
        Space::Spatial => &["x", "y", "z", "rx", "ry", "rz"],
    };
    let resolve = |what: &str, rows: &[Ident], errors: &mut Errors| {
        let mut out = Vec::new();
        for t in rows {
            match names.iter().position(|n| t == n) {
                Some(i) if out.contains(&i) => {
                    errors.at(t, format!("{what} row `{t}` is listed twice"))
                }
                Some(i) => out.push(i),
                None => errors.at(
                    t,
                    format!(
                        "unknown {what} row `{t}`: expected one of {}",
                        names.join(", ")
                    ),
                ),
            }
        }
        out
    };
    let task_pose_rows = resolve("task", &decl.task, &mut errors);
    if decl.task.is_empty() {
        errors.at(&decl.name, "the task needs at least one row");
    }
    let closure = match &decl.closure {
        None => task_pose_rows.clone(),
        Some((keyword, rows)) => {
            if rows.is_empty() {
                errors.at(keyword, "the closure needs at least one row");
            }
            resolve("closure", rows, &mut errors)
        }
    };
    let mut task = Vec::new();
    for (t, row) in decl.task.iter().zip(&task_pose_rows) {
        match closure.iter().position(|c| c == row) {
            Some(i) => task.push(i),
            None => errors.at(
                t,
                format!(
                    "task row `{t}` is not among the closure rows ({}): the controller commands rows the legs meet on",
                    closure.iter().map(|&c| names[c]).collect::<Vec<_>>().join(", ")
                ),
            ),
        }
    }
    errors.finish()?;
    Ok(Mechanism {
        decl,
        docs,
        krate,
        rows: Rows { closure, task },
    })
}
