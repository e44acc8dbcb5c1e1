//! The rustdoc of generated functions: closed forms in readable math, the
//! shared temporaries they use, and operation counts.

use std::collections::{HashMap, HashSet};

use super::schedule::{Let, Name, OpCounts, Schedule};
use crate::expr::print::{Symbols, math};
use crate::expr::{ExprId, Graph};

/// Formulas of `outputs` (label, node) as doc lines, in a `text` block,
/// followed by the temporaries they share.
pub(crate) fn formulas(
    g: &Graph,
    schedule: &Schedule,
    symbols: &Symbols,
    labels: &HashMap<ExprId, String>,
    outputs: &[(String, ExprId)],
) -> Vec<String> {
    // Temporaries whose text is short are written out where they are used;
    // the others are named, as in the code, and listed after the formulas.
    // Outputs are always written out, so they are never named.
    let mut long: HashSet<ExprId> = HashSet::new();
    for l in &schedule.lets {
        if let Let::Temp { id, .. } = l {
            if outputs.iter().any(|(_, o)| o == id) {
                continue;
            }
            let text = math(
                g,
                *id,
                symbols,
                &doc_name(schedule, labels, &long, Some(*id)),
            );
            if text.chars().count() > INLINE_CHARS {
                long.insert(*id);
            }
        }
    }
    let named = |except: Option<ExprId>| doc_name(schedule, labels, &long, except);
    let mut lines = vec!["```text".to_string()];
    let width = outputs
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    for (label, id) in outputs {
        let pad = " ".repeat(width - label.chars().count());
        let text = math(g, *id, symbols, &named(Some(*id)));
        lines.push(format!("{label}{pad} = {text}"));
    }
    let shared: Vec<String> = schedule
        .lets
        .iter()
        .filter_map(|l| match l {
            Let::Temp { id, index } if long.contains(id) && !labels.contains_key(id) => Some(
                format!("t{index} = {}", math(g, *id, symbols, &named(Some(*id)))),
            ),
            _ => None,
        })
        .collect();
    if !shared.is_empty() {
        lines.push(String::new());
        lines.push("where".to_string());
        lines.extend(shared.into_iter().map(|l| format!("  {l}")));
    }
    lines.push("```".to_string());
    lines
}

/// Temporaries up to this many characters are written inline in the docs.
const INLINE_CHARS: usize = 32;

/// How the docs name a node: its label, else `t<i>` for a long temporary
/// other than `except`, else nothing (written out).
fn doc_name<'a>(
    schedule: &'a Schedule,
    labels: &'a HashMap<ExprId, String>,
    long: &'a HashSet<ExprId>,
    except: Option<ExprId>,
) -> impl Fn(ExprId) -> Option<String> + 'a {
    move |id| {
        if let Some(l) = labels.get(&id) {
            return Some(l.clone());
        }
        match schedule.name(id) {
            Some(Name::Temp(i)) if Some(id) != except && long.contains(&id) => {
                Some(format!("t{i}"))
            }
            _ => None,
        }
    }
}

/// `Operations: 2 sin_cos, 10 mul, 9 add/sub, 1 neg.`
pub(crate) fn counts(c: &OpCounts) -> String {
    format!(
        "Operations: {} `sin_cos`, {} mul, {} add/sub, {} neg (shared subexpressions counted once).",
        c.sin_cos, c.mul, c.add, c.neg
    )
}
